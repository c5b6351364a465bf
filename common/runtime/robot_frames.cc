#include "common/runtime/robot_frames.h"

#include <cmath>

#include "common/core/speed_limits.h"

namespace mocam::runtime {

double YawOf(const Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

Quaternion QuaternionOfYaw(double yaw) {
  return Quaternion{0.0, 0.0, std::sin(0.5 * yaw), std::cos(0.5 * yaw)};
}

bool IsUnitQuaternion(const Quaternion& q, double tolerance) {
  if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w)) {
    return false;
  }
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  return std::abs(norm - 1.0) <= tolerance;
}

core::Vec2 VectorToWorld(const Pose2& origin, const core::Vec2& in_pose_frame) {
  const double c = std::cos(origin.yaw);
  const double s = std::sin(origin.yaw);
  return core::Vec2(c * in_pose_frame.x() - s * in_pose_frame.y(),
                    s * in_pose_frame.x() + c * in_pose_frame.y());
}

core::Vec2 VectorToPoseFrame(const Pose2& origin, const core::Vec2& in_world) {
  return VectorToWorld(Pose2{0.0, 0.0, -origin.yaw}, in_world);
}

Pose2 ToWorld(const Pose2& origin, const Pose2& in_pose_frame) {
  const core::Vec2 p = VectorToWorld(origin, core::Vec2(in_pose_frame.x, in_pose_frame.y));
  return Pose2{origin.x + p.x(), origin.y + p.y(), in_pose_frame.yaw + origin.yaw};
}

Pose2 ToPoseFrame(const Pose2& origin, const Pose2& in_world) {
  const core::Vec2 p =
      VectorToPoseFrame(origin, core::Vec2(in_world.x - origin.x, in_world.y - origin.y));
  return Pose2{p.x(), p.y(), in_world.yaw - origin.yaw};
}

core::Vec2 ControlPoint(const Pose2& axle, double look_ahead) {
  return core::Vec2(axle.x, axle.y) + look_ahead * core::UnitVector(axle.yaw);
}

Pose2 AxleOf(const core::Vec2& control_point, double heading, double look_ahead) {
  const core::Vec2 axle = control_point - look_ahead * core::UnitVector(heading);
  return Pose2{axle.x(), axle.y(), heading};
}

}  // namespace mocam::runtime
