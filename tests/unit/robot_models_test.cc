// The simulated robot bodies of `mocam robot` (common/runtime/robot_models.h): acceleration
// limits, exact arcs, the command watchdog, prescribed paths and measurement noise. The
// property tests draw random commands and steps from fixed seeds.

#include "common/runtime/robot_models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "common/runtime/arc_motion.h"
#include "common/runtime/plant.h"

namespace mocam::runtime {
namespace {

using core::Vec2;
constexpr double kPi = 3.14159265358979323846;

TEST(StepTowardsTest, MovesAtMostTheStep) {
  EXPECT_EQ(StepTowards(0.0, 1.0, 0.25), 0.25);
  EXPECT_EQ(StepTowards(0.0, -1.0, 0.25), -0.25);
  EXPECT_EQ(StepTowards(0.9, 1.0, 0.25), 1.0);
  const Vec2 v = StepTowards(Vec2(0, 0), Vec2(3, 4), 1.0);
  EXPECT_NEAR(v.x(), 0.6, 1e-15);
  EXPECT_NEAR(v.y(), 0.8, 1e-15);
  EXPECT_EQ(StepTowards(Vec2(1, 1), Vec2(1.1, 1), 1.0), Vec2(1.1, 1));
}

TEST(MoveOnArcTest, IsExactOnACircleWhateverTheStep) {
  // v = 0.5 m/s, ω = 0.25 rad/s: a circle of radius 2 about (0, 2) from the origin heading +x.
  for (double dt : {2.0, 0.5, 0.01}) {
    Vec2 axle(0, 0);
    double heading = 0;
    const int steps = static_cast<int>(std::lround(4.0 / dt));
    for (int i = 0; i < steps; ++i) MoveOnArc(0.5, 0.25, dt, &axle, &heading);
    EXPECT_NEAR(axle.x(), 2.0 * std::sin(1.0), 1e-12) << dt;
    EXPECT_NEAR(axle.y(), 2.0 - 2.0 * std::cos(1.0), 1e-12) << dt;
    EXPECT_NEAR(heading, 1.0, 1e-12) << dt;
  }
}

TEST(MoveOnArcTest, SimulatedUnicycleMovesByIt) {
  // The agent's in-process unicycle and `mocam robot`'s differential drive share the arc.
  SimulatedUnicycle unicycle(Vec2(1, 2), 0.3, 0.1);
  unicycle.Command(Vec2(0.2, 0.4), 0.05);
  const core::UnicycleCommand c = core::UnicycleCommandFor(Vec2(0.2, 0.4), 0.3, 0.1);
  Vec2 axle = Vec2(1, 2) - 0.1 * core::UnitVector(0.3);
  double heading = 0.3;
  MoveOnArc(c.v, c.omega, 0.05, &axle, &heading);
  EXPECT_EQ(unicycle.Heading(), heading);
  EXPECT_EQ(unicycle.Position(), axle + 0.1 * core::UnitVector(heading));
}

TEST(CommandWatchdogTest, ZeroAfterTheTimeoutUntilTheNextCommand) {
  CommandWatchdog watchdog(0.5);
  EXPECT_FALSE(watchdog.received());
  EXPECT_EQ(watchdog.At(0.0).linear, Vec2(0, 0));
  EXPECT_FALSE(watchdog.TimedOut(10.0));  // nothing received: nothing timed out
  ASSERT_TRUE(watchdog.Receive({Vec2(0.3, 0), 0.1}, 1.0));
  EXPECT_EQ(watchdog.At(1.5).linear, Vec2(0.3, 0));  // exactly at the timeout: in force
  EXPECT_FALSE(watchdog.TimedOut(1.5));
  EXPECT_TRUE(watchdog.TimedOut(1.51));
  EXPECT_EQ(watchdog.At(1.51).linear, Vec2(0, 0));
  EXPECT_EQ(watchdog.At(1.51).angular, 0.0);
  EXPECT_EQ(watchdog.last().linear, Vec2(0.3, 0));  // the last command is still known
  EXPECT_FALSE(watchdog.Receive({Vec2(std::nan(""), 0), 0}, 1.2));  // ignored
  EXPECT_EQ(watchdog.last().angular, 0.1);
  ASSERT_TRUE(watchdog.Receive({Vec2(0, 0), -0.2}, 2.0));
  EXPECT_EQ(watchdog.At(2.1).angular, -0.2);
  EXPECT_THROW(CommandWatchdog(0.0), std::invalid_argument);
  EXPECT_THROW(CommandWatchdog(std::nan("")), std::invalid_argument);
}

TEST(DifferentialDriveTest, PropertyAccelerationsNeverExceedTheirLimits) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> command(-2.0, 2.0);
  std::uniform_real_distribution<double> step(0.001, 0.1);
  for (int trial = 0; trial < 50; ++trial) {
    DifferentialDrive drive(Pose2{command(random), command(random), command(random)}, 0.5, 3.0);
    for (int i = 0; i < 200; ++i) {
      const double v0 = drive.v();
      const double w0 = drive.omega();
      const double dt = step(random);
      drive.Advance(command(random), 3.0 * command(random), dt);
      ASSERT_LE(std::abs(drive.v() - v0), 0.5 * dt * (1 + 1e-12)) << trial << " " << i;
      ASSERT_LE(std::abs(drive.omega() - w0), 3.0 * dt * (1 + 1e-12)) << trial << " " << i;
    }
  }
}

TEST(DifferentialDriveTest, PropertyMovesOnlyAlongItsHeading) {
  // No lateral slip: over each step the axle moves along the mean heading of the step.
  std::mt19937 random(11);
  std::uniform_real_distribution<double> command(-1.0, 1.0);
  DifferentialDrive drive(Pose2{0, 0, 0.4}, 1.0, 5.0);
  for (int i = 0; i < 500; ++i) {
    const Pose2 before = drive.pose();
    drive.Advance(command(random), 2.0 * command(random), 0.02);
    const Pose2 after = drive.pose();
    const Vec2 moved(after.x - before.x, after.y - before.y);
    const double mid = 0.5 * (before.yaw + after.yaw);
    ASSERT_NEAR(moved.dot(core::UnitNormal(mid)), 0.0, 1e-12) << i;
  }
}

TEST(DifferentialDriveTest, ReachesTheCommandThenDrivesTheExactCircle) {
  DifferentialDrive drive(Pose2{1, -1, 0.5}, 0.5, 2.0);
  // 0.4 m/s takes 0.8 s at 0.5 m/s², 0.2 rad/s takes 0.1 s at 2 rad/s².
  for (int i = 0; i < 100; ++i) drive.Advance(0.4, 0.2, 0.01);
  EXPECT_NEAR(drive.v(), 0.4, 1e-12);
  EXPECT_NEAR(drive.omega(), 0.2, 1e-12);
  const Pose2 p0 = drive.pose();
  drive.Advance(0.4, 0.2, 5.0);  // one long step on the arc: exact
  Vec2 axle(p0.x, p0.y);
  double heading = p0.yaw;
  for (int i = 0; i < 500; ++i) MoveOnArc(0.4, 0.2, 0.01, &axle, &heading);
  EXPECT_NEAR(drive.pose().x, axle.x(), 1e-12);
  EXPECT_NEAR(drive.pose().y, axle.y(), 1e-12);
  EXPECT_NEAR(drive.pose().yaw, heading, 1e-12);
}

TEST(DifferentialDriveTest, DeceleratesUnderItsLimitWhenTheCommandStops) {
  DifferentialDrive drive(Pose2{0, 0, 0}, 0.5, 2.0);
  for (int i = 0; i < 200; ++i) drive.Advance(0.5, 0.0, 0.01);
  ASSERT_NEAR(drive.v(), 0.5, 1e-12);
  drive.Advance(0.0, 0.0, 0.1);  // a watchdog's zero: no sudden stop
  EXPECT_NEAR(drive.v(), 0.45, 1e-12);
  for (int i = 0; i < 100; ++i) drive.Advance(0.0, 0.0, 0.01);
  EXPECT_EQ(drive.v(), 0.0);
  const Pose2 stopped = drive.pose();
  drive.Advance(0.0, 0.0, 1.0);
  EXPECT_EQ(drive.pose().x, stopped.x);
}

TEST(DifferentialDriveTest, RejectsBadArguments) {
  EXPECT_THROW(DifferentialDrive(Pose2{0, 0, 0}, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(DifferentialDrive(Pose2{0, 0, 0}, 1.0, -1.0), std::invalid_argument);
  EXPECT_THROW(DifferentialDrive(Pose2{std::nan(""), 0, 0}, 1.0, 1.0), std::invalid_argument);
  DifferentialDrive drive(Pose2{0, 0, 0}, 1.0, 1.0);
  drive.Advance(1.0, 0.0, -1.0);  // no step backwards in time
  drive.Advance(1.0, 0.0, std::nan(""));
  EXPECT_EQ(drive.v(), 0.0);
}

TEST(HolonomicRobotTest, PropertyAccelerationNeverExceedsItsLimit) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> command(-2.0, 2.0);
  std::uniform_real_distribution<double> step(0.001, 0.1);
  HolonomicRobot robot(Vec2(0, 0), 0.8);
  for (int i = 0; i < 5000; ++i) {
    const Vec2 v0 = robot.velocity();
    const Vec2 p0 = robot.position();
    const double dt = step(random);
    robot.Advance(Vec2(command(random), command(random)), dt);
    ASSERT_LE((robot.velocity() - v0).norm(), 0.8 * dt * (1 + 1e-12)) << i;
    ASSERT_NEAR((robot.position() - (p0 + robot.velocity() * dt)).norm(), 0.0, 1e-12) << i;
  }
}

TEST(HolonomicRobotTest, ReachesTheCommandAndStopsGradually) {
  HolonomicRobot robot(Vec2(1, 2), 1.0);
  for (int i = 0; i < 100; ++i) robot.Advance(Vec2(0.3, -0.4), 0.01);  // 0.5 m/s in 0.5 s
  EXPECT_NEAR((robot.velocity() - Vec2(0.3, -0.4)).norm(), 0.0, 1e-12);
  robot.Advance(Vec2(0, 0), 0.1);
  EXPECT_NEAR(robot.velocity().norm(), 0.4, 1e-12);  // 0.1 m/s less, same direction
  EXPECT_NEAR(robot.velocity().normalized().dot(Vec2(0.6, -0.8)), 1.0, 1e-12);
  EXPECT_THROW(HolonomicRobot(Vec2(0, 0), 0.0), std::invalid_argument);
  EXPECT_THROW(HolonomicRobot(Vec2(std::nan(""), 0), 1.0), std::invalid_argument);
}

PrescribedPath Circle(Vec2 center, double radius, double speed) {
  PrescribedPath path;
  path.shape = PrescribedPath::Shape::kCircle;
  path.center = center;
  path.radius = radius;
  path.speed = speed;
  return path;
}

PrescribedPath LawnMower(double width, double spacing, double speed) {
  PrescribedPath path;
  path.shape = PrescribedPath::Shape::kLawnMower;
  path.width = width;
  path.spacing = spacing;
  path.speed = speed;
  return path;
}

TEST(PathFollowerTest, CircleStartsAtTheNearestPointAndKeepsItsRadiusAndSpeed) {
  const Vec2 center(1, 1);
  // The start (4, 5) lies 5 m from the centre at angle atan2(4, 3): the path starts at the
  // circle's point in that direction.
  PathFollower follower(Circle(center, 2.0, 0.5), Vec2(4, 5));
  const Pose2 p0 = follower.At(0);
  EXPECT_NEAR(p0.x, 1 + 2.0 * 0.6, 1e-12);
  EXPECT_NEAR(p0.y, 1 + 2.0 * 0.8, 1e-12);
  EXPECT_NEAR(p0.yaw, std::atan2(0.8, 0.6) + 0.5 * kPi, 1e-12);  // counter-clockwise
  for (double t = 0; t < 60; t += 0.37) {
    const Pose2 p = follower.At(t);
    ASSERT_NEAR((Vec2(p.x, p.y) - center).norm(), 2.0, 1e-12) << t;
    const Pose2 q = follower.At(t + 1e-6);
    const Vec2 finite_difference = (Vec2(q.x, q.y) - Vec2(p.x, p.y)) / 1e-6;
    ASSERT_NEAR((finite_difference - follower.Velocity(t)).norm(), 0.0, 1e-6) << t;
    ASSERT_NEAR(std::remainder(q.yaw - p.yaw, 2 * kPi) / 1e-6, follower.TurnRate(), 1e-6) << t;
  }
  EXPECT_NEAR(follower.TurnRate(), 0.25, 1e-15);
  // Once round in 2π R / speed.
  const Pose2 round = follower.At(2 * kPi * 2.0 / 0.5);
  EXPECT_NEAR(round.x, p0.x, 1e-9);
  EXPECT_NEAR(round.y, p0.y, 1e-9);
}

TEST(PathFollowerTest, NegativeCircleSpeedGoesClockwise) {
  PathFollower follower(Circle(Vec2(0, 0), 1.0, -0.5), Vec2(1, 0));
  const Pose2 p = follower.At(0.1);
  EXPECT_LT(p.y, 0.0);
  EXPECT_NEAR(follower.At(0).yaw, -0.5 * kPi, 1e-12);
  // A start at the centre: angle 0.
  PathFollower at_center(Circle(Vec2(2, 3), 1.0, 0.5), Vec2(2, 3));
  EXPECT_NEAR(at_center.At(0).x, 3.0, 1e-12);
  EXPECT_NEAR(at_center.At(0).y, 3.0, 1e-12);
}

TEST(PathFollowerTest, LawnMowerSweepsLanesFromTheStart) {
  const Vec2 start(-1, 2);
  PathFollower follower(LawnMower(4.0, 1.0, 0.5), start);
  auto at = [&](double t) {
    const Pose2 p = follower.At(t);
    return Vec2(p.x, p.y);
  };
  EXPECT_EQ(at(0), start);
  EXPECT_NEAR((at(8.0) - Vec2(3, 2)).norm(), 0.0, 1e-12);    // the first lane, 4 m at 0.5 m/s
  EXPECT_NEAR((at(10.0) - Vec2(3, 3)).norm(), 0.0, 1e-12);   // a step of 1 m
  EXPECT_NEAR((at(18.0) - Vec2(-1, 3)).norm(), 0.0, 1e-12);  // the lane back
  EXPECT_NEAR((at(20.0) - Vec2(-1, 4)).norm(), 0.0, 1e-12);  // one cycle: 2 spacings up
  EXPECT_NEAR(follower.At(1.0).yaw, 0.0, 1e-15);
  EXPECT_NEAR(follower.At(9.0).yaw, 0.5 * kPi, 1e-15);
  EXPECT_NEAR(follower.At(12.0).yaw, kPi, 1e-15);
  // Property: continuous at the speed, within the lanes' x range, never going back in y.
  Vec2 previous = at(0);
  for (double t = 0.013; t < 200; t += 0.013) {
    const Vec2 p = at(t);
    ASSERT_LE((p - previous).norm(), 0.5 * 0.013 + 1e-9) << t;
    ASSERT_GE(p.x(), -1 - 1e-9) << t;
    ASSERT_LE(p.x(), 3 + 1e-9) << t;
    ASSERT_GE(p.y(), previous.y() - 1e-12) << t;
    ASSERT_NEAR(follower.Velocity(t).norm(), 0.5, 1e-12);
    previous = p;
  }
  EXPECT_EQ(follower.TurnRate(), 0.0);
}

TEST(PathFollowerTest, LawnMowerSignsChooseTheDirections) {
  PathFollower follower(LawnMower(-2.0, -0.5, 1.0), Vec2(0, 0));
  const Pose2 lane = follower.At(1.0);
  EXPECT_NEAR(lane.x, -1.0, 1e-12);
  EXPECT_NEAR(lane.yaw, kPi, 1e-15);
  const Pose2 step = follower.At(2.25);
  EXPECT_NEAR(step.x, -2.0, 1e-12);
  EXPECT_NEAR(step.y, -0.25, 1e-12);
}

TEST(PathFollowerTest, RejectsPathsThatCannotBeFollowed) {
  EXPECT_THROW(PathFollower(Circle(Vec2(0, 0), 0.0, 1.0), Vec2(0, 0)), std::invalid_argument);
  EXPECT_THROW(PathFollower(Circle(Vec2(0, 0), 1.0, 0.0), Vec2(0, 0)), std::invalid_argument);
  EXPECT_THROW(PathFollower(Circle(Vec2(std::nan(""), 0), 1.0, 1.0), Vec2(0, 0)),
               std::invalid_argument);
  EXPECT_THROW(PathFollower(LawnMower(0.0, 1.0, 1.0), Vec2(0, 0)), std::invalid_argument);
  EXPECT_THROW(PathFollower(LawnMower(1.0, 0.0, 1.0), Vec2(0, 0)), std::invalid_argument);
  EXPECT_THROW(PathFollower(LawnMower(1.0, 1.0, -1.0), Vec2(0, 0)), std::invalid_argument);
  EXPECT_THROW(PathFollower(LawnMower(1.0, 1.0, 1.0), Vec2(INFINITY, 0)), std::invalid_argument);
}

TEST(MeasurementNoiseTest, SeededGaussianOfTheGivenDeviations) {
  MeasurementNoise a(0.02, 0.01, 42);
  MeasurementNoise b(0.02, 0.01, 42);
  MeasurementNoise c(0.02, 0.01, 43);
  const Pose2 truth{1, 2, 0.5};
  std::vector<double> dx, dy, dyaw;
  bool differs_from_other_seed = false;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Pose2 pa = a.Apply(truth);
    const Pose2 pb = b.Apply(truth);
    ASSERT_EQ(pa.x, pb.x);
    ASSERT_EQ(pa.yaw, pb.yaw);
    differs_from_other_seed |= c.Apply(truth).x != pa.x;
    dx.push_back(pa.x - truth.x);
    dy.push_back(pa.y - truth.y);
    dyaw.push_back(pa.yaw - truth.yaw);
  }
  EXPECT_TRUE(differs_from_other_seed);
  auto check = [n](const std::vector<double>& d, double sigma) {
    double mean = 0, square = 0;
    for (double v : d) mean += v / n;
    for (double v : d) square += (v - mean) * (v - mean) / (n - 1);
    // 20000 draws: the mean within 5 standard errors, the deviation within 3 %.
    EXPECT_NEAR(mean, 0.0, 5 * sigma / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(square), sigma, 0.03 * sigma);
  };
  check(dx, 0.02);
  check(dy, 0.02);
  check(dyaw, 0.01);
}

TEST(MeasurementNoiseTest, NoNoiseLeavesThePoseExact) {
  MeasurementNoise none(0.0, 0.0, 1);
  const Pose2 p = none.Apply(Pose2{1.25, -3.5, 0.125});
  EXPECT_EQ(p.x, 1.25);
  EXPECT_EQ(p.y, -3.5);
  EXPECT_EQ(p.yaw, 0.125);
  EXPECT_THROW(MeasurementNoise(-0.1, 0.0, 1), std::invalid_argument);
  EXPECT_THROW(MeasurementNoise(0.0, std::nan(""), 1), std::invalid_argument);
}

}  // namespace
}  // namespace mocam::runtime
