#pragma once

/// @file
/// What mocam sends to and accepts from a ROS 2 robot (docs/DDS.md, "Robot drivers"), as pure
/// functions that services::Ros2Plant, the DDS shell, calls: the velocity command of an agent
/// turned into the robot's command frame and clamped to its limits, and a received pose checked
/// and placed in the scenario's world frame. No Fast DDS header: tested without a participant.

#include <cstdint>
#include <optional>
#include <string>

#include "common/core/scenario.h"
#include "common/core/speed_limits.h"
#include "common/core/state.h"
#include "common/runtime/fleet.h"
#include "common/runtime/robot_frames.h"

namespace mocam::runtime {

/// The kinematics and limits a ROS 2 robot's commands obey (a copy of core::BodyOf's).
struct Ros2Body {
  bool unicycle = false;
  double look_ahead = 0.0;              ///< ℓ, m (unicycle)
  std::optional<double> max_speed;      ///< m/s: |u| (holonomic), |v| (unicycle)
  std::optional<double> max_turn_rate;  ///< rad/s: |ω| (unicycle)
};
Ros2Body Ros2BodyOf(const core::RobotBody& body);

/// The members of a Twist that mocam sets (every other one is 0): m/s and rad/s of wall clock.
struct TwistCommand {
  double linear_x = 0.0;
  double linear_y = 0.0;
  double angular_z = 0.0;
  /// The command exceeded the robot's limits by more than rounding and was clamped. The law
  /// already scales into the limits (docs/MATH.md E, F), so in a sound run this never happens.
  bool clamped = false;
  /// The command was not finite and a zero command was sent instead.
  bool non_finite = false;
};

/// A relative excess over a limit below this is rounding of the law's own scale (s = v_max/|u|
/// gives |s u| = v_max (1 ± ε)); it is clamped but not reported as `clamped`.
inline constexpr double kClampReportTolerance = 1e-9;

/// u scaled down uniformly to |u| ≤ `max_speed` (direction kept). `clamped` (if not null) is
/// set when the excess was more than kClampReportTolerance.
core::Vec2 ClampSpeed(const core::Vec2& u, std::optional<double> max_speed, bool* clamped);

/// (v, ω) scaled down by one factor to |v| ≤ `max_speed` and |ω| ≤ `max_turn_rate`, so that
/// the path's curvature ω / v is kept. `clamped` as for ClampSpeed.
core::UnicycleCommand ClampUnicycle(const core::UnicycleCommand& c, std::optional<double> max_speed,
                                    std::optional<double> max_turn_rate, bool* clamped);

/// The command for the control-point velocity `u_world` (m/s, scenario world frame) of a robot
/// whose measured heading is `heading_world` (rad, world; read for `body` only):
/// - `world`: linear.x, .y = u turned into the pose frame (by −origin.yaw), |u| clamped to
///   max_speed;
/// - `body`: linear.x = v, angular.z = ω = core::UnicycleCommandFor(u, ψ, ℓ) (docs/MATH.md F),
///   clamped to max_speed and max_turn_rate.
/// A non-finite input gives the zero command (`non_finite`).
TwistCommand CommandFor(CommandFrame frame, const core::Vec2& u_world, double heading_world,
                        const Pose2& origin, const Ros2Body& body);

/// The planar content of a received pose message: header.frame_id, position x, y (m, pose frame)
/// the orientation, and header.stamp (ns since the Unix epoch on the robot's clock; 0: none).
struct PoseMessage {
  std::string frame_id;
  double x = 0.0;
  double y = 0.0;
  Quaternion orientation;
  std::int64_t stamp_ns = 0;
};

/// The pose of `message` in the world frame (source.origin ⊕ pose, heading = yaw of the
/// quaternion), or nullopt with `why` (if not null) naming what is wrong: a frame other than
/// source.frame_id, a position that is not finite, an orientation that is not a finite unit
/// quaternion.
std::optional<Pose2> WorldPoseOf(const PoseMessage& message, const PoseSource& source,
                                 std::string* why);

/// The position the agent controls for a robot at world pose `pose`: its control point
/// z = (x, y) + ℓ e(ψ) for a unicycle (docs/MATH.md F), (x, y) for a holonomic robot.
core::Vec2 ControlledPosition(const Pose2& pose, const Ros2Body& body);

/// An angle wrapped into (−π, π].
double WrapAngle(double angle);

}  // namespace mocam::runtime
