#pragma once
/// @file ValidationSuite.h
/// The cross-formulation validation suite behind `fatiguesim validate`: for one model,
/// both formulations (formulations/Formulation.h) are run on the same inputs and every compared
/// quantity becomes a Check with its largest error, its tolerance, the tolerance's units and the
/// reason for that tolerance. Report.h writes the results (summary.json, report.md, report.html,
/// figures).
///
/// Formulation A is "simbody", formulation B is "natural"; every error is |A - B| (Euclidean
/// distance for points and vectors, wrapped to (-pi, pi] for joint angles).
///
/// A check that cannot run because a formulation is missing from the build or does not support
/// what the check needs is NotAvailable, with the reason; it never counts as passed, and a model
/// (and the suite) passes only when every one of its checks passed.
///
/// Agreement on a signal that never changes is no evidence: a check with a required change
/// (the fatigue states: SuiteSettings::minFatigueChange) whose compared values stayed within it
/// in both formulations is NotExercised, counted apart from passed and never passing. So that
/// the forward-dynamics fatigue check is exercised on every model with muscles,
/// validateModel(desc) runs forward dynamics on withForwardActivation(desc): a muscle whose
/// activation function is zero over the whole forward run gets SuiteSettings::fdaActivation.

#include "formulations/Formulation.h"
#include "model/ModelDescription.h"

#include <functional>
#include <iosfwd>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace fsim::validation {

/// Names of the two formulations compared, A first.
constexpr const char* kFormulationA = "simbody";
constexpr const char* kFormulationB = "natural";

enum class CheckStatus { Passed, Failed, NotAvailable, NotExercised };
const char* toString(CheckStatus s);

/// One overlaid quantity in a figure: its values in A and in B at the figure's x values.
struct FigureSeries {
    std::string label;
    std::vector<double> a, b;
};

/// Data of one check's figure: the overlaid values of a few representative components (both
/// formulations) and the largest error over all components at each x.
struct FigureData {
    std::string xLabel;      ///< e.g. "time [s]" or "configuration"
    std::string valueLabel;  ///< e.g. "joint angle [rad]"
    std::vector<double> x;
    std::vector<FigureSeries> series;  ///< overlaid (a few)
    std::vector<double> error;         ///< max over all components of |A - B| at each x
};

struct CheckResult {
    std::string name;  ///< e.g. "fda.joint_angles"
    std::string what;  ///< what is compared, in words
    CheckStatus status = CheckStatus::NotAvailable;
    double maxError = formulations::kNaN;  ///< NaN when not available
    double tolerance = formulations::kNaN;
    std::string units;
    std::string why;     ///< why this tolerance (integrator accuracy, solver tolerance, ...)
    std::string detail;  ///< where the largest error is, or why the check is not available
    int samples = 0;     ///< compared values (components x instants)
    FigureData figure;   ///< empty x: no figure
    bool passed() const { return status == CheckStatus::Passed; }
};

struct ModelResult {
    std::string name;
    std::string source;  ///< the model file
    std::string description;
    std::string topology;  ///< JointGraph::describe()
    std::vector<CheckResult> checks;
    std::vector<std::string> notApplicable;  ///< "check: reason" for checks this model has no use for
    double seconds = 0.0;                    ///< wall time of the model's checks
    bool passed() const;
};

struct SuiteResult {
    std::vector<ModelResult> models;
    bool passed() const;  ///< true only if there is a model and every check of every model passed
};

/// Makes formulation `name` ("simbody" or "natural") for the model being checked. The default
/// (makeFormulation(desc, name)) builds both from the same description; tests pass their own to
/// feed one formulation a different model and see the relevant check fail.
using FormulationMaker = std::function<std::unique_ptr<formulations::Formulation>(const std::string& name)>;

/// What the suite runs and how long. The defaults are the bundled suite's (about a minute of CI
/// time on two cores with both formulations).
struct SuiteSettings {
    /// Check groups to run: "kinematics", "fda", "id", "so" (empty: all).
    std::set<std::string> groups;
    /// Kinematics: configurations compared on tree models (the first is the initial state).
    int configurations = 6;
    /// Closed loops: driven configurations at this many instants over kinematicsSpan.
    int drivenConfigurations = 9;
    double kinematicsSpan = 2.0;  ///< [s]
    /// Forward dynamics: span, output interval, and the accuracy asked of both integrators
    /// (both error-controlled: Simbody's Runge-Kutta-Fehlberg, the natural coordinates'
    /// Dormand-Prince with projections; formulations/natural).
    double fdaDuration = 1.0;   ///< [s]
    double fdaInterval = 0.01;  ///< [s]
    double fdaAccuracy = 1e-10;
    /// Forward dynamics of validateModel(desc): the constant activation of a muscle whose
    /// activation function is zero over the whole run (withForwardActivation).
    double fdaActivation = 0.05;
    /// Fatigue checks (fda and so): the least change of a fatigue state (M_A, M_R or M_F, in
    /// either formulation) over the run for the check to count as exercised.
    double minFatigueChange = 1e-3;
    /// Inverse dynamics (no optimization): instants over idSpan at idRate, muscles at this
    /// activation (the same in both).
    double idSpan = 4.0;   ///< [s]
    double idRate = 20.0;  ///< [Hz]
    double idActivation = 0.2;
    /// Static optimization: the model's analysis span at this frame rate (at most the file's),
    /// stopping at the first infeasible frame (the endurance time).
    double soFrameRate = 10.0;  ///< [Hz]
    double soMaxSpan = 600.0;   ///< [s] cap on the analysis span
    /// Progress lines ("validate [2/5] elbow: ...") go here; nullptr: none.
    std::ostream* progress = nullptr;
    /// Reads one model file for runSuite; empty: model::loadModelFile. (The command line passes its
    /// own loader, which also takes OpenSim models and overlays.)
    std::function<model::ModelDescription(const std::string&)> loadModel;
};

/// Runs every applicable check on one model.
ModelResult validateModel(const model::ModelDescription& desc, const FormulationMaker& make,
                          const SuiteSettings& settings = SuiteSettings());
/// `desc` with every muscle whose activation function is zero at every output instant of the
/// forward run (settings.fdaDuration, fdaInterval) at the constant settings.fdaActivation
/// instead; the activation functions drive forward dynamics only, so nothing else changes.
model::ModelDescription withForwardActivation(const model::ModelDescription& desc,
                                              const SuiteSettings& settings = SuiteSettings());
/// The same with both formulations built from withForwardActivation(desc) by makeFormulation().
ModelResult validateModel(const model::ModelDescription& desc, const SuiteSettings& settings = SuiteSettings());

/// Loads (ModelLoader.h; throws model::ModelError) and checks each model file in order, writing a
/// progress line per model to settings.progress.
SuiteResult runSuite(const std::vector<std::string>& modelFiles, const SuiteSettings& settings = SuiteSettings());

/// The folder of the bundled models: $FSIM_MODELS_DIR if set, else the source tree's
/// model/models.
std::string bundledModelsDir();
/// The bundled suite: every *.yaml there, sorted — the five validation models and example.yaml
/// (the format's showcase, which adds a weld, a follower load, spline drivers, two muscles sharing
/// the elbow, an initially fatigued muscle and non-zero activations in forward dynamics).
std::vector<std::string> bundledModelFiles();

}  // namespace fsim::validation
