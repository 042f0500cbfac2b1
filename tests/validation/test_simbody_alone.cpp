// A model only the Simbody formulation expresses (a planar pelvis, a custom knee whose centre moves
// along a spline of its angle, a custom ankle of constant rotations and translation): validate lists the comparisons as not applicable and checks the
// Simbody formulation against its own references, which pass for the real formulation and fail
// for one whose positions are shifted or whose efforts are scaled.
#include "formulations/FormulationFactory.h"
#include "model/ModelLoader.h"
#include "validation/ValidationSuite.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace fsim;
using namespace fsim::validation;
using formulations::Formulation;

namespace {

const char* kModel = R"(name: planar_leg
bodies:
  - {name: thigh, mass: 7, center_of_mass: [0, -0.2, 0], inertia: [0.1, 0.02, 0.1]}
  - {name: shank, mass: 3, center_of_mass: [0, -0.2, 0], inertia: [0.05, 0.01, 0.05]}
  - {name: foot, mass: 1, center_of_mass: [0.05, 0, 0], inertia: [0.002, 0.004, 0.004]}
joints:
  - name: hip
    type: planar
    parent: ground
    child: thigh
    coordinates:
      - {name: hip_rz, initial_deg: 10, range_deg: [-90, 90]}
      - {name: hip_tx, initial_m: 0.1}
      - {name: hip_ty, initial_m: 0.9}
  - name: knee
    type: custom
    parent: thigh
    child: shank
    parent_frame: {location: [0, -0.4, 0]}
    coordinates:
      - {name: knee_angle, initial_deg: -30, range_deg: [-120, 10]}
    rotations:
      - {axis: [0, 0, 1], coordinate: knee_angle}
    translations:
      - {axis: [1, 0, 0], coordinate: knee_angle, function: {type: simm_spline, x: [-2.1, -1.0, -0.5, 0.0, 0.2], y: [-0.003, 0.002, 0.004, 0.0, -0.001]}}
      - {axis: [0, 1, 0], coordinate: knee_angle, function: {type: natural_cubic_spline, x: [-2.1, -1.0, 0.0, 0.2], y: [-0.42, -0.40, -0.396, -0.395]}}
  - name: ankle
    type: custom
    parent: shank
    child: foot
    parent_frame: {location: [0, -0.4, 0], axis: [0, 0.2, 1]}
    coordinates: []
    rotations:
      - {axis: [0, 0, 1], function: {type: constant, value: 0.3}}
      - {axis: [1, 0, 0], function: {type: constant, value: -0.2}}
    translations:
      - {axis: [0, 1, 0], function: {type: constant, value: -0.05}}
muscles:
  - name: vasti
    max_isometric_force: 2000
    optimal_fiber_length: 0.09
    tendon_slack_length: 0.2
    path:
      - {body: thigh, location: [0.03, -0.1, 0]}
      - {body: thigh, location: [0.05, -0.38, 0]}
      - {body: shank, location: [0.04, -0.05, 0]}
drivers:
  - {joint: hip, coordinate: hip_rz, bounded_effort: false, angle: {type: sinusoid, mean_deg: 0, amplitude_deg: 20, frequency: 0.8, phase_deg: 10}}
  - {joint: hip, coordinate: hip_tx, bounded_effort: false, angle: {type: sinusoid, mean: 0.2, amplitude: 0.3, frequency: 0.5, phase_deg: 40}}
  - {joint: hip, coordinate: hip_ty, bounded_effort: false, angle: {type: sinusoid, mean: 0.9, amplitude: 0.05, frequency: 1.1, phase_deg: 70}}
  - {joint: knee, bounded_effort: false, angle: {type: sinusoid, mean_deg: -50, amplitude_deg: 40, frequency: 0.9, phase_deg: 0}}
analysis: {start_time: 0, end_time: 2}
)";

/// The Simbody formulation with one answer perturbed.
class Perturbed : public Formulation {
public:
    Perturbed(std::unique_ptr<Formulation> f, double shift, double effortScale)
        : f_(std::move(f)), shift_(shift), scale_(effortScale) {}
    std::string name() const override { return f_->name(); }
    const model::ModelDescription& description() const override { return f_->description(); }
    void setState(double t, const std::vector<double>& q, const std::vector<double>& u) override {
        f_->setState(t, q, u);
    }
    formulations::Sample setDrivenState(double t) override { return f_->setDrivenState(t); }
    model::Vec3 calcPointLocation(int b, const model::Vec3& p) const override {
        model::Vec3 r = f_->calcPointLocation(b, p);
        r[0] += shift_;
        return r;
    }
    model::Vec3 calcPointVelocity(int b, const model::Vec3& p) const override { return f_->calcPointVelocity(b, p); }
    double calcMuscleLength(int m) const override { return f_->calcMuscleLength(m); }
    double calcMuscleLengtheningSpeed(int m) const override { return f_->calcMuscleLengtheningSpeed(m); }
    double calcMomentArm(int m, int c) const override { return f_->calcMomentArm(m, c); }
    void simulate(const formulations::SimulationOptions& o,
                  const std::function<bool(const formulations::Sample&)>& obs) override {
        f_->simulate(o, obs);
    }
    formulations::InverseDynamicsSample calcInverseDynamics(double t, const std::vector<double>& a) override {
        formulations::InverseDynamicsSample s = f_->calcInverseDynamics(t, a);
        for (double& e : s.driverEfforts) e *= scale_;
        return s;
    }
    formulations::IdaSummary runStaticOptimization(
        const formulations::IdaOptions& o, const std::function<bool(const formulations::IdaFrame&)>& obs) override {
        return f_->runStaticOptimization(o, obs);
    }

private:
    std::unique_ptr<Formulation> f_;
    double shift_, scale_;
};

const CheckResult* find(const ModelResult& r, const std::string& name) {
    for (const CheckResult& c : r.checks)
        if (c.name == name) return &c;
    return nullptr;
}

ModelResult run(const model::ModelDescription& d, double shift, double scale) {
    return validateModel(d, [&](const std::string& name) -> std::unique_ptr<Formulation> {
        std::unique_ptr<Formulation> f = formulations::makeFormulation(d, name);
        return std::make_unique<Perturbed>(std::move(f), shift, scale);
    });
}

}  // namespace

TEST(SimbodyAlone, ReferenceChecksPassAndTheComparisonsAreNotApplicable) {
    const model::ModelDescription d = model::parseModel(kModel, "planar_leg.yaml");
    const ModelResult r = validateModel(d);
    std::vector<std::string> names;
    for (const CheckResult& c : r.checks) names.push_back(c.name);
    EXPECT_EQ(names, (std::vector<std::string>{"reference.points", "reference.point_velocities",
                                               "reference.moment_arms", "reference.lagrange_efforts"}));
    for (const CheckResult& c : r.checks) EXPECT_TRUE(c.passed()) << c.name << ": " << c.detail;
    EXPECT_TRUE(r.passed());
    EXPECT_GT(find(r, "reference.lagrange_efforts")->samples, 0);
    const bool listed = std::any_of(r.notApplicable.begin(), r.notApplicable.end(), [](const std::string& s) {
        return s.find("joint 'hip' is planar") != std::string::npos;
    });
    EXPECT_TRUE(listed);
}

TEST(SimbodyAlone, ACoupledModelIsPlacedOnItsCouplerForTheReferences) {
    // hip_ty follows the knee angle; its driver goes (a dependent coordinate is not driven).
    std::string text = kModel;
    const std::string drv =
        "  - {joint: hip, coordinate: hip_ty, bounded_effort: false, angle: {type: sinusoid, mean: 0.9, amplitude: "
        "0.05, frequency: 1.1, phase_deg: 70}}\n";
    text.erase(text.find(drv), drv.size());
    text +=
        "couplers:\n  - {name: bob, dependent: {joint: hip, coordinate: hip_ty}, independent: {joint: knee, "
        "coordinate: knee_angle}, function: {type: polynomial, coefficients: [0.02, 0.05, 0.9]}}\n";
    const model::ModelDescription d = model::parseModel(text, "coupled_leg.yaml");
    const ModelResult r = validateModel(d);
    EXPECT_TRUE(find(r, "reference.points")->passed()) << find(r, "reference.points")->detail;
    EXPECT_TRUE(find(r, "reference.point_velocities")->passed()) << find(r, "reference.point_velocities")->detail;
    EXPECT_EQ(find(r, "reference.lagrange_efforts"), nullptr);  // a coupler's force is not a driver's
}

TEST(SimbodyAlone, ShiftedPositionsAndScaledEffortsFailTheirReferences) {
    const model::ModelDescription d = model::parseModel(kModel, "planar_leg.yaml");
    const ModelResult shifted = run(d, 1e-6, 1.0);  // 1 um: a thousand times the tolerance
    EXPECT_EQ(find(shifted, "reference.points")->status, CheckStatus::Failed);
    EXPECT_NEAR(find(shifted, "reference.points")->maxError, 1e-6, 1e-9);
    EXPECT_TRUE(find(shifted, "reference.point_velocities")->passed());  // a constant shift moves nothing
    const ModelResult scaled = run(d, 0.0, 1.0 + 1e-4);
    EXPECT_TRUE(find(scaled, "reference.points")->passed());
    EXPECT_EQ(find(scaled, "reference.lagrange_efforts")->status, CheckStatus::Failed);
}
