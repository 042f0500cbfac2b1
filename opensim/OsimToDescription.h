#pragma once
/// @file OsimToDescription.h
/// An OsimModel carried into the formulation-free model description (model/ModelDescription.h) for
/// what the description can express, through the project's own model loader (so the result passes
/// every check a hand-written model file does).
///
/// Mapped exactly:
/// - bodies (mass, mass centre, inertia with its products);
/// - WeldJoint (to ground: `fixed`, else `weld`), PinJoint (`revolute` about the joint frame's z),
///   UniversalJoint (`universal`: x then the rotated y, the description's convention), and a
///   CustomJoint whose SpatialTransform is one rotation about a constant axis equal to its
///   coordinate (LinearFunction slope 1, intercept 0), the other rotations constant zero and the
///   translations constant (`revolute`; the constant translation moves the parent frame's
///   origin): every joint of arm26;
/// - coordinates' default values (initial angles) and ranges;
/// - muscles' F0, l_opt, l_s, v_max and fixed path points; ConditionalPathPoints as `active_when`
///   (the joint owning the coordinate, the coordinate's place in it, the range); MovingPathPoints
///   as `moving` (a Constant component as a number, a LinearFunction exactly, any other function
///   as the natural cubic spline through samples over its coordinate's range, refined to 1e-10 m
///   at the midpoints, the deviation left listed in `leftOut`);
/// - wrap objects (WrapCylinder, WrapSphere, WrapEllipsoid: body, translation, xyz_body_rotation,
///   radius, length, dimensions, quadrant; the active ones a PathWrap names) as `wrap_objects`, and
///   each muscle's PathWraps in order with their `range` as its `wraps` (a PathWrap over an
///   inactive object is skipped, as OsimKinematics does).
///
/// Refused (OsimMappingError naming the file, line, element and reason): PlanarJoints, CustomJoints
/// with more than one rotating axis, a rotation that is not the coordinate itself or a translation
/// that moves with a coordinate (gait2354's knees), translational coordinates, coupler constraints,
/// a MovingPathPoint whose components follow different coordinates, a body without mass, a PathWrap naming no wrap object and a
/// quadrant OpenSim does not know.
///
/// Carried over approximately, each listed in `leftOut`: wrap objects when `dropWraps` (the paths
/// run straight, so moment arms differ wherever a wrap engages), pennation (the description's muscles
/// have none), Thelen curve constants that are neither of the description's two sets (the nearer
/// set is used), DeGroote-Fregly curves (the Thelen set stands for them), coordinate actuators and
/// contact forces (not mapped). Fatigue parameters are the paper's (the description's default).

#include "model/ModelDescription.h"
#include "opensim/OsimModel.h"
#include "opensim/OsimReader.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace fsim::opensim {

/// An .osim element the model description cannot express; a kind of OsimError (the same
/// "FILE:LINE: <Element name="x">: ..." message), so callers that report one report both.
struct OsimMappingError : OsimError {
    explicit OsimMappingError(const std::string& what) : OsimError(what) {}
};

struct DescriptionMapping {
    model::ModelDescription description;
    std::vector<std::string> leftOut;  ///< one line per approximation: "TRIlong: pennation 12 deg dropped"
    std::string modelText;             ///< the model file given to the loader (for inspection)
};

/// Throws OsimMappingError for what the description cannot express (see above). `holdDefaultPose`
/// adds one constant driver per coordinate at its default_value (what `fatiguesim ida MODEL.osim`
/// runs without an overlay: the posture held, muscles bearing the load of every joint they span).
DescriptionMapping toModelDescription(const OsimModel& model, bool dropWraps = false, bool holdDefaultPose = false);

}  // namespace fsim::opensim
