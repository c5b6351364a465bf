// The plant seam (common/runtime/plant.h): the freshness rule of a measured plant, the real-time
// agent holding still (a zero command) while its own plant is not fresh or a needed peer is lost
// or stale, and an observed robot never commanded. The bodies of `mocam robot` are tested in
// robot_models_test.

#include "common/runtime/plant.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/runtime/realtime_agent.h"
#include "tests/support/paper_scenarios.h"

namespace mocam::runtime {
namespace {

TEST(MeasurementFreshTest, MissingOrOlderThanTheTimeoutIsNotFresh) {
  std::string why;
  EXPECT_FALSE(MeasurementFresh(std::nullopt, 0.5, "pose from the driver of prey", &why));
  EXPECT_EQ(why, "no pose from the driver of prey");
  EXPECT_FALSE(MeasurementFresh(0.8124, 0.5, "pose from the driver of prey", &why));
  EXPECT_EQ(why, "pose from the driver of prey is 812 ms old (timeout 500 ms)");
  why.clear();
  EXPECT_TRUE(MeasurementFresh(0.5, 0.5, "pose", &why));
  EXPECT_TRUE(MeasurementFresh(0.0, 0.5, "pose", nullptr));
  EXPECT_EQ(why, "");
  EXPECT_FALSE(MeasurementFresh(0.51, 0.5, "pose", nullptr));
}

TEST(SimulatedPlantTest, AlwaysFresh) {
  SimulatedPlant plant({1, 2});
  std::string why = "untouched";
  EXPECT_TRUE(plant.Fresh(&why));
  EXPECT_EQ(why, "untouched");
}

// A differential drive (docs/MATH.md F): the control point starts where it is put, the command
// becomes (v, ω) at the period-start heading, so the control point starts at exactly the
// commanded velocity, and the held (v, ω) move the axle on the exact arc.
TEST(SimulatedUnicycleTest, ControlPointFollowsTheCommandAndTheAxleItsArc) {
  const double l = 0.2;
  const Vec2 z0(1.0, -2.0);
  const double psi0 = 2.5;
  SimulatedUnicycle plant(z0, psi0, l);
  EXPECT_TRUE(plant.Position().isApprox(z0, 1e-15));
  EXPECT_EQ(plant.Heading(), psi0);
  std::string why;
  EXPECT_TRUE(plant.Fresh(&why));

  const Vec2 u(0.7, -0.4);
  const core::UnicycleCommand c = core::UnicycleCommandFor(u, psi0, l);
  // ż(0) = u: a tiny period moves the control point by u dt to first order.
  SimulatedUnicycle probe(z0, psi0, l);
  const double tiny = 1e-7;
  probe.Command(u, tiny);
  EXPECT_LT(((probe.Position() - z0) / tiny - u).norm(), 1e-6);

  const double dt = 0.8;
  plant.Command(u, dt);
  EXPECT_EQ(plant.last_command().v, c.v);
  EXPECT_EQ(plant.last_command().omega, c.omega);
  EXPECT_DOUBLE_EQ(plant.Heading(), psi0 + c.omega * dt);
  // The axle (x, y) = z − ℓ e(ψ) on the circle of radius v / ω.
  const Vec2 axle0 = z0 - l * core::UnitVector(psi0);
  const double psi1 = psi0 + c.omega * dt;
  const Vec2 axle1 = axle0 + (c.v / c.omega) * Vec2(std::sin(psi1) - std::sin(psi0),
                                                    std::cos(psi0) - std::cos(psi1));
  EXPECT_LT((plant.Position() - (axle1 + l * core::UnitVector(psi1))).norm(), 1e-14);
}

TEST(SimulatedUnicycleTest, StraightWithoutTurnAndTurnsOnTheSpotWithoutSpeed) {
  const double l = 0.1;
  SimulatedUnicycle straight({0.0, 0.0}, 0.0, l);
  straight.Command({0.5, 0.0}, 2.0);  // along the heading: v = 0.5, ω = 0
  EXPECT_EQ(straight.last_command().omega, 0.0);
  EXPECT_TRUE(straight.Position().isApprox(Vec2(1.0, 0.0), 1e-15));
  EXPECT_EQ(straight.Heading(), 0.0);

  SimulatedUnicycle spin({0.0, 0.0}, 0.0, l);
  spin.Command({0.0, 0.1}, M_PI);  // across: v = 0, ω = 1 rad/s for π s
  EXPECT_EQ(spin.last_command().v, 0.0);
  EXPECT_NEAR(spin.Heading(), M_PI, 1e-15);
  // The axle stays at (−ℓ, 0); the control point swings round to the other side of it.
  EXPECT_LT((spin.Position() - Vec2(-2.0 * l, 0.0)).norm(), 1e-15);

  // A small turn takes the series branch of sinc and agrees with the arc.
  SimulatedUnicycle slight({0.0, 0.0}, 0.0, l);
  slight.Command({1.0, 1e-6}, 1.0);
  const double w = slight.last_command().omega;
  const Vec2 axle = (1.0 / w) * Vec2(std::sin(w), 2.0 * std::pow(std::sin(0.5 * w), 2));
  EXPECT_LT((slight.Position() - (Vec2(-l, 0.0) + axle + l * core::UnitVector(w))).norm(), 1e-12);
}

/// A plant whose measurement the test controls: moves as commanded, fresh or not at will.
class MeasuredPlant final : public Plant {
 public:
  explicit MeasuredPlant(Vec2 z) : z_(z) {}
  void Measure() override { ++measures_; }
  Vec2 Position() const override { return z_; }
  void Command(const Vec2& v, double dt_s) override {
    last_command_ = v;
    z_ += v * dt_s;
  }
  bool Fresh(std::string* why) const override {
    if (!fresh_ && why != nullptr) *why = "pose from the driver of prey is 900 ms old";
    return fresh_;
  }
  bool fresh_ = true;
  Vec2 last_command_{0, 0};
  int measures_ = 0;

 private:
  Vec2 z_;
};

TEST(RealtimeAgentPlantTest, HoldsWithThePlantsReasonWhileNotFreshAndResumes) {
  const core::Scenario s = testing::PaperScenario1();
  const core::LyapunovFunction L(s);
  MeasuredPlant plant(s.shadowees[0].initial_position);
  RealtimeAgent prey(L, 0, &plant, 0.3, 1.0);
  RobotSample hunter;
  hunter.robot = 1;
  hunter.r = 10.0;
  hunter.theta = 0.0;
  hunter.position = {10.0, 0.0};
  auto fresh_peer = [&](int) -> std::optional<PeerState> { return PeerState{hunter, 0.01}; };

  RealtimeAgent::Tick tick = prey.Step(fresh_peer, 0.02, 0.02);
  ASSERT_FALSE(tick.holding) << tick.reason;
  EXPECT_GT(plant.last_command_.norm(), 0.0);
  EXPECT_EQ(plant.measures_, 1);  // one measurement per period, taken at its start

  plant.fresh_ = false;  // the driver went silent; the peer is still fresh
  tick = prey.Step(fresh_peer, 0.04, 0.02);
  EXPECT_TRUE(tick.holding);
  EXPECT_EQ(tick.reason, "pose from the driver of prey is 900 ms old");
  EXPECT_EQ(plant.last_command_, Vec2(0, 0));  // a zero command: the robot is told to stop
  EXPECT_EQ(tick.sample.input, Vec2(0, 0));
  EXPECT_EQ(tick.sample.velocity, Vec2(0, 0));

  // A missing peer as well: the plant's reason comes first (own position is needed first).
  auto none = [](int) -> std::optional<PeerState> { return std::nullopt; };
  tick = prey.Step(none, 0.06, 0.02);
  EXPECT_TRUE(tick.holding);
  EXPECT_EQ(tick.reason, "pose from the driver of prey is 900 ms old");

  plant.fresh_ = true;
  tick = prey.Step(fresh_peer, 0.08, 0.02);
  EXPECT_FALSE(tick.holding);
  EXPECT_EQ(tick.reason, "");
  EXPECT_GT(plant.last_command_.norm(), 0.0);
}

TEST(RealtimeAgentPlantTest, LostOrStalePeerCommandsZero) {
  // What a ROS 2 robot must be sent when its agent loses a needed peer (docs/DDS.md, "Robot
  // drivers", safety): a zero command, every period, until the peer is back.
  const core::Scenario s = testing::PaperScenario1();
  const core::LyapunovFunction L(s);
  MeasuredPlant plant(s.shadowees[0].initial_position);
  RealtimeAgent prey(L, 0, &plant, 0.3, 1.0);
  RobotSample hunter;
  hunter.robot = 1;
  hunter.r = 10.0;
  hunter.position = {10.0, 0.0};
  ASSERT_FALSE(prey.Step(
                       [&](int) {
                         return std::optional<PeerState>(PeerState{hunter, 0.01});
                       },
                       0.02, 0.02)
                   .holding);
  ASSERT_GT(plant.last_command_.norm(), 0.0);
  const RealtimeAgent::Tick lost = prey.Step(
      [&](int) {
        return std::optional<PeerState>(PeerState{hunter, 0.01, /*lost=*/true});
      },
      0.04, 0.02);
  EXPECT_TRUE(lost.holding);
  EXPECT_EQ(plant.last_command_, Vec2(0, 0));
  plant.last_command_ = {1, 1};
  const RealtimeAgent::Tick stale = prey.Step(
      [&](int) {
        return std::optional<PeerState>(PeerState{hunter, 0.31});
      },
      0.06, 0.02);
  EXPECT_TRUE(stale.holding);
  EXPECT_EQ(plant.last_command_, Vec2(0, 0));
}

/// An observed robot: its position and velocity are measured; it must never be commanded.
class ObservedPlant final : public Plant {
 public:
  Vec2 Position() const override { return z; }
  void Command(const Vec2& /*v*/, double /*dt_s*/) override { ++commands; }
  bool Fresh(std::string* why) const override {
    if (!fresh && why != nullptr) *why = "no pose of prey on /prey/odom";
    return fresh;
  }
  std::optional<Vec2> ObservedVelocity() const override { return v; }
  Vec2 z{3, 4};
  Vec2 v{0.1, -0.2};
  bool fresh = true;
  int commands = 0;
};

TEST(RealtimeAgentPlantTest, ObservedShadoweePublishesItsMeasuredStateAndIsNeverCommanded) {
  const core::Scenario s = testing::PaperScenario1();
  const core::LyapunovFunction L(s);
  ObservedPlant plant;
  RealtimeAgent prey(L, 0, &plant, 0.3, 1.0);
  // No peer is needed: the law is not evaluated for it.
  auto none = [](int) -> std::optional<PeerState> { return std::nullopt; };
  RealtimeAgent::Tick tick = prey.Step(none, 0.02, 0.02);
  EXPECT_FALSE(tick.holding) << tick.reason;
  EXPECT_EQ(tick.sample.position, Vec2(3, 4));
  EXPECT_EQ(tick.sample.velocity, Vec2(0.1, -0.2));
  EXPECT_EQ(tick.sample.input, Vec2(0.1, -0.2));
  plant.fresh = false;
  tick = prey.Step(none, 0.04, 0.02);
  EXPECT_TRUE(tick.holding);
  EXPECT_EQ(tick.reason, "no pose of prey on /prey/odom");
  EXPECT_EQ(tick.sample.velocity, Vec2(0, 0));  // not extrapolated while its pose is stale
  EXPECT_EQ(plant.commands, 0);
}

}  // namespace
}  // namespace mocam::runtime
