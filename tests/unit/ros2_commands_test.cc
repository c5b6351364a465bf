// What mocam sends to and accepts from a ROS 2 robot (common/runtime/ros2_commands.h): the
// world-frame and body-frame commands, the clamp to the robot's limits (a no-op for commands the
// law's own scale has put within them), and received poses checked and placed in the world.

#include "common/runtime/ros2_commands.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/core/speed_limits.h"

namespace mocam::runtime {
namespace {

constexpr double kTol = 1e-12;

Ros2Body Holonomic(std::optional<double> max_speed) {
  Ros2Body b;
  b.max_speed = max_speed;
  return b;
}

Ros2Body Unicycle(double look_ahead, std::optional<double> max_speed,
                  std::optional<double> max_turn_rate) {
  Ros2Body b;
  b.unicycle = true;
  b.look_ahead = look_ahead;
  b.max_speed = max_speed;
  b.max_turn_rate = max_turn_rate;
  return b;
}

TEST(Ros2BodyTest, CopiesTheScenarioBody) {
  core::UnicycleBody u;
  u.look_ahead = 0.2;
  u.max_turn_rate = 1.5;
  const Ros2Body b = Ros2BodyOf(core::RobotBody{core::Kinematics::kUnicycle, 0.3, &u});
  EXPECT_TRUE(b.unicycle);
  EXPECT_EQ(b.look_ahead, 0.2);
  EXPECT_EQ(b.max_speed, 0.3);
  EXPECT_EQ(b.max_turn_rate, 1.5);
  const Ros2Body h =
      Ros2BodyOf(core::RobotBody{core::Kinematics::kHolonomic, std::nullopt, nullptr});
  EXPECT_FALSE(h.unicycle);
  EXPECT_FALSE(h.max_speed.has_value());
  EXPECT_FALSE(h.max_turn_rate.has_value());
}

TEST(Ros2CommandsTest, WorldFrameTurnsIntoThePoseFrame) {
  // Identity origin: the world velocity itself.
  TwistCommand c = CommandFor(CommandFrame::kWorld, {0.3, -0.2}, 0.0, Pose2{}, Holonomic({}));
  EXPECT_EQ(c.linear_x, 0.3);
  EXPECT_EQ(c.linear_y, -0.2);
  EXPECT_EQ(c.angular_z, 0.0);
  EXPECT_FALSE(c.clamped);
  // A pose frame turned a quarter turn: world +y is its +x. The heading is not read.
  c = CommandFor(CommandFrame::kWorld, {0.0, 0.5}, 1.0, Pose2{3, 4, M_PI / 2}, Holonomic({}));
  EXPECT_NEAR(c.linear_x, 0.5, kTol);
  EXPECT_NEAR(c.linear_y, 0.0, kTol);
  EXPECT_EQ(c.angular_z, 0.0);
}

TEST(Ros2CommandsTest, BodyFrameIsForwardSpeedAndTurnRateAtTheHeading) {
  const Ros2Body body = Unicycle(0.1, {}, {});
  // Heading +x, u along +x: straight on, no turn.
  TwistCommand c = CommandFor(CommandFrame::kBody, {0.2, 0.0}, 0.0, Pose2{}, body);
  EXPECT_NEAR(c.linear_x, 0.2, kTol);
  EXPECT_EQ(c.linear_y, 0.0);
  EXPECT_NEAR(c.angular_z, 0.0, kTol);
  // Heading +y (π/2), u = (0.1, 0.2): v = u · e(ψ) = 0.2, ω = u · e⊥(ψ) / ℓ = −0.1 / 0.1 = −1.
  c = CommandFor(CommandFrame::kBody, {0.1, 0.2}, M_PI / 2, Pose2{}, body);
  EXPECT_NEAR(c.linear_x, 0.2, kTol);
  EXPECT_NEAR(c.angular_z, -1.0, kTol);
  // The pose origin does not enter: v and ω are the same in every frame.
  const TwistCommand d =
      CommandFor(CommandFrame::kBody, {0.1, 0.2}, M_PI / 2, Pose2{5, 5, 1.0}, body);
  EXPECT_EQ(d.linear_x, c.linear_x);
  EXPECT_EQ(d.angular_z, c.angular_z);
  // Backwards: u against the heading gives v < 0.
  c = CommandFor(CommandFrame::kBody, {-0.3, 0.0}, 0.0, Pose2{}, body);
  EXPECT_NEAR(c.linear_x, -0.3, kTol);
}

TEST(Ros2CommandsTest, BodyCommandMovesTheControlPointAtU) {
  // Property (docs/MATH.md F): ż = v e(ψ) + ℓ ω e⊥(ψ) = u for every u, ψ and ℓ.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> comp(-2.0, 2.0);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> length(0.05, 0.5);
  for (int i = 0; i < 1000; ++i) {
    const core::Vec2 u(comp(rng), comp(rng));
    const double psi = angle(rng);
    const Ros2Body body = Unicycle(length(rng), {}, {});
    const TwistCommand c = CommandFor(CommandFrame::kBody, u, psi, Pose2{}, body);
    const core::Vec2 zdot =
        c.linear_x * core::UnitVector(psi) + body.look_ahead * c.angular_z * core::UnitNormal(psi);
    EXPECT_NEAR((zdot - u).norm(), 0.0, 1e-9);
    EXPECT_FALSE(c.clamped);
  }
}

TEST(Ros2CommandsTest, ClampsToTheLimitsAsTheLastLineOfDefence) {
  // Holonomic: |u| ≤ max_speed, direction kept.
  TwistCommand c = CommandFor(CommandFrame::kWorld, {3.0, 4.0}, 0.0, Pose2{}, Holonomic(0.5));
  EXPECT_TRUE(c.clamped);
  EXPECT_NEAR(std::hypot(c.linear_x, c.linear_y), 0.5, kTol);
  EXPECT_NEAR(c.linear_x / c.linear_y, 0.75, kTol);
  // Body: |v| ≤ max_speed and |ω| ≤ max_turn_rate, by one factor (the curvature kept).
  const Ros2Body body = Unicycle(0.1, 0.22, 2.84);
  c = CommandFor(CommandFrame::kBody, {0.44, 0.0}, 0.0, Pose2{}, body);
  EXPECT_TRUE(c.clamped);
  EXPECT_NEAR(c.linear_x, 0.22, kTol);
  c = CommandFor(CommandFrame::kBody, {0.1, 0.1}, 0.0, Pose2{}, body);  // v 0.1, ω 1.0: inside
  EXPECT_FALSE(c.clamped);
  EXPECT_NEAR(c.linear_x, 0.1, kTol);
  EXPECT_NEAR(c.angular_z, 1.0, kTol);
  c = CommandFor(CommandFrame::kBody, {0.2, 0.568}, 0.0, Pose2{}, body);  // ω 5.68: twice
  EXPECT_TRUE(c.clamped);
  EXPECT_NEAR(c.angular_z, 2.84, 1e-9);
  EXPECT_NEAR(c.linear_x, 0.1, 1e-9);
  EXPECT_NEAR(c.angular_z / c.linear_x, 5.68 / 0.2, 1e-9);
  c = CommandFor(CommandFrame::kBody, {-0.3, -0.6}, 0.0, Pose2{}, body);  // both, negative
  EXPECT_TRUE(c.clamped);
  EXPECT_LE(std::abs(c.linear_x), 0.22 + kTol);
  EXPECT_LE(std::abs(c.angular_z), 2.84 + kTol);
  EXPECT_LT(c.linear_x, 0.0);
  EXPECT_LT(c.angular_z, 0.0);
}

TEST(Ros2CommandsTest, ClampIsANoOpForCommandsTheLawScaledIntoTheLimits) {
  // The law scales u by core::ScaleWithin (docs/MATH.md E, F); the clamp must change nothing
  // beyond rounding and report nothing, for every heading and direction.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> comp(-5.0, 5.0);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int i = 0; i < 2000; ++i) {
    const core::Vec2 raw(comp(rng), comp(rng));
    const double psi = angle(rng);
    const Ros2Body body = Unicycle(0.1, 0.22, 2.84);
    core::VelocityLimits limits;
    limits.max_speed = body.max_speed;
    limits.max_lateral_speed = body.look_ahead * *body.max_turn_rate;
    limits.unicycle = true;
    limits.heading = psi;
    const core::Vec2 u = raw * core::ScaleWithin(limits, raw);
    const TwistCommand c = CommandFor(CommandFrame::kBody, u, psi, Pose2{}, body);
    const core::UnicycleCommand exact = core::UnicycleCommandFor(u, psi, body.look_ahead);
    EXPECT_FALSE(c.clamped) << i;
    EXPECT_NEAR(c.linear_x, exact.v, 1e-12);
    EXPECT_NEAR(c.angular_z, exact.omega, 1e-9);

    core::VelocityLimits disk;
    disk.max_speed = 0.5;
    const core::Vec2 w = raw * core::ScaleWithin(disk, raw);
    const TwistCommand h = CommandFor(CommandFrame::kWorld, w, 0.0, Pose2{}, Holonomic(0.5));
    EXPECT_FALSE(h.clamped) << i;
    EXPECT_NEAR(h.linear_x, w.x(), 1e-12);
    EXPECT_NEAR(h.linear_y, w.y(), 1e-12);
  }
}

TEST(Ros2CommandsTest, NonFiniteInputIsAStop) {
  const double nan = std::nan("");
  TwistCommand c = CommandFor(CommandFrame::kWorld, {nan, 0.1}, 0.0, Pose2{}, Holonomic(1.0));
  EXPECT_TRUE(c.non_finite);
  EXPECT_EQ(c.linear_x, 0.0);
  EXPECT_EQ(c.linear_y, 0.0);
  c = CommandFor(CommandFrame::kBody, {0.1, 0.1}, nan, Pose2{}, Unicycle(0.1, {}, {}));
  EXPECT_TRUE(c.non_finite);
  EXPECT_EQ(c.linear_x, 0.0);
  EXPECT_EQ(c.angular_z, 0.0);
  c = CommandFor(CommandFrame::kBody, {INFINITY, 0.0}, 0.0, Pose2{}, Unicycle(0.1, 0.2, 1.0));
  EXPECT_TRUE(c.non_finite);
  EXPECT_EQ(c.linear_x, 0.0);
  // Zero in, zero out (what a holding agent sends).
  c = CommandFor(CommandFrame::kBody, {0.0, 0.0}, 1.0, Pose2{}, Unicycle(0.1, 0.2, 1.0));
  EXPECT_FALSE(c.non_finite);
  EXPECT_EQ(c.linear_x, 0.0);
  EXPECT_EQ(c.angular_z, 0.0);
}

PoseSource Source(const std::string& frame_id, Pose2 origin = {}) {
  PoseSource s;
  s.topic = "/tb3_1/odom";
  s.type = PoseType::kOdometry;
  s.frame_id = frame_id;
  s.origin = origin;
  return s;
}

TEST(WorldPoseTest, PlacesThePoseByItsOrigin) {
  // Odom started at (1, 2) in the world facing +y; the robot is 1 m ahead in odom, facing odom +x.
  const PoseSource source = Source("odom", Pose2{1.0, 2.0, M_PI / 2});
  std::string why;
  const auto pose = WorldPoseOf(PoseMessage{"odom", 1.0, 0.0, QuaternionOfYaw(0.0)}, source, &why);
  ASSERT_TRUE(pose) << why;
  EXPECT_NEAR(pose->x, 1.0, kTol);
  EXPECT_NEAR(pose->y, 3.0, kTol);
  EXPECT_NEAR(pose->yaw, M_PI / 2, kTol);
  // Its control point with ℓ = 0.1 is ahead of it along world +y.
  const core::Vec2 z = ControlledPosition(*pose, Unicycle(0.1, {}, {}));
  EXPECT_NEAR(z.x(), 1.0, kTol);
  EXPECT_NEAR(z.y(), 3.1, kTol);
  // A holonomic robot is controlled at its reported position.
  EXPECT_EQ(ControlledPosition(*pose, Holonomic({})), core::Vec2(pose->x, pose->y));
  // Headings wrap into (−π, π].
  const auto turned = WorldPoseOf(PoseMessage{"odom", 0, 0, QuaternionOfYaw(3.0)}, source, nullptr);
  ASSERT_TRUE(turned);
  EXPECT_NEAR(turned->yaw, 3.0 + M_PI / 2 - 2 * M_PI, 1e-12);
}

TEST(WorldPoseTest, RejectsWrongFrameNonFiniteAndNonUnitOrientation) {
  const PoseSource source = Source("odom");
  std::string why;
  EXPECT_FALSE(WorldPoseOf(PoseMessage{"world", 0, 0, Quaternion{}}, source, &why));
  EXPECT_EQ(why, "frame 'world', not 'odom'");
  EXPECT_FALSE(WorldPoseOf(PoseMessage{"odom", std::nan(""), 0, Quaternion{}}, source, &why));
  EXPECT_EQ(why, "a position that is not finite");
  EXPECT_FALSE(WorldPoseOf(PoseMessage{"odom", 0, 0, Quaternion{0, 0, 0, 0}}, source, &why));
  EXPECT_EQ(why, "an orientation that is not a unit quaternion (0, 0, 0, 0)");
  EXPECT_FALSE(WorldPoseOf(PoseMessage{"odom", 0, 0, Quaternion{0, 0, 0, INFINITY}}, source, &why));
  EXPECT_NE(why.find("not a unit quaternion"), std::string::npos);
  EXPECT_TRUE(WorldPoseOf(PoseMessage{"odom", 0, 0, Quaternion{}}, source, nullptr));
}

TEST(WrapAngleTest, IntoMinusPiPi) {
  EXPECT_NEAR(WrapAngle(0.5), 0.5, kTol);
  EXPECT_NEAR(WrapAngle(2 * M_PI + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(WrapAngle(-2 * M_PI - 0.5), -0.5, 1e-12);
  EXPECT_EQ(WrapAngle(M_PI), M_PI);
  EXPECT_EQ(WrapAngle(-M_PI), M_PI);
}

}  // namespace
}  // namespace mocam::runtime
