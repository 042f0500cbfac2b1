// The validation suite (validation/): its machinery with stand-in formulations (always), and
// the real bundled suite with both formulations (when this build has both).
#include "FakeFormulation.h"

#include "formulations/FormulationFactory.h"
#include "model/ModelLoader.h"
#include "validation/Report.h"
#include "validation/ValidationSuite.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using namespace fsim::validation;
using namespace fsim::formulations;
using fsim::model::ModelDescription;

namespace {

std::string outDir(const std::string& name) {
#ifdef FSIM_TEST_OUTPUT_DIR
    fs::path p = fs::path(FSIM_TEST_OUTPUT_DIR) / name;
#else
    fs::path p = fs::temp_directory_path() / "fsim_validation_suite" / name;
#endif
    fs::remove_all(p);
    return p.string();
}

ModelDescription load(const std::string& stem) {
    return fsim::model::loadModelFile(bundledModelsDir() + "/" + stem + ".yaml");
}

FormulationMaker fakes(const ModelDescription& a, const ModelDescription& b, double noise = 0.0,
                       std::set<std::string> unsupportedB = {}) {
    return [&a, &b, noise, unsupportedB](const std::string& name) -> std::unique_ptr<Formulation> {
        if (name == kFormulationA) return std::make_unique<fake::FakeFormulation>(a, name);
        return std::make_unique<fake::FakeFormulation>(b, name, noise, unsupportedB);
    };
}

const CheckResult* find(const ModelResult& r, const std::string& name) {
    for (const auto& c : r.checks)
        if (c.name == name) return &c;
    return nullptr;
}

std::string explain(const ModelResult& r) {
    std::ostringstream os;
    for (const auto& c : r.checks)
        os << r.name << " " << c.name << ": " << toString(c.status) << " max " << c.maxError << " tol " << c.tolerance
           << " " << c.units << " — " << c.detail << "\n";
    return os.str();
}

std::string readAll(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// summary.json has exactly the documented keys and types.
void expectSummaryShape(const nlohmann::json& j, const SuiteResult& r) {
    ASSERT_TRUE(j.is_object());
    EXPECT_EQ(j.size(), 2u);
    ASSERT_TRUE(j.contains("passed") && j["passed"].is_boolean());
    EXPECT_EQ(j["passed"].get<bool>(), r.passed());
    ASSERT_TRUE(j.contains("models") && j["models"].is_array());
    ASSERT_EQ(j["models"].size(), r.models.size());
    for (std::size_t m = 0; m < r.models.size(); ++m) {
        const auto& jm = j["models"][m];
        ASSERT_TRUE(jm.is_object());
        EXPECT_EQ(jm.size(), 3u);
        EXPECT_EQ(jm.at("name").get<std::string>(), r.models[m].name);
        EXPECT_EQ(jm.at("passed").get<bool>(), r.models[m].passed());
        ASSERT_TRUE(jm.at("checks").is_array());
        ASSERT_EQ(jm["checks"].size(), r.models[m].checks.size());
        for (std::size_t c = 0; c < r.models[m].checks.size(); ++c) {
            const auto& jc = jm["checks"][c];
            const CheckResult& cr = r.models[m].checks[c];
            ASSERT_TRUE(jc.is_object());
            EXPECT_EQ(jc.size(), 5u);
            EXPECT_EQ(jc.at("name").get<std::string>(), cr.name);
            EXPECT_TRUE(jc.at("max_error").is_number() || jc.at("max_error").is_null());
            EXPECT_TRUE(jc.at("tolerance").is_number() || jc.at("tolerance").is_null());
            EXPECT_TRUE(jc.at("units").is_string());
            EXPECT_EQ(jc.at("passed").get<bool>(), cr.passed());
            if (cr.status == CheckStatus::NotAvailable) {
                EXPECT_TRUE(jc["max_error"].is_null());
                EXPECT_FALSE(jc["passed"].get<bool>());
            }
            if (cr.passed()) {
                EXPECT_TRUE(jc["max_error"].is_number());
                EXPECT_LE(jc["max_error"].get<double>(), jc["tolerance"].get<double>());
            }
        }
    }
}

void expectOutputs(const SuiteResult& r, const ReportFiles& files, const std::string& dir) {
    for (const std::string f : {"summary.json", "report.md", "report.html"}) {
        EXPECT_TRUE(fs::exists(fs::path(dir) / f)) << f;
        EXPECT_FALSE(fs::exists(fs::path(dir) / (f + ".partial"))) << f;
    }
    EXPECT_TRUE(files.figureProblem.empty()) << files.figureProblem;
    const std::string md = readAll(files.markdown), html = readAll(files.html);
    int withFigure = 0;
    for (const auto& m : r.models)
        for (const auto& c : m.checks) {
            EXPECT_NE(md.find(m.name + ": " + c.name), std::string::npos) << c.name;
            EXPECT_NE(html.find(c.name), std::string::npos) << c.name;
            EXPECT_FALSE(c.why.empty()) << c.name;
            EXPECT_FALSE(c.units.empty()) << c.name;
            if (c.figure.x.empty()) continue;
            ++withFigure;
            std::string stem = m.name + "__" + c.name;
            for (char& ch : stem)
                if (ch == '.') ch = '_';
            for (const std::string ext : {".png", ".svg"}) {
                const fs::path f = fs::path(dir) / "figures" / (stem + ext);
                EXPECT_TRUE(fs::exists(f) && fs::file_size(f) > 1000) << f;
            }
        }
    EXPECT_EQ(files.figures.size(), 2u * static_cast<std::size_t>(withFigure));
    // Self-contained HTML: every figure embedded, nothing linked.
    std::size_t embedded = 0;
    for (std::size_t p = html.find("data:image/png;base64,"); p != std::string::npos;
         p = html.find("data:image/png;base64,", p + 1))
        ++embedded;
    EXPECT_EQ(embedded, static_cast<std::size_t>(withFigure));
    EXPECT_EQ(html.find("src=\"figures/"), std::string::npos);
}

}  // namespace

// ---- Machinery, with stand-in formulations -------------------------------------------------

TEST(ValidationSuiteMachinery, IdenticalFormulationsPassEveryCheckAndTheReportHasTheDocumentedShape) {
    SuiteResult r;
    std::vector<ModelDescription> models;
    SuiteSettings s;
    s.soMaxSpan = 5.0;
    for (const auto& f : bundledModelFiles()) models.push_back(withForwardActivation(fsim::model::loadModelFile(f), s));
    ASSERT_EQ(models.size(), 6u);  // the bundled suite: the five validation models and example.yaml
    for (const auto& d : models) r.models.push_back(validateModel(d, fakes(d, d, 1e-7), s));
    for (const auto& m : r.models) {
        EXPECT_TRUE(m.passed()) << explain(m);
        EXPECT_FALSE(m.checks.empty());
    }
    EXPECT_TRUE(r.passed());
    // Applicable checks only: the four-bar (a closed loop without muscles) has no muscle or SO checks.
    auto named = [&r](const std::string& n) -> const ModelResult& {
        for (const auto& m : r.models)
            if (m.name == n) return m;
        throw std::runtime_error("no model " + n);
    };
    const ModelResult& fourBar = named("four_bar");
    EXPECT_EQ(find(fourBar, "muscle.lengths"), nullptr);
    EXPECT_EQ(find(fourBar, "so.activations"), nullptr);
    EXPECT_NE(find(fourBar, "kinematics.assembled_coordinates"), nullptr);
    EXPECT_NE(find(fourBar, "id.joint_reaction_moments"), nullptr);
    const ModelResult& elbow = named("elbow");
    for (const char* c : {"kinematics.points", "muscle.lengths", "muscle.lengthening_speeds", "muscle.moment_arms",
                          "fda.joint_angles", "fda.point_positions", "id.driver_efforts", "id.joint_reaction_forces",
                          "so.activations", "so.fatigue_states", "so.endurance_time"})
        EXPECT_NE(find(elbow, c), nullptr) << c;
    // The known forward-dynamics offset shows up as the error (1e-7 rad/s over the span).
    EXPECT_NEAR(find(named("simple_pendulum"), "fda.joint_angles")->maxError, 1e-7 * s.fdaDuration, 1e-9);

    const std::string dir = outDir("machinery");
    const ReportFiles files = writeReport(r, dir);
    expectOutputs(r, files, dir);
    const nlohmann::json j = nlohmann::json::parse(readAll(files.summaryJson));
    expectSummaryShape(j, r);
    EXPECT_TRUE(j["passed"].get<bool>());
    EXPECT_EQ(j, nlohmann::json::parse(summaryJson(r)));
    EXPECT_EQ(summaryJson(r).rfind("{\"passed\":true,\"models\":[{\"name\":", 0), 0u);  // documented key order
}

TEST(ValidationSuiteMachinery, AShiftedMusclePointFailsTheChecksItAffectsAndOnlyThose) {
    const ModelDescription d = load("elbow");
    ModelDescription moved = d;
    moved.muscles[0].path[1].location[0] += 0.005;  // insertion 5 mm off in one formulation
    SuiteSettings s;
    s.groups = {"kinematics", "fda"};
    const ModelResult r = validateModel(d, fakes(d, moved), s);
    EXPECT_FALSE(r.passed());
    for (const char* c : {"muscle.lengths", "muscle.moment_arms", "fda.muscle_lengths"}) {
        ASSERT_NE(find(r, c), nullptr) << c;
        EXPECT_EQ(find(r, c)->status, CheckStatus::Failed) << c;
        EXPECT_GT(find(r, c)->maxError, 1e-4) << c;
    }
    EXPECT_NE(find(r, "muscle.lengths")->detail.find("elbow_flexors"), std::string::npos)
        << find(r, "muscle.lengths")->detail;
    // Points are compared at the same body-fixed locations in both: the shift does not touch them.
    EXPECT_EQ(find(r, "kinematics.points")->status, CheckStatus::Passed);
    EXPECT_EQ(find(r, "fda.joint_angles")->status, CheckStatus::Passed);
    EXPECT_NE(summaryJson(SuiteResult{{r}}).find("\"passed\":false"), std::string::npos);
}

// Fatigue states that never leave rest (the elbow's muscle has no activation function, so forward
// dynamics keeps it at (0, 1, 0) in both) agree trivially: the check is "not exercised", not
// passed. With withForwardActivation the muscle runs at SuiteSettings::fdaActivation and the
// states move.
TEST(ValidationSuiteMachinery, FatigueStatesThatNeverMoveAreNotExercised) {
    const ModelDescription d = load("elbow");
    SuiteSettings s;
    s.groups = {"fda"};
    const ModelResult idle = validateModel(d, fakes(d, d), s);
    ASSERT_NE(find(idle, "fda.fatigue_states"), nullptr);
    EXPECT_EQ(find(idle, "fda.fatigue_states")->status, CheckStatus::NotExercised) << explain(idle);
    EXPECT_EQ(find(idle, "fda.fatigue_states")->maxError, 0.0);
    EXPECT_NE(find(idle, "fda.fatigue_states")->detail.find("no evidence"), std::string::npos);
    EXPECT_TRUE(find(idle, "fda.joint_angles")->passed());
    EXPECT_FALSE(idle.passed());
    EXPECT_NE(summaryJson(SuiteResult{{idle}}).find("\"passed\":false"), std::string::npos);

    const ModelDescription active = withForwardActivation(d, s);
    EXPECT_EQ(active.muscles[0].activation.evaluate(0.5), s.fdaActivation);
    const ModelResult moved = validateModel(active, fakes(active, active), s);
    EXPECT_TRUE(moved.passed()) << explain(moved);
    // The legend names the states.
    const auto& series = find(moved, "fda.fatigue_states")->figure.series;
    ASSERT_EQ(series.size(), 3u);
    EXPECT_EQ(series[0].label, "elbow_flexors.MA");
    EXPECT_EQ(series[1].label, "elbow_flexors.MR");
    EXPECT_EQ(series[2].label, "elbow_flexors.MF");
}

// A model's own non-zero activation functions are kept.
TEST(ValidationSuiteMachinery, ForwardActivationKeepsTheModelsOwnActivations) {
    const ModelDescription d = load("example");
    const ModelDescription out = withForwardActivation(d);
    ASSERT_EQ(out.muscles.size(), d.muscles.size());
    for (std::size_t m = 0; m < d.muscles.size(); ++m)
        for (double t : {0.0, 0.3, 0.7})
            EXPECT_EQ(out.muscles[m].activation.evaluate(t), d.muscles[m].activation.evaluate(t)) << m;
}

TEST(ValidationSuiteMachinery, NotSupportedIsNotAvailableNeverPassed) {
    const ModelDescription d = load("elbow");
    SuiteSettings s;
    s.groups = {"kinematics", "so"};
    s.soMaxSpan = 2.0;
    const ModelResult r = validateModel(d, fakes(d, d, 0.0, {"runStaticOptimization"}), s);
    EXPECT_FALSE(r.passed());
    for (const char* c : {"so.activations", "so.fatigue_states", "so.endurance_time"}) {
        ASSERT_NE(find(r, c), nullptr);
        EXPECT_EQ(find(r, c)->status, CheckStatus::NotAvailable) << c;
        EXPECT_NE(find(r, c)->detail.find("not supported"), std::string::npos) << find(r, c)->detail;
        EXPECT_NE(find(r, c)->detail.find(kFormulationB), std::string::npos) << find(r, c)->detail;
    }
    EXPECT_TRUE(find(r, "muscle.lengths")->passed());
    const nlohmann::json j = nlohmann::json::parse(summaryJson(SuiteResult{{r}}));
    expectSummaryShape(j, SuiteResult{{r}});
    EXPECT_FALSE(j["passed"].get<bool>());
}

// "Not available" comes from the exception's type (formulations::NotSupported), never from its
// words: a plain std::runtime_error saying "not supported" is a failed check.
TEST(ValidationSuiteMachinery, OnlyTheNotSupportedTypeMakesACheckNotAvailable) {
    const ModelDescription d = load("elbow");
    SuiteSettings s;
    s.groups = {"so"};
    s.soMaxSpan = 2.0;
    const ModelResult r = validateModel(d, fakes(d, d, 0.0, {"runStaticOptimization plain error"}), s);
    EXPECT_FALSE(r.passed());
    for (const char* c : {"so.activations", "so.fatigue_states", "so.endurance_time"}) {
        ASSERT_NE(find(r, c), nullptr);
        EXPECT_EQ(find(r, c)->status, CheckStatus::Failed) << c;
        EXPECT_NE(find(r, c)->detail.find("not supported"), std::string::npos) << find(r, c)->detail;
    }
}

TEST(ValidationSuiteMachinery, AFeatureOnlyTheOtherFormulationHasIsNotAvailable) {
    const ModelDescription d = load("elbow");
    SuiteSettings s;
    s.groups = {"id"};
    const ModelResult r = validateModel(d, fakes(d, d, 0.0, {"calcInverseDynamics only elsewhere"}), s);
    ASSERT_NE(find(r, "id.driver_efforts"), nullptr);
    EXPECT_EQ(find(r, "id.driver_efforts")->status, CheckStatus::NotAvailable) << explain(r);
    EXPECT_FALSE(r.passed());
}

TEST(ValidationSuiteMachinery, AFormulationMissingFromTheBuildMakesEveryCheckNotAvailable) {
    const ModelDescription d = load("simple_pendulum");
    const ModelResult r = validateModel(d, [&d](const std::string& name) -> std::unique_ptr<Formulation> {
        if (name == kFormulationB) throw NotSupported("formulation 'natural' is not part of this build");
        return std::make_unique<fake::FakeFormulation>(d, name);
    });
    ASSERT_FALSE(r.checks.empty());
    for (const auto& c : r.checks) {
        EXPECT_EQ(c.status, CheckStatus::NotAvailable) << c.name;
        EXPECT_NE(c.detail.find("not part of this build"), std::string::npos);
    }
    EXPECT_FALSE(r.passed());
    EXPECT_FALSE(SuiteResult{}.passed());  // nothing checked is not a pass either
}

TEST(ValidationSuiteMachinery, AnEnduranceTimeOneFrameApartPassesTwoFramesApartFails) {
    // The fake fails at start + 3 s; shifting one model's start time moves the endurance time.
    const ModelDescription d = load("elbow");
    SuiteSettings s;
    s.groups = {"so"};
    s.soMaxSpan = 5.0;
    auto endurance = [&](double shift) {
        ModelDescription other = d;
        other.analysis.startTime = shift;  // its failAt is 3 + shift; frames stay on the same grid
        return validateModel(d, fakes(d, other), s);
    };
    const ModelResult same = endurance(0.0);
    EXPECT_TRUE(find(same, "so.endurance_time")->passed()) << explain(same);
    const ModelResult twoFrames = endurance(0.2);  // 10 Hz frames: 2 frames later
    EXPECT_EQ(find(twoFrames, "so.endurance_time")->status, CheckStatus::Failed) << explain(twoFrames);
    EXPECT_NEAR(find(twoFrames, "so.endurance_time")->maxError, 0.2, 1e-9);
}

// ---- The command (its stdout is summary.json with --json; exit status) ----------------------

TEST(ValidateCommand, JsonIsTheOnlyStdoutAndTheExitStatusFollowsTheResult) {
    const std::string dir = outDir("command");
    const std::string json = dir + ".stdout";
    fs::create_directories(fs::path(dir).parent_path());
    const std::string cmd = std::string(FSIM_TOOL) + " validate " + bundledModelsDir() +
                            "/simple_pendulum.yaml --out " + dir + " --json > " + json + " 2> " + json + ".stderr";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    const nlohmann::json j = nlohmann::json::parse(readAll(json));  // nothing else on stdout
    EXPECT_EQ(readAll(json), readAll(dir + "/summary.json"));
    EXPECT_EQ(WEXITSTATUS(status), j["passed"].get<bool>() ? 0 : 1);
    const std::string err = readAll(json + ".stderr");
    EXPECT_NE(err.find("validate [1/1] simple_pendulum"), std::string::npos) << err;
    const std::vector<std::string> both{"natural", "simbody"};
    if (availableFormulations() != both) {
        EXPECT_FALSE(j["passed"].get<bool>());
    }
    // A missing model file is bad input: status 2.
    const int bad = std::system(
        (std::string(FSIM_TOOL) + " validate no_such_model.yaml --out " + dir + " > /dev/null 2>&1").c_str());
    ASSERT_TRUE(WIFEXITED(bad));
    EXPECT_EQ(WEXITSTATUS(bad), 2);
}

// The help states the defaults the suite really uses and the exit statuses.
TEST(ValidateCommand, HelpStatesTheRealDefaultsAndTheExitStatuses) {
    const std::string out = outDir("help") + ".txt";
    fs::create_directories(fs::path(out).parent_path());
    const int status = std::system((std::string(FSIM_TOOL) + " validate --help > " + out + " 2>&1").c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
    const std::string help = readAll(out);
    const SuiteSettings d;
    for (const std::string& s :
         {fmt::format("(default {:g},", d.fdaDuration), fmt::format("(default {:g})", d.fdaAccuracy),
          fmt::format("(default {:g})", d.soFrameRate), std::string("Exit status: 0"), std::string("2 bad input")})
        EXPECT_NE(help.find(s), std::string::npos) << s << "\n" << help;
}

// ---- The real thing: both formulations ----------------------------------------------------

TEST(BundledSuite, BothFormulationsAgreeOnEveryCheckOfEveryBundledModel) {
    SuiteSettings s;
    s.progress = &std::cerr;
    const SuiteResult r = runSuite(bundledModelFiles(), s);
    ASSERT_EQ(r.models.size(), 6u);
    for (const auto& m : r.models) {
        EXPECT_GE(m.checks.size(), 5u) << m.name;
        for (const auto& c : m.checks)
            EXPECT_TRUE(c.passed()) << m.name << " " << c.name << ": " << toString(c.status) << ", max error "
                                    << c.maxError << " " << c.units << " (tolerance " << c.tolerance
                                    << "): " << c.detail;
    }
    EXPECT_TRUE(r.passed());
    // Every model with muscles moves its fatigue states in forward dynamics (by at least 1e-3 in
    // some state, read from the compared values themselves), so the fatigue check is evidence.
    for (const auto& m : r.models) {
        const CheckResult* c = find(m, "fda.fatigue_states");
        const bool muscles = find(m, "fda.muscle_lengths") != nullptr;
        EXPECT_EQ(c != nullptr, muscles) << m.name;
        if (!c) continue;
        double change = 0;
        for (const auto& sr : c->figure.series)
            for (const auto* v : {&sr.a, &sr.b}) {
                const auto [lo, hi] = std::minmax_element(v->begin(), v->end());
                if (lo != v->end()) change = std::max(change, *hi - *lo);
            }
        EXPECT_GE(change, 1e-3) << m.name;
        EXPECT_EQ(c->figure.series[0].label.substr(c->figure.series[0].label.size() - 3), ".MA") << m.name;
    }
    const std::string dir = outDir("bundled");
    const ReportFiles files = writeReport(r, dir);
    expectOutputs(r, files, dir);
    expectSummaryShape(nlohmann::json::parse(readAll(files.summaryJson)), r);
    // report.html is self-contained and small enough to open and mail.
    EXPECT_LT(fs::file_size(files.html), 2'000'000u);
    std::cerr << "report: " << files.markdown << "\n";
}

// The command's default suite (the bundled models and the OpenSim overlays) passes every check,
// and its report.html, figures embedded, stays under 2 MB.
TEST(BundledSuite, TheCommandsDefaultSuitePassesWithAReportUnderTwoMegabytes) {
    const std::string dir = outDir("command_default");
    fs::create_directories(fs::path(dir).parent_path());
    const int status =
        std::system((std::string(FSIM_TOOL) + " validate --out " + dir + " > " + dir + ".log 2>&1").c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << readAll(dir + ".log");
    const nlohmann::json j = nlohmann::json::parse(readAll(dir + "/summary.json"));
    EXPECT_TRUE(j["passed"].get<bool>());
    EXPECT_GE(j["models"].size(), 6u);
    // The gait skeletons (Simbody only) are in it with their kinematics and inverse-dynamics references.
    for (const char* gait : {"gait2354_skeleton", "gait2d_skeleton"}) {
        std::set<std::string> checks;
        for (const auto& m : j["models"])
            if (m["name"] == gait)
                for (const auto& c : m["checks"])
                    if (c["passed"].get<bool>()) checks.insert(c["name"].get<std::string>());
        EXPECT_EQ(checks, (std::set<std::string>{"reference.points", "reference.point_velocities",
                                                 "reference.lagrange_efforts"}))
            << gait;
    }
    const auto bytes = fs::file_size(fs::path(dir) / "report.html");
    EXPECT_LT(bytes, 2'000'000u);
    std::cerr << "report.html: " << bytes << " bytes for " << j["models"].size() << " models\n";
}

TEST(BundledSuite, AShiftedMusclePointInOneFormulationFailsTheMuscleChecks) {
    const ModelDescription d = load("elbow");
    ModelDescription moved = d;
    moved.muscles[0].path[1].location[0] += 0.005;  // insertion 5 mm off, natural formulation only
    SuiteSettings s;
    s.groups = {"kinematics", "id", "so"};
    s.soMaxSpan = 20.0;
    const ModelResult r = validateModel(
        d, [&](const std::string& name) { return makeFormulation(name == kFormulationB ? moved : d, name); }, s);
    EXPECT_FALSE(r.passed());
    for (const char* c :
         {"muscle.lengths", "muscle.moment_arms", "id.driver_efforts", "so.activations", "so.fatigue_states"}) {
        ASSERT_NE(find(r, c), nullptr) << c;
        EXPECT_EQ(find(r, c)->status, CheckStatus::Failed) << explain(r);
        EXPECT_TRUE(std::isfinite(find(r, c)->maxError)) << explain(r);
    }
    // What the shift does not touch still agrees: points at the same body-fixed locations.
    EXPECT_TRUE(find(r, "kinematics.points")->passed()) << explain(r);
}

TEST(BundledSuite, ADifferentInertiaInOneFormulationFailsForwardDynamicsOnly) {
    const ModelDescription d = load("simple_pendulum");
    ModelDescription heavier = d;
    heavier.bodies[0].inertia[2][2] *= 1.5;  // I_zz of the bob, natural formulation only
    SuiteSettings s;
    s.groups = {"kinematics", "fda"};
    const ModelResult r = validateModel(
        d, [&](const std::string& name) { return makeFormulation(name == kFormulationB ? heavier : d, name); }, s);
    EXPECT_FALSE(r.passed());
    EXPECT_TRUE(find(r, "kinematics.points")->passed()) << explain(r);
    EXPECT_EQ(find(r, "fda.joint_angles")->status, CheckStatus::Failed) << explain(r);
    EXPECT_GT(find(r, "fda.joint_angles")->maxError, 1e-4) << explain(r);
}
