#pragma once

/// @file
/// Planar frames of a ROS 2 robot (docs/ROBOTS.md): a pose frame (a robot's "odom") placed in
/// the scenario's world frame by its origin, headings from and to orientation quaternions, and
/// the control point of a differential drive (docs/MATH.md F). Pure functions.

#include "common/core/scenario.h"
#include "common/runtime/fleet.h"

namespace mocam::runtime {

struct Quaternion {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double w = 1.0;
};

/// The yaw (rotation about z, rad, in (−π, π]) of a unit quaternion, REP 103 (ZYX): the heading
/// of a planar robot whatever roll and pitch its estimate carries.
double YawOf(const Quaternion& q);
/// The rotation about z by `yaw`.
Quaternion QuaternionOfYaw(double yaw);
/// True if every component is finite and | |q| − 1 | ≤ `tolerance`.
bool IsUnitQuaternion(const Quaternion& q, double tolerance = 1e-3);

/// A pose in the pose frame expressed in the world frame: origin ⊕ pose.
Pose2 ToWorld(const Pose2& origin, const Pose2& in_pose_frame);
/// A world pose expressed in the pose frame: origin⁻¹ ⊕ pose.
Pose2 ToPoseFrame(const Pose2& origin, const Pose2& in_world);
/// A world vector (a velocity) in the pose frame: turned by −origin.yaw.
core::Vec2 VectorToPoseFrame(const Pose2& origin, const core::Vec2& in_world);
/// A pose-frame vector in the world frame: turned by origin.yaw.
core::Vec2 VectorToWorld(const Pose2& origin, const core::Vec2& in_pose_frame);

/// The control point z = (x, y) + ℓ e(ψ) of an axle pose (docs/MATH.md F).
core::Vec2 ControlPoint(const Pose2& axle, double look_ahead);
/// The axle pose whose control point is `control_point` at heading `heading`.
Pose2 AxleOf(const core::Vec2& control_point, double heading, double look_ahead);

}  // namespace mocam::runtime
