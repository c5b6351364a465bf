#include "common/runtime/robot_models.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/runtime/arc_motion.h"

namespace mocam::runtime {
namespace {

constexpr double kPi = 3.14159265358979323846;

void RequirePositive(double value, const char* what) {
  if (!std::isfinite(value) || !(value > 0)) {
    throw std::invalid_argument(std::string(what) + " must be a finite number > 0");
  }
}

bool Finite(const Pose2& pose) {
  return std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.yaw);
}

}  // namespace

double StepTowards(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

core::Vec2 StepTowards(const core::Vec2& current, const core::Vec2& target, double max_step) {
  const core::Vec2 change = target - current;
  const double norm = change.norm();
  if (norm <= max_step) return target;
  return current + change * (max_step / norm);
}

CommandWatchdog::CommandWatchdog(double timeout_s) : timeout_s_(timeout_s) {
  RequirePositive(timeout_s, "the command timeout");
}

bool CommandWatchdog::Receive(const PlanarTwist& command, double t_s) {
  if (!command.linear.allFinite() || !std::isfinite(command.angular) || !std::isfinite(t_s)) {
    return false;
  }
  last_ = command;
  last_at_s_ = t_s;
  received_ = true;
  return true;
}

bool CommandWatchdog::TimedOut(double t_s) const {
  return received_ && t_s - last_at_s_ > timeout_s_;
}

PlanarTwist CommandWatchdog::At(double t_s) const {
  if (!received_ || TimedOut(t_s)) return PlanarTwist{};
  return last_;
}

DifferentialDrive::DifferentialDrive(const Pose2& axle, double max_acceleration,
                                     double max_angular_acceleration)
    : axle_(axle.x, axle.y),
      heading_(axle.yaw),
      max_acceleration_(max_acceleration),
      max_angular_acceleration_(max_angular_acceleration) {
  if (!Finite(axle)) throw std::invalid_argument("the start pose is not finite");
  RequirePositive(max_acceleration, "max_acceleration");
  RequirePositive(max_angular_acceleration, "max_angular_acceleration");
}

void DifferentialDrive::Advance(double commanded_v, double commanded_omega, double dt_s) {
  if (!(dt_s > 0) || !std::isfinite(dt_s)) return;
  v_ = StepTowards(v_, commanded_v, max_acceleration_ * dt_s);
  omega_ = StepTowards(omega_, commanded_omega, max_angular_acceleration_ * dt_s);
  MoveOnArc(v_, omega_, dt_s, &axle_, &heading_);
}

HolonomicRobot::HolonomicRobot(const core::Vec2& position, double max_acceleration)
    : position_(position), max_acceleration_(max_acceleration) {
  if (!position.allFinite()) throw std::invalid_argument("the start position is not finite");
  RequirePositive(max_acceleration, "max_acceleration");
}

void HolonomicRobot::Advance(const core::Vec2& commanded_velocity, double dt_s) {
  if (!(dt_s > 0) || !std::isfinite(dt_s)) return;
  velocity_ = StepTowards(velocity_, commanded_velocity, max_acceleration_ * dt_s);
  position_ += velocity_ * dt_s;
}

PathFollower::PathFollower(const PrescribedPath& path, const core::Vec2& start)
    : path_(path), start_(start) {
  if (!start.allFinite()) throw std::invalid_argument("the start position is not finite");
  if (path.shape == PrescribedPath::Shape::kCircle) {
    RequirePositive(path.radius, "the circle's radius");
    if (!path.center.allFinite()) throw std::invalid_argument("the circle's center is not finite");
    if (!std::isfinite(path.speed) || path.speed == 0) {
      throw std::invalid_argument("the circle's speed must be a finite number other than 0");
    }
    const core::Vec2 from_center = start - path.center;
    start_angle_ =
        from_center.squaredNorm() > 0 ? std::atan2(from_center.y(), from_center.x()) : 0.0;
  } else {
    RequirePositive(path.speed, "the lawn mower's speed");
    for (double v : {path.width, path.spacing}) {
      if (!std::isfinite(v) || v == 0) {
        throw std::invalid_argument(
            "the lawn mower's width and spacing must be finite numbers other than 0");
      }
    }
  }
}

Pose2 PathFollower::At(double t_s) const {
  const double s = std::max(0.0, t_s) * path_.speed;  // arc length travelled (signed: circle)
  if (path_.shape == PrescribedPath::Shape::kCircle) {
    const double angle = start_angle_ + s / path_.radius;
    const core::Vec2 p = path_.center + path_.radius * core::UnitVector(angle);
    return Pose2{p.x(), p.y(),
                 std::remainder(angle + (path_.speed > 0 ? 0.5 : -0.5) * kPi, 2.0 * kPi)};
  }
  // One cycle: a lane out, a step, a lane back, a step.
  const double w = std::abs(path_.width);
  const double d = std::abs(path_.spacing);
  const double cycle = 2.0 * (w + d);
  const double cycles = std::floor(s / cycle);
  double r = s - cycles * cycle;
  const double sx = path_.width > 0 ? 1.0 : -1.0;
  const double sy = path_.spacing > 0 ? 1.0 : -1.0;
  core::Vec2 p = start_ + core::Vec2(0.0, sy * 2.0 * d * cycles);
  const double along_x = 0.0;
  const double along_y = sy > 0 ? 0.5 * kPi : -0.5 * kPi;
  const double back_x = kPi;
  if (r < w) {
    p.x() += sx * r;
    return Pose2{p.x(), p.y(), sx > 0 ? along_x : back_x};
  }
  p.x() += sx * w;
  r -= w;
  if (r < d) {
    p.y() += sy * r;
    return Pose2{p.x(), p.y(), along_y};
  }
  p.y() += sy * d;
  r -= d;
  if (r < w) {
    p.x() -= sx * r;
    return Pose2{p.x(), p.y(), sx > 0 ? back_x : along_x};
  }
  p.x() -= sx * w;
  r -= w;
  p.y() += sy * r;
  return Pose2{p.x(), p.y(), along_y};
}

core::Vec2 PathFollower::Velocity(double t_s) const {
  return std::abs(path_.speed) * core::UnitVector(At(t_s).yaw);
}

double PathFollower::TurnRate() const {
  return path_.shape == PrescribedPath::Shape::kCircle ? path_.speed / path_.radius : 0.0;
}

MeasurementNoise::MeasurementNoise(double position_noise, double heading_noise, unsigned seed)
    : position_noise_(position_noise), heading_noise_(heading_noise), generator_(seed) {
  for (double v : {position_noise, heading_noise}) {
    if (!std::isfinite(v) || v < 0) {
      throw std::invalid_argument("position_noise and heading_noise must be finite and >= 0");
    }
  }
}

Pose2 MeasurementNoise::Apply(const Pose2& pose) {
  Pose2 out = pose;
  if (position_noise_ > 0) {
    out.x += position_noise_ * normal_(generator_);
    out.y += position_noise_ * normal_(generator_);
  }
  if (heading_noise_ > 0) out.yaw += heading_noise_ * normal_(generator_);
  return out;
}

}  // namespace mocam::runtime
