// Lock-step flow control towards the recorder: an agent never runs more than the window ahead
// of the steps the recorder reports, keeps exactly the samples the recorder may still need, and
// stops holding back once the recorder leaves.

#include "common/runtime/recorder_window.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <memory>

#include "common/runtime/lockstep_agent.h"
#include "tests/support/paper_scenarios.h"

namespace mocam::runtime {
namespace {

RobotSample Sample(std::uint64_t step, int stage) {
  RobotSample s;
  s.robot = 0;
  s.step = step;
  s.stage = stage;
  return s;
}

TEST(RecorderWindow, DisabledAllowsEveryStepAndKeepsNothing) {
  RecorderWindow w(/*enabled=*/false, 4);
  EXPECT_FALSE(w.active());
  EXPECT_TRUE(w.Allows(1000000));
  w.Keep(Sample(0, 0));
  EXPECT_EQ(w.kept(), 0u);
}

TEST(RecorderWindow, BeforeAnyReportAllowsTheFirstWindow) {
  RecorderWindow w(true, 4);
  EXPECT_TRUE(w.Allows(0));
  EXPECT_TRUE(w.Allows(4));
  EXPECT_FALSE(w.Allows(5));
  EXPECT_EQ(w.first_missing(), 0u);
}

TEST(RecorderWindow, ReportsMoveTheWindowAndIgnoreStaleOnes) {
  RecorderWindow w(true, 4);
  w.OnRecorded(10);
  EXPECT_EQ(w.first_missing(), 11u);
  EXPECT_TRUE(w.Allows(15));
  EXPECT_FALSE(w.Allows(16));
  w.OnRecorded(3);  // late, out of order
  EXPECT_EQ(w.first_missing(), 11u);
  w.OnRecorded(0);
  EXPECT_EQ(w.first_missing(), 11u);
}

TEST(RecorderWindow, KeepsOnlyWhatTheRecorderLacksAndReturnsTheFirstMissingStep) {
  RecorderWindow w(true, 8);
  for (std::uint64_t n = 0; n < 3; ++n) {
    for (int s = 0; s < 4; ++s) w.Keep(Sample(n, s));
  }
  EXPECT_EQ(w.kept(), 12u);
  w.Keep(Sample(0, 0));  // a republication of step 0
  w.OnRecorded(0);
  EXPECT_EQ(w.kept(), 9u);  // steps 1 and 2, and the republished step-0 sample went
  const std::vector<RobotSample> missing = w.FirstMissingStep();
  ASSERT_EQ(missing.size(), 4u);
  for (int s = 0; s < 4; ++s) {
    EXPECT_EQ(missing[static_cast<std::size_t>(s)].step, 1u);
    EXPECT_EQ(missing[static_cast<std::size_t>(s)].stage, s);
  }
  w.Keep(Sample(0, 3));  // older than what was recorded: not kept
  EXPECT_EQ(w.kept(), 9u);
}

TEST(RecorderWindow, RecorderGoneReleasesEverything) {
  RecorderWindow w(true, 2);
  w.Keep(Sample(0, 0));
  EXPECT_FALSE(w.Allows(3));
  w.OnRecorderGone();
  EXPECT_FALSE(w.active());
  EXPECT_TRUE(w.Allows(1000));
  EXPECT_EQ(w.kept(), 0u);
  EXPECT_TRUE(w.FirstMissingStep().empty());
}

// Agents over an in-memory bus, each gated by its window, with a recorder that records a step
// only every few deliveries (a slow recorder): no agent ever publishes a step beyond the
// window, every agent keeps at most (window + 1) × 4 samples, and the run still finishes.
TEST(RecorderWindow, SlowRecorderBoundsTheLeadOfEveryAgent) {
  core::Scenario scenario = mocam::testing::PaperScenario2();
  scenario.integration.t_max_s = 10.0;  // 1000 steps of h = 0.01
  const core::LyapunovFunction L(scenario);
  constexpr std::uint64_t kWindow = 5;
  const int robots = L.num_robots();
  std::vector<std::unique_ptr<LockstepAgent>> agents;
  std::vector<RecorderWindow> windows(static_cast<std::size_t>(robots),
                                      RecorderWindow(true, kWindow));
  std::deque<RobotSample> bus;
  for (int i = 0; i < robots; ++i) {
    agents.push_back(std::make_unique<LockstepAgent>(L, i));
    bus.push_back(agents.back()->Start());
    windows[static_cast<std::size_t>(i)].Keep(bus.back());
  }
  std::vector<std::uint64_t> committed(static_cast<std::size_t>(robots), 0);  // stage-0 count
  std::uint64_t recorded_through = 0;
  bool any_recorded = false;
  std::uint64_t deliveries = 0;
  std::uint64_t max_lead = 0;
  std::size_t max_kept = 0;
  const auto record = [&] {  // the slow recorder: one step per 23 deliveries, when complete
    const std::uint64_t next = any_recorded ? recorded_through + 1 : 0;
    if (*std::min_element(committed.begin(), committed.end()) <= next) return;
    recorded_through = next;
    any_recorded = true;
    for (auto& w : windows) w.OnRecorded(recorded_through);
  };
  const auto advance = [&](int i) {
    auto& agent = *agents[static_cast<std::size_t>(i)];
    auto& window = windows[static_cast<std::size_t>(i)];
    while (window.Allows(agent.step() + 1)) {
      auto next = agent.TryAdvance();
      if (!next) break;
      const std::uint64_t first_missing = any_recorded ? recorded_through + 1 : 0;
      max_lead = std::max(max_lead, next->step - first_missing);
      window.Keep(*next);
      max_kept = std::max(max_kept, window.kept());
      bus.push_back(*next);
    }
  };
  while (true) {
    if (bus.empty()) {  // everyone waits for the recorder (or all finished)
      const std::uint64_t before = recorded_through;
      const bool had = any_recorded;
      record();
      for (int i = 0; i < robots; ++i) advance(i);
      if (bus.empty() && before == recorded_through && had == any_recorded) break;
      continue;
    }
    const RobotSample sample = bus.front();
    bus.pop_front();
    if (sample.stage == 0) ++committed[static_cast<std::size_t>(sample.robot)];
    if (++deliveries % 23 == 0) record();
    for (int i = 0; i < robots; ++i) {
      agents[static_cast<std::size_t>(i)]->Receive(sample);
      advance(i);
    }
  }
  for (const auto& agent : agents) {
    EXPECT_TRUE(agent->finished());
    EXPECT_GE(agent->step(), 1000u);
  }
  EXPECT_GE(recorded_through, 999u);
  EXPECT_LE(max_lead, kWindow);
  EXPECT_GE(max_lead, kWindow - 1);  // the recorder really did hold the agents back
  EXPECT_LE(max_kept, static_cast<std::size_t>((kWindow + 1) * 4 + 1));
}

}  // namespace
}  // namespace mocam::runtime
