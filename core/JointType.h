#pragma once
/// @file JointType.h
/// The kinds of joint. Every joint has a frame on its parent and one on its child (origin, z axis,
/// x axis); all coordinates zero <=> the two frames coincide. For the first four the origins always
/// coincide, and the rotation from the parent's joint frame to the child's is, with the joint
/// coordinates (angles [rad]) q0, q1, q2:
/// - Weld:      identity (no coordinates): the child is rigidly attached to its parent (to
///              ground or to another body);
/// - Revolute:  Rz(q0), about the common z axis;
/// - Universal: Rx(q0) Ry(q1), body-fixed: q0 about the parent frame's x, then q1 about the
///              child frame's y (the two rotation axes stay orthogonal);
/// - Spherical: Rx(q0) Ry(q1) Rz(q2), body-fixed x-y-z sequence (as Simbody's Gimbal mobilizer).
/// Two more move the child's origin too:
/// - Planar:    Rz(q0), then the child frame's origin at (q1, q2, 0) [m] in the parent's frame;
/// - Custom:    up to three rotations about given axes and up to three translations along given
///              axes, each a function of one of the joint's own coordinates (model/ModelDescription.h,
///              CustomTransform); its number of coordinates is its own, not the type's.

namespace fsim::core {

enum class JointType { Weld, Revolute, Universal, Spherical, Planar, Custom };

/// "weld", "revolute", "universal", "spherical", "planar" or "custom".
const char* toString(JointType type);

/// Number of joint coordinates: weld 0, revolute 1, universal 2, spherical 3, planar 3; a custom
/// joint has as many as it lists (std::invalid_argument here: ask the joint).
int coordinateCount(JointType type);

}  // namespace fsim::core
