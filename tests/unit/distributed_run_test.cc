// The rules of a distributed run (common/core/distributed_run.h), each broken once.

#include "common/core/distributed_run.h"

#include <gtest/gtest.h>

#include <string>

#include "common/core/scenario_error.h"
#include "tests/support/paper_scenarios.h"

namespace mocam::core {
namespace {

std::string BrokenRule(const Scenario& s, const RunOptions& run) {
  try {
    CheckDistributedRun(s, run);
  } catch (const ScenarioError& e) {
    return e.key_path();
  }
  return "";
}

TEST(DistributedRunTest, AcceptsThePaperScenario) {
  EXPECT_NO_THROW(CheckDistributedRun(testing::PaperScenario1(), RunOptions{}));
}

TEST(DistributedRunTest, NamesEachBrokenRule) {
  const Scenario s = testing::PaperScenario1();
  RunOptions rate;
  rate.control_rate_hz = 0.0;
  EXPECT_EQ(BrokenRule(s, rate), "control_rate_hz");
  RunOptions scale;
  scale.time_scale = -1.0;
  EXPECT_EQ(BrokenRule(s, scale), "time_scale");
  RunOptions stale;
  stale.stale_timeout_ms = 0;
  EXPECT_EQ(BrokenRule(s, stale), "stale_timeout_ms");
  Scenario dopri = s;
  dopri.integration.method = IntegratorKind::kDopri5;
  EXPECT_EQ(BrokenRule(dopri, RunOptions{}), "integration.method");
  RunOptions realtime;
  realtime.mode = RunMode::kRealtime;
  EXPECT_EQ(BrokenRule(dopri, realtime), "");
}

// docs/MATH.md G: simulate only, for now.
TEST(DistributedRunTest, RefusesAShadowerAtInfinity) {
  Scenario s = testing::PaperScenario1();
  s.shadowers[0].focal_direction = Vec2(1.0, 0.0);
  s.shadowers[0].initial_distance = 5.0;
  EXPECT_EQ(BrokenRule(s, RunOptions{}), "shadowers[0].focal_direction");
  RunOptions realtime;
  realtime.mode = RunMode::kRealtime;
  EXPECT_EQ(BrokenRule(s, realtime), "shadowers[0].focal_direction");
}

}  // namespace
}  // namespace mocam::core
