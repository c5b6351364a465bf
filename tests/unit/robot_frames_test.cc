// Planar frames of a ROS 2 robot (common/runtime/robot_frames.h): yaw of quaternions whatever
// their roll and pitch, pose frames placed by their origin (round trips, composition), and the
// control point of an axle pose. Property tests over seeded random poses.

#include "common/runtime/robot_frames.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mocam::runtime {
namespace {

constexpr double kTol = 1e-12;

/// The difference of two angles wrapped into [−π, π].
double AngleDiff(double a, double b) { return std::remainder(a - b, 2.0 * M_PI); }

Quaternion Multiply(const Quaternion& a, const Quaternion& b) {
  return Quaternion{
      a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
      a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}

/// REP 103 / tf2 setRPY: q = q_z(yaw) q_y(pitch) q_x(roll).
Quaternion FromRollPitchYaw(double roll, double pitch, double yaw) {
  const Quaternion qx{std::sin(0.5 * roll), 0, 0, std::cos(0.5 * roll)};
  const Quaternion qy{0, std::sin(0.5 * pitch), 0, std::cos(0.5 * pitch)};
  return Multiply(QuaternionOfYaw(yaw), Multiply(qy, qx));
}

TEST(RobotFramesTest, YawOfKnownQuaternions) {
  EXPECT_NEAR(YawOf(Quaternion{}), 0.0, kTol);
  EXPECT_NEAR(YawOf(QuaternionOfYaw(M_PI / 2)), M_PI / 2, kTol);
  EXPECT_NEAR(YawOf(QuaternionOfYaw(-M_PI / 4)), -M_PI / 4, kTol);
  // Half a turn: z = 1, w = 0 (either sign of the angle is the same heading).
  EXPECT_NEAR(std::abs(YawOf(Quaternion{0, 0, 1, 0})), M_PI, kTol);
  // −q is the same rotation.
  const Quaternion q = QuaternionOfYaw(2.0);
  EXPECT_NEAR(YawOf(Quaternion{-q.x, -q.y, -q.z, -q.w}), 2.0, kTol);
}

TEST(RobotFramesTest, YawIgnoresRollAndPitch) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  // Pitch short of ±π/2, where yaw and roll are one axis (gimbal lock).
  std::uniform_real_distribution<double> tilt(-1.4, 1.4);
  for (int i = 0; i < 1000; ++i) {
    const double yaw = angle(rng);
    const double roll = tilt(rng);
    const double pitch = tilt(rng);
    const Quaternion q = FromRollPitchYaw(roll, pitch, yaw);
    ASSERT_TRUE(IsUnitQuaternion(q));
    EXPECT_NEAR(AngleDiff(YawOf(q), yaw), 0.0, 1e-9) << roll << " " << pitch << " " << yaw;
  }
}

TEST(RobotFramesTest, UnitQuaternionCheck) {
  EXPECT_TRUE(IsUnitQuaternion(Quaternion{}));
  EXPECT_TRUE(IsUnitQuaternion(QuaternionOfYaw(1.0)));
  EXPECT_TRUE(IsUnitQuaternion(Quaternion{0, 0, 0, 1.0009}));
  EXPECT_FALSE(IsUnitQuaternion(Quaternion{0, 0, 0, 1.0011}));
  EXPECT_FALSE(IsUnitQuaternion(Quaternion{0, 0, 0, 0}));  // an unset ROS 2 orientation
  EXPECT_FALSE(IsUnitQuaternion(Quaternion{0, 0, 0, 2}));
  EXPECT_FALSE(IsUnitQuaternion(Quaternion{std::nan(""), 0, 0, 1}));
  EXPECT_FALSE(IsUnitQuaternion(Quaternion{0, 0, INFINITY, 1}));
  EXPECT_TRUE(IsUnitQuaternion(Quaternion{0, 0, 0, 1.01}, 0.05));
}

TEST(RobotFramesTest, KnownOriginTransform) {
  // An odom frame whose origin lies at (2, 1) in the world, turned a quarter turn.
  const Pose2 origin{2.0, 1.0, M_PI / 2};
  const Pose2 world = ToWorld(origin, Pose2{1.0, 0.0, 0.0});
  EXPECT_NEAR(world.x, 2.0, kTol);
  EXPECT_NEAR(world.y, 2.0, kTol);
  EXPECT_NEAR(world.yaw, M_PI / 2, kTol);
  const core::Vec2 v = VectorToPoseFrame(origin, core::Vec2(0.0, 1.0));  // world +y = odom +x
  EXPECT_NEAR(v.x(), 1.0, kTol);
  EXPECT_NEAR(v.y(), 0.0, kTol);
}

TEST(RobotFramesTest, RoundTripsOverRandomPoses) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-50.0, 50.0);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int i = 0; i < 1000; ++i) {
    const Pose2 origin{coord(rng), coord(rng), angle(rng)};
    const Pose2 p{coord(rng), coord(rng), angle(rng)};
    const Pose2 back = ToPoseFrame(origin, ToWorld(origin, p));
    EXPECT_NEAR(back.x, p.x, 1e-9);
    EXPECT_NEAR(back.y, p.y, 1e-9);
    EXPECT_NEAR(AngleDiff(back.yaw, p.yaw), 0.0, 1e-12);
    const Pose2 again = ToWorld(origin, ToPoseFrame(origin, p));
    EXPECT_NEAR(again.x, p.x, 1e-9);
    EXPECT_NEAR(again.y, p.y, 1e-9);
    // Vectors: round trip, and a rotation keeps the length.
    const core::Vec2 v(coord(rng), coord(rng));
    EXPECT_NEAR((VectorToWorld(origin, VectorToPoseFrame(origin, v)) - v).norm(), 0.0, 1e-9);
    EXPECT_NEAR(VectorToPoseFrame(origin, v).norm(), v.norm(), 1e-9);
    // A velocity turns as a difference of two positions does.
    const Pose2 q{coord(rng), coord(rng), 0.0};
    const Pose2 wp = ToPoseFrame(origin, p);
    const Pose2 wq = ToPoseFrame(origin, q);
    const core::Vec2 d = VectorToPoseFrame(origin, core::Vec2(q.x - p.x, q.y - p.y));
    EXPECT_NEAR(d.x(), wq.x - wp.x, 1e-9);
    EXPECT_NEAR(d.y(), wq.y - wp.y, 1e-9);
    // The heading of the quaternion of a world heading round-trips.
    EXPECT_NEAR(AngleDiff(YawOf(QuaternionOfYaw(p.yaw)), p.yaw), 0.0, 1e-12);
  }
}

TEST(RobotFramesTest, ControlPointAndAxleAreInverse) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(-20.0, 20.0);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> length(0.01, 1.0);
  for (int i = 0; i < 500; ++i) {
    const Pose2 axle{coord(rng), coord(rng), angle(rng)};
    const double l = length(rng);
    const core::Vec2 z = ControlPoint(axle, l);
    EXPECT_NEAR((z - core::Vec2(axle.x, axle.y)).norm(), l, 1e-9);
    const Pose2 back = AxleOf(z, axle.yaw, l);
    EXPECT_NEAR(back.x, axle.x, 1e-9);
    EXPECT_NEAR(back.y, axle.y, 1e-9);
    EXPECT_EQ(back.yaw, axle.yaw);
  }
  // Heading +y, ℓ = 0.5: the control point is half a metre ahead along y.
  const core::Vec2 z = ControlPoint(Pose2{1.0, 1.0, M_PI / 2}, 0.5);
  EXPECT_NEAR(z.x(), 1.0, kTol);
  EXPECT_NEAR(z.y(), 1.5, kTol);
}

}  // namespace
}  // namespace mocam::runtime
