// The strict reader of fleet files (docs/ROBOTS.md). The YAML rules (one document, known
// distinct keys, plain finite numbers) are the scenario's (core::StrictYamlReader); the schema
// and the rules of a ROS 2 robot are here, the checks against a scenario in fleet_validation.cc.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <regex>
#include <set>

#include "common/core/scenario_loader.h"
#include "common/core/strict_yaml.h"
#include "common/runtime/fleet.h"
#include "common/runtime/fleet_summary.h"

namespace mocam::runtime {
namespace {

using core::Bound;
using core::Child;
using core::Keys;
using core::KindOf;
using core::Printable;
using core::Render;

const Keys kTopLevelKeys = {"coordinator", "recorder", "discovery_server", "robots"};
const Keys kHostKeys = {"host"};
const Keys kRobotKeys = {"plant", "host", "command", "pose", "simulated"};
const Keys kCommandKeys = {"topic", "type", "frame", "frame_id"};
const Keys kPoseKeys = {"topic", "type", "frame_id", "origin"};
const Keys kSimulatedKeys = {"rate_hz",
                             "max_acceleration",
                             "max_angular_acceleration",
                             "position_noise",
                             "heading_noise",
                             "cmd_timeout_ms",
                             "seed",
                             "path"};
const Keys kPathKeys = {"shape", "center", "radius", "width", "spacing", "speed"};
const Keys kCircleKeys = {"shape", "center", "radius", "speed"};
const Keys kLawnMowerKeys = {"shape", "width", "spacing", "speed"};

const char* const kTwist = "geometry_msgs/msg/Twist";
const char* const kTwistStamped = "geometry_msgs/msg/TwistStamped";
const char* const kPoseStamped = "geometry_msgs/msg/PoseStamped";
const char* const kOdometry = "nav_msgs/msg/Odometry";

/// rmw_fastrtps names the DDS topic "rt" + the ROS 2 name, and a DDS topic name is at most 255
/// characters (RMW_TOPIC_MAX_NAME_LENGTH).
constexpr std::size_t kMaxRosTopicLength = 255 - 2;
/// Longest header.frame_id accepted (tf2 frame names are short words such as "odom").
constexpr std::size_t kMaxFrameIdLength = 255;
constexpr double kMaxRate_hz = 1000.0;
constexpr double kMaxCmdTimeout_ms = 600000.0;
constexpr double kMaxSeed = 4294967295.0;

/// Empty if `topic` is a fully qualified ROS 2 topic name as rmw_validate_full_topic_name and
/// the ROS 2 naming rules accept it; else the rule it breaks.
std::string TopicNameFault(const std::string& topic) {
  if (topic.empty()) return "must not be empty";
  if (topic.front() != '/') {
    return "must be an absolute ROS 2 name starting with '/' (e.g. /tb3_1/cmd_vel); relative "
           "and '~' names are not resolved";
  }
  if (topic.size() == 1) return "must name a topic below '/' (e.g. /tb3_1/cmd_vel)";
  if (topic.size() > kMaxRosTopicLength) {
    return "is longer than " + std::to_string(kMaxRosTopicLength) +
           " characters (the DDS topic \"rt\" + name is at most 255)";
  }
  for (const char c : topic) {
    const auto u = static_cast<unsigned char>(c);
    if (!(std::isalnum(u) || c == '_' || c == '/') || u >= 0x80) {
      return "may hold only the characters A-Z, a-z, 0-9, '_' and '/'";
    }
  }
  if (topic.back() == '/') return "must not end with '/'";
  if (topic.find("//") != std::string::npos) return "must not contain '//' (an empty token)";
  if (topic.find("__") != std::string::npos) {
    return "must not contain '__' (repeated underscores are reserved in ROS 2 names)";
  }
  for (std::size_t i = 0; i + 1 < topic.size(); ++i) {
    if (topic[i] == '/' && std::isdigit(static_cast<unsigned char>(topic[i + 1]))) {
      return "a token (between '/') must not start with a digit";
    }
  }
  return "";
}

class FleetParser : public core::StrictYamlReader {
 public:
  using core::StrictYamlReader::StrictYamlReader;

  void Parse(const std::string& text, Fleet* fleet) {
    const YAML::Node root = LoadDocument(text, "a map with at least the key robots");
    try {
      ParseRoot(root, fleet);
    } catch (const YAML::Exception& e) {
      // Not expected (every access is type-checked first); reported as bad input, never a crash.
      Fail(e.mark, "", "", "cannot read the fleet file: " + e.msg);
    }
  }

 private:
  void ParseRoot(const YAML::Node& root, Fleet* fleet) {
    if (!root.IsMap()) {
      Fail(root.Mark(), "", "",
           std::string("the top level must be a map with the key robots (and optionally "
                       "coordinator, recorder, discovery_server); found ") +
               KindOf(root) + " (" + Render(root) + ")");
    }
    Record("", root.Mark());
    ExpectMap(root, "", kTopLevelKeys, "the fleet");
    fleet->coordinator_host = RoleHost(root, "coordinator");
    fleet->recorder_host = RoleHost(root, "recorder");
    fleet->discovery_server_host = RoleHost(root, "discovery_server");
    const YAML::Node robots = Require(root, "", "robots");
    if (!robots.IsMap()) {
      Fail("robots", Render(robots),
           std::string("must be a map of robot id to its embodiment (use {} for none), not ") +
               KindOf(robots));
    }
    std::set<std::string> seen;
    for (const auto& kv : robots) {
      const YAML::Node& key = kv.first;
      if (!key.IsScalar()) {
        Fail(key.Mark(), Child("robots", Render(key)), "",
             "a robot id must be a plain string (the id of a robot of the scenario)");
      }
      const std::string id = key.Scalar();
      const std::string path = Child("robots", Printable(id));
      static const std::regex kIdPattern("[A-Za-z][A-Za-z0-9_]*");
      if (id.size() > core::kMaxIdLength || !std::regex_match(id, kIdPattern)) {
        Fail(key.Mark(), path, "",
             "a robot id must match [A-Za-z][A-Za-z0-9_]* and be at most 63 characters");
      }
      if (!seen.insert(id).second) {
        Fail(key.Mark(), path, "", "duplicate robot; each robot may appear once");
      }
      const YAML::Node& value = kv.second;
      Record(path, value.IsNull() || value.Mark().is_null() ? key.Mark() : value.Mark());
      fleet->robots[id] = ReadRobot(value, path);
    }
    CheckTopicsDistinct(*fleet);
  }

  std::optional<std::string> RoleHost(const YAML::Node& root, const std::string& role) {
    const YAML::Node n = Get(root, role);
    if (!n.IsDefined()) return std::nullopt;
    ExpectMap(n, role, kHostKeys, "where the " + role + " runs");
    return Host(Require(n, role, "host"), Child(role, "host"));
  }

  std::string Host(const YAML::Node& n, const std::string& path) const {
    static const std::regex kHost("h([1-9]|[1-5][0-9]|6[0-4])");
    std::string host = Text(n, path);
    if (!std::regex_match(host, kHost)) {
      Fail(path, Printable(host), "must be a test-bed host h1..h64 (docs/TESTBED.md)");
    }
    return host;
  }

  std::string Topic(const YAML::Node& n, const std::string& path) const {
    std::string topic = Text(n, path);
    if (const std::string fault = TopicNameFault(topic); !fault.empty()) {
      Fail(path, Printable(topic), fault);
    }
    return topic;
  }

  std::string FrameId(const YAML::Node& n, const std::string& path) const {
    std::string frame_id = Text(n, path);
    bool printable = !frame_id.empty() && frame_id.size() <= kMaxFrameIdLength;
    for (const char c : frame_id) printable = printable && c > ' ' && c < 0x7f;
    if (!printable) {
      Fail(path, Printable(frame_id),
           "must be a frame name of 1 to 255 printable ASCII characters without spaces");
    }
    return frame_id;
  }

  /// A whole number in [lo, hi].
  double Whole(const YAML::Node& n, const std::string& path, double lo, double hi,
               const std::string& rule) const {
    const double value = Number(n, path, Bound::kAny);
    if (value != std::floor(value) || value < lo || value > hi) {
      Fail(path, core::FormatNumber(value), rule);
    }
    return value;
  }

  FleetRobot ReadRobot(const YAML::Node& n, const std::string& path) {
    ExpectMap(n, path, kRobotKeys, "a robot's embodiment");
    FleetRobot robot;
    if (const YAML::Node v = Get(n, "plant"); v.IsDefined()) {
      const std::string plant = Text(v, Child(path, "plant"));
      if (plant == "sim") {
        robot.plant = PlantType::kSim;
      } else if (plant == "ros2") {
        robot.plant = PlantType::kRos2;
      } else if (plant == "observed") {
        robot.plant = PlantType::kObserved;
      } else {
        Fail(Child(path, "plant"), Printable(plant), "must be one of: sim, ros2, observed");
      }
    }
    if (const YAML::Node v = Get(n, "host"); v.IsDefined()) {
      robot.host = Host(v, Child(path, "host"));
    }

    const YAML::Node pose = Get(n, "pose");
    if (robot.plant == PlantType::kSim) {
      if (pose.IsDefined()) {
        Fail(Child(path, "pose"), Render(pose),
             "only a ros2 or observed robot reads its pose from a topic; a sim robot is "
             "simulated inside its agent");
      }
    } else if (!pose.IsDefined()) {
      Fail(Child(path, "pose"), "",
           std::string("required key is missing for ") +
               (robot.plant == PlantType::kRos2 ? "a ros2" : "an observed") +
               " robot: its pose source {topic, type}");
    } else {
      robot.pose = ReadPose(pose, Child(path, "pose"));
    }

    const YAML::Node command = Get(n, "command");
    if (robot.plant == PlantType::kRos2) {
      if (!command.IsDefined()) {
        Fail(Child(path, "command"), "",
             "required key is missing for a ros2 robot: its velocity command interface "
             "{topic, type, frame}");
      }
      robot.command = ReadCommand(command, Child(path, "command"), robot.pose->frame_id);
    } else if (command.IsDefined()) {
      Fail(Child(path, "command"), Render(command),
           robot.plant == PlantType::kSim
               ? "only a ros2 robot is commanded over a topic; a sim robot is simulated inside "
                 "its agent"
               : "an observed robot is never commanded (mocam only reads its pose); use plant: "
                 "ros2 for a robot mocam drives");
    }

    const YAML::Node simulated = Get(n, "simulated");
    if (robot.plant == PlantType::kSim) {
      if (simulated.IsDefined()) {
        Fail(Child(path, "simulated"), Render(simulated),
             "describes the stand-in process of a ros2 or observed robot (mocam run "
             "--simulate-robots); a sim robot is simulated inside its agent");
      }
    } else if (simulated.IsDefined()) {
      ReadSimulated(simulated, Child(path, "simulated"), robot.plant, &robot.simulated);
    }
    if (robot.plant == PlantType::kObserved && !robot.simulated.path) {
      Fail(Child(Child(path, "simulated"), "path"), "",
           "required key is missing for an observed robot: the prescribed path its stand-in "
           "drives under mocam run --simulate-robots (shape circle or lawn_mower)");
    }
    return robot;
  }

  PoseSource ReadPose(const YAML::Node& n, const std::string& path) {
    ExpectMap(n, path, kPoseKeys, "a pose source");
    PoseSource pose;
    pose.topic = Topic(Require(n, path, "topic"), Child(path, "topic"));
    const std::string type_path = Child(path, "type");
    const std::string type = Text(Require(n, path, "type"), type_path);
    if (type == kPoseStamped) {
      pose.type = PoseType::kPoseStamped;
    } else if (type == kOdometry) {
      pose.type = PoseType::kOdometry;
    } else {
      Fail(type_path, Printable(type),
           std::string("must be one of: ") + kPoseStamped + ", " + kOdometry +
               " (the full ROS 2 type name pkg/msg/Type)");
    }
    if (const YAML::Node v = Get(n, "frame_id"); v.IsDefined()) {
      pose.frame_id = FrameId(v, Child(path, "frame_id"));
    }
    if (const YAML::Node v = Get(n, "origin"); v.IsDefined()) {
      const std::string origin_path = Child(path, "origin");
      if (!v.IsSequence() || v.size() != 3) {
        Fail(origin_path, Render(v),
             "must be a list [x, y, yaw] of 3 numbers (m, m, rad): where the pose frame's origin "
             "lies in the scenario's world frame");
      }
      double xyyaw[3];
      for (std::size_t i = 0; i < 3; ++i) {
        Record(core::Item(origin_path, i), v[i].Mark());
        xyyaw[i] = Number(v[i], core::Item(origin_path, i), Bound::kAny);
      }
      pose.origin = Pose2{xyyaw[0], xyyaw[1], xyyaw[2]};
    }
    return pose;
  }

  CommandInterface ReadCommand(const YAML::Node& n, const std::string& path,
                               const std::string& pose_frame_id) {
    ExpectMap(n, path, kCommandKeys, "a velocity command interface");
    CommandInterface command;
    command.topic = Topic(Require(n, path, "topic"), Child(path, "topic"));
    const std::string type_path = Child(path, "type");
    const std::string type = Text(Require(n, path, "type"), type_path);
    if (type == kTwist) {
      command.type = CommandType::kTwist;
    } else if (type == kTwistStamped) {
      command.type = CommandType::kTwistStamped;
    } else {
      Fail(type_path, Printable(type),
           std::string("must be one of: ") + kTwist + ", " + kTwistStamped +
               " (the full ROS 2 type name pkg/msg/Type)");
    }
    const std::string frame_path = Child(path, "frame");
    const YAML::Node frame = Get(n, "frame");
    if (!frame.IsDefined()) {
      Fail(frame_path, "",
           "required key is missing: body (forward speed linear.x and turn rate angular.z of a "
           "differential drive) or world (linear.x, linear.y of a holonomic robot)");
    }
    const std::string frame_name = Text(frame, frame_path);
    if (frame_name == "body") {
      command.frame = CommandFrame::kBody;
    } else if (frame_name == "world") {
      command.frame = CommandFrame::kWorld;
    } else {
      Fail(frame_path, Printable(frame_name), "must be one of: body, world");
    }
    if (const YAML::Node v = Get(n, "frame_id"); v.IsDefined()) {
      if (command.type != CommandType::kTwistStamped) {
        Fail(Child(path, "frame_id"), Render(v),
             std::string("only a ") + kTwistStamped + " has a header.frame_id; a " + kTwist +
                 " has none");
      }
      command.frame_id = FrameId(v, Child(path, "frame_id"));
    } else {
      command.frame_id = command.frame == CommandFrame::kBody ? "base_link" : pose_frame_id;
    }
    return command;
  }

  void ReadSimulated(const YAML::Node& n, const std::string& path, PlantType plant,
                     SimulatedRobot* sim) {
    ExpectMap(n, path, kSimulatedKeys, "the stand-in of mocam run --simulate-robots");
    if (const YAML::Node v = Get(n, "rate_hz"); v.IsDefined()) {
      sim->rate_hz = Number(v, Child(path, "rate_hz"), Bound::kPositive);
      if (sim->rate_hz > kMaxRate_hz) {
        Fail(Child(path, "rate_hz"), core::FormatNumber(sim->rate_hz), "must be <= 1000 Hz");
      }
    }
    if (const YAML::Node v = Get(n, "max_acceleration"); v.IsDefined()) {
      sim->max_acceleration = Number(v, Child(path, "max_acceleration"), Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "max_angular_acceleration"); v.IsDefined()) {
      sim->max_angular_acceleration =
          Number(v, Child(path, "max_angular_acceleration"), Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "position_noise"); v.IsDefined()) {
      sim->position_noise = Number(v, Child(path, "position_noise"), Bound::kNonNegative);
    }
    if (const YAML::Node v = Get(n, "heading_noise"); v.IsDefined()) {
      sim->heading_noise = Number(v, Child(path, "heading_noise"), Bound::kNonNegative);
    }
    if (const YAML::Node v = Get(n, "cmd_timeout_ms"); v.IsDefined()) {
      sim->cmd_timeout_s = Whole(v, Child(path, "cmd_timeout_ms"), 1.0, kMaxCmdTimeout_ms,
                                 "must be a whole number of ms, 1..600000") /
                           1000.0;
    }
    if (const YAML::Node v = Get(n, "seed"); v.IsDefined()) {
      sim->seed = static_cast<unsigned>(
          Whole(v, Child(path, "seed"), 0.0, kMaxSeed, "must be a whole number, 0..4294967295"));
    }
    if (const YAML::Node v = Get(n, "path"); v.IsDefined()) {
      if (plant != PlantType::kObserved) {
        Fail(Child(path, "path"), Render(v),
             "only an observed robot's stand-in drives a prescribed path; a ros2 robot's stand-in "
             "moves as its commands say");
      }
      sim->path = ReadPath(v, Child(path, "path"));
    }
  }

  PrescribedPath ReadPath(const YAML::Node& n, const std::string& path) {
    ExpectMap(n, path, kPathKeys, "a prescribed path");
    PrescribedPath p;
    const std::string shape_path = Child(path, "shape");
    const std::string shape = Text(Require(n, path, "shape"), shape_path);
    if (shape == "circle") {
      p.shape = PrescribedPath::Shape::kCircle;
    } else if (shape == "lawn_mower") {
      p.shape = PrescribedPath::Shape::kLawnMower;
    } else {
      Fail(shape_path, Printable(shape), "must be one of: circle, lawn_mower");
    }
    const Keys& keys = p.shape == PrescribedPath::Shape::kCircle ? kCircleKeys : kLawnMowerKeys;
    for (const auto& kv : n) {
      const std::string key = kv.first.Scalar();
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
        Fail(Child(path, key), Render(kv.second),
             "not a key of a " + shape + " path; its keys: " + core::Join(keys));
      }
    }
    if (p.shape == PrescribedPath::Shape::kCircle) {
      p.center = Pair(Require(n, path, "center"), Child(path, "center"), Bound::kAny, "[x, y]");
      p.radius = Number(Require(n, path, "radius"), Child(path, "radius"), Bound::kPositive);
    } else {
      p.width = Number(Require(n, path, "width"), Child(path, "width"), Bound::kPositive);
      p.spacing = Number(Require(n, path, "spacing"), Child(path, "spacing"), Bound::kPositive);
    }
    if (const YAML::Node v = Get(n, "speed"); v.IsDefined()) {
      p.speed = Number(v, Child(path, "speed"), Bound::kPositive);
    }
    return p;
  }

  /// Two endpoints on one topic would be one DDS topic written by two robots, or read as two.
  void CheckTopicsDistinct(const Fleet& fleet) const {
    std::map<std::string, std::string> user_of;  // topic → key path of its first use
    const auto claim = [&](const std::string& topic, const std::string& path) {
      const auto [it, fresh] = user_of.emplace(topic, path);
      if (!fresh) {
        Fail(path, Printable(topic),
             "already used by " + it->second +
                 "; every command and pose topic of the fleet "
                 "must be distinct");
      }
    };
    for (const auto& [id, robot] : fleet.robots) {
      const std::string path = Child("robots", id);
      if (robot.command) claim(robot.command->topic, Child(Child(path, "command"), "topic"));
      if (robot.pose) claim(robot.pose->topic, Child(Child(path, "pose"), "topic"));
    }
  }
};

}  // namespace

Fleet ParseFleet(const std::string& text, const std::string& file) {
  Fleet fleet;
  fleet.file = file.empty() ? "<string>" : file;
  fleet.where = core::SourceMap(fleet.file);
  FleetParser(fleet.file, &fleet.where).Parse(text, &fleet);
  return fleet;
}

Fleet LoadFleetFile(const std::string& path) {
  return ParseFleet(core::ReadConfigFile(path, "fleet"), path);
}

}  // namespace mocam::runtime
