#pragma once

/// @file
/// The bodies `mocam robot` simulates in place of a real ROS 2 robot (docs/ROBOTS.md, "`mocam
/// robot`"): a differential drive commanded by a body-frame twist, a holonomic robot commanded
/// by a world-frame velocity, the prescribed path of an observed robot, the command watchdog and
/// the measurement noise of the published pose. Pure: the DDS shell
/// (services/dds/robot_service.cc) feeds them commands and wall-clock time and publishes their
/// poses.

#include <random>

#include "common/core/scenario.h"
#include "common/runtime/fleet.h"

namespace mocam::runtime {

/// A planar velocity command: `linear` (m/s) and `angular` (rad/s, about z). A differential
/// drive reads linear.x = v and angular = ω (body frame); a holonomic robot reads linear
/// (world or pose frame) and ignores angular.
struct PlanarTwist {
  core::Vec2 linear = core::Vec2::Zero();
  double angular = 0.0;
};

/// `current` moved towards `target` by at most `max_step` (≥ 0).
double StepTowards(double current, double target, double max_step);
/// `current` moved towards `target` by a vector of length at most `max_step` (≥ 0), along
/// target − current.
core::Vec2 StepTowards(const core::Vec2& current, const core::Vec2& target, double max_step);

/// The latest velocity command and its watchdog: with no command for longer than `timeout_s`
/// the commanded velocity is zero (a base driver must not run on when its controller goes
/// silent). The body then still decelerates under its acceleration limit.
class CommandWatchdog {
 public:
  /// `timeout_s` > 0 (std::invalid_argument otherwise).
  explicit CommandWatchdog(double timeout_s);
  /// A command received at wall time `t_s`. A non-finite one is ignored (returns false): the
  /// previous command stays in force until the timeout.
  bool Receive(const PlanarTwist& command, double t_s);
  /// The command in force at `t_s`: the latest one, or zero once it is older than the timeout
  /// (or before the first).
  PlanarTwist At(double t_s) const;
  /// True if a command was received and is older than the timeout at `t_s`.
  bool TimedOut(double t_s) const;
  /// The latest command received (zero before the first), whatever its age.
  const PlanarTwist& last() const { return last_; }
  bool received() const { return received_; }

 private:
  double timeout_s_;
  PlanarTwist last_;
  double last_at_s_ = 0.0;
  bool received_ = false;
};

/// A differential drive (docs/MATH.md F) whose axle pose (x, y, ψ) follows a commanded forward
/// speed and turn rate (v, ω): each period it first moves (v, ω) towards the command by at most
/// max_acceleration dt and max_angular_acceleration dt, then holds them for the period and
/// moves exactly on the arc (MoveOnArc, as SimulatedUnicycle).
class DifferentialDrive {
 public:
  /// Limits > 0 and a finite pose (std::invalid_argument otherwise).
  DifferentialDrive(const Pose2& axle, double max_acceleration, double max_angular_acceleration);
  /// Advances `dt_s` (> 0; otherwise nothing happens) under the command (`v`, `omega`).
  void Advance(double commanded_v, double commanded_omega, double dt_s);
  /// The axle pose, world frame.
  Pose2 pose() const { return Pose2{axle_.x(), axle_.y(), heading_}; }
  double v() const { return v_; }          ///< forward speed, m/s
  double omega() const { return omega_; }  ///< turn rate, rad/s

 private:
  core::Vec2 axle_;
  double heading_;
  double max_acceleration_;
  double max_angular_acceleration_;
  double v_ = 0.0;
  double omega_ = 0.0;
};

/// A holonomic robot: a point whose velocity follows the commanded one with |a| ≤
/// max_acceleration (the velocity moves towards the command by at most max_acceleration dt each
/// period, then is held for the period). It has no heading of its own; its published heading
/// is 0.
class HolonomicRobot {
 public:
  /// max_acceleration > 0 and a finite position (std::invalid_argument otherwise).
  HolonomicRobot(const core::Vec2& position, double max_acceleration);
  /// Advances `dt_s` (> 0; otherwise nothing happens) under the commanded velocity.
  void Advance(const core::Vec2& commanded_velocity, double dt_s);
  const core::Vec2& position() const { return position_; }
  const core::Vec2& velocity() const { return velocity_; }

 private:
  core::Vec2 position_;
  double max_acceleration_;
  core::Vec2 velocity_ = core::Vec2::Zero();
};

/// The prescribed path of an observed robot (PrescribedPath), as a function of the time since
/// it started, s. Circle: about `center` with radius `radius` at `speed` (counter-clockwise;
/// clockwise for a negative speed), starting at the point of the circle nearest the start
/// position (the start's angle about the centre; angle 0 if the start is the centre). Lawn
/// mower: from the start position, a lane of `width` along +x (−x for a negative width), a step
/// of `spacing` along +y (−y for a negative spacing), a lane back, a step, and so on for as long
/// as the run lasts, at `speed`. The heading is the direction of travel.
class PathFollower {
 public:
  /// std::invalid_argument for a path that cannot be followed (radius ≤ 0, width or spacing 0,
  /// speed not > 0 for a lawn mower or 0 for a circle, anything not finite).
  PathFollower(const PrescribedPath& path, const core::Vec2& start);
  /// The pose at `t_s` ≥ 0 after the start.
  Pose2 At(double t_s) const;
  /// The velocity, m/s, world frame, at `t_s` (along the heading, |velocity| = |speed|).
  core::Vec2 Velocity(double t_s) const;
  /// The turn rate at `t_s`, rad/s (speed / radius on a circle; 0 on a lawn mower's straight
  /// segments, whose corners are turned on the spot).
  double TurnRate() const;

 private:
  PrescribedPath path_;
  core::Vec2 start_;
  double start_angle_ = 0.0;  // circle
};

/// Gaussian measurement noise of a published pose: independent zero-mean draws of standard
/// deviation `position_noise` on x and y and `heading_noise` on the heading, from a generator
/// seeded with `seed` (the same seed, the same sequence). A zero deviation draws nothing.
class MeasurementNoise {
 public:
  /// Deviations finite and ≥ 0 (std::invalid_argument otherwise).
  MeasurementNoise(double position_noise, double heading_noise, unsigned seed);
  Pose2 Apply(const Pose2& pose);

 private:
  double position_noise_;
  double heading_noise_;
  std::mt19937_64 generator_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace mocam::runtime
