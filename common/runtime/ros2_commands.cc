#include "common/runtime/ros2_commands.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/core/speed_limits.h"

namespace mocam::runtime {

Ros2Body Ros2BodyOf(const core::RobotBody& body) {
  Ros2Body out;
  out.unicycle = body.kinematics == core::Kinematics::kUnicycle && body.unicycle != nullptr;
  out.max_speed = body.max_speed;
  if (out.unicycle) {
    out.look_ahead = body.unicycle->look_ahead;
    out.max_turn_rate = body.unicycle->max_turn_rate;
  }
  return out;
}

namespace {

/// The largest s ∈ [0, 1] with s |value| ≤ limit; notes an excess beyond rounding.
double ScaleWithin(double value, std::optional<double> limit, bool* clamped) {
  if (!limit || std::abs(value) <= *limit) return 1.0;
  if (clamped != nullptr && std::abs(value) > *limit * (1.0 + kClampReportTolerance)) {
    *clamped = true;
  }
  return *limit / std::abs(value);
}

}  // namespace

core::Vec2 ClampSpeed(const core::Vec2& u, std::optional<double> max_speed, bool* clamped) {
  return u * ScaleWithin(u.norm(), max_speed, clamped);
}

core::UnicycleCommand ClampUnicycle(const core::UnicycleCommand& c, std::optional<double> max_speed,
                                    std::optional<double> max_turn_rate, bool* clamped) {
  const double s =
      std::min(ScaleWithin(c.v, max_speed, clamped), ScaleWithin(c.omega, max_turn_rate, clamped));
  return core::UnicycleCommand{c.v * s, c.omega * s};
}

TwistCommand CommandFor(CommandFrame frame, const core::Vec2& u_world, double heading_world,
                        const Pose2& origin, const Ros2Body& body) {
  TwistCommand out;
  if (!u_world.allFinite() || (frame == CommandFrame::kBody && !std::isfinite(heading_world))) {
    out.non_finite = true;  // hardware gets a stop, never a NaN
    return out;
  }
  if (frame == CommandFrame::kWorld) {
    const core::Vec2 u =
        VectorToPoseFrame(origin, ClampSpeed(u_world, body.max_speed, &out.clamped));
    out.linear_x = u.x();
    out.linear_y = u.y();
    return out;
  }
  // The heading is a world angle and u a world vector: v and ω are the same in every frame.
  const core::UnicycleCommand c =
      ClampUnicycle(core::UnicycleCommandFor(u_world, heading_world, body.look_ahead),
                    body.max_speed, body.max_turn_rate, &out.clamped);
  if (!std::isfinite(c.v) || !std::isfinite(c.omega)) {
    out.non_finite = true;  // ℓ = 0 would divide by zero
    return out;
  }
  out.linear_x = c.v;
  out.angular_z = c.omega;
  return out;
}

std::optional<Pose2> WorldPoseOf(const PoseMessage& message, const PoseSource& source,
                                 std::string* why) {
  std::string reason;
  if (message.frame_id != source.frame_id) {
    reason = "frame '" + message.frame_id + "', not '" + source.frame_id + "'";
  } else if (!std::isfinite(message.x) || !std::isfinite(message.y)) {
    reason = "a position that is not finite";
  } else if (!IsUnitQuaternion(message.orientation)) {
    std::ostringstream out;
    const Quaternion& q = message.orientation;
    out << "an orientation that is not a unit quaternion (" << q.x << ", " << q.y << ", " << q.z
        << ", " << q.w << ")";
    reason = out.str();
  }
  if (!reason.empty()) {
    if (why != nullptr) *why = reason;
    return std::nullopt;
  }
  Pose2 world = ToWorld(source.origin, Pose2{message.x, message.y, YawOf(message.orientation)});
  world.yaw = WrapAngle(world.yaw);
  return world;
}

core::Vec2 ControlledPosition(const Pose2& pose, const Ros2Body& body) {
  return body.unicycle ? ControlPoint(pose, body.look_ahead) : core::Vec2(pose.x, pose.y);
}

double WrapAngle(double angle) {
  const double wrapped = std::remainder(angle, 2.0 * M_PI);  // [−π, π]
  return wrapped <= -M_PI ? wrapped + 2.0 * M_PI : wrapped;
}

}  // namespace mocam::runtime
