// `fatiguesim ida --opensim-so` on arm26's inverse-kinematics trial (runs the built tool): the
// results' contract (time [s] first, one <muscle>.activation[-] and one <muscle>.force[N] per
// muscle), frames at the motion's own time stamps, the two formulations agreeing to 1e-6 in
// activation, and the passive fibre force left out (force = F_CE) where the paper's default
// includes it (force = F_CE + F_PE, with F_PE of tens of N on this trial).
#include "../hardening/ToolRun.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

using hardening::run;

namespace {
struct Csv {
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
    int column(const std::string& name) const {
        const auto it = std::find(header.begin(), header.end(), name);
        return it == header.end() ? -1 : static_cast<int>(it - header.begin());
    }
    int count(const std::string& name) const {
        return static_cast<int>(std::count(header.begin(), header.end(), name));
    }
};

Csv readCsv(const hardening::fs::path& p) {
    std::istringstream in(hardening::readFile(p));
    Csv c;
    std::string line;
    std::getline(in, line);
    std::istringstream h(line);
    for (std::string f; std::getline(h, f, ',');) c.header.push_back(f);
    while (std::getline(in, line)) {
        std::istringstream r(line);
        std::vector<double> row;
        for (std::string f; std::getline(r, f, ',');) row.push_back(std::stod(f));
        if (!row.empty()) c.rows.push_back(row);
    }
    return c;
}

const std::string kData = hardening::sourceDir() + "/tests/motion/data/";
const std::string kOsim = hardening::sourceDir() + "/opensim/models/arm26/arm26.osim";
const std::vector<std::string> kMuscles = {"TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"};

Csv runIda(const std::string& formulation, bool opensimSo) {
    const auto out = hardening::scratch() / ("arm26_ida_" + formulation + (opensimSo ? "_so" : ""));
    const hardening::ToolRun r = run(
        "ida " + kOsim + " --motion " + kData + "arm26_InverseKinematics.mot --lowpass 6 --ignore-unmatched-columns " +
        (opensimSo ? "--opensim-so " : "") + "--formulation " + formulation + " --out " + out.string());
    EXPECT_EQ(r.status, 0) << r.err;
    return readCsv(out / ("ida_" + formulation + ".csv"));
}
}  // namespace

TEST(OpensimSoIda, Arm26BothFormulationsAtTheMotionsTimeStamps) {
    // The trial's own time column (121 rows, 0 .. 1 s).
    std::vector<double> stamps;
    {
        std::istringstream in(hardening::readFile(kData + "arm26_InverseKinematics.mot"));
        std::string line;
        while (std::getline(in, line) && line != "endheader") {}
        std::getline(in, line);  // labels
        while (std::getline(in, line)) {
            std::istringstream r(line);
            double t;
            if (r >> t) stamps.push_back(t);
        }
    }
    ASSERT_EQ(stamps.size(), 121u);
    const Csv nat = runIda("natural", true), sim = runIda("simbody", true);
    for (const Csv* c : {&nat, &sim}) {
        ASSERT_FALSE(c->header.empty());
        EXPECT_EQ(c->header[0], "time[s]");
        for (const std::string& m : kMuscles) {
            EXPECT_EQ(c->count(m + ".activation[-]"), 1) << m;
            EXPECT_EQ(c->count(m + ".force[N]"), 1) << m;
        }
        ASSERT_EQ(c->rows.size(), stamps.size());
        for (std::size_t k = 0; k < stamps.size(); ++k) EXPECT_NEAR(c->rows[k][0], stamps[k], 1e-6) << "row " << k;
    }
    double worst = 0;
    for (const std::string& m : kMuscles) {
        const int a = nat.column(m + ".activation[-]");
        ASSERT_EQ(a, sim.column(m + ".activation[-]"));
        for (std::size_t k = 0; k < nat.rows.size(); ++k) {
            EXPECT_NEAR(nat.rows[k][a], sim.rows[k][a], 1e-6) << m << " row " << k;
            worst = std::max(worst, std::fabs(nat.rows[k][a] - sim.rows[k][a]));
        }
    }
    std::printf("arm26 --opensim-so: natural vs Simbody, largest activation difference %.2e over %zu frames\n", worst,
                nat.rows.size());
}

TEST(OpensimSoIda, PassiveForceLeftOut) {
    const Csv so = runIda("simbody", true), paper = runIda("simbody", false);
    double largestPassive = 0;
    for (const std::string& m : kMuscles) {
        const int f = so.column(m + ".force[N]"), ce = so.column(m + ".F_CE[N]"), pe = so.column(m + ".F_PE[N]");
        ASSERT_GT(f, 0);
        ASSERT_GT(ce, 0);
        ASSERT_GT(pe, 0);
        for (const auto& row : so.rows) {
            EXPECT_NEAR(row[f], row[ce], 1e-6 * (1 + std::fabs(row[ce]))) << m << " t = " << row[0];
            largestPassive = std::max(largestPassive, row[pe]);
        }
        for (const auto& row : paper.rows)
            EXPECT_NEAR(row[f], row[ce] + row[pe], 1e-6 * (1 + std::fabs(row[ce] + row[pe]))) << m << " t = " << row[0];
    }
    // The trial stretches the long heads: the passive term the conventions drop is tens of N.
    EXPECT_GT(largestPassive, 10.0);
}

TEST(OpensimSoIda, BadOptionsAreRefused) {
    hardening::ToolRun r =
        run("ida " + kOsim + " --motion " + kData +
            "arm26_InverseKinematics.mot --lowpass 6 --ignore-unmatched-columns --activation-exponent 3 "
            "--out " +
            (hardening::scratch() / "bad1").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--activation-exponent goes with --opensim-so"), std::string::npos) << r.err;
    r = run("ida " + kOsim + " --motion " + kData +
            "arm26_InverseKinematics.mot --lowpass 6 --ignore-unmatched-columns --opensim-so --activation-exponent 1.5 "
            "--out " +
            (hardening::scratch() / "bad2").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--activation-exponent must be >= 2"), std::string::npos) << r.err;
}
