// Stalls (docs/MATH.md I): RunMonitor's rule on hand-made sequences, every scenario of the
// stall catalogue (tests/scenarios/stalls) ends stalled with the robots its header names, and
// no scenario that converges is ever called stalled.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/core/measures.h"
#include "common/core/robot_ids.h"
#include "common/core/scenario_loader.h"
#include "common/core/simulator.h"
#include "tests/support/paper_scenarios.h"

namespace mocam::core {
namespace {

namespace fs = std::filesystem;

// Paper scenario 1 (target (20, 25), radius 0.5; capture radius 0.5) with the stall rule of
// 10 s below 0.01 m/s and |L̇| ≤ 1e-3 max(1, L).
Scenario StallRule() {
  Scenario s = testing::PaperScenario1();
  s.integration.stall_time_s = 10.0;
  s.integration.stall_speed = 0.01;
  s.integration.stall_L_rate = 1e-3;
  return s;
}

TEST(StallRule, StandingStillNotConvergedForStallTimeIsAStall) {
  const Scenario s = StallRule();
  const LyapunovFunction L(s);
  RunMonitor monitor(L);
  const std::vector<Vec2> stuck{{5, 5}, {1, 1}};
  for (int n = 0; n <= 9; ++n) {
    EXPECT_FALSE(monitor.Add(n, stuck, 50.0).stalled) << "t = " << n;
  }
  const InstantMeasures& m = monitor.Add(10.0, stuck, 50.0);  // still since t = 0: 10 s
  EXPECT_TRUE(m.stalled);
  const RunSummary& sum = monitor.summary();
  ASSERT_TRUE(sum.stall.has_value());
  EXPECT_EQ(sum.stall->t_from, 0.0);
  EXPECT_EQ(sum.stall->t, 10.0);
  EXPECT_EQ(sum.stall->L, 50.0);
  EXPECT_EQ(sum.stall->robots, (std::vector<int>{0, 1}));  // neither arrived nor captured
  EXPECT_EQ(sum.stall->positions, stuck);
  EXPECT_EQ(DescribeStall(s, *sum.stall),
            "stalled at t = 10 s (since t = 0 s), L = 50; not done: shadowee at (5, 5), "
            "shadower at (1, 1)");
  EXPECT_TRUE(monitor.Add(11.0, stuck, 50.0).stalled);  // the first stall is kept
  EXPECT_EQ(monitor.summary().stall->t, 10.0);
}

TEST(StallRule, AnyMotionOrChangeOfLRestartsTheClock) {
  const Scenario s = StallRule();
  const LyapunovFunction L(s);
  {
    RunMonitor monitor(L);
    for (int n = 0; n <= 5; ++n) monitor.Add(n, {{5, 5}, {1, 1}}, 50.0);
    // The shadower moves 0.02 m in 1 s (above 0.01 m/s): still again from t = 6 on.
    monitor.Add(6.0, {{5, 5}, {1, 1.02}}, 50.0);
    for (int n = 7; n <= 15; ++n) EXPECT_FALSE(monitor.Add(n, {{5, 5}, {1, 1.02}}, 50.0).stalled);
    EXPECT_TRUE(monitor.Add(16.0, {{5, 5}, {1, 1.02}}, 50.0).stalled);
    EXPECT_EQ(monitor.summary().stall->t_from, 6.0);
  }
  {
    RunMonitor monitor(L);
    // Motion below the speed threshold (0.009 m/s) but L falling 0.06/s > 1e-3 · 50.
    double L_value = 50.0;
    for (int n = 0; n <= 20; ++n, L_value -= 0.06) {
      const Vec2 p(5.0 + 0.009 * n, 5.0);
      EXPECT_FALSE(monitor.Add(n, {p, {1, 1}}, L_value).stalled) << "t = " << n;
    }
    EXPECT_FALSE(monitor.summary().stall.has_value());
  }
}

TEST(StallRule, AConvergedRunAtRestIsNoStall) {
  Scenario s = StallRule();
  s.integration.stop_when_converged = false;
  const LyapunovFunction L(s);
  RunMonitor monitor(L);
  const std::vector<Vec2> done{{20, 25}, {20, 25.2}};  // arrived and captured
  for (int n = 0; n <= 30; ++n) EXPECT_FALSE(monitor.Add(n, done, 1e-3).stalled);
  EXPECT_FALSE(monitor.summary().stall.has_value());
}

TEST(StallRule, OnlyTheRobotsNotDoneAreNamed) {
  const Scenario s = StallRule();
  const LyapunovFunction L(s);
  RunMonitor monitor(L);
  const std::vector<Vec2> arrived_not_captured{{20, 25}, {10, 12}};
  for (int n = 0; n <= 10; ++n) monitor.Add(n, arrived_not_captured, 30.0);
  ASSERT_TRUE(monitor.summary().stall.has_value());
  EXPECT_EQ(monitor.summary().stall->robots, std::vector<int>{1});
}

/// The ids after "# expect stalled:" on a file's first line.
std::vector<std::string> ExpectedStalled(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  const std::string key = "# expect stalled:";
  if (line.rfind(key, 0) != 0) return {};
  std::vector<std::string> ids;
  std::istringstream list(line.substr(key.size()));
  std::string id;
  while (std::getline(list, id, ',')) {
    id.erase(0, id.find_first_not_of(' '));
    id.erase(id.find_last_not_of(' ') + 1);
    ids.push_back(id);
  }
  return ids;
}

SimulationResult SimulateUnrecorded(const Scenario& s) {
  SimulationHooks hooks;
  hooks.record = false;
  return Simulate(s, hooks);
}

std::vector<fs::path> YamlFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    // Scenario files only: a fleet file (docs/ROBOTS.md) may sit next to its scenario.
    const bool fleet = name.size() > 11 && name.compare(name.size() - 11, 11, ".fleet.yaml") == 0;
    if (e.path().extension() == ".yaml" && !fleet) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(StallCatalogue, EveryScenarioEndsStalledWithTheRobotsItNames) {
  const std::vector<fs::path> files =
      YamlFiles(fs::path(MOCAM_SOURCE_DIR) / "tests/scenarios/stalls");
  ASSERT_GE(files.size(), 3u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const std::vector<std::string> expected = ExpectedStalled(file);
    ASSERT_FALSE(expected.empty()) << "no '# expect stalled: ...' first line";
    const Scenario s = LoadScenarioFile(file.string());
    const SimulationResult r = SimulateUnrecorded(s);
    EXPECT_EQ(r.stop_reason, "stalled");
    EXPECT_FALSE(r.summary.converged);
    ASSERT_TRUE(r.summary.stall.has_value());
    EXPECT_EQ(r.summary.stall->t, r.summary.t_end);
    EXPECT_LT(r.summary.t_end, s.integration.t_max_s);
    std::vector<std::string> named;
    for (int i : r.summary.stall->robots) named.push_back(RobotId(s, i));
    EXPECT_EQ(named, expected);
    EXPECT_GT(r.summary.stall->L, 1.0);  // stuck far from the equilibrium, where L = 0
  }
}

TEST(StallCatalogue, NoConvergingScenarioIsEverCalledStalled) {
  std::vector<fs::path> files = YamlFiles(fs::path(MOCAM_SOURCE_DIR) / "deploy/scenarios");
  const std::vector<fs::path> tests = YamlFiles(fs::path(MOCAM_SOURCE_DIR) / "tests/scenarios");
  files.insert(files.end(), tests.begin(), tests.end());
  ASSERT_GE(files.size(), 7u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    Scenario s = LoadScenarioFile(file.string());
    // To t_max: a robot at rest after convergence must not count as stuck either.
    s.integration.stop_when_converged = false;
    const SimulationResult r = SimulateUnrecorded(s);
    EXPECT_EQ(r.stop_reason, "t_max");
    EXPECT_TRUE(r.summary.converged);
    EXPECT_FALSE(r.summary.stall.has_value());
  }
}

}  // namespace
}  // namespace mocam::core
