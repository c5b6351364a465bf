// summary.json: every field of docs/OUTPUTS.md, the nulls (no obstacles, no pairs, never
// reached, unknown step counts), and the file written and parsed back.

#include "common/io/summary_json.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "common/core/scenario_loader.h"
#include "common/core/scenario_validation.h"
#include "common/io/io_error.h"
#include "tests/support/paper_scenarios.h"

namespace mocam::io {
namespace {

using core::Scenario;
using Json = nlohmann::ordered_json;

/// Simulates `s` (validated) and returns its summary.json document.
Json RunSummaryJson(const Scenario& s, core::SimulationResult* result_out = nullptr) {
  core::ValidateScenario(s);
  core::SimulationHooks hooks;
  hooks.record = false;
  const core::SimulationResult result = core::Simulate(s, hooks);
  if (result_out != nullptr) *result_out = result;
  return SummaryJson(result.summary, s, SimulationMetadata(s, result));
}

/// Paper scenario 1 plus a second, independent shadowee: one avoiding pair (shadowee–shadowee,
/// and the shadower with the other shadowee), so robot clearance is measured.
Scenario WithSecondShadowee() {
  Scenario s = testing::PaperScenario1();
  core::Shadowee other = s.shadowees[0];
  other.id = "bystander";
  other.initial_position = {-20.0, 10.0};
  other.target = {-25.0, 20.0};
  s.shadowees.push_back(other);
  return s;
}

TEST(SummaryJson, PaperScenario1Converges) {
  const Scenario s = testing::PaperScenario1();
  core::SimulationResult r;
  const Json j = RunSummaryJson(s, &r);
  EXPECT_EQ(j["format_version"], kSummaryFormatVersion);
  EXPECT_EQ(j["scenario"], "paper-scenario-1");
  EXPECT_EQ(j["producer"], "simulate");
  EXPECT_EQ(j["converged"], true);
  EXPECT_EQ(j["stop_reason"], "converged");
  EXPECT_EQ(j["left_domain"], false);
  EXPECT_EQ(j["t_end"].get<double>(), r.summary.t_end);
  EXPECT_EQ(j["final_L"].get<double>(), r.summary.final_L);
  EXPECT_EQ(j["L_monotone"], true);
  EXPECT_EQ(j["L_monotone_tolerance"].get<double>(), r.summary.L_monotone_tolerance);
  EXPECT_EQ(j["max_L_increase"].get<double>(), r.summary.max_L_increase);
  EXPECT_LT(j["max_L_increase"].get<double>(), 0.0);  // L strictly decreasing
  EXPECT_EQ(j["max_ccl_deviation"].get<double>(), r.summary.max_ccl_deviation);
  EXPECT_LT(j["max_ccl_deviation"].get<double>(), 1e-9);
  EXPECT_TRUE(j["min_obstacle_clearance"].is_null());
  EXPECT_TRUE(j["min_robot_clearance"].is_null());
  EXPECT_EQ(j["capture_radius"].get<double>(), 0.5);
  const Json& integ = j["integrator"];
  EXPECT_EQ(integ["method"], "rk4");
  EXPECT_EQ(integ["step"].get<double>(), 0.01);
  EXPECT_EQ(integ["t_max"].get<double>(), 200.0);
  EXPECT_EQ(integ["record_interval"].get<double>(), 0.1);
  EXPECT_EQ(integ["abs_tol"].get<double>(), 1e-10);
  EXPECT_EQ(integ["rel_tol"].get<double>(), 1e-10);
  EXPECT_EQ(integ["stop_when_converged"], true);
  EXPECT_EQ(j["steps"].get<std::size_t>(), r.steps);
  EXPECT_EQ(j["evaluations"].get<std::size_t>(), r.evaluations);
  EXPECT_EQ(j["instants"].get<std::size_t>(), r.summary.instants);
  EXPECT_EQ(j["measured_at"], "integration steps");

  ASSERT_EQ(j["robots"].size(), 2u);
  const Json& prey = j["robots"][0];
  EXPECT_EQ(prey["id"], "shadowee");
  EXPECT_EQ(prey["role"], "shadowee");
  EXPECT_EQ(prey["observed"], false);
  EXPECT_EQ(prey["target_radius"].get<double>(), 0.5);
  EXPECT_EQ(prey["arrival_time"].get<double>(), *r.summary.arrival_time[0]);
  EXPECT_FALSE(prey.contains("capture_time"));
  const Json& hunter = j["robots"][1];
  EXPECT_EQ(hunter["id"], "shadower");
  EXPECT_EQ(hunter["role"], "shadower");
  EXPECT_EQ(hunter["chases"], "shadowee");
  EXPECT_EQ(hunter["capture_time"].get<double>(), *r.summary.capture_time[0]);
  EXPECT_EQ(hunter["max_ccl_deviation"].get<double>(), r.summary.max_ccl_deviation);
  EXPECT_FALSE(hunter.contains("arrival_time"));
  // The run ends at the later of the two events.
  EXPECT_EQ(j["t_end"].get<double>(),
            std::max(prey["arrival_time"].get<double>(), hunter["capture_time"].get<double>()));
}

// With an observed shadowee L̇ ≤ 0 is no property of the run: L_monotone is null, not a verdict.
TEST(SummaryJson, ObservedShadoweeHasNoLVerdict) {
  Scenario s = testing::PaperScenario1();
  s.shadowees[0].observed = true;
  const core::LyapunovFunction L(s);
  core::RunMonitor run(L);
  run.Add(0.0, {{25, 0}, {10, 0}}, 3.0);
  run.Add(1.0, {{24, 1}, {11, 1}}, 2.0);
  core::SimulationResult r;
  r.summary = run.summary();
  const Json j = SummaryJson(r.summary, s, SimulationMetadata(s, r));
  EXPECT_TRUE(j["L_monotone"].is_null());
  EXPECT_EQ(j["robots"][0]["observed"], true);
  EXPECT_EQ(j["robots"][1]["max_ccl_deviation"].get<double>(),
            r.summary.shadower_max_ccl_deviation[0]);
}

// docs/MATH.md G: a shadower at infinity carries its direction; the others keep their keys.
TEST(SummaryJson, AShadowerAtInfinityNamesItsDirection) {
  Scenario s = testing::PaperScenario1();
  const Json plain = RunSummaryJson(s);
  EXPECT_FALSE(plain["robots"][1].contains("focal_direction"));
  s.shadowers[0].focal_direction = core::Vec2(0.6, -0.8);
  s.shadowers[0].initial_distance = 5.0;
  const Json j = RunSummaryJson(s);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_EQ(j["robots"][1]["focal_direction"], Json::array({0.6, -0.8}));
  EXPECT_LE(j["robots"][1]["max_ccl_deviation"].get<double>(), 1e-12);
}

TEST(SummaryJson, ObstacleClearanceWithObstacles) {
  const Json j = RunSummaryJson(testing::PaperScenario2());
  ASSERT_TRUE(j["min_obstacle_clearance"].is_number());
  EXPECT_GT(j["min_obstacle_clearance"].get<double>(), 0.0);
  EXPECT_TRUE(j["min_robot_clearance"].is_null());
  EXPECT_EQ(j["converged"], true);
}

TEST(SummaryJson, RobotClearanceWithPairs) {
  const Json j = RunSummaryJson(WithSecondShadowee());
  ASSERT_TRUE(j["min_robot_clearance"].is_number());
  EXPECT_GT(j["min_robot_clearance"].get<double>(), 0.0);
  EXPECT_TRUE(j["min_obstacle_clearance"].is_null());
  ASSERT_EQ(j["robots"].size(), 3u);
  EXPECT_EQ(j["robots"][1]["id"], "bystander");
  EXPECT_EQ(j["robots"][2]["role"], "shadower");
}

TEST(SummaryJson, NullTimesWhenNeverReached) {
  Scenario s = testing::PaperScenario1();
  s.integration.t_max_s = 1.0;
  const Json j = RunSummaryJson(s);
  EXPECT_EQ(j["converged"], false);
  EXPECT_EQ(j["stop_reason"], "t_max");
  EXPECT_EQ(j["t_end"].get<double>(), 1.0);
  EXPECT_TRUE(j["robots"][0]["arrival_time"].is_null());
  EXPECT_TRUE(j["robots"][1]["capture_time"].is_null());
}

TEST(SummaryJson, UnknownStepCountsAreNull) {
  // What the distributed recorder writes: measured at the recorded instants, no step counts.
  const Scenario s = testing::PaperScenario1();
  const core::LyapunovFunction L(s);
  const core::RunMonitor monitor(L);
  RunMetadata meta;
  meta.producer = "recorder";
  meta.stop_reason = "t_max";
  meta.measured_at = "recorded instants";
  meta.integration = s.integration;
  const Json j = SummaryJson(monitor.summary(), s, meta);
  EXPECT_TRUE(j["steps"].is_null());
  EXPECT_TRUE(j["evaluations"].is_null());
  EXPECT_EQ(j["producer"], "recorder");
  EXPECT_EQ(j["instants"], 0);
}

TEST(SummaryJson, RejectsASummaryOfAnotherScenario) {
  const core::LyapunovFunction L(WithSecondShadowee());
  const core::RunMonitor monitor(L);
  EXPECT_THROW(SummaryJson(monitor.summary(), testing::PaperScenario1(), RunMetadata{}),
               std::invalid_argument);
}

/// Paper scenario 1 with a speed limit on the shadowee and the shadower a unicycle with limits.
Scenario WithLimitsAndAUnicycle() {
  Scenario s = testing::PaperScenario1();
  s.shadowees[0].max_speed = 2.0;
  core::Shadower& h = s.shadowers[0];
  h.kinematics = core::Kinematics::kUnicycle;
  h.unicycle.look_ahead = 0.1;
  h.unicycle.max_turn_rate = 3.0;
  h.safety_radius = 0.1;
  h.max_speed = 1.0;
  core::ValidateScenario(s);
  return s;
}

/// An empty summary of `s` (every list sized for its robots) with `peaks` as commanded peaks.
core::RunSummary SummaryWithPeaks(const Scenario& s, std::vector<core::CommandedPeak> peaks) {
  const core::LyapunovFunction L(s);
  core::RunSummary summary = core::RunMonitor(L).summary();
  summary.commanded_peak = std::move(peaks);
  return summary;
}

TEST(SummaryJson, CommandedPeaksAgainstTheirLimits) {
  const Scenario s = WithLimitsAndAUnicycle();
  const Json j =
      SummaryJson(SummaryWithPeaks(s, {{1.75, std::nullopt}, {1.0, 2.5}}), s, RunMetadata{});
  const Json& prey = j["robots"][0];
  EXPECT_EQ(prey["kinematics"], "holonomic");
  EXPECT_EQ(prey["max_commanded_speed"].get<double>(), 1.75);
  EXPECT_EQ(prey["max_speed"].get<double>(), 2.0);
  EXPECT_TRUE(prey["max_commanded_turn_rate"].is_null());
  EXPECT_TRUE(prey["max_turn_rate"].is_null());
  const Json& hunter = j["robots"][1];
  EXPECT_EQ(hunter["kinematics"], "unicycle");
  EXPECT_EQ(hunter["max_commanded_speed"].get<double>(), 1.0);
  EXPECT_EQ(hunter["max_speed"].get<double>(), 1.0);
  EXPECT_EQ(hunter["max_commanded_turn_rate"].get<double>(), 2.5);
  EXPECT_EQ(hunter["max_turn_rate"].get<double>(), 3.0);
  // The new keys follow the role's own, in this order.
  std::vector<std::string> keys;
  for (const auto& item : hunter.items()) keys.push_back(item.key());
  EXPECT_EQ(keys,
            (std::vector<std::string>{"id", "role", "chases", "capture_time", "max_ccl_deviation",
                                      "kinematics", "max_commanded_speed", "max_speed",
                                      "max_commanded_turn_rate", "max_turn_rate"}));
}

TEST(SummaryJson, NoLimitsAndUnmeasuredPeaksAreNull) {
  const Scenario s = testing::PaperScenario1();
  const Json measured = SummaryJson(
      SummaryWithPeaks(s, {{0.5, std::nullopt}, {0.25, std::nullopt}}), s, RunMetadata{});
  EXPECT_EQ(measured["robots"][1]["max_commanded_speed"].get<double>(), 0.25);
  EXPECT_TRUE(measured["robots"][1]["max_speed"].is_null());
  EXPECT_TRUE(measured["robots"][1]["max_commanded_turn_rate"].is_null());
  // A producer that measured no commanded motion leaves commanded_peak empty.
  const Json unmeasured = SummaryJson(SummaryWithPeaks(WithLimitsAndAUnicycle(), {}),
                                      WithLimitsAndAUnicycle(), RunMetadata{});
  for (const Json& robot : unmeasured["robots"]) {
    EXPECT_TRUE(robot["max_commanded_speed"].is_null());
    EXPECT_TRUE(robot["max_commanded_turn_rate"].is_null());
  }
  EXPECT_EQ(unmeasured["robots"][1]["max_turn_rate"].get<double>(), 3.0);
}

TEST(SummaryJson, RejectsCommandedPeaksOfAnotherTeam) {
  const Scenario s = testing::PaperScenario1();
  EXPECT_THROW(SummaryJson(SummaryWithPeaks(s, {{1.0, std::nullopt}}), s, RunMetadata{}),
               std::invalid_argument);
}

// The deployed scenarios with unicycles and speed limits converge with every limit binding at
// some instant: the commanded peak equals the limit to rounding (8 ulp: the scales are computed
// in closed form, docs/MATH.md E) and never exceeds it by more.
TEST(SummaryJson, DeployedUnicycleScenariosConvergeWithTheirLimitsBinding) {
  for (const char* name : {"paper-scenario-2-unicycle-hunter", "mixed-team-speed-limits"}) {
    SCOPED_TRACE(name);
    const Scenario s = core::LoadScenarioFile(std::string(MOCAM_SOURCE_DIR) + "/deploy/scenarios/" +
                                              name + ".yaml");
    const Json j = RunSummaryJson(s);
    EXPECT_EQ(j["converged"], true);
    EXPECT_EQ(j["L_monotone"], true);
    EXPECT_LT(j["max_ccl_deviation"].get<double>(), 1e-9);
    int speed_limits = 0;
    int turn_limits = 0;
    for (const Json& robot : j["robots"]) {
      SCOPED_TRACE(robot["id"].get<std::string>());
      const double tolerance = 8 * std::numeric_limits<double>::epsilon();
      if (robot["max_speed"].is_number()) {
        ++speed_limits;
        EXPECT_NEAR(robot["max_commanded_speed"].get<double>() / robot["max_speed"].get<double>(),
                    1.0, tolerance);
      }
      if (robot["kinematics"] == "unicycle") {
        ASSERT_TRUE(robot["max_commanded_turn_rate"].is_number());
        EXPECT_LE(robot["max_commanded_turn_rate"].get<double>(),
                  robot["max_turn_rate"].get<double>() * (1 + tolerance));
        turn_limits += robot["max_commanded_turn_rate"].get<double>() >=
                       robot["max_turn_rate"].get<double>() * (1 - tolerance);
      }
    }
    EXPECT_GE(speed_limits, 1);
    EXPECT_GE(turn_limits, 1);  // at least one turn-rate limit binds too
  }
}

TEST(SummaryJson, WrittenFileParsesBackEqual) {
  const Json j = RunSummaryJson(testing::PaperScenario2());
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("mocam-summary-test-" + std::to_string(::getpid()) + ".json"))
                               .string();
  WriteJsonFile(path, j);
  std::ifstream in(path);
  const Json back = Json::parse(in);
  std::remove(path.c_str());
  EXPECT_EQ(back, j);
  // Doubles print with round-trip precision.
  EXPECT_EQ(back["final_L"].get<double>(), j["final_L"].get<double>());
  EXPECT_THROW(WriteJsonFile("/nonexistent-dir/summary.json", j), IoError);
}

}  // namespace
}  // namespace mocam::io
