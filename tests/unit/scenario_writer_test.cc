// ScenarioToYaml writes every value explicitly: loading what it writes gives the scenario back
// exactly (bit for bit), for every scenario shipped in deploy/scenarios (found through
// MOCAM_SOURCE_DIR, the repository root, so that it runs from any working directory).

#include "common/core/scenario_writer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/core/scenario_loader.h"

namespace mocam::core {
namespace {

void ExpectSameGains(const Gains& a, const Gains& b, bool gamma) {
  EXPECT_EQ(a.alpha, b.alpha);
  EXPECT_EQ(a.beta, b.beta);
  if (gamma) {
    EXPECT_EQ(a.gamma, b.gamma);
  }
  EXPECT_EQ(a.delta, b.delta);
}

void ExpectSameBody(Kinematics ka, const UnicycleBody& a, Kinematics kb, const UnicycleBody& b) {
  EXPECT_EQ(ka, kb);
  if (ka != Kinematics::kUnicycle) return;
  EXPECT_EQ(a.look_ahead, b.look_ahead);
  EXPECT_EQ(a.max_turn_rate, b.max_turn_rate);
  EXPECT_EQ(a.heading, b.heading);
}

/// Every field of `a` and `b` that the file format holds is equal.
void ExpectSameScenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.eta, b.eta);
  EXPECT_EQ(a.capture_radius, b.capture_radius);
  EXPECT_EQ(a.integration.method, b.integration.method);
  EXPECT_EQ(a.integration.step_s, b.integration.step_s);
  EXPECT_EQ(a.integration.t_max_s, b.integration.t_max_s);
  EXPECT_EQ(a.integration.record_interval_s, b.integration.record_interval_s);
  EXPECT_EQ(a.integration.abs_tol, b.integration.abs_tol);
  EXPECT_EQ(a.integration.rel_tol, b.integration.rel_tol);
  EXPECT_EQ(a.integration.stop_when_converged, b.integration.stop_when_converged);
  EXPECT_EQ(a.integration.stall_time_s, b.integration.stall_time_s);
  EXPECT_EQ(a.integration.stall_speed, b.integration.stall_speed);
  EXPECT_EQ(a.integration.stall_L_rate, b.integration.stall_L_rate);
  EXPECT_EQ(a.integration.stop_when_stalled, b.integration.stop_when_stalled);
  EXPECT_EQ(a.run.mode, b.run.mode);
  EXPECT_EQ(a.run.control_rate_hz, b.run.control_rate_hz);
  EXPECT_EQ(a.run.time_scale, b.run.time_scale);
  EXPECT_EQ(a.run.stale_timeout_ms, b.run.stale_timeout_ms);
  ASSERT_EQ(a.shadowees.size(), b.shadowees.size());
  for (std::size_t k = 0; k < a.shadowees.size(); ++k) {
    EXPECT_EQ(a.shadowees[k].id, b.shadowees[k].id);
    EXPECT_EQ(a.shadowees[k].initial_position, b.shadowees[k].initial_position);
    EXPECT_EQ(a.shadowees[k].target, b.shadowees[k].target);
    EXPECT_EQ(a.shadowees[k].target_radius, b.shadowees[k].target_radius);
    EXPECT_EQ(a.shadowees[k].safety_radius, b.shadowees[k].safety_radius);
    EXPECT_EQ(a.shadowees[k].max_speed, b.shadowees[k].max_speed);
    ExpectSameGains(a.shadowees[k].gains, b.shadowees[k].gains, false);
    ExpectSameBody(a.shadowees[k].kinematics, a.shadowees[k].unicycle, b.shadowees[k].kinematics,
                   b.shadowees[k].unicycle);
  }
  ASSERT_EQ(a.shadowers.size(), b.shadowers.size());
  for (std::size_t j = 0; j < a.shadowers.size(); ++j) {
    EXPECT_EQ(a.shadowers[j].id, b.shadowers[j].id);
    EXPECT_EQ(a.shadowers[j].focal_point, b.shadowers[j].focal_point);
    EXPECT_EQ(a.shadowers[j].chases, b.shadowers[j].chases);
    EXPECT_EQ(a.shadowers[j].initial_r, b.shadowers[j].initial_r);
    EXPECT_EQ(a.shadowers[j].initial_theta, b.shadowers[j].initial_theta);
    EXPECT_EQ(a.shadowers[j].safety_radius, b.shadowers[j].safety_radius);
    EXPECT_EQ(a.shadowers[j].max_speed, b.shadowers[j].max_speed);
    EXPECT_EQ(a.shadowers[j].focal_direction, b.shadowers[j].focal_direction);
    EXPECT_EQ(a.shadowers[j].initial_distance, b.shadowers[j].initial_distance);
    ExpectSameGains(a.shadowers[j].gains, b.shadowers[j].gains, !a.shadowers[j].at_infinity());
    ExpectSameBody(a.shadowers[j].kinematics, a.shadowers[j].unicycle, b.shadowers[j].kinematics,
                   b.shadowers[j].unicycle);
  }
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t l = 0; l < a.obstacles.size(); ++l) {
    EXPECT_EQ(a.obstacles[l].id, b.obstacles[l].id);
    EXPECT_EQ(a.obstacles[l].center, b.obstacles[l].center);
    EXPECT_EQ(a.obstacles[l].radius, b.obstacles[l].radius);
  }
}

TEST(ScenarioWriterTest, RoundTripsEveryDeployScenario) {
  int files = 0;
  const std::filesystem::path dir = std::filesystem::path(MOCAM_SOURCE_DIR) / "deploy/scenarios";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    SCOPED_TRACE(entry.path().string());
    const Scenario a = LoadScenarioFile(entry.path().string());
    ExpectSameScenario(a, LoadScenarioString(ScenarioToYaml(a), "written"));
  }
  EXPECT_GE(files, 4);
}

// Shadowers at infinity (docs/MATH.md G) beside one with a focal point on the same shadowee: the
// normalised direction (here of [1, 2], whose components need 17 digits) and the distance read
// back bit for bit, and no focal point, r, theta or gamma is written for them.
TEST(ScenarioWriterTest, RoundTripsShadowersAtInfinity) {
  const Scenario a = LoadScenarioString(R"(version: 1
name: at-infinity
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: bat
    focal_direction: [1, 2]
    chases: prey
    distance: 7.300000000000001
    gains: {alpha: 2, delta: [5, 8]}
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
  - id: hoverfly
    focal_direction: [0, -1]
    chases: prey
    distance: 3
    max_speed: 2
)",
                                        "a");
  ASSERT_TRUE(a.shadowers[0].at_infinity());
  EXPECT_EQ(*a.shadowers[0].focal_direction, Vec2(1.0, 2.0) / std::sqrt(5.0));
  const std::string text = ScenarioToYaml(a);
  EXPECT_EQ(text.find("gamma"), text.rfind("gamma"));  // only the hunter's
  const Scenario b = LoadScenarioString(text, "written");
  ExpectSameScenario(a, b);
  EXPECT_EQ(ScenarioToYaml(b), text);
}

// Unicycle robots with and without the optional keys (max_turn_rate, heading), values that need
// all 17 digits, and the unicycle body given through defaults.
TEST(ScenarioWriterTest, RoundTripsUnicycleKeys) {
  const Scenario a = LoadScenarioString(R"(version: 1
name: unicycles
defaults: {look_ahead: 0.30000000000000004, max_turn_rate: 2.5}
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
    kinematics: unicycle
    safety_radius: 0.5
    heading: -2.0943951023931957
  - id: other
    position: [0, 25]
    target: [5, 20]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
    kinematics: unicycle
    look_ahead: 0.1
    safety_radius: 0.1
    max_speed: 1.5
)",
                                        "unicycles.yaml");
  ASSERT_EQ(a.shadowees[0].kinematics, Kinematics::kUnicycle);
  ASSERT_EQ(a.shadowees[1].kinematics, Kinematics::kHolonomic);
  ASSERT_TRUE(a.shadowees[0].unicycle.heading.has_value());
  ASSERT_FALSE(a.shadowers[0].unicycle.heading.has_value());
  const std::string text = ScenarioToYaml(a);
  const Scenario b = LoadScenarioString(text, "written");
  ExpectSameScenario(a, b);
  EXPECT_EQ(b.shadowees[0].unicycle.look_ahead, 0.30000000000000004);
  EXPECT_EQ(b.shadowers[0].unicycle.max_turn_rate, std::optional<double>(2.5));
  // The holonomic robot is written exactly as before: no unicycle key in its entry.
  const std::size_t other = text.find("- id: other");
  const std::size_t next = text.find("- id:", other + 1);
  ASSERT_NE(other, std::string::npos);
  EXPECT_EQ(text.substr(other, next - other).find("kinematics"), std::string::npos);
}

}  // namespace
}  // namespace mocam::core
