#pragma once
/// @file OsimToDescription.h
/// An OsimModel carried into the formulation-free model description (model/ModelDescription.h) for
/// what the description can express, through the project's own model loader (so the result passes
/// every check a hand-written model file does).
///
/// Mapped exactly:
/// - bodies (mass, mass centre, inertia with its products; a diagonal inertia with I1 + I2 = I3, a
///   flat plate, gains 1e-6 of its largest moment on the two smaller ones, listed in `leftOut`);
/// - WeldJoint (to ground: `fixed`, else `weld`), PinJoint (`revolute` about the joint frame's z),
///   UniversalJoint (`universal`: x then the rotated y, the description's convention);
/// - a CustomJoint whose SpatialTransform is one rotation about a constant axis equal to its
///   coordinate (LinearFunction slope 1, intercept 0), the other rotations constant zero and the
///   translations constant (`revolute`; the constant translation moves the parent frame's origin):
///   every joint of arm26, which both formulations run;
/// - every other CustomJoint as `custom`: its rotations in order and its translations, each axis
///   with its function (Constant, LinearFunction, PolynomialFunction, SimmSpline,
///   NaturalCubicSpline, MultiplierFunction) of one coordinate; axes of zero length or constant
///   zero are left out (gait2354's pelvis, hips, knees and back);
/// - PlanarJoint as `planar` (2D_gait's pelvis);
/// - coordinates: default values and speeds, ranges (an empty range [a, a] is left out, listed),
///   rotational or translational (a Coupled one is rotational if it turns a rotation axis);
/// - enforced CoordinateCouplerConstraints of one independent coordinate as `couplers`;
/// - muscles' F0, l_opt, l_s, v_max and fixed path points; ConditionalPathPoints as `active_when`
///   (the joint owning the coordinate, the coordinate's place in it, the range); MovingPathPoints
///   as `moving` (a Constant component as a number, a LinearFunction exactly, any other function
///   as the natural cubic spline through samples over its coordinate's range, refined to 1e-10 m
///   at the midpoints, the deviation left listed in `leftOut`);
/// - wrap objects (WrapCylinder, WrapSphere, WrapEllipsoid: body, translation, xyz_body_rotation,
///   radius, length, dimensions, quadrant; the active ones a PathWrap names) as `wrap_objects`, and
///   each muscle's PathWraps in order with their `range` as its `wraps` (a PathWrap over an
///   inactive object is skipped, as OsimKinematics does).
/// Custom and planar joints and couplers run in the Simbody formulation only.
///
/// Refused (OsimMappingError naming the file, line, element and reason): a transform axis or a
/// coupler depending on several coordinates, a MovingPathPoint whose components follow different
/// coordinates, a body without mass, a PathWrap naming no wrap object and a quadrant OpenSim does
/// not know. The model loader refuses a conditional or moving point that follows a coordinate of a
/// joint other than a revolute or universal one (gait2354's knees are custom): map such a model
/// with MappingOptions::dropMuscles.
///
/// Carried over approximately, each listed in `leftOut`: wrap objects when `dropWraps` (the paths
/// run straight, so moment arms differ wherever a wrap engages), DeGroote-Fregly curves (the Thelen
/// set stands for them), coordinate actuators and
/// contact forces (not mapped), locked coordinates (free in the description), couplers the .osim
/// does not enforce (not mapped), dropped muscles. Fatigue parameters are the paper's (the
/// description's default).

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
    std::vector<std::string>
        leftOut;            ///< one line per approximation: "TRIlong: wrap over TRI dropped (the path runs straight)"
    std::string modelText;  ///< the model file given to the loader (for inspection)
};

struct MappingOptions {
    bool dropWraps = false;    ///< map muscles without their PathWraps (listed in leftOut)
    bool dropMuscles = false;  ///< map the skeleton only: no muscles (one line in leftOut)
    /// Add one constant driver per coordinate at its default_value (what `fatiguesim ida MODEL.osim`
    /// runs without an overlay: the posture held, muscles bearing the load of every joint they span).
    bool holdDefaultPose = false;
};

/// Throws OsimMappingError for what the description cannot express (see above).
DescriptionMapping toModelDescription(const OsimModel& model, const MappingOptions& options);
DescriptionMapping toModelDescription(const OsimModel& model, bool dropWraps = false, bool holdDefaultPose = false);

}  // namespace fsim::opensim
