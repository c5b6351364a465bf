// The real-time agent step, run for every robot in a deterministic loop with perfect,
// one-period-old information: it must converge like the continuous law, keep shadowers on
// their camouflage constraint lines, and hold still on missing or stale peers.

#include "common/runtime/realtime_agent.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "common/core/measures.h"
#include "common/core/speed_limits.h"
#include "tests/support/mixed_teams.h"
#include "tests/support/paper_scenarios.h"

namespace mocam::runtime {
namespace {

struct Team {
  explicit Team(const core::Scenario& scenario) : L(scenario) {
    const core::StateVector x0 = core::InitialState(scenario);
    std::vector<Vec2> z;
    core::RobotPositions(scenario, x0, &z);
    const core::StateLayout layout(scenario);
    for (int i = 0; i < L.num_robots(); ++i) {
      const Vec2& z0 = z[static_cast<std::size_t>(i)];
      if (layout.is_unicycle(i)) {
        plants.push_back(std::make_unique<SimulatedUnicycle>(
            z0, x0[layout.heading(i)], core::BodyOf(scenario, i).unicycle->look_ahead));
      } else {
        plants.push_back(std::make_unique<SimulatedPlant>(z0));
      }
      agents.push_back(std::make_unique<RealtimeAgent>(L, i, plants.back().get(), 0.3, 1.0));
      published.push_back(agents.back()->Current(0.0));
    }
  }
  /// Every agent steps on the samples published at the end of the previous period.
  void Period(double t, double dt) {
    std::vector<RobotSample> next;
    for (auto& agent : agents) {
      const RealtimeAgent::Tick tick = agent->Step(
          [&](int peer) -> std::optional<PeerState> {
            return PeerState{published[static_cast<std::size_t>(peer)], dt};
          },
          t, dt);
      holding = holding || tick.holding;
      next.push_back(tick.sample);
    }
    published = next;
  }
  /// The largest gauge of the command of each robot's last period at its heading then.
  std::vector<double> CommandGauges() const {
    std::vector<double> g;
    for (const RobotSample& s : published) {
      g.push_back(core::LimitsOf(L.scenario(), s.robot, s.heading).Gauge(s.velocity));
    }
    return g;
  }
  std::vector<Vec2> Positions() const {
    std::vector<Vec2> z;
    for (const auto& p : plants) z.push_back(p->Position());
    return z;
  }
  core::LyapunovFunction L;
  std::vector<std::unique_ptr<Plant>> plants;
  bool holding = false;  ///< some agent held in some period
  std::vector<std::unique_ptr<RealtimeAgent>> agents;
  std::vector<RobotSample> published;
};

TEST(RealtimeAgentTest, PaperScenario2ConvergesOnTheCcl) {
  const core::Scenario s = testing::PaperScenario2();
  Team team(s);
  core::RunMonitor monitor(team.L, /*L_tolerance=*/1e-3);
  const double dt = 0.02;  // 50 Hz at time scale 1
  for (int n = 1; n <= 10000 && !monitor.summary().converged; ++n) {
    team.Period(n * dt, dt);
    monitor.Add(n * dt, team.Positions(), team.L.Value(team.Positions()));
  }
  const core::RunSummary& m = monitor.summary();
  std::printf("t_end %.2f s, max L rise %.3g, max CCL deviation %.3g m\n", m.t_end,
              m.max_L_increase, m.max_ccl_deviation);
  EXPECT_TRUE(m.converged);
  EXPECT_GT(*m.min_obstacle_clearance, 0.0);
  // One period of delay: L may rise by a little relative to its size; we see ≤ 1e-3 relative.
  EXPECT_TRUE(m.L_monotone) << "max rise " << m.max_L_increase;
  // The bearing form keeps the shadower within the shadowee's motion over one period of the line.
  EXPECT_LT(m.max_ccl_deviation, 0.05) << m.max_ccl_deviation;
}

TEST(RealtimeAgentTest, UnicyclesConvergeWithEveryCommandWithinTheirLimits) {
  const core::Scenario s = testing::UnicyclePaperScenario2();
  Team team(s);
  core::RunMonitor monitor(team.L, /*L_tolerance=*/1e-3);
  const double dt = 0.02;
  std::vector<double> largest(2, 0.0);
  double largest_v[2] = {0, 0};
  double largest_omega[2] = {0, 0};
  int n = 1;
  for (; n <= 20000 && !monitor.summary().converged; ++n) {
    team.Period(n * dt, dt);
    monitor.Add(n * dt, team.Positions(), team.L.Value(team.Positions()));
    const std::vector<double> g = team.CommandGauges();
    for (std::size_t i = 0; i < 2; ++i) {
      largest[i] = std::max(largest[i], g[i]);
      // What each wheel controller was told, held over the period.
      const auto& c = static_cast<const SimulatedUnicycle&>(*team.plants[i]).last_command();
      largest_v[i] = std::max(largest_v[i], std::abs(c.v));
      largest_omega[i] = std::max(largest_omega[i], std::abs(c.omega));
    }
  }
  const core::RunSummary& m = monitor.summary();
  std::printf("t_end %.2f s, max L rise %.3g, max CCL deviation %.3g m\n", m.t_end,
              m.max_L_increase, m.max_ccl_deviation);
  for (std::size_t i = 0; i < 2; ++i) {
    std::printf("robot %zu: largest gauge %.17g, |v| %.6g, |omega| %.6g\n", i, largest[i],
                largest_v[i], largest_omega[i]);
  }
  EXPECT_TRUE(m.converged);
  EXPECT_FALSE(team.holding);
  EXPECT_LE(largest_v[0], 0.6 * (1 + 1e-12));
  EXPECT_LE(largest_v[1], 0.5 * (1 + 1e-12));
  EXPECT_LE(largest_omega[0], 1.5 * (1 + 1e-12));
  EXPECT_LE(largest_omega[1], 1.5 * (1 + 1e-12));
  for (double g : largest) EXPECT_LE(g, 1.0 + 1e-12);
  // The limits bind: the hunter's, and through its share the prey's.
  EXPECT_GE(largest[1], 1.0 - 1e-9);
  EXPECT_GT(*m.min_obstacle_clearance, 0.0);
  EXPECT_LT(m.max_ccl_deviation, 0.05) << m.max_ccl_deviation;
}

// With a shadowee's state that asks more of its shadower than its limits allow (a stale sample of
// a shadowee that moved fast), the shadower's bearing-form command is scaled down to its limits,
// not sent as it is.
TEST(RealtimeAgentTest, BearingFormCommandIsScaledDownToTheShadowersLimits) {
  core::Scenario s = testing::PaperScenario1();
  s.shadowers[0].max_speed = 0.5;
  const core::LyapunovFunction L(s);
  SimulatedPlant plant({10.0, 0.0});
  RealtimeAgent hunter(L, 1, &plant, 0.3, 1.0);
  RobotSample prey;
  prey.robot = 0;
  prey.position = s.shadowees[0].initial_position;
  prey.velocity = {0.0, 20.0};  // sweeps the bearing round fast: r θ̇ = 8 m/s at r = 10
  const RealtimeAgent::Tick tick = hunter.Step(
      [&](int) -> std::optional<PeerState> {
        return PeerState{prey, 0.01};
      },
      0.02, 0.02);
  ASSERT_FALSE(tick.holding) << tick.reason;
  EXPECT_NEAR(tick.sample.velocity.norm(), 0.5, 1e-12);
  EXPECT_GT(tick.sample.velocity.y(), 0.0);  // still towards its line
  EXPECT_LE((plant.Position() - Vec2(10.0, 0.0)).norm(), 0.5 * 0.02 * (1 + 1e-12));

  // A unicycle's limits are its rectangle at its heading.
  s.shadowers[0].kinematics = core::Kinematics::kUnicycle;
  s.shadowers[0].unicycle.look_ahead = 0.1;
  s.shadowers[0].unicycle.max_turn_rate = 2.0;  // |u · e⊥| ≤ 0.2 m/s
  const core::LyapunovFunction L2(s);
  SimulatedUnicycle body({10.0, 0.0}, 0.0, 0.1);
  RealtimeAgent unicycle(L2, 1, &body, 0.3, 1.0);
  const RealtimeAgent::Tick turn = unicycle.Step(
      [&](int) -> std::optional<PeerState> {
        return PeerState{prey, 0.01};
      },
      0.02, 0.02);
  ASSERT_FALSE(turn.holding) << turn.reason;
  EXPECT_EQ(turn.sample.heading, 0.0);
  EXPECT_NEAR(core::LimitsOf(s, 1, 0.0).Gauge(turn.sample.velocity), 1.0, 1e-12);
  EXPECT_LE(std::abs(body.last_command().v), 0.5 * (1 + 1e-12));
  EXPECT_NEAR(std::abs(body.last_command().omega), 2.0, 1e-12);
}

// Paper scenario 1's shadowee at 50 Hz with a 300 ms stale timeout, and a state of its shadower.
class RealtimePreyTest : public ::testing::Test {
 protected:
  RealtimePreyTest() {
    hunter.robot = 1;
    hunter.r = 10.0;
    hunter.theta = 0.0;
    hunter.position = {10.0, 0.0};
  }
  const core::Scenario s = testing::PaperScenario1();
  const core::LyapunovFunction L{s};
  SimulatedPlant plant{s.shadowees[0].initial_position};
  RealtimeAgent prey{L, 0, &plant, 0.3, 1.0};
  RobotSample hunter;
};

TEST_F(RealtimePreyTest, HoldsOnStaleOrMissingPeerAndResumes) {
  auto none = [](int) -> std::optional<PeerState> { return std::nullopt; };
  RealtimeAgent::Tick tick = prey.Step(none, 0.02, 0.02);
  EXPECT_TRUE(tick.holding);
  EXPECT_EQ(tick.reason, "no state from shadower");
  EXPECT_EQ(plant.Position(), s.shadowees[0].initial_position);

  auto stale = [&](int) -> std::optional<PeerState> { return PeerState{hunter, 0.5}; };
  tick = prey.Step(stale, 0.04, 0.02);
  EXPECT_TRUE(tick.holding);
  EXPECT_EQ(tick.reason, "state from shadower is 500 ms old (timeout 300 ms)");
  EXPECT_EQ(tick.sample.input, Vec2(0, 0));

  auto fresh = [&](int) -> std::optional<PeerState> { return PeerState{hunter, 0.01}; };
  tick = prey.Step(fresh, 0.06, 0.02);
  EXPECT_FALSE(tick.holding);
  EXPECT_NE(plant.Position(), s.shadowees[0].initial_position);
}

// A young state whose source was lost is absent input (core::IsAbsentInput); a state that is
// both old and lost is worded by its age.
TEST_F(RealtimePreyTest, AYoungStateOfALostSourceHolds) {
  auto lost = [&](int) -> std::optional<PeerState> { return PeerState{hunter, 0.01, true}; };
  RealtimeAgent::Tick tick = prey.Step(lost, 0.02, 0.02);
  EXPECT_TRUE(tick.holding);
  EXPECT_EQ(tick.reason, "no state from shadower");
  EXPECT_EQ(plant.Position(), s.shadowees[0].initial_position);

  auto old_and_lost = [&](int) -> std::optional<PeerState> { return PeerState{hunter, 0.5, true}; };
  tick = prey.Step(old_and_lost, 0.04, 0.02);
  EXPECT_EQ(tick.reason, "state from shadower is 500 ms old (timeout 300 ms)");

  auto back = [&](int) -> std::optional<PeerState> { return PeerState{hunter, 0.01, false}; };
  tick = prey.Step(back, 0.06, 0.02);
  EXPECT_FALSE(tick.holding);
  EXPECT_NE(plant.Position(), s.shadowees[0].initial_position);
}

}  // namespace
}  // namespace mocam::runtime
