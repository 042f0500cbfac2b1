// Installs the built tree into a temporary prefix (cmake --install) and packs and unpacks the
// Debian package (cpack, dpkg-deb -x), then for each builds examples/consumer with nothing but
// find_package(FatigueSim COMPONENTS plugin) in CMake's Release mode, and the same program with
// g++ and pkg-config, runs both and checks M_F after 20 s at full activation against the closed
// form of the fatigue model (FullActivationClosedForm.h) and F_CE = RC F^_CE.
#include "FullActivationClosedForm.h"
#include "muscle/FatigueModel.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

/// Runs a shell command, returning its exit status; output goes to `log`.
int run(const std::string& cmd, const fs::path& log) {
    const std::string full = "(" + cmd + ") >>'" + log.string() + "' 2>&1";
    const int rc = std::system(full.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

std::string readFile(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// "name = value ..." lines of the consumer's output.
std::map<std::string, double> parseValues(const std::string& text) {
    std::map<std::string, double> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        const auto eq = line.find(" = ");
        if (eq == std::string::npos) continue;
        out[line.substr(0, eq)] = std::atof(line.c_str() + eq + 3);
    }
    return out;
}

/// A fresh folder for one route, under the build tree.
fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::path(std::string(FSIM_BINARY_DIR)) / "package-test" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

/// Builds and runs both consumers against the FatigueSim installed under `prefix`.
void checkConsumers(const fs::path& prefix, const fs::path& work) {
    const std::string src = std::string(FSIM_SOURCE_DIR) + "/examples/consumer";
    const fs::path log = work / "consumers.log";
    // CMake: Release (which adds -DNDEBUG), nothing but CMAKE_PREFIX_PATH.
    ASSERT_EQ(run("cmake -S '" + src + "' -B '" + (work / "cmake-build").string() +
                      "' -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH='" + prefix.string() + "'",
                  log),
              0)
        << readFile(log);
    ASSERT_EQ(run("cmake --build '" + (work / "cmake-build").string() + "'", log), 0) << readFile(log);
    const fs::path out1 = work / "cmake-consumer.out";
    ASSERT_EQ(run("'" + (work / "cmake-build" / "fatiguing_pendulum").string() + "' > '" + out1.string() + "'", log), 0)
        << readFile(log);
    // pkg-config: -DNDEBUG first, as a release build would; the package's flags must undo it.
    const fs::path out2 = work / "pkgconfig-consumer.out";
    const std::string pc = "PKG_CONFIG_PATH='" + (prefix / "lib" / "pkgconfig").string() + "'";
    ASSERT_EQ(run("g++ -std=c++17 -O2 -DNDEBUG '" + src + "/fatiguing_pendulum.cpp' -o '" +
                      (work / "pc-consumer").string() + "' $(" + pc + " pkg-config --cflags --libs fatiguesim)",
                  log),
              0)
        << readFile(log);
    ASSERT_EQ(run("'" + (work / "pc-consumer").string() + "' > '" + out2.string() + "'", log), 0) << readFile(log);

    const fsim::FatigueParameters p;  // the paper's rates, the "paper" preset
    const auto exact = fsim::test::fullActivationFatigue(p.F, p.R, p.LD, 20.0);
    for (const fs::path& out : {out1, out2}) {
        const std::string text = readFile(out);
        auto v = parseValues(text);
        SCOPED_TRACE(out.string() + ":\n" + text);
        EXPECT_NE(text.find("fatiguesim " + std::string(FSIM_VERSION_STRING)), std::string::npos);
        EXPECT_NEAR(v["t"], 20.0, 1e-12);
        // The consumer asks for accuracy 1e-6: the plugin's M_F must be that close.
        EXPECT_NEAR(v["M_F"], exact[2], 1e-6);
        EXPECT_NEAR(v["M_A"], exact[0], 1e-6);
        EXPECT_NEAR(v["M_A"] + v["M_R"] + v["M_F"], 1.0, 3e-9);  // printed to 9 digits
        // F_CE = a RC F^_CE with a = 1 (printed to 9 digits: relative 1e-8).
        EXPECT_NEAR(v["F_CE"], (1 - v["M_F"]) * v["F^_CE"], 1e-8 * v["F^_CE"]);
        EXPECT_GT(v["F^_CE"], 10.0) << "the muscle must carry load";
    }
}

}  // namespace

TEST(Package, InstalledPrefixServesCMakeAndPkgConfigConsumers) {
    const fs::path work = freshDir("prefix");
    const fs::path prefix = work / "prefix", log = work / "install.log";
    ASSERT_EQ(run("cmake --install '" + std::string(FSIM_BINARY_DIR) + "' --prefix '" + prefix.string() + "'", log), 0)
        << readFile(log);
    EXPECT_TRUE(fs::exists(prefix / "lib/cmake/FatigueSim/FatigueSimConfig.cmake"));
    EXPECT_TRUE(fs::exists(prefix / "lib/cmake/FatigueSim/FatigueSimConfigVersion.cmake"));
    EXPECT_TRUE(fs::exists(prefix / "include/fatiguesim/plugin/FatigueMuscleSubsystem.h"));
    EXPECT_TRUE(fs::exists(prefix / "include/fatiguesim/muscle/FatigueModel.h"));
    EXPECT_TRUE(fs::exists(prefix / "lib/pkgconfig/fatiguesim.pc"));
    checkConsumers(prefix, work);
}

TEST(Package, DebianPackageDependsAndServesConsumers) {
    const fs::path work = freshDir("deb");
    const fs::path log = work / "cpack.log";
    ASSERT_EQ(run("cd '" + work.string() + "' && cpack -G DEB --config '" + std::string(FSIM_BINARY_DIR) +
                      "/CPackConfig.cmake' -B '" + work.string() + "'",
                  log),
              0)
        << readFile(log);
    const fs::path deb = work / ("fatiguesim_" + std::string(FSIM_VERSION_STRING) + "_amd64.deb");
    ASSERT_TRUE(fs::exists(deb)) << readFile(log);
    const fs::path info = work / "info.txt";
    ASSERT_EQ(run("dpkg-deb -I '" + deb.string() + "' > '" + info.string() + "'", log), 0) << readFile(log);
    const std::string control = readFile(info);
    EXPECT_NE(control.find("Depends:"), std::string::npos) << control;
    EXPECT_NE(control.find("libsimbody-dev"), std::string::npos) << control;
    EXPECT_NE(control.find("libsimbody3.7"), std::string::npos) << "dpkg-shlibdeps: " << control;
    const fs::path root = work / "root";
    ASSERT_EQ(run("dpkg-deb -x '" + deb.string() + "' '" + root.string() + "'", log), 0) << readFile(log);
    EXPECT_TRUE(fs::exists(root / "usr/lib/cmake/FatigueSim/FatigueSimConfig.cmake"));
    EXPECT_TRUE(fs::exists(root / "usr/include/fatiguesim/plugin/FatigueMuscleSubsystem.h"));
    checkConsumers(root / "usr", work);

    // The Python package the .deb installs into dist-packages: M_F after 20 s at TL = 1 from rest
    // against the same closed form (the exact integrator: round-off).
    EXPECT_NE(control.find("python3-numpy"), std::string::npos) << control;
    const fs::path site = root / "usr/lib/python3/dist-packages";
    ASSERT_TRUE(fs::exists(site / "fatiguesim/__init__.py"));
    const fs::path pyOut = work / "python.out";
    ASSERT_EQ(run("PYTHONPATH='" + site.string() +
                      "' /usr/bin/python3 -c 'import fatiguesim as fs; "
                      "print(\"%.17g\" % fs.preset(\"paper\").advance([0.0, 1.0, 0.0], 1.0, 20.0)[2])' > '" +
                      pyOut.string() + "'",
                  log),
              0)
        << readFile(log);
    const fsim::FatigueParameters p;
    EXPECT_NEAR(std::atof(readFile(pyOut).c_str()), fsim::test::fullActivationFatigue(p.F, p.R, p.LD, 20.0)[2], 1e-12)
        << readFile(pyOut);
}

// The plugin alone, as a user who wants only it configures the project: the build must find
// Simbody and Eigen (its wrapping surfaces, wrap/) and nothing of the optimizer, the model reader
// or the command line, and its install must serve the same consumers.
TEST(Package, PluginComponentAloneNeedsOnlySimbodyAndEigen) {
    const fs::path work = freshDir("plugin-only");
    const fs::path build = work / "build", prefix = work / "prefix", log = work / "build.log";
    ASSERT_EQ(run("cmake -S '" + std::string(FSIM_SOURCE_DIR) + "' -B '" + build.string() +
                      "' -DCMAKE_BUILD_TYPE=Release -DFATIGUESIM_COMPONENTS=plugin -DFSIM_BUILD_TESTS=OFF "
                      "-DFSIM_BUILD_BENCHMARKS=OFF",
                  log),
              0)
        << readFile(log);
    EXPECT_NE(readFile(log).find("layers muscle wrap plugin\n"), std::string::npos) << readFile(log);
    const std::string cache = readFile(build / "CMakeCache.txt");
    for (const char* other : {"yaml-cpp_DIR", "CLI11_DIR", "fmt_DIR", "nlohmann_json_DIR", "pybind11_DIR", "IPOPT"})
        EXPECT_EQ(cache.find(other), std::string::npos) << "the plugin-only build looked for " << other;
    ASSERT_EQ(run("cmake --build '" + build.string() + "' -j2", log), 0) << readFile(log);
    ASSERT_EQ(run("cmake --install '" + build.string() + "' --prefix '" + prefix.string() + "'", log), 0)
        << readFile(log);
    EXPECT_TRUE(fs::exists(prefix / "include/fatiguesim/plugin/FatigueMuscleSubsystem.h"));
    EXPECT_TRUE(fs::exists(prefix / "include/fatiguesim/wrap/WrapPath.h"));
    EXPECT_FALSE(fs::exists(prefix / "include/fatiguesim/ida"));
    checkConsumers(prefix, work);
}
