// Tests of the fleet file reader and its checks against a scenario (common/runtime/fleet.h):
// the catalogue of bad files in tests/fleets/bad (each with its exact message), the good files
// in tests/fleets/good and deploy/fleets read into the structs they describe.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/core/scenario_loader.h"
#include "common/runtime/fleet.h"

namespace mocam::runtime {
namespace {

namespace fs = std::filesystem;

std::string SourcePath(const std::string& relative) {
  return (fs::path(MOCAM_SOURCE_DIR) / relative).generic_string();
}

const std::string kBadDir = SourcePath("tests/fleets/bad");
const std::string kGoodDir = SourcePath("tests/fleets/good");
const std::string kDeployDir = SourcePath("deploy/fleets");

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

/// The text after `prefix` on the first comment line of `path` that starts with it, or "".
std::string HeaderValue(const std::string& path, const std::string& prefix) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  while (std::getline(in, line) && line.rfind('#', 0) == 0) {
    if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
  }
  return "";
}

/// The fleet at `path`, checked against the scenario its "# scenario: " line names (if any).
Fleet LoadAndCheck(const std::string& path) {
  Fleet fleet = LoadFleetFile(path);
  const std::string scenario = HeaderValue(path, "# scenario: ");
  if (!scenario.empty()) ValidateFleetAgainst(fleet, core::LoadScenarioFile(SourcePath(scenario)));
  return fleet;
}

void Replace(std::string* text, const std::string& from, const std::string& to) {
  for (std::size_t at = text->find(from); at != std::string::npos; at = text->find(from, at)) {
    text->replace(at, from.size(), to);
    at += to.size();
  }
}

Fleet Parse(const std::string& text) { return ParseFleet(text, "test.yaml"); }

/// The message of the error ParseFleet raises on `text` (a test failure if it raises none).
std::string ParseError(const std::string& text) {
  try {
    Parse(text);
  } catch (const core::ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

// ---------------------------------------------------------------------------------------------
// The bad-file catalogue: the first line of each file is "# expect: " and the message after the
// file name; the scenario's path in it reads SCENARIO.

class BadFleetFileTest : public testing::TestWithParam<std::string> {};

TEST_P(BadFleetFileTest, RejectedWithExactMessage) {
  const std::string path = GetParam();
  const std::string expected = HeaderValue(path, "# expect: ");
  ASSERT_FALSE(expected.empty()) << path << ": first line must be '# expect: <message>'";
  try {
    LoadAndCheck(path);
    FAIL() << path << " was accepted";
  } catch (const core::ScenarioError& e) {
    std::string what = e.what();
    const std::string scenario = HeaderValue(path, "# scenario: ");
    if (!scenario.empty()) Replace(&what, SourcePath(scenario), "SCENARIO");
    EXPECT_EQ(what, path + expected);
    EXPECT_EQ(e.where().file, path);
    EXPECT_GT(e.where().line, 0) << what;
    EXPECT_GT(e.where().column, 0) << what;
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

INSTANTIATE_TEST_SUITE_P(Catalogue, BadFleetFileTest, testing::ValuesIn(YamlFilesIn(kBadDir)),
                         TestNameOf);

TEST(BadFleetCatalogueTest, HasAtLeast60Files) {
  EXPECT_GE(YamlFilesIn(kBadDir).size(), 60u) << kBadDir;
}

// ---------------------------------------------------------------------------------------------
// Good files.

class GoodFleetFileTest : public testing::TestWithParam<std::string> {};

TEST_P(GoodFleetFileTest, LoadsAndMatchesItsScenario) {
  const std::string path = GetParam();
  EXPECT_NO_THROW(LoadAndCheck(path)) << path;
}

INSTANTIATE_TEST_SUITE_P(Good, GoodFleetFileTest, testing::ValuesIn(YamlFilesIn(kGoodDir)),
                         TestNameOf);

class DeployFleetFileTest : public testing::TestWithParam<std::string> {};

TEST_P(DeployFleetFileTest, NamesItsScenarioAndMatchesIt) {
  const std::string path = GetParam();
  ASSERT_FALSE(HeaderValue(path, "# scenario: ").empty())
      << path << ": a deployed fleet names its scenario in a '# scenario: ' line";
  try {
    const Fleet fleet = LoadAndCheck(path);
    EXPECT_TRUE(fleet.HasRos2Robots()) << path;
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Deploy, DeployFleetFileTest, testing::ValuesIn(YamlFilesIn(kDeployDir)),
                         TestNameOf);

TEST(FleetLoaderTest, EveryKeyReadIntoTheStructs) {
  const Fleet fleet = LoadFleetFile(SourcePath("tests/fleets/good/every-key.yaml"));
  EXPECT_EQ(fleet.coordinator_host, "h1");
  EXPECT_EQ(fleet.recorder_host, "h2");
  EXPECT_EQ(fleet.discovery_server_host, "h64");
  ASSERT_EQ(fleet.robots.size(), 5u);
  EXPECT_TRUE(fleet.HasRos2Robots());

  const FleetRobot& u = fleet.robots.at("hunter_u");
  EXPECT_EQ(u.plant, PlantType::kRos2);
  EXPECT_EQ(u.host, "h3");
  ASSERT_TRUE(u.command && u.pose);
  EXPECT_EQ(u.command->topic, "/tb3_1/cmd_vel");
  EXPECT_EQ(u.command->type, CommandType::kTwistStamped);
  EXPECT_EQ(u.command->frame, CommandFrame::kBody);
  EXPECT_EQ(u.command->frame_id, "base_footprint");
  EXPECT_EQ(u.pose->topic, "/tb3_1/odom");
  EXPECT_EQ(u.pose->type, PoseType::kOdometry);
  EXPECT_EQ(u.pose->frame_id, "odom");
  EXPECT_EQ(u.pose->origin.x, 0.5);
  EXPECT_EQ(u.pose->origin.y, -2.0);
  EXPECT_EQ(u.pose->origin.yaw, 1.5707963267948966);
  EXPECT_EQ(u.simulated.rate_hz, 30.0);
  EXPECT_EQ(u.simulated.max_acceleration, 0.5);
  EXPECT_EQ(u.simulated.max_angular_acceleration, 3.2);
  EXPECT_EQ(u.simulated.position_noise, 0.01);
  EXPECT_EQ(u.simulated.heading_noise, 0.02);
  EXPECT_EQ(u.simulated.cmd_timeout_s, 0.25);
  EXPECT_EQ(u.simulated.seed, 4294967295u);
  EXPECT_FALSE(u.simulated.path);

  const FleetRobot& h = fleet.robots.at("hunter_h");
  EXPECT_EQ(h.plant, PlantType::kRos2);
  EXPECT_FALSE(h.host);
  ASSERT_TRUE(h.command && h.pose);
  EXPECT_EQ(h.command->type, CommandType::kTwist);
  EXPECT_EQ(h.command->frame, CommandFrame::kWorld);
  EXPECT_EQ(h.command->frame_id, "map");  // a world command's default: the pose's frame
  EXPECT_EQ(h.pose->type, PoseType::kPoseStamped);
  EXPECT_EQ(h.pose->frame_id, "map");
  EXPECT_EQ(h.pose->origin.x, 0.0);
  EXPECT_EQ(h.pose->origin.yaw, 0.0);

  const FleetRobot& a = fleet.robots.at("prey_a");
  EXPECT_EQ(a.plant, PlantType::kObserved);
  EXPECT_FALSE(a.command);
  ASSERT_TRUE(a.pose);
  EXPECT_EQ(a.pose->frame_id, "world");
  ASSERT_TRUE(a.simulated.path);
  EXPECT_EQ(a.simulated.path->shape, PrescribedPath::Shape::kCircle);
  EXPECT_EQ(a.simulated.path->center, core::Vec2(3.0, 1.0));
  EXPECT_EQ(a.simulated.path->radius, 1.5);
  EXPECT_EQ(a.simulated.path->speed, 0.1);
  EXPECT_EQ(a.simulated.rate_hz, 50.0);

  const FleetRobot& b = fleet.robots.at("prey_b");
  EXPECT_EQ(b.host, "h4");
  ASSERT_TRUE(b.simulated.path);
  EXPECT_EQ(b.simulated.path->shape, PrescribedPath::Shape::kLawnMower);
  EXPECT_EQ(b.simulated.path->width, 3.0);
  EXPECT_EQ(b.simulated.path->spacing, 0.5);
  EXPECT_EQ(b.simulated.path->speed, PrescribedPath{}.speed);

  const FleetRobot& free = fleet.robots.at("hunter_free");
  EXPECT_EQ(free.plant, PlantType::kSim);
  EXPECT_EQ(free.host, "h5");
  EXPECT_FALSE(free.command);
  EXPECT_FALSE(free.pose);

  // Where each value was read, for the checks against the scenario.
  EXPECT_EQ(fleet.where.Find("robots.hunter_u.command.frame").line, 10);
  EXPECT_EQ(fleet.where.Find("robots.prey_b.simulated.path.width").line, 34);
}

TEST(FleetLoaderTest, DefaultsOfAnRos2RobotAndOfUnlistedRobots) {
  const Fleet fleet = LoadFleetFile(SourcePath("tests/fleets/good/defaults.yaml"));
  const FleetRobot& h = fleet.robots.at("hunter_h");
  ASSERT_TRUE(h.command && h.pose);
  EXPECT_EQ(h.pose->frame_id, "world");
  EXPECT_EQ(h.command->frame_id, "world");
  const SimulatedRobot defaults;
  EXPECT_EQ(h.simulated.rate_hz, defaults.rate_hz);
  EXPECT_EQ(h.simulated.cmd_timeout_s, defaults.cmd_timeout_s);
  EXPECT_EQ(h.simulated.seed, defaults.seed);
  EXPECT_EQ(fleet.robots.at("hunter_u").plant, PlantType::kSim);
  EXPECT_EQ(fleet.robots.at("hunter_free").plant, PlantType::kSim);
  // A robot the file does not list is simulated inside its agent.
  EXPECT_EQ(fleet.Robot("prey_a").plant, PlantType::kSim);
  EXPECT_FALSE(fleet.Robot("prey_a").host);
  EXPECT_EQ(fleet.Robot("hunter_h").plant, PlantType::kRos2);
  EXPECT_FALSE(fleet.coordinator_host);
}

TEST(FleetLoaderTest, BodyCommandFrameIdDefaultsToBaseLink) {
  const Fleet fleet = Parse(
      "robots:\n  r:\n    plant: ros2\n"
      "    command: {topic: /r/cmd_vel, type: geometry_msgs/msg/TwistStamped, frame: body}\n"
      "    pose: {topic: /r/odom, type: nav_msgs/msg/Odometry, frame_id: odom}\n");
  EXPECT_EQ(fleet.robots.at("r").command->frame_id, "base_link");
}

TEST(FleetLoaderTest, OnlySimRobotsAreNotRos2) {
  EXPECT_FALSE(Parse("robots: {a: {}, b: {plant: sim, host: h2}}\n").HasRos2Robots());
  EXPECT_FALSE(Parse("robots: {}\n").HasRos2Robots());
  EXPECT_TRUE(Parse("robots:\n  a:\n    plant: observed\n"
                    "    pose: {topic: /a, type: geometry_msgs/msg/PoseStamped}\n"
                    "    simulated: {path: {shape: circle, center: [0, 0], radius: 1}}\n")
                  .HasRos2Robots());
}

/// A ros2 robot whose command topic is `topic`.
std::string WithCommandTopic(const std::string& topic) {
  return "robots:\n  r:\n    plant: ros2\n    command: {topic: '" + topic +
         "', type: geometry_msgs/msg/Twist, frame: world}\n"
         "    pose: {topic: /r/pose, type: geometry_msgs/msg/PoseStamped}\n";
}

TEST(FleetLoaderTest, TopicNamesAsRosAcceptsThem) {
  for (const char* topic :
       {"/cmd_vel", "/tb3_1/cmd_vel", "/_hidden/cmd_vel", "/a/b/c/d", "/A9_b/Z", "/x_/y"}) {
    EXPECT_NO_THROW(Parse(WithCommandTopic(topic))) << topic;
  }
  // "rt" + the name fits the 255 characters of a DDS topic name exactly.
  const std::string longest = "/" + std::string(252, 'a');
  EXPECT_NO_THROW(Parse(WithCommandTopic(longest)));
  EXPECT_NE(ParseError(WithCommandTopic(longest + "a")).find("is longer than 253 characters"),
            std::string::npos);
}

TEST(FleetLoaderTest, EveryByteOutsideTheTopicAlphabetIsRefused) {
  for (int c = 1; c < 256; ++c) {
    const auto ch = static_cast<char>(c);
    if (std::isalnum(c) || ch == '_' || ch == '/' || ch == '\'' || ch == '\n' || ch == '\r') {
      continue;
    }
    const std::string message = ParseError(WithCommandTopic(std::string("/a") + ch + "b"));
    EXPECT_NE(message.find("robots.r.command.topic"), std::string::npos) << c << ": " << message;
  }
}

TEST(FleetLoaderTest, GarbageIsAnErrorNeverACrash) {
  for (const std::string& text :
       {std::string("robots: {a: {plant: ros2, command: [1, 2]}}"), std::string("robots: !!map"),
        std::string("robots: {a: *x}"), std::string("{[1]: 2}"), std::string("robots: {? [a]: 1}"),
        std::string("robots:\n  a:\n    simulated: {path: {shape: circle}}"),
        std::string("\xff\xfe\x00\x01", 4)}) {
    try {
      Parse(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const core::ScenarioError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("test.yaml", 0), 0u) << e.what();
    }
  }
}

TEST(FleetLoaderTest, UnreadableFiles) {
  try {
    LoadFleetFile(SourcePath("tests/fleets/no-such-file.yaml"));
    ADD_FAILURE() << "accepted a missing file";
  } catch (const core::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open the fleet file"), std::string::npos);
  }
  try {
    LoadFleetFile(kBadDir);
    ADD_FAILURE() << "accepted a directory";
  } catch (const core::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory, not a fleet file"), std::string::npos);
  }
  EXPECT_THROW(LoadFleetFile(""), core::ScenarioError);
}

TEST(FleetLoaderTest, DefaultRos2RobotAndDdsTopic) {
  const FleetRobot robot = DefaultRos2Robot("hunter");
  ASSERT_TRUE(robot.command && robot.pose);
  EXPECT_EQ(DdsTopicOf(robot.command->topic), "rt/mocam/robot/hunter/cmd_vel");
  EXPECT_EQ(DdsTopicOf(robot.pose->topic), "rt/mocam/robot/hunter/pose");
  // The default interface is a valid fleet entry.
  EXPECT_NO_THROW(Parse(
      "robots:\n  hunter:\n    plant: ros2\n    command: {topic: " + robot.command->topic +
      ", type: geometry_msgs/msg/Twist, frame: world}\n    pose: {topic: " + robot.pose->topic +
      ", type: geometry_msgs/msg/PoseStamped}\n"));
}

}  // namespace
}  // namespace mocam::runtime
