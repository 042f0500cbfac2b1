#pragma once
/// @file Sections.h
/// The mapping of each section of a model file onto the ModelDescription, and the checks made
/// once a section's references can be resolved. A Reader holds the file, the description being
/// filled and what later sections need from earlier ones; model/ModelLoader.cpp calls the
/// sections in dependency order: analysis, bodies, joints, the joint graph, reaction penalties
/// (they name joints), couplers, wrap objects, muscles, drivers (they need the muscles to know which joints are
/// spanned), loads, actuators.

#include "model/reader/YamlValues.h"

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

namespace fsim::model::reader {

struct Reader {
    Source src;
    ModelDescription model;
    /// analysis.reaction_penalty, read once the joints are known.
    std::optional<YAML::Node> penaltyNode;

    /// n as a list ("expected a list ..." otherwise); `nonEmpty`: an empty list is an error.
    const YAML::Node& sequence(const YAML::Node& n, const std::string& field, bool nonEmpty) const;
    /// The body of an index, nullptr for ground.
    const Body* bodyPtr(int index) const;
    /// Index of a named body; `allowGround` decides whether "ground" is accepted. An unknown
    /// name is an error with a did-you-mean and the known names.
    int bodyRef(const YAML::Node& n, const std::string& field, bool allowGround) const;
    /// The entry's required `joint` field: its node into `jn` (for later messages), its name
    /// into `name`, its index in the model as the result; an unknown name is an error at that
    /// line with a did-you-mean and the known names.
    int needJoint(MapReader& m, YAML::Node& jn, std::string& name) const;
};

// Sections (one file each).
void readAnalysis(Reader& r, const YAML::Node& n);           // ReadAnalysis.cpp
void readReactionPenalties(Reader& r, const YAML::Node& n);  // ReadAnalysis.cpp
void readBodies(Reader& r, const YAML::Node& n);             // ReadBodies.cpp
void readJoints(Reader& r, const YAML::Node& n);             // ReadJoints.cpp
void readCouplers(Reader& r, const YAML::Node& n);           // ReadCustomJoints.cpp

// Planar and custom joints (ReadCustomJoints.cpp).
/// A planar joint's optional or a custom joint's required `coordinates` list: names, motion,
/// initial values, speeds and ranges.
void readNamedCoordinates(Reader& r, MapReader& m, Joint& j);
/// A custom joint's `rotations` and `translations`.
void readCustomTransform(Reader& r, MapReader& m, Joint& j);
/// A coordinate of joint j by name (planar and custom joints) or index.
int coordinateRef(const Reader& r, const Joint& j, const YAML::Node& n, const std::string& field);
/// A `function` mapping (constant, linear, polynomial, simm_spline, natural_cubic_spline, multiplier).
CoordinateFunction readCoordinateFunction(const Reader& r, const YAML::Node& n, const std::string& field);
void buildJointGraph(Reader& r);                       // JointGraphBuilder.cpp
void readWrapObjects(Reader& r, const YAML::Node& n);  // ReadWraps.cpp
void readMuscles(Reader& r, const YAML::Node& n);      // ReadMuscles.cpp
/// A muscle's `wraps` list (after its path, whose point numbers `range` refers to).
void readMuscleWraps(const Reader& r, const YAML::Node& n, const std::string& field, Muscle& mu);  // ReadWraps.cpp
void readDrivers(Reader& r, const YAML::Node& n);                                                  // ReadDrivers.cpp
void readLoads(Reader& r, const YAML::Node& n);                                                    // ReadLoads.cpp
void readActuators(Reader& r, const YAML::Node& n);                                                // ReadActuators.cpp

/// How a time function's values are written: with a "_deg" suffix and converted to rad, or as is.
struct ValueUnit {
    const char* suffix;  ///< appended to value/mean/amplitude/values
    double scale;        ///< file value * scale = stored value
};
constexpr ValueUnit kAngleDeg{"_deg", kDeg};
constexpr ValueUnit kPlain{"", 1.0};

/// A time function (ReadTimeFunction.cpp); a spline's table must cover the analysis time span
/// (so no value ever comes from extrapolation).
TimeFunction readTimeFunction(const Reader& r, const YAML::Node& n, const std::string& field, const ValueUnit& unit);

// Load-time checks (Checks.cpp).
/// Throws if the driver's angle leaves the coordinate's range (model/README.md: how each kind
/// of time function is checked); the error names the field that puts it outside.
void checkDriverInRange(const Reader& r, const Driver& d, const Joint& j, const CoordinateRange& range,
                        const YAML::Node& angleNode, const std::string& angleField);
/// Throws if the activation leaves [0, 1] (1e-12 allowed) over the analysis time span.
void checkActivationInUnitRange(const Reader& r, const TimeFunction& activation, const YAML::Node& node,
                                const std::string& field);
/// True if a muscle path segment spans the joint (the joint is on the tree path between the
/// segment's two bodies).
bool spannedByMuscle(const ModelDescription& model, int jointIndex);

}  // namespace fsim::model::reader
