// Tests of the strict scenario loader, the semantic validation and the scenario files.
// Finds the files through MOCAM_SOURCE_DIR (the repository root, set by tests/unit/CMakeLists.txt),
// so it runs from any working directory.

#include "common/core/scenario_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/core/state.h"

namespace mocam::core {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;

/// A path under the repository root, whatever the working directory.
std::string SourcePath(const std::string& relative) {
  return (fs::path(MOCAM_SOURCE_DIR) / relative).generic_string();
}

const std::string kBadDir = SourcePath("tests/scenarios/bad");
const std::string kDeployDir = SourcePath("deploy/scenarios");

std::vector<std::string> YamlFilesIn(const std::string& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      files.push_back(entry.path().generic_string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The substring after "# expect: " on the first line of a catalogue file.
std::string ExpectedSubstring(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string first;
  std::getline(in, first);
  const std::string prefix = "# expect: ";
  if (first.rfind(prefix, 0) != 0) return "";
  return first.substr(prefix.size());
}

/// Loads `text` and returns the ScenarioError it must raise; fails the test if it raises none or
/// anything else.
ScenarioError LoadError(const std::string& text, const std::string& source = "test.yaml") {
  try {
    LoadScenarioString(text, source);
  } catch (const ScenarioError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ScenarioError: " << e.what();
    return ScenarioError({}, "", "", "wrong exception");
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return ScenarioError({}, "", "", "accepted");
}

ScenarioError ValidateError(const Scenario& s) {
  try {
    ValidateScenario(s);
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "ValidateScenario accepted the scenario";
  return ScenarioError({}, "", "", "accepted");
}

/// Empty if `text` can be shown as is: valid UTF-8 without ASCII control characters; else what
/// is wrong and where.
std::string NotPrintable(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto b = static_cast<unsigned char>(text[i]);
    if (b < 0x20 || b == 0x7F) return "control byte at " + std::to_string(i);
    std::size_t length = 1;
    if (b >= 0xF0) {
      length = 4;
    } else if (b >= 0xE0) {
      length = 3;
    } else if (b >= 0xC2) {
      length = 2;
    } else if (b >= 0x80) {
      return "invalid UTF-8 lead byte at " + std::to_string(i);
    }
    if (b > 0xF4 || i + length > text.size()) return "invalid UTF-8 at " + std::to_string(i);
    for (std::size_t k = 1; k < length; ++k) {
      if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) {
        return "invalid UTF-8 continuation at " + std::to_string(i + k);
      }
    }
    i += length;
  }
  return "";
}

// One shadowee and one shadower, the paper's scenario 1 without the optional keys.
const char* const kMinimal = R"(version: 1
name: minimal
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: hunter
    focal_point: [0, 0]
    chases: prey
    r: 10
)";

// ---------------------------------------------------------------------------------------------
// The bad-file catalogue: every file is rejected with the message its first line announces.

class BadScenarioFileTest : public testing::TestWithParam<std::string> {};

TEST_P(BadScenarioFileTest, RejectedWithExpectedMessageAndLocation) {
  const std::string path = GetParam();
  const std::string expected = ExpectedSubstring(path);
  ASSERT_FALSE(expected.empty()) << path << ": first line must be '# expect: <substring>'";
  try {
    LoadScenarioFile(path);
    FAIL() << path << " was accepted";
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(expected), std::string::npos)
        << path << "\n  message:  " << what << "\n  expected: " << expected;
    EXPECT_EQ(e.where().file, path);
    EXPECT_GT(e.where().line, 0) << what;
    EXPECT_GT(e.where().column, 0) << what;
    EXPECT_EQ(what.rfind(path + ":" + std::to_string(e.where().line) + ":", 0), 0u) << what;
  } catch (const std::exception& e) {
    FAIL() << path << ": not a ScenarioError: " << e.what();
  }
}

std::string TestNameOf(const testing::TestParamInfo<std::string>& info) {
  std::string name = fs::path(info.param).stem().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadScenarioFileTest, testing::ValuesIn(YamlFilesIn(kBadDir)),
                         TestNameOf);

TEST(BadScenarioCatalogueTest, HasAtLeast35Files) {
  EXPECT_GE(YamlFilesIn(kBadDir).size(), 35u) << kBadDir;
}

// ---------------------------------------------------------------------------------------------
// The deployed scenario files.

TEST(DeployScenariosTest, EveryFileValidates) {
  const std::vector<std::string> files = YamlFilesIn(kDeployDir);
  ASSERT_GE(files.size(), 4u) << kDeployDir;
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    Scenario s;
    ASSERT_NO_THROW(s = LoadScenarioFile(path));
    EXPECT_EQ(s.source, path);
    // By convention a deployed scenario is named after its file.
    EXPECT_EQ(s.name, fs::path(path).stem().string());
    EXPECT_FALSE(s.description.empty());
    EXPECT_EQ(DescribeScenario(s).rfind(s.name + ": ", 0), 0u);
    // The same scenario passes the location-free validation used for network input.
    EXPECT_NO_THROW(ValidateScenario(s));
  }
}

TEST(DeployScenariosTest, MultiRobotFilesHaveTheRequiredSize) {
  const Scenario two = LoadScenarioFile(SourcePath("deploy/scenarios/two-prey-three-hunters.yaml"));
  EXPECT_EQ(two.num_shadowees(), 2);
  EXPECT_EQ(two.num_shadowers(), 3);
  int chasing_first = 0;
  for (const Shadower& h : two.shadowers) chasing_first += h.chases == 0 ? 1 : 0;
  EXPECT_EQ(chasing_first, 2);
  EXPECT_NE(two.shadowers[0].focal_point, two.shadowers[1].focal_point);

  const Scenario eight =
      LoadScenarioFile(SourcePath("deploy/scenarios/eight-robots-obstacles.yaml"));
  EXPECT_GE(eight.num_robots(), 8);
  EXPECT_GE(eight.obstacles.size(), 3u);
}

TEST(DeployScenariosTest, PaperScenario1IsThePapers) {
  const Scenario s = LoadScenarioFile(SourcePath("deploy/scenarios/paper-scenario-1.yaml"));
  ASSERT_EQ(s.num_shadowees(), 1);
  ASSERT_EQ(s.num_shadowers(), 1);
  EXPECT_TRUE(s.obstacles.empty());
  const Shadowee& e = s.shadowees[0];
  const Shadower& h = s.shadowers[0];
  // Section VII A: x(0) = (25, 0, 10, 0), target (20, 25), f = (0, 0), δj = 10, α1 = α2 = 1, γ =
  // 0.1.
  EXPECT_EQ(e.initial_position, Vec2(25, 0));
  EXPECT_EQ(e.target, Vec2(20, 25));
  EXPECT_EQ(h.focal_point, Vec2(0, 0));
  EXPECT_EQ(h.chases, 0);
  EXPECT_EQ(h.initial_r, 10.0);
  EXPECT_EQ(h.initial_theta, 0.0);
  EXPECT_EQ(e.gains.alpha, 1.0);
  EXPECT_EQ(h.gains.alpha, 1.0);
  EXPECT_EQ(h.gains.gamma, 0.1);
  EXPECT_EQ(e.gains.delta, Vec2(10, 10));
  EXPECT_EQ(h.gains.delta, Vec2(10, 10));
  // Our choices.
  EXPECT_EQ(e.target_radius, 0.5);
  EXPECT_EQ(s.capture_radius, 0.5);
  EXPECT_EQ(s.integration.method, IntegratorKind::kRk4);
  EXPECT_EQ(s.integration.step_s, 0.01);
  EXPECT_EQ(s.integration.t_max_s, 200.0);
  EXPECT_EQ(s.integration.record_interval_s, 0.1);
  EXPECT_EQ(DescribeScenario(s),
            "paper-scenario-1: 1 shadowee, 1 shadower, 0 obstacles; rk4 h=0.01 s, t_max=200 s");
}

TEST(DeployScenariosTest, PaperScenario2IsThePapers) {
  const Scenario s = LoadScenarioFile(SourcePath("deploy/scenarios/paper-scenario-2.yaml"));
  ASSERT_EQ(s.num_shadowees(), 1);
  ASSERT_EQ(s.num_shadowers(), 1);
  ASSERT_EQ(s.obstacles.size(), 1u);
  // Figure 5: x(0) = (0, 25, 10, π/2), target (25, 5); obstacle (10, 17), radius 2.
  EXPECT_EQ(s.shadowees[0].initial_position, Vec2(0, 25));
  EXPECT_EQ(s.shadowees[0].target, Vec2(25, 5));
  EXPECT_EQ(s.shadowers[0].initial_r, 10.0);
  EXPECT_EQ(s.shadowers[0].initial_theta, kPi / 2);
  EXPECT_EQ(s.obstacles[0].center, Vec2(10, 17));
  EXPECT_EQ(s.obstacles[0].radius, 2.0);
  // docs/MATH.md A: β = 1 for every obstacle term.
  EXPECT_EQ(s.shadowees[0].gains.beta, 1.0);
  EXPECT_EQ(s.shadowers[0].gains.beta, 1.0);
  EXPECT_NE(s.description.find("beta = 1"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Defaults, overrides and computed values.

TEST(ScenarioLoaderTest, BuiltInDefaultsWhenNothingIsGiven) {
  const Scenario s = LoadScenarioString(kMinimal, "minimal.yaml");
  const Gains paper;
  EXPECT_EQ(s.eta, 1.0);
  EXPECT_EQ(s.capture_radius, 0.5);
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.source, "minimal.yaml");
  for (const Gains& g : {s.shadowees[0].gains, s.shadowers[0].gains}) {
    EXPECT_EQ(g.alpha, paper.alpha);
    EXPECT_EQ(g.beta, paper.beta);
    EXPECT_EQ(g.gamma, paper.gamma);
    EXPECT_EQ(g.delta, paper.delta);
  }
  EXPECT_EQ(s.shadowees[0].target_radius, 0.5);
  EXPECT_EQ(s.shadowees[0].safety_radius, 0.0);
  EXPECT_EQ(s.shadowers[0].safety_radius, 0.0);
  EXPECT_FALSE(s.shadowees[0].max_speed.has_value());
  EXPECT_FALSE(s.shadowers[0].max_speed.has_value());
  const IntegrationOptions built_in;
  EXPECT_EQ(s.integration.method, built_in.method);
  EXPECT_EQ(s.integration.step_s, built_in.step_s);
  EXPECT_EQ(s.integration.t_max_s, built_in.t_max_s);
  EXPECT_EQ(s.integration.record_interval_s, built_in.record_interval_s);
  EXPECT_EQ(s.integration.abs_tol, built_in.abs_tol);
  EXPECT_EQ(s.integration.rel_tol, built_in.rel_tol);
  EXPECT_EQ(s.integration.stop_when_converged, built_in.stop_when_converged);
}

TEST(ScenarioLoaderTest, DefaultsBlockAppliesAndRobotsOverridePartially) {
  const std::string text = std::string(kMinimal) + R"(defaults:
  gains: {alpha: 2, beta: 3, gamma: 0.5, delta: [4, 5]}
  safety_radius: 0.25
  target_radius: 1.5
  max_speed: 2
)";
  const Scenario s = LoadScenarioString(text, "defaults.yaml");
  const Shadowee& e = s.shadowees[0];
  const Shadower& h = s.shadowers[0];
  EXPECT_EQ(e.gains.alpha, 2.0);
  EXPECT_EQ(e.gains.beta, 3.0);
  EXPECT_EQ(e.gains.delta, Vec2(4, 5));
  EXPECT_EQ(h.gains.gamma, 0.5);
  EXPECT_EQ(e.target_radius, 1.5);
  EXPECT_EQ(e.safety_radius, 0.25);
  EXPECT_EQ(h.safety_radius, 0.25);
  ASSERT_TRUE(e.max_speed.has_value());
  EXPECT_EQ(*e.max_speed, 2.0);
  ASSERT_TRUE(h.max_speed.has_value());
  EXPECT_EQ(*h.max_speed, 2.0);

  // A robot's own partial gains replace only the keys it names.
  std::string overriding = text;
  overriding.replace(
      overriding.find("    r: 10\n"), 10,
      "    r: 10\n    gains: {alpha: 7}\n    safety_radius: 0.5\n    max_speed: 3\n");
  const Scenario o = LoadScenarioString(overriding, "override.yaml");
  const Shadower& ho = o.shadowers[0];
  EXPECT_EQ(ho.gains.alpha, 7.0);
  EXPECT_EQ(ho.gains.beta, 3.0);
  EXPECT_EQ(ho.gains.gamma, 0.5);
  EXPECT_EQ(ho.gains.delta, Vec2(4, 5));
  EXPECT_EQ(ho.safety_radius, 0.5);
  EXPECT_EQ(*ho.max_speed, 3.0);
  EXPECT_EQ(o.shadowees[0].gains.alpha, 2.0);  // the shadowee keeps the defaults
}

// ---------------------------------------------------------------------------------------------
// Unicycle robots (docs/MATH.md F): kinematics, look_ahead, max_turn_rate, heading.

/// kMinimal with `keys` (lines of 4-space indented keys) added to the shadower.
std::string WithShadowerKeys(const std::string& keys) {
  std::string text = kMinimal;
  text.replace(text.find("    r: 10\n"), 10, "    r: 10\n" + keys);
  return text;
}

TEST(ScenarioLoaderTest, KinematicsIsHolonomicUnlessSaid) {
  const Scenario s = LoadScenarioString(kMinimal, "");
  EXPECT_EQ(s.shadowees[0].kinematics, Kinematics::kHolonomic);
  EXPECT_EQ(s.shadowers[0].kinematics, Kinematics::kHolonomic);
  const Scenario h = LoadScenarioString(WithShadowerKeys("    kinematics: holonomic\n"), "");
  EXPECT_EQ(h.shadowers[0].kinematics, Kinematics::kHolonomic);
}

TEST(ScenarioLoaderTest, UnicycleKeysAreRead) {
  const Scenario s = LoadScenarioString(
      WithShadowerKeys("    kinematics: unicycle\n    look_ahead: 0.2\n    safety_radius: 0.3\n"
                       "    max_speed: 1.5\n    max_turn_rate: 2\n    heading: -3\n"),
      "");
  const Shadower& h = s.shadowers[0];
  EXPECT_EQ(h.kinematics, Kinematics::kUnicycle);
  EXPECT_EQ(h.unicycle.look_ahead, 0.2);
  EXPECT_EQ(h.unicycle.max_turn_rate, std::optional<double>(2.0));
  EXPECT_EQ(h.unicycle.heading, std::optional<double>(-3.0));
  EXPECT_EQ(h.max_speed, std::optional<double>(1.5));
  EXPECT_EQ(s.shadowees[0].kinematics, Kinematics::kHolonomic);

  // max_turn_rate and heading are optional: no turn-rate limit, heading from the first input.
  const Scenario bare = LoadScenarioString(
      WithShadowerKeys("    kinematics: unicycle\n    look_ahead: 0.2\n    safety_radius: 0.2\n"),
      "");
  EXPECT_FALSE(bare.shadowers[0].unicycle.max_turn_rate.has_value());
  EXPECT_FALSE(bare.shadowers[0].unicycle.heading.has_value());
}

TEST(ScenarioLoaderTest, DefaultsCarryTheUnicycleBodyForUnicyclesOnly) {
  const std::string text = std::string(kMinimal) + R"(defaults:
  kinematics: unicycle
  look_ahead: 0.1
  max_turn_rate: 1.5
  safety_radius: 0.4
)";
  const Scenario s = LoadScenarioString(text, "");
  for (const Kinematics k : {s.shadowees[0].kinematics, s.shadowers[0].kinematics}) {
    EXPECT_EQ(k, Kinematics::kUnicycle);
  }
  EXPECT_EQ(s.shadowers[0].unicycle.look_ahead, 0.1);
  EXPECT_EQ(s.shadowees[0].unicycle.max_turn_rate, std::optional<double>(1.5));

  // A robot that says holonomic ignores the default body; its own look_ahead overrides it.
  std::string mixed = text;
  mixed.replace(mixed.find("    target: [20, 25]\n"), 21,
                "    target: [20, 25]\n    kinematics: holonomic\n");
  mixed.replace(mixed.find("    r: 10\n"), 10, "    r: 10\n    look_ahead: 0.3\n");
  const Scenario m = LoadScenarioString(mixed, "");
  EXPECT_EQ(m.shadowees[0].kinematics, Kinematics::kHolonomic);
  EXPECT_EQ(m.shadowers[0].unicycle.look_ahead, 0.3);
  EXPECT_EQ(m.shadowers[0].unicycle.max_turn_rate, std::optional<double>(1.5));
}

TEST(ScenarioLoaderTest, UnicycleRulesNameKeyValueAndRule) {
  struct Case {
    std::string keys;  ///< added to the shadower of kMinimal
    std::string key_path;
    std::string value;
    std::string rule_starts;
  };
  const std::string uni = "    kinematics: unicycle\n";
  const std::vector<Case> cases = {
      {"    kinematics: mecanum\n", "shadowers[0].kinematics", "mecanum",
       "must be one of: holonomic, unicycle"},
      {uni + "    safety_radius: 1\n", "shadowers[0].look_ahead", "",
       "required key is missing for a unicycle robot"},
      {uni + "    look_ahead: 0\n", "shadowers[0].look_ahead", "0", "must be > 0"},
      {uni + "    look_ahead: -0.1\n", "shadowers[0].look_ahead", "-0.1", "must be > 0"},
      {uni + "    look_ahead: 0.2\n    safety_radius: 0.2\n    max_turn_rate: 0\n",
       "shadowers[0].max_turn_rate", "0", "must be > 0"},
      {uni + "    look_ahead: 0.2\n    safety_radius: 0.2\n    heading: .inf\n",
       "shadowers[0].heading", ".inf", "must be finite"},
      {uni + "    look_ahead: 0.2\n    safety_radius: 0.19\n", "shadowers[0].safety_radius", "0.19",
       "must be >= look_ahead = 0.2 for a unicycle robot"},
      {uni + "    look_ahead: 0.2\n", "shadowers[0].safety_radius", "0",
       "must be >= look_ahead = 0.2 for a unicycle robot"},
      {"    look_ahead: 0.2\n", "shadowers[0].look_ahead", "0.2",
       "only a unicycle robot has it (kinematics: unicycle); this robot is holonomic"},
      {"    kinematics: holonomic\n    max_turn_rate: 1\n", "shadowers[0].max_turn_rate", "1",
       "only a unicycle robot has it"},
      {"    heading: 0\n", "shadowers[0].heading", "0", "only a unicycle robot has it"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.keys);
    const ScenarioError e = LoadError(WithShadowerKeys(c.keys));
    EXPECT_EQ(e.key_path(), c.key_path);
    EXPECT_EQ(e.value(), c.value);
    EXPECT_EQ(e.rule().rfind(c.rule_starts, 0), 0u) << e.rule();
    EXPECT_GT(e.where().line, 0);
  }
}

TEST(ScenarioLoaderTest, UnicycleRuleOnAShadoweeAndInDefaults) {
  std::string shadowee = kMinimal;
  shadowee.replace(shadowee.find("    target: [20, 25]\n"), 21,
                   "    target: [20, 25]\n    heading: 1\n");
  EXPECT_EQ(LoadError(shadowee).key_path(), "shadowees[0].heading");
  const ScenarioError d = LoadError(std::string(kMinimal) + "defaults: {look_ahead: 0}\n");
  EXPECT_EQ(d.key_path(), "defaults.look_ahead");
  EXPECT_EQ(d.rule(), "must be > 0");
  // heading is a robot's initial state, not a team value.
  const ScenarioError h = LoadError(std::string(kMinimal) + "defaults: {heading: 0}\n");
  EXPECT_EQ(h.key_path(), "defaults.heading");
  EXPECT_EQ(h.rule().rfind("unknown key", 0), 0u) << h.rule();
}

TEST(ScenarioLoaderTest, SafetyRadiusRuleIsReportedAtTheSafetyRadius) {
  const ScenarioError e = LoadError(
      WithShadowerKeys("    kinematics: unicycle\n    look_ahead: 0.2\n    safety_radius: 0.1\n"),
      "body.yaml");
  EXPECT_EQ(e.where().line, 14);  // "    safety_radius: 0.1"
  EXPECT_EQ(e.where().column, 20);
}

TEST(ScenarioLoaderTest, DeltaIsAScalarOrAPair) {
  std::string scalar = kMinimal;
  scalar.replace(scalar.find("    r: 10\n"), 10, "    r: 10\n    gains: {delta: 3.5}\n");
  EXPECT_EQ(LoadScenarioString(scalar, "").shadowers[0].gains.delta, Vec2(3.5, 3.5));

  std::string pair = kMinimal;
  pair.replace(pair.find("    r: 10\n"), 10, "    r: 10\n    gains: {delta: [3, 8]}\n");
  EXPECT_EQ(LoadScenarioString(pair, "").shadowers[0].gains.delta, Vec2(3, 8));
}

TEST(ScenarioLoaderTest, ThetaAbsentIsTheBearingOfTheShadoweeFromTheFocalPoint) {
  std::string text = kMinimal;
  text.replace(text.find("focal_point: [0, 0]"), 19, "focal_point: [1, 2]");
  text.replace(text.find("position: [25, 0]"), 17, "position: [-3, 7]");
  const Scenario s = LoadScenarioString(text, "");
  EXPECT_DOUBLE_EQ(s.shadowers[0].initial_theta, std::atan2(7.0 - 2.0, -3.0 - 1.0));
  // The shadower then sits on its CCL: q − f is parallel to p − f.
  const Vec2 q = s.shadowers[0].focal_point +
                 s.shadowers[0].initial_r * UnitVector(s.shadowers[0].initial_theta);
  const Vec2 u = q - s.shadowers[0].focal_point;
  const Vec2 w = s.shadowees[0].initial_position - s.shadowers[0].focal_point;
  EXPECT_NEAR(u.x() * w.y() - u.y() * w.x(), 0.0, 1e-12);
}

TEST(ScenarioLoaderTest, ThetaPresentMustEqualTheBearingModTwoPi) {
  auto with_theta = [](const std::string& theta) {
    std::string text = kMinimal;
    text.replace(text.find("    r: 10\n"), 10, "    r: 10\n    theta: " + theta + "\n");
    return text;
  };
  // Bearing of (25, 0) from (0, 0) is 0.
  EXPECT_NO_THROW(LoadScenarioString(with_theta("0"), ""));
  EXPECT_NO_THROW(LoadScenarioString(with_theta("6.283185307179586"), ""));   // 2π
  EXPECT_NO_THROW(LoadScenarioString(with_theta("-6.283185307179586"), ""));  // −2π
  EXPECT_NO_THROW(LoadScenarioString(with_theta("1e-10"), ""));               // within 1e-9
  const ScenarioError off = LoadError(with_theta("1e-8"));
  EXPECT_EQ(off.key_path(), "shadowers[0].theta");
  EXPECT_EQ(off.value(), "1e-08");  // ValidateScenario formats the value it checked
  EXPECT_NE(off.rule().find("not on its camouflage constraint line"), std::string::npos);
  EXPECT_NE(off.rule().find("bearing 0 rad"), std::string::npos);
  EXPECT_EQ(off.where().line, 12);
  const ScenarioError opposite = LoadError(with_theta("3.141592653589793"));
  EXPECT_EQ(opposite.key_path(), "shadowers[0].theta");
}

TEST(ScenarioLoaderTest, ObstacleIdsAreSeparateFromRobotIds) {
  const std::string text = std::string(kMinimal) + R"(obstacles:
  - id: prey
    center: [-10, -10]
    radius: 1
)";
  EXPECT_NO_THROW(LoadScenarioString(text, ""));
}

TEST(ScenarioLoaderTest, IdLengthLimitIs63) {
  std::string ok = kMinimal;
  ok.replace(ok.find("id: hunter"), 10, "id: h" + std::string(62, 'x'));
  EXPECT_NO_THROW(LoadScenarioString(ok, ""));
  std::string too_long = kMinimal;
  too_long.replace(too_long.find("id: hunter"), 10, "id: h" + std::string(63, 'x'));
  EXPECT_EQ(LoadError(too_long).key_path(), "shadowers[0].id");
}

TEST(ScenarioLoaderTest, ExcludedPairsMayCoincide) {
  // Two shadowers of the same shadowee, and a shadower on its own shadowee, are not avoiding pairs
  // (docs/MATH.md B): they may start and end at the same point whatever their safety radii.
  const std::string text = R"(version: 1
name: excluded-pairs
defaults: {safety_radius: 1}
shadowees:
  - {id: prey, position: [25, 0], target: [20, 25]}
shadowers:
  - {id: h1, focal_point: [0, 0], chases: prey, r: 10}
  - {id: h2, focal_point: [0, 0], chases: prey, r: 10}
  - {id: h3, focal_point: [0, 0], chases: prey, r: 25}
)";
  EXPECT_NO_THROW(LoadScenarioString(text, ""));
}

TEST(ScenarioLoaderTest, ShadowersOfDifferentShadoweesMustNotOverlap) {
  // ha starts at q = (0, 0) + 10 e(0) = (10, 0); hb on the vertical ray from (10, −15) towards b,
  // at q = (10, −15 + r). Safety radii 0.5: they overlap when less than 1 m apart.
  const std::string apart = R"(version: 1
name: overlap
defaults: {safety_radius: 0.5}
shadowees:
  - {id: a, position: [25, 0], target: [20, 25]}
  - {id: b, position: [10, 25], target: [-20, 25]}
shadowers:
  - {id: ha, focal_point: [0, 0], chases: a, r: 10}
  - {id: hb, focal_point: [10, -15], chases: b, r: 10}
)";
  EXPECT_NO_THROW(LoadScenarioString(apart, ""));  // 5 m apart
  std::string same_point = apart;
  same_point.replace(same_point.find("chases: b, r: 10"), 16, "chases: b, r: 14.5");
  const ScenarioError e = LoadError(same_point);
  EXPECT_EQ(e.key_path(), "shadowers[1].r");
  EXPECT_EQ(e.value(), "14.5");
  EXPECT_NE(e.rule().find("overlaps shadowers[0] 'ha' at the start"), std::string::npos)
      << e.what();
  EXPECT_EQ(e.where().line, 9);
}

TEST(ScenarioLoaderTest, ShadowersMayBeAbsentOrEmpty) {
  const char* const text = R"(version: 1
name: lone-prey
shadowees:
  - {id: prey, position: [25, 0], target: [20, 25]}
)";
  EXPECT_EQ(LoadScenarioString(text, "").num_shadowers(), 0);
  EXPECT_EQ(
      LoadScenarioString(std::string(text) + "shadowers: []\nobstacles: []\n", "").num_shadowers(),
      0);
}

TEST(ScenarioLoaderTest, IntegrationBlock) {
  const std::string text = std::string(kMinimal) + R"(integration:
  method: dopri5
  step: 0.001
  t_max: 50
  record_interval: 0.05
  abs_tol: 1.0e-9
  rel_tol: 1.0e-8
  stop_when_converged: false
  stall_time: 4.5
  stall_speed: 0.002
  stall_L_rate: 1.0e-5
  stop_when_stalled: false
)";
  const Scenario s = LoadScenarioString(text, "");
  EXPECT_EQ(s.integration.method, IntegratorKind::kDopri5);
  EXPECT_EQ(s.integration.step_s, 0.001);
  EXPECT_EQ(s.integration.t_max_s, 50.0);
  EXPECT_EQ(s.integration.record_interval_s, 0.05);
  EXPECT_EQ(s.integration.abs_tol, 1e-9);
  EXPECT_EQ(s.integration.rel_tol, 1e-8);
  EXPECT_FALSE(s.integration.stop_when_converged);
  EXPECT_EQ(s.integration.stall_time_s, 4.5);
  EXPECT_EQ(s.integration.stall_speed, 0.002);
  EXPECT_EQ(s.integration.stall_L_rate, 1e-5);
  EXPECT_FALSE(s.integration.stop_when_stalled);
  EXPECT_EQ(DescribeScenario(s),
            "minimal: 1 shadowee, 1 shadower, 0 obstacles; dopri5 h0=0.001 s, abs_tol=1e-09, "
            "rel_tol=1e-08, t_max=50 s");
}

TEST(ScenarioLoaderTest, FlowStyleAndKeyOrderDoNotMatter) {
  const char* const text =
      "{shadowers: [{r: 10, chases: prey, focal_point: [0, 0], id: hunter}], name: flow, "
      "shadowees: [{target: [20, 25], id: prey, position: [25, 0]}], version: 1}";
  const Scenario s = LoadScenarioString(text, "");
  EXPECT_EQ(s.name, "flow");
  EXPECT_EQ(s.shadowers[0].chases, 0);
}

// ---------------------------------------------------------------------------------------------
// Locations.

TEST(ScenarioLoaderTest, SemanticErrorsCarryTheLineOfTheOffendingKey) {
  std::string text = kMinimal;
  text.replace(text.find("id: hunter"), 10, "id: prey");
  const ScenarioError e = LoadError(text, "dup.yaml");
  EXPECT_EQ(e.key_path(), "shadowers[0].id");
  EXPECT_EQ(e.value(), "prey");
  EXPECT_EQ(e.where().file, "dup.yaml");
  EXPECT_EQ(e.where().line, 8);
  EXPECT_EQ(e.where().column, 9);
  EXPECT_EQ(std::string(e.what()).rfind("dup.yaml:8:9: shadowers[0].id = prey: ", 0), 0u);
}

TEST(ScenarioLoaderTest, MissingKeyIsReportedAtTheEnclosingMap) {
  std::string text = kMinimal;
  text.erase(text.find("    r: 10\n"), 10);
  const ScenarioError e = LoadError(text);
  EXPECT_EQ(e.key_path(), "shadowers[0].r");
  EXPECT_EQ(e.rule(), "required key is missing");
  EXPECT_EQ(e.where().line, 8);  // "  - id: hunter": the map starts at "id"
  EXPECT_EQ(e.where().column, 5);
}

TEST(ScenarioLoaderTest, SyntaxErrorCarriesTheParsersMark) {
  const ScenarioError e = LoadError("version: 1\nname: x\nshadowees: [\n");
  EXPECT_GT(e.where().line, 0);
  EXPECT_NE(e.rule().find("not valid YAML"), std::string::npos);
}

TEST(ScenarioLoaderTest, EmptySourceNameIsShownAsString) {
  const ScenarioError e = LoadError("version: 2\n", "");
  EXPECT_EQ(e.where().file, "<string>");
}

TEST(ScenarioLoaderTest, MissingFileAndDirectoryAreNamed) {
  const std::string missing = SourcePath("tests/scenarios/no-such-file.yaml");
  try {
    LoadScenarioFile(missing);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find(missing + ": cannot open"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().line, 0);
  }
  try {
    LoadScenarioFile(SourcePath("tests/scenarios"));
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadScenarioFile(""), ScenarioError);
}

TEST(SourceMapTest, FallsBackToTheNearestEnclosingKey) {
  SourceMap map("f.yaml");
  map.Add("", 1, 1);
  map.Add("shadowers[0]", 8, 5);
  map.Add("shadowers[0].gains", 12, 12);
  const SourceLocation exact = map.Find("shadowers[0].gains");
  EXPECT_EQ(exact.line, 12);
  EXPECT_EQ(map.Find("shadowers[0].gains.delta[1]").line, 12);
  EXPECT_EQ(map.Find("shadowers[0].theta").line, 8);
  EXPECT_EQ(map.Find("shadowees[3].target").line, 1);
  EXPECT_EQ(SourceMap("g.yaml").Find("a.b").line, 0);
  EXPECT_EQ(SourceMap("g.yaml").Find("a.b").file, "g.yaml");
}

// ---------------------------------------------------------------------------------------------
// ValidateScenario on scenarios built in code (no file, no line).

Scenario CodeBuiltScenario() {
  Scenario s = LoadScenarioString(kMinimal, "");
  s.source = "";
  return s;
}

TEST(ValidateScenarioTest, AcceptsAValidScenarioBuiltInCode) {
  Scenario s;
  s.name = "in-code";
  Shadowee e;
  e.id = "prey";
  e.initial_position = Vec2(25.0, 0.0);
  e.target = Vec2(20.0, 25.0);
  s.shadowees.push_back(e);
  Shadower h;
  h.id = "hunter";
  h.chases = 0;
  h.initial_r = 10;
  h.initial_theta = 0;
  s.shadowers.push_back(h);
  EXPECT_NO_THROW(ValidateScenario(s));
}

// docs/MATH.md G: the loader normalises focal_direction and reads distance; q(0) = p − s d.
TEST(ScenarioLoaderTest, FocalDirectionIsNormalisedAndPlacesTheShadowerBehindItsShadowee) {
  const Scenario s = LoadScenarioString(R"(version: 1
name: bat
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
  - id: bat
    focal_direction: [0, 4]
    chases: prey
    distance: 6
)",
                                        "test.yaml");
  const Shadower& h = s.shadowers[0];
  ASSERT_TRUE(h.at_infinity());
  EXPECT_EQ(*h.focal_direction, Vec2(0.0, 1.0));
  EXPECT_EQ(h.initial_distance, 6.0);
  std::vector<Vec2> z;
  RobotPositions(s, InitialState(s), &z);
  EXPECT_EQ(z[1], Vec2(25.0, -6.0));
}

// What the loader cannot produce but a scenario built in code can: a direction that is not a
// unit vector, a non-positive distance, a unicycle at infinity. γ is not checked at infinity.
TEST(ValidateScenarioTest, ShadowerAtInfinityRules) {
  Scenario s = CodeBuiltScenario();
  s.shadowers[0].focal_direction = Vec2(1.0, 0.0);
  s.shadowers[0].initial_distance = 4.0;
  s.shadowers[0].gains.gamma = -1.0;
  EXPECT_NO_THROW(ValidateScenario(s));
  Scenario long_direction = s;
  long_direction.shadowers[0].focal_direction = Vec2(2.0, 0.0);
  EXPECT_EQ(ValidateError(long_direction).key_path(), "shadowers[0].focal_direction");
  Scenario no_distance = s;
  no_distance.shadowers[0].initial_distance = 0.0;
  EXPECT_EQ(ValidateError(no_distance).key_path(), "shadowers[0].distance");
  Scenario unicycle = s;
  unicycle.shadowers[0].kinematics = Kinematics::kUnicycle;
  unicycle.shadowers[0].safety_radius = 0.5;
  EXPECT_EQ(ValidateError(unicycle).key_path(), "shadowers[0].kinematics");
}

TEST(ValidateScenarioTest, NamesKeyValueAndRuleWithoutALine) {
  Scenario s = CodeBuiltScenario();
  s.shadowers[0].gains.alpha = -1;
  const ScenarioError e = ValidateError(s);
  EXPECT_EQ(e.key_path(), "shadowers[0].gains.alpha");
  EXPECT_EQ(e.value(), "-1");
  EXPECT_EQ(e.rule(), "must be > 0");
  EXPECT_EQ(e.where().line, 0);
  EXPECT_STREQ(e.what(), "shadowers[0].gains.alpha = -1: must be > 0");
}

TEST(ValidateScenarioTest, ChecksEveryRangeRule) {
  struct Case {
    std::function<void(Scenario*)> breaks;
    std::string key_path;
    std::string rule;
  };
  const double nan = std::nan("");
  const std::vector<Case> cases = {
      {[](Scenario* s) { s->version = 2; }, "version", "unsupported format version; must be 1"},
      {[](Scenario* s) { s->name = "a b"; }, "name", "must match [A-Za-z0-9_.-]+"},
      {[](Scenario* s) { s->eta = -1; }, "eta", "must be >= 0"},
      {[](Scenario* s) { s->capture_radius = 0; }, "capture_radius", "must be > 0"},
      {[](Scenario* s) { s->integration.step_s = 0; }, "integration.step", "must be > 0"},
      {[](Scenario* s) { s->integration.t_max_s = 0.001; }, "integration.t_max",
       "must be >= integration.step = 0.01"},
      {[](Scenario* s) { s->integration.record_interval_s = -1; }, "integration.record_interval",
       "must be > 0"},
      {[](Scenario* s) { s->integration.abs_tol = 0; }, "integration.abs_tol", "must be > 0"},
      {[](Scenario* s) { s->integration.rel_tol = 0; }, "integration.rel_tol", "must be > 0"},
      {[](Scenario* s) { s->shadowees.clear(); }, "shadowees", "must list at least one shadowee"},
      {[](Scenario* s) { s->shadowees[0].id = ""; }, "shadowees[0].id",
       "must match [A-Za-z][A-Za-z0-9_]* and be at most 63 characters"},
      {[nan](Scenario* s) { s->shadowees[0].initial_position.y() = nan; },
       "shadowees[0].position[1]", "must be finite"},
      {[](Scenario* s) { s->shadowees[0].target.x() = HUGE_VAL; }, "shadowees[0].target[0]",
       "must be finite"},
      {[](Scenario* s) { s->shadowees[0].target_radius = -1; }, "shadowees[0].target_radius",
       "must be >= 0"},
      {[](Scenario* s) { s->shadowees[0].gains.beta = -1; }, "shadowees[0].gains.beta",
       "must be >= 0"},
      {[](Scenario* s) { s->shadowees[0].gains.delta.y() = 0; }, "shadowees[0].gains.delta[1]",
       "must be > 0"},
      {[](Scenario* s) { s->shadowees[0].safety_radius = -0.1; }, "shadowees[0].safety_radius",
       "must be >= 0"},
      {[](Scenario* s) { s->shadowees[0].max_speed = 0.0; }, "shadowees[0].max_speed",
       "must be > 0"},
      {[](Scenario* s) { s->shadowers[0].chases = 1; }, "shadowers[0].chases",
       "must be the index of a shadowee, 0 .. 0"},
      {[](Scenario* s) { s->shadowers[0].initial_r = 0; }, "shadowers[0].r", "must be > 0"},
      {[nan](Scenario* s) { s->shadowers[0].initial_theta = nan; }, "shadowers[0].theta",
       "must be finite"},
      {[](Scenario* s) { s->shadowers[0].gains.gamma = 0; }, "shadowers[0].gains.gamma",
       "must be > 0"},
      {[](Scenario* s) {
         s->obstacles.push_back({"rock", {-50, -50}, -1});
       },
       "obstacles[0].radius", "must be >= 0"},
      {[](Scenario* s) {
         s->shadowers[0].kinematics = Kinematics::kUnicycle;
         s->shadowers[0].safety_radius = 1;
         s->shadowers[0].unicycle.look_ahead = 0;
       },
       "shadowers[0].look_ahead", "must be > 0"},
      {[](Scenario* s) {
         s->shadowees[0].kinematics = Kinematics::kUnicycle;
         s->shadowees[0].safety_radius = 1;
         s->shadowees[0].unicycle.max_turn_rate = -1.0;
       },
       "shadowees[0].max_turn_rate", "must be > 0"},
      {[nan](Scenario* s) {
         s->shadowees[0].kinematics = Kinematics::kUnicycle;
         s->shadowees[0].safety_radius = 1;
         s->shadowees[0].unicycle.heading = nan;
       },
       "shadowees[0].heading", "must be finite"},
      {[](Scenario* s) {
         s->shadowers[0].kinematics = Kinematics::kUnicycle;
         s->shadowers[0].safety_radius = 0.05;
       },
       "shadowers[0].safety_radius",
       "must be >= look_ahead = 0.1 for a unicycle robot: its body lies within look_ahead of its "
       "control point, whose clearance the law keeps (docs/MATH.md F)"},
      {[](Scenario* s) { s->shadowers[0].kinematics = static_cast<Kinematics>(7); },
       "shadowers[0].kinematics", "must be one of: holonomic, unicycle"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE("case " + std::to_string(i) + ": " + cases[i].key_path);
    Scenario s = CodeBuiltScenario();
    cases[i].breaks(&s);
    const ScenarioError e = ValidateError(s);
    EXPECT_EQ(e.key_path(), cases[i].key_path);
    EXPECT_EQ(e.rule(), cases[i].rule);
  }
}

TEST(ValidateScenarioTest, ShadoweeGammaIsNotChecked) {
  // γ belongs to the shadower's singularity term of (5); a shadowee's value is unused.
  Scenario s = CodeBuiltScenario();
  s.shadowees[0].gains.gamma = -5;
  EXPECT_NO_THROW(ValidateScenario(s));
}

TEST(ValidateScenarioTest, ReportsTheSourceFileWhenKnown) {
  Scenario s = CodeBuiltScenario();
  s.source = "from-network";
  s.eta = -1;
  EXPECT_STREQ(ValidateError(s).what(), "from-network: eta = -1: must be >= 0");
}

// ---------------------------------------------------------------------------------------------
// Values quoted in messages are printable and short, whatever bytes the file holds.

TEST(PrintableTextTest, KeepsPrintableAsciiAndUtf8) {
  EXPECT_EQ(PrintableText("shadowers[0].gains = {alpha: 1}"), "shadowers[0].gains = {alpha: 1}");
  EXPECT_EQ(PrintableText("θ é ≥ \xF0\x9F\x98\x80"), "θ é ≥ \xF0\x9F\x98\x80");  // 2, 3, 4 bytes
  EXPECT_EQ(PrintableText(R"(C:\dir)"), R"(C:\dir)");  // a backslash is kept
  EXPECT_EQ(PrintableText(""), "");
}

TEST(PrintableTextTest, EscapesControlCharactersAsHex) {
  EXPECT_EQ(PrintableText(std::string("a\0b", 3)), R"(a\x00b)");
  EXPECT_EQ(PrintableText("\x01\t\n\r\x1B\x7F"), R"(\x01\x09\x0a\x0d\x1b\x7f)");
}

TEST(PrintableTextTest, EscapesEveryByteOfInvalidUtf8) {
  EXPECT_EQ(PrintableText("\xFF\xFE"), R"(\xff\xfe)");
  EXPECT_EQ(PrintableText("\x80x"), R"(\x80x)");                        // stray continuation byte
  EXPECT_EQ(PrintableText("ab\xC3"), R"(ab\xc3)");                      // cut sequence at the end
  EXPECT_EQ(PrintableText("\xC3("), R"(\xc3()");                        // bad continuation
  EXPECT_EQ(PrintableText("\xC0\xAF"), R"(\xc0\xaf)");                  // overlong '/'
  EXPECT_EQ(PrintableText("\xE0\x80\xAF"), R"(\xe0\x80\xaf)");          // overlong, 3 bytes
  EXPECT_EQ(PrintableText("\xED\xA0\x80"), R"(\xed\xa0\x80)");          // surrogate U+D800
  EXPECT_EQ(PrintableText("\xF4\x90\x80\x80"), R"(\xf4\x90\x80\x80)");  // above U+10FFFF
  EXPECT_EQ(PrintableText("\xF8\x88\x80\x80\x80"), R"(\xf8\x88\x80\x80\x80)");
}

TEST(PrintableTextTest, EscapesInvisibleUnicodeAsCodePoints) {
  EXPECT_EQ(PrintableText("\xC2\x85"), R"(\u0085)");  // NEL, a C1 control
  EXPECT_EQ(PrintableText("a\xE2\x80\xAE"
                          "b"),
            R"(a\u202eb)");  // right-to-left override
  EXPECT_EQ(PrintableText("\xE2\x80\x8B\xE2\x80\xA8"), R"(\u200b\u2028)");
  EXPECT_EQ(PrintableText("\xEF\xBB\xBF"
                          "id"),
            R"(\ufeffid)");                                       // byte-order mark
  EXPECT_EQ(PrintableText("\xF3\xA0\x81\x81"), R"(\U000e0041)");  // tag letter A
}

TEST(PrintableTextTest, CutsLongTextAfter60CharactersWithAnEllipsis) {
  EXPECT_EQ(kMaxQuotedChars, 60u);
  EXPECT_EQ(PrintableText(std::string(60, 'a')), std::string(60, 'a'));
  EXPECT_EQ(PrintableText(std::string(61, 'a')), std::string(60, 'a') + "…");
  EXPECT_EQ(PrintableText(std::string(100000, 'a')), std::string(60, 'a') + "…");
  // Characters, not bytes: 70 θ (140 bytes) keep 60 of them.
  std::string thetas;
  for (int i = 0; i < 70; ++i) thetas += "θ";
  EXPECT_EQ(PrintableText(thetas), thetas.substr(0, 120) + "…");
  // An escape counts as the characters it is written with and is never cut.
  EXPECT_EQ(PrintableText(std::string(58, 'a') + "\x01"), std::string(58, 'a') + "…");
  EXPECT_EQ(PrintableText(std::string(56, 'a') + "\x01"), std::string(56, 'a') + R"(\x01)");
  EXPECT_EQ(PrintableText("\x01\x02", 5), R"(\x01…)");
  EXPECT_EQ(PrintableText(std::string(1000, 'a'), kNoCharLimit), std::string(1000, 'a'));
}

TEST(PrintableTextTest, IsIdempotent) {
  std::mt19937 rng(7);  // fixed seed: deterministic
  std::uniform_int_distribution<int> byte(0, 255);
  for (int trial = 0; trial < 200; ++trial) {
    std::string text(static_cast<std::size_t>(trial), '\0');
    for (char& c : text) c = static_cast<char>(byte(rng));
    const std::string once = PrintableText(text);
    EXPECT_EQ(NotPrintable(once), "") << once;
    EXPECT_EQ(PrintableText(once), once);
    const std::string whole = PrintableText(text, kNoCharLimit);
    EXPECT_EQ(NotPrintable(whole), "") << whole;
    EXPECT_EQ(PrintableText(whole, kNoCharLimit), whole);
  }
}

TEST(ScenarioErrorTest, QuotesThePrintableValue) {
  const ScenarioError e({"f.yaml", 2, 7}, "name", "bad\x01\xFF" + std::string(100, 'x'),
                        "must match [A-Za-z0-9_.-]+");
  const std::string value = R"(bad\x01\xff)" + std::string(49, 'x') + "…";
  EXPECT_EQ(e.value(), value);
  EXPECT_EQ(std::string(e.what()), "f.yaml:2:7: name = " + value + ": must match [A-Za-z0-9_.-]+");
  // Key path, rule and file name are escaped but not cut.
  const ScenarioError f({"dir\x1B/f.yaml", 0, 0}, "a\x7F", "", std::string(80, 'r') + "\xFE");
  EXPECT_EQ(f.key_path(), R"(a\x7f)");
  EXPECT_EQ(f.rule(), std::string(80, 'r') + R"(\xfe)");
  EXPECT_EQ(f.where().file, "dir\x1B/f.yaml");  // as given
  EXPECT_EQ(std::string(f.what()), R"(dir\x1b/f.yaml: a\x7f: )" + std::string(80, 'r') + R"(\xfe)");
}

TEST(ScenarioLoaderTest, BinaryContentIsQuotedEscapedAndCut) {
  // A binary blob that yaml-cpp reads as one plain scalar (the top level is not a map).
  const std::string png =
      "\x89PNG\x1A\x01\x7F\xFF\xFE"
      "\xC3\xA9\xC3(" +
      std::string(40, 'A');
  const ScenarioError e = LoadError(png + "\n", "blob.yaml");
  const std::string what = e.what();
  EXPECT_EQ(NotPrintable(what), "") << what;
  EXPECT_NE(what.find(R"(found a scalar (\x89PNG\x1a\x01\x7f\xff\xfeé\xc3()" +
                      std::string(27, 'A') + "…)"),
            std::string::npos)
      << what;
  // yaml-cpp puts the offending character of an escape into its own message: escaped too.
  const ScenarioError escape = LoadError("name: \"a\\\x01\"\n");
  EXPECT_NE(std::string(escape.what()).find(R"(unknown escape character: \x01)"), std::string::npos)
      << escape.what();
  // A key made of binary bytes, in the key path.
  const ScenarioError key = LoadError("version: 1\n\"\\xFF\x7F\": 1\n");
  EXPECT_EQ(NotPrintable(key.what()), "") << key.what();
}

TEST(ScenarioLoaderTest, LongRenderedValuesEndInAnEllipsis) {
  // Many short multi-byte items: cut by characters, not bytes, and marked as cut.
  std::string list = "[";
  for (int i = 0; i < 40; ++i) list += std::string(i == 0 ? "" : ", ") + "θθ";
  list += "]";
  const ScenarioError e = LoadError("version: 1\nname: " + list + "\n");
  // 60 characters: "[", 14 items "θθ, " (4 characters each) and "θθ,"; then "…".
  std::string shown = "[";
  for (int i = 0; i < 14; ++i) shown += "θθ, ";
  EXPECT_EQ(e.value(), shown + "θθ,…");
  EXPECT_EQ(NotPrintable(e.what()), "") << e.what();
}

// ---------------------------------------------------------------------------------------------
// Robustness: nothing the file holds may crash the loader or escape as another exception.

TEST(ScenarioLoaderRobustnessTest, EveryTruncationAndSeededMutationIsAScenarioErrorOrValid) {
  const std::string original = ReadAll(SourcePath("deploy/scenarios/paper-scenario-2.yaml"));
  ASSERT_FALSE(original.empty());
  auto load = [](const std::string& text) {
    try {
      LoadScenarioString(text, "fuzz.yaml");
    } catch (const ScenarioError& e) {
      // The alphabet holds \x01 and \xff: no raw byte of the file may reach the message.
      EXPECT_EQ(NotPrintable(e.what()), "") << e.what() << "\n" << text;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a ScenarioError: " << e.what() << "\n" << text;
    }
  };
  for (std::size_t n = 0; n <= original.size(); ++n) load(original.substr(0, n));

  std::mt19937 rng(20240601);  // fixed seed: deterministic
  const std::string alphabet = "{}[]:,-#&*!|>'\"%@`?\n\t .0123456789eE+abcxyz\x01\xff";
  std::uniform_int_distribution<std::size_t> pick_char(0, alphabet.size() - 1);
  std::uniform_int_distribution<std::size_t> pick_pos(0, original.size() - 1);
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = original;
    const int edits = 1 + trial % 4;
    for (int k = 0; k < edits; ++k) text[pick_pos(rng)] = alphabet[pick_char(rng)];
    load(text);
  }
}

TEST(FormatNumberTest, ShortestRoundTrip) {
  EXPECT_EQ(FormatNumber(200), "200");
  EXPECT_EQ(FormatNumber(0.01), "0.01");
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(kPi / 2), "1.5707963267948966");
  EXPECT_EQ(FormatNumber(1e-10), "1e-10");
  EXPECT_EQ(FormatNumber(std::nan("")), ".nan");
  EXPECT_EQ(FormatNumber(-HUGE_VAL), "-.inf");
  EXPECT_EQ(FormatPoint(Vec2(25, -0.5)), "(25, -0.5)");
}

}  // namespace
}  // namespace mocam::core
