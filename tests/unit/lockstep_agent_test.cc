// The lock-step stage machine, run by one LockstepAgent per robot over an in-memory bus, must
// reproduce the central RK4 simulation (core::Simulate) step by step: the same method and step,
// computed by robots that each hold only their own state.

#include "common/runtime/lockstep_agent.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <vector>

#include "common/core/scenario_loader.h"
#include "common/core/simulator.h"
#include "common/core/speed_limits.h"
#include "common/runtime/step_assembler.h"
#include "tests/support/mixed_teams.h"
#include "tests/support/paper_scenarios.h"

namespace mocam::runtime {
namespace {

using core::Scenario;

/// Runs one agent per robot, delivering every published sample to every agent (in publication
/// order, like a reliable DDS topic per robot) until all have finished. Returns the committed
/// samples (stage 0) of every robot by step.
std::vector<std::vector<RobotSample>> RunOverBus(const Scenario& scenario) {
  const core::LyapunovFunction L(scenario);
  std::vector<std::unique_ptr<LockstepAgent>> agents;
  std::deque<RobotSample> bus;
  std::vector<std::vector<RobotSample>> committed(static_cast<std::size_t>(L.num_robots()));
  for (int i = 0; i < L.num_robots(); ++i) {
    agents.push_back(std::make_unique<LockstepAgent>(L, i));
    bus.push_back(agents.back()->Start());
  }
  while (!bus.empty()) {
    const RobotSample sample = bus.front();
    bus.pop_front();
    if (sample.stage == 0) committed[static_cast<std::size_t>(sample.robot)].push_back(sample);
    for (auto& agent : agents) {
      agent->Receive(sample);
      while (auto next = agent->TryAdvance()) bus.push_back(*next);
    }
  }
  for (auto& agent : agents)
    EXPECT_TRUE(agent->finished()) << "waiting for " << agent->waiting_for();
  return committed;
}

/// Largest difference between the lock-step committed states and the simulator's rows.
double MaxDeviation(const Scenario& scenario_in, double t_max) {
  Scenario scenario = scenario_in;
  scenario.integration.t_max_s = t_max;
  scenario.integration.stop_when_converged = false;
  scenario.integration.record_interval_s = scenario.integration.step_s;  // every step
  const core::SimulationResult reference = core::Simulate(scenario);
  const auto committed = RunOverBus(scenario);
  const core::StateLayout layout(scenario);
  double worst = 0.0;
  for (std::size_t n = 0; n < reference.rows.size(); ++n) {
    const core::StateVector& x = reference.rows[n].x;
    for (int i = 0; i < layout.num_robots(); ++i) {
      const auto& samples = committed[static_cast<std::size_t>(i)];
      EXPECT_EQ(samples.size(), reference.rows.size());
      if (n >= samples.size()) return 1e300;
      const RobotSample& s = samples[n];
      EXPECT_EQ(s.step, n);
      if (layout.is_shadower(i)) {
        const int j = i - layout.num_shadowees();
        worst = std::max(worst, std::abs(s.r - x[layout.r(j)]));
        worst = std::max(worst, std::abs(s.theta - x[layout.theta(j)]));
      } else {
        worst = std::max(worst, std::abs(s.position.x() - x[layout.p(i)]));
        worst = std::max(worst, std::abs(s.position.y() - x[layout.p(i) + 1]));
      }
      if (layout.is_unicycle(i))
        worst = std::max(worst, std::abs(s.heading - x[layout.heading(i)]));
    }
  }
  return worst;
}

// Tolerance: the issue asks for 1e-9 in every state variable; both sides run the same
// arithmetic, so we expect far less and check 1e-12.
constexpr double kTolerance = 1e-12;

TEST(LockstepAgentTest, PaperScenario1EqualsCentralRk4) {
  EXPECT_LE(MaxDeviation(testing::PaperScenario1(), 30.0), kTolerance);
}

TEST(LockstepAgentTest, PaperScenario2EqualsCentralRk4) {
  EXPECT_LE(MaxDeviation(testing::PaperScenario2(), 30.0), kTolerance);
}

/// Paper scenario 2 grown to two shadowees and three shadowers (η = 1): "prey" chased by
/// "hunter" and "other", "second" by "third".
Scenario TwoPreyThreeHunters() {
  Scenario s = testing::PaperScenario2();
  core::Shadowee second = s.shadowees[0];
  second.id = "second";
  second.initial_position = {-20.0, 10.0};
  second.target = {-5.0, 30.0};
  s.shadowees.push_back(second);
  core::Shadower other = s.shadowers[0];
  other.id = "other";
  other.focal_point = {5.0, 40.0};
  other.chases = 0;
  other.initial_r = 5.0;
  other.initial_theta = std::atan2(25.0 - 40.0, 0.0 - 5.0);
  s.shadowers.push_back(other);
  core::Shadower third = s.shadowers[0];
  third.id = "third";
  third.focal_point = {-30.0, 0.0};
  third.chases = 1;
  third.initial_r = 4.0;
  third.initial_theta = std::atan2(10.0, 10.0);
  s.shadowers.push_back(third);
  s.eta = 1.0;
  return s;
}

TEST(LockstepAgentTest, MultiRobotEqualsCentralRk4) {
  const Scenario s = TwoPreyThreeHunters();
  const double dev = MaxDeviation(s, 10.0);
  RecordProperty("max_deviation", std::to_string(dev));
  std::printf("multi-robot max deviation %.3g\n", dev);
  EXPECT_LE(dev, kTolerance);
}

TEST(LockstepAgentTest, ShorterLastStepMatches) {
  Scenario s = testing::PaperScenario1();
  s.integration.step_s = 0.03;  // 1.0 / 0.03 is not an integer: the last step is shorter
  EXPECT_LE(MaxDeviation(s, 1.0), kTolerance);
}

// Two hunters on one prey without robot avoidance (η = 0): a hunter's own share reads only the
// prey, but the prey's input, which the hunter evaluates for θ̇ of (1), reads both hunters, so
// each hunter also needs the other (LockstepPeers ⊋ RequiredRobots).
Scenario TwoHuntersOnePreyNoAvoidance() {
  Scenario s = testing::PaperScenario1();
  core::Shadower other = s.shadowers[0];
  other.id = "other";
  other.focal_point = {5.0, 40.0};
  other.initial_r = 5.0;
  other.initial_theta = std::atan2(25.0 - 40.0, 0.0 - 5.0);
  s.shadowers.push_back(other);
  s.eta = 0.0;
  return s;
}

TEST(LockstepAgentTest, ShadowerAlsoReadsWhatItsShadoweeNeeds) {
  const Scenario s = TwoHuntersOnePreyNoAvoidance();
  const core::LyapunovFunction L(s);
  // Robots: 0 prey, 1 hunter, 2 other.
  ASSERT_EQ(L.RequiredRobots(1), (std::vector<int>{0, 1}));
  ASSERT_EQ(L.RequiredRobots(0), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(LockstepPeers(L, 0), (std::vector<int>{1, 2}));
  EXPECT_EQ(LockstepPeers(L, 1), (std::vector<int>{0, 2}));
  EXPECT_EQ(LockstepPeers(L, 2), (std::vector<int>{0, 1}));
  EXPECT_EQ(LockstepAgent(L, 1).peers(), LockstepPeers(L, 1));
  // The paper's pair: nothing beyond the shadower's own share.
  const core::LyapunovFunction L1(testing::PaperScenario1());
  EXPECT_EQ(LockstepPeers(L1, 1), (std::vector<int>{0}));
  EXPECT_EQ(LockstepPeers(L1, 0), (std::vector<int>{1}));
}

TEST(LockstepAgentTest, TwoShadowersWithoutAvoidanceEqualCentralRk4) {
  EXPECT_LE(MaxDeviation(TwoHuntersOnePreyNoAvoidance(), 10.0), kTolerance);
}

// A stage needs only the peers' samples of that stage: both robots of the paper's pair compute
// stage 0 from each other's x_0, at the same time (a shadower does not wait for its shadowee's
// next sample), so each stage costs one message per robot, not a round trip.
TEST(LockstepAgentTest, EveryRobotAdvancesOnThePeersSamplesOfTheSameStage) {
  const Scenario s = testing::PaperScenario1();
  const core::LyapunovFunction L(s);
  LockstepAgent prey(L, 0);
  LockstepAgent hunter(L, 1);
  const RobotSample prey0 = prey.Start();
  const RobotSample hunter0 = hunter.Start();
  ASSERT_TRUE(hunter.Receive(prey0));
  const auto hunter1 = hunter.TryAdvance();
  ASSERT_TRUE(hunter1.has_value()) << "waiting for " << hunter.waiting_for();
  EXPECT_EQ(hunter1->stage, 1);
  ASSERT_TRUE(prey.Receive(hunter0));
  const auto prey1 = prey.TryAdvance();
  ASSERT_TRUE(prey1.has_value());
  EXPECT_EQ(prey1->stage, 1);
  EXPECT_FALSE(hunter.TryAdvance().has_value());  // stage 1 needs the prey's stage-1 sample
  EXPECT_EQ(hunter.waiting_for(), 0);
}

/// A team of three shadowers on two shadowees: unicycles and holonomic robots mixed, some with
/// limits, one unicycle with a given heading and none without.
Scenario MixedTeam() {
  Scenario s = TwoPreyThreeHunters();
  core::Shadowee& prey = s.shadowees[0];
  prey.kinematics = core::Kinematics::kUnicycle;
  prey.unicycle.look_ahead = 0.15;
  prey.safety_radius = 0.2;
  prey.max_speed = 0.8;
  s.shadowees[1].max_speed = 0.7;
  s.shadowers[0].max_speed = 0.9;  // holonomic: its true speed, tangential part included
  core::Shadower& other = s.shadowers[1];
  other.kinematics = core::Kinematics::kUnicycle;
  other.unicycle.look_ahead = 0.1;
  other.unicycle.max_turn_rate = 2.0;
  other.unicycle.heading = 1.0;
  other.safety_radius = 0.1;
  other.max_speed = 0.6;
  core::Shadower& third = s.shadowers[2];
  third.kinematics = core::Kinematics::kUnicycle;
  third.unicycle.look_ahead = 0.2;
  third.safety_radius = 0.2;
  return s;
}

/// Per robot, the largest gauge g(ż) of its true velocity over the simulator's rows (≤ 1: within
/// its limits; 1: a limit binds). Rows every step.
std::vector<double> LargestGauges(const Scenario& scenario_in, double t_max) {
  Scenario scenario = scenario_in;
  scenario.integration.t_max_s = t_max;
  scenario.integration.stop_when_converged = false;
  scenario.integration.record_interval_s = scenario.integration.step_s;
  const core::SimulationResult reference = core::Simulate(scenario);
  const core::StateLayout layout(scenario);
  std::vector<double> largest(static_cast<std::size_t>(layout.num_robots()), 0.0);
  for (const core::TraceRow& row : reference.rows) {
    for (int i = 0; i < layout.num_robots(); ++i) {
      const double psi = layout.is_unicycle(i) ? row.x[layout.heading(i)] : 0.0;
      const double g = core::LimitsOf(scenario, i, psi).Gauge(row.velocity[core::Idx(i)]);
      largest[core::Idx(i)] = std::max(largest[core::Idx(i)], g);
    }
  }
  return largest;
}

TEST(LockstepAgentTest, UnicyclesWithBindingLimitsEqualCentralRk4ToTheBit) {
  const Scenario s = testing::UnicyclePaperScenario2();
  const std::vector<double> gauges = LargestGauges(s, 20.0);
  for (std::size_t i = 0; i < gauges.size(); ++i) {
    std::printf("robot %zu: largest gauge %.17g\n", i, gauges[i]);
    EXPECT_LE(gauges[i], 1.0 + 1e-12) << "robot " << i << " exceeds its limits";
  }
  // Both robots reach a limit: the scales are at work.
  EXPECT_GE(gauges[0], 1.0 - 1e-9);
  EXPECT_GE(gauges[1], 1.0 - 1e-9);
  EXPECT_EQ(MaxDeviation(s, 20.0), 0.0);
}

TEST(LockstepAgentTest, MixedTeamWithLimitsEqualsCentralRk4ToTheBit) {
  const Scenario s = MixedTeam();
  const std::vector<double> gauges = LargestGauges(s, 10.0);
  int binding = 0;
  for (std::size_t i = 0; i < gauges.size(); ++i) {
    std::printf("robot %zu: largest gauge %.17g\n", i, gauges[i]);
    EXPECT_LE(gauges[i], 1.0 + 1e-12) << "robot " << i << " exceeds its limits";
    binding += gauges[i] >= 1.0 - 1e-9 ? 1 : 0;
  }
  EXPECT_GE(binding, 2);
  EXPECT_EQ(MaxDeviation(s, 10.0), 0.0);
}

// The deploy scenarios with differential drives and speed limits, over their first seconds, where
// the limits bind (their descriptions say so; checked here too).
TEST(LockstepAgentTest, DeployScenariosWithUnicyclesEqualCentralRk4ToTheBit) {
  for (const char* name : {"paper-scenario-2-unicycle-hunter", "mixed-team-speed-limits"}) {
    SCOPED_TRACE(name);
    const Scenario s = core::LoadScenarioFile(std::string(MOCAM_SOURCE_DIR) + "/deploy/scenarios/" +
                                              name + ".yaml");
    const std::vector<double> gauges = LargestGauges(s, 5.0);
    double largest = 0.0;
    for (double g : gauges) largest = std::max(largest, g);
    EXPECT_GE(largest, 1.0 - 1e-9);
    EXPECT_LE(largest, 1.0 + 1e-12);
    EXPECT_EQ(MaxDeviation(s, 5.0), 0.0);
  }
}

TEST(LockstepAgentTest, UnicycleSamplesCarryTheHeadingOfTheirStagePoint) {
  Scenario s = testing::UnicyclePaperScenario2();
  // Not the default heading, which faces the first input and so starts with ψ̇ = 0.
  s.shadowees[0].unicycle.heading = 0.3;
  const core::LyapunovFunction L(s);
  const core::StateVector x0 = core::InitialState(s);
  const core::StateLayout layout(s);
  LockstepAgent prey(L, 0);
  LockstepAgent hunter(L, 1);
  const RobotSample prey0 = prey.Start();
  const RobotSample hunter0 = hunter.Start();
  EXPECT_EQ(prey0.heading, x0[layout.heading(0)]);
  EXPECT_EQ(hunter0.heading, x0[layout.heading(1)]);
  ASSERT_TRUE(prey.Receive(hunter0));
  const auto prey1 = prey.TryAdvance();
  ASSERT_TRUE(prey1.has_value());
  // X^{0,1} = x_0 + h/2 k0, with k0 = ψ̇ at x_0 of the central field.
  core::ClosedLoopSystem system(L);
  core::StateVector dxdt;
  system(x0, dxdt, 0.0);
  EXPECT_EQ(prey1->heading, x0[layout.heading(0)] + (0.5 * 0.01) * dxdt[layout.heading(0)]);
  EXPECT_NE(prey1->heading, prey0.heading);
}

TEST(LockstepAgentTest, WaitsForMissingPeer) {
  const Scenario s = testing::PaperScenario1();
  const core::LyapunovFunction L(s);
  LockstepAgent prey(L, 0);
  prey.Start();
  EXPECT_FALSE(prey.TryAdvance().has_value());
  EXPECT_EQ(prey.waiting_for(), 1);
}

}  // namespace
}  // namespace mocam::runtime

namespace mocam::runtime {
namespace {

TEST(StepAssemblerTest, HandsOutWholeStepsInOrder) {
  const core::Scenario s = testing::PaperScenario1();
  StepAssembler steps(s);
  RobotSample prey;
  prey.robot = 0;
  prey.position = {25.0, 0.0};
  RobotSample hunter;
  hunter.robot = 1;
  hunter.r = 10.0;
  steps.Add(prey);
  EXPECT_FALSE(steps.Next().has_value());
  EXPECT_EQ(steps.MissingRobots(), std::vector<int>{1});
  RobotSample stage1 = hunter;
  stage1.stage = 1;
  steps.Add(stage1);  // not a committed state: ignored
  EXPECT_FALSE(steps.Next().has_value());
  RobotSample later = prey;
  later.step = 1;
  steps.Add(later);  // a step ahead is kept for later
  steps.Add(hunter);
  const auto step0 = steps.Next();
  ASSERT_TRUE(step0.has_value());
  EXPECT_EQ(step0->n, 0u);
  EXPECT_EQ(step0->x, (core::StateVector{25.0, 0.0, 10.0, 0.0}));
  EXPECT_FALSE(steps.Next().has_value());
  EXPECT_EQ(steps.pending_step(), 1u);

  // Step 1 lacks the hunter, step 2 is whole: a watcher may skip to step 2.
  RobotSample prey2 = prey;
  prey2.step = 2;
  RobotSample hunter2 = hunter;
  hunter2.step = 2;
  steps.Add(prey2);
  steps.Add(hunter2);
  EXPECT_FALSE(steps.Next().has_value());
  std::uint64_t skipped = 0;
  const auto step2 = steps.NextSkippingGaps(&skipped);
  ASSERT_TRUE(step2.has_value());
  EXPECT_EQ(step2->n, 2u);
  EXPECT_EQ(skipped, 1u);
  EXPECT_EQ(steps.pending_step(), 3u);
}

TEST(StepAssemblerTest, PutsUnicycleHeadingsIntoTheState) {
  core::Scenario s = testing::PaperScenario1();
  s.shadowers[0].kinematics = core::Kinematics::kUnicycle;
  StepAssembler steps(s);
  RobotSample prey;
  prey.robot = 0;
  prey.position = {25.0, 0.0};
  prey.heading = 9.0;  // a holonomic robot's heading has no place in x
  RobotSample hunter;
  hunter.robot = 1;
  hunter.r = 10.0;
  hunter.heading = -0.75;
  steps.Add(prey);
  steps.Add(hunter);
  const auto step0 = steps.Next();
  ASSERT_TRUE(step0.has_value());
  EXPECT_EQ(step0->x, (core::StateVector{25.0, 0.0, 10.0, 0.0, -0.75}));
}

}  // namespace
}  // namespace mocam::runtime

namespace mocam::runtime {
namespace {

// A robot's process dies mid-run and a new one resumes from a committed state it published
// earlier (as the coordinator serves it: possibly several steps behind the latest), replaying
// the peers' samples it gets from their histories. Its later samples, and every peer's, must be
// exactly those of the uninterrupted run: lock-step determinism makes the replay invisible.
void ExpectRestartIsInvisible(const Scenario& scenario_in, int victim, std::size_t kill_after,
                              std::uint64_t steps_back) {
  Scenario scenario = scenario_in;
  scenario.integration.t_max_s = 5.0;
  const core::LyapunovFunction L(scenario);
  const int robots = L.num_robots();
  std::vector<std::unique_ptr<LockstepAgent>> agents;
  std::vector<RobotSample> log;  // every sample published, in order (the peers' histories)
  std::deque<RobotSample> bus;
  for (int i = 0; i < robots; ++i) {
    agents.push_back(std::make_unique<LockstepAgent>(L, i));
    bus.push_back(agents.back()->Start());
  }
  const auto deliver = [&](const RobotSample& sample) {
    for (int i = 0; i < robots; ++i) {
      auto& agent = agents[static_cast<std::size_t>(i)];
      if (agent == nullptr || i == sample.robot) continue;
      agent->Receive(sample);
      while (auto next = agent->TryAdvance()) bus.push_back(*next);
    }
  };
  std::size_t delivered = 0;
  bool restarted = false;
  while (!bus.empty()) {
    const RobotSample sample = bus.front();
    bus.pop_front();
    if (agents[static_cast<std::size_t>(sample.robot)] == nullptr) continue;  // died unsent
    log.push_back(sample);
    deliver(sample);
    if (!restarted && ++delivered == kill_after) {
      agents[static_cast<std::size_t>(victim)].reset();  // SIGKILL
      // The resume point: the victim's committed state `steps_back` steps before its latest.
      std::vector<RobotSample> committed;
      for (const RobotSample& s : log) {
        if (s.robot == victim && s.stage == 0) committed.push_back(s);
      }
      ASSERT_FALSE(committed.empty());
      const RobotSample resume =
          committed[committed.size() - 1 - std::min<std::size_t>(steps_back, committed.size() - 1)];
      auto fresh = std::make_unique<LockstepAgent>(L, victim);
      bus.push_back(fresh->Resume(resume));
      for (const RobotSample& s : log) {  // transient local: the peers' histories
        if (s.robot != victim) fresh->Receive(s);
      }
      while (auto next = fresh->TryAdvance()) bus.push_back(*next);
      agents[static_cast<std::size_t>(victim)] = std::move(fresh);
      restarted = true;
    }
  }
  ASSERT_TRUE(restarted);
  for (auto& agent : agents) EXPECT_TRUE(agent->finished());
  // The committed states of every robot, last value per step, against the central run.
  scenario.integration.stop_when_converged = false;
  scenario.integration.record_interval_s = scenario.integration.step_s;
  const core::SimulationResult reference = core::Simulate(scenario);
  const core::StateLayout layout(scenario);
  std::size_t compared = 0;
  for (const RobotSample& s : log) {
    if (s.stage != 0) continue;
    ASSERT_LT(s.step, reference.rows.size());
    const core::StateVector& x = reference.rows[s.step].x;
    if (layout.is_shadower(s.robot)) {
      const int j = s.robot - layout.num_shadowees();
      EXPECT_EQ(s.r, x[layout.r(j)]) << "robot " << s.robot << " step " << s.step;
      EXPECT_EQ(s.theta, x[layout.theta(j)]) << "robot " << s.robot << " step " << s.step;
    } else {
      EXPECT_EQ(s.position.x(), x[layout.p(s.robot)]) << "robot " << s.robot << " step " << s.step;
      EXPECT_EQ(s.position.y(), x[layout.p(s.robot) + 1]) << "robot " << s.robot;
    }
    if (layout.is_unicycle(s.robot)) {
      EXPECT_EQ(s.heading, x[layout.heading(s.robot)]) << "robot " << s.robot << " step " << s.step;
    }
    ++compared;
  }
  EXPECT_GT(compared, reference.rows.size() * static_cast<std::size_t>(robots));
}

TEST(LockstepAgentRestart, ShadowerResumesFromItsLatestCommittedState) {
  ExpectRestartIsInvisible(testing::PaperScenario2(), /*victim=*/1, 700, 0);
}

TEST(LockstepAgentRestart, ShadowerResumesFromAnOlderCommittedState) {
  ExpectRestartIsInvisible(testing::PaperScenario2(), /*victim=*/1, 901, 40);
}

TEST(LockstepAgentRestart, ShadoweeResumesFromAnOlderCommittedState) {
  ExpectRestartIsInvisible(testing::PaperScenario2(), /*victim=*/0, 1203, 17);
}

// A unicycle resumes with the heading of its resume point.
TEST(LockstepAgentRestart, UnicycleShadowerResumesWithItsHeading) {
  ExpectRestartIsInvisible(testing::UnicyclePaperScenario2(), /*victim=*/1, 901, 40);
}

}  // namespace
}  // namespace mocam::runtime
