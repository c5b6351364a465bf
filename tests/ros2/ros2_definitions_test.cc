// common/ros2/definitions.h: the embedded .msg texts, their concatenation in rosbag2's form, and
// the DDS↔ROS 2 type and topic name mappings (no DDS). tests/ros2/check_definitions.js parses
// the same concatenations with Foxglove's parser.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "common/ros2/definitions.h"

namespace mocam::ros2 {
namespace {

// The checked-in .msg file of `ros_type` ("pkg/msg/Type"); tests run in the source directory.
std::string MsgFile(const std::string& ros_type) {
  const std::string pkg = ros_type.substr(0, ros_type.find('/'));
  const std::string path =
      pkg == "mocam" ? "ros2/" + ros_type + ".msg" : "ros2/upstream/" + ros_type + ".msg";
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// rosbag2's delimiter before a dependency: its writer names it "pkg/Type" (no "/msg/").
std::string Delimiter(const std::string& ros_type) {
  const std::string name =
      ros_type.substr(0, ros_type.find('/')) + "/" + ros_type.substr(ros_type.rfind('/') + 1);
  return "\n" + std::string(80, '=') + "\nMSG: " + name + "\n";
}

TEST(Ros2DefinitionsTest, EmbedsEveryMessageOfTheRepository) {
  const std::vector<std::string> known = KnownRosTypes();
  for (const char* type : {"mocam/msg/Vec2",
                           "mocam/msg/RobotGains",
                           "mocam/msg/UnicycleBody",
                           "mocam/msg/Shadowee",
                           "mocam/msg/Shadower",
                           "mocam/msg/Obstacle",
                           "mocam/msg/IntegrationSettings",
                           "mocam/msg/Scenario",
                           "mocam/msg/RobotState",
                           "mocam/msg/RunControl",
                           "mocam/msg/RejectCounters",
                           "mocam/msg/ProcessStatus",
                           "builtin_interfaces/msg/Time",
                           "std_msgs/msg/Header",
                           "geometry_msgs/msg/Vector3",
                           "geometry_msgs/msg/Twist",
                           "geometry_msgs/msg/TwistStamped",
                           "geometry_msgs/msg/Point",
                           "geometry_msgs/msg/Quaternion",
                           "geometry_msgs/msg/Pose",
                           "geometry_msgs/msg/PoseStamped",
                           "geometry_msgs/msg/PoseWithCovariance",
                           "geometry_msgs/msg/TwistWithCovariance",
                           "nav_msgs/msg/Odometry"}) {
    EXPECT_NE(std::find(known.begin(), known.end(), type), known.end()) << type;
    EXPECT_TRUE(ConcatenatedDefinition(type).has_value()) << type;
  }
  EXPECT_EQ(known.size(), 24u);
  EXPECT_TRUE(std::is_sorted(known.begin(), known.end()));
}

TEST(Ros2DefinitionsTest, AMessageOfPrimitivesIsItsFileUnchanged) {
  for (const char* type : {"mocam/msg/RobotState", "mocam/msg/RunControl", "mocam/msg/Vec2",
                           "builtin_interfaces/msg/Time", "geometry_msgs/msg/Vector3"}) {
    EXPECT_EQ(ConcatenatedDefinition(type), MsgFile(type)) << type;
  }
}

TEST(Ros2DefinitionsTest, DependenciesFollowDepthFirstEachOnceInRosbag2Order) {
  // rosbag2 appends a message's dependencies in sorted order, each followed by its own.
  std::string expected = MsgFile("mocam/msg/Scenario");
  for (const char* dep : {"mocam/msg/IntegrationSettings", "mocam/msg/Obstacle", "mocam/msg/Vec2",
                          "mocam/msg/Shadowee", "mocam/msg/RobotGains", "mocam/msg/UnicycleBody",
                          "mocam/msg/Shadower"}) {
    expected += Delimiter(dep) + MsgFile(dep);
  }
  EXPECT_EQ(ConcatenatedDefinition("mocam/msg/Scenario"), expected);

  expected = MsgFile("mocam/msg/ProcessStatus") + Delimiter("mocam/msg/RejectCounters") +
             MsgFile("mocam/msg/RejectCounters");
  EXPECT_EQ(ConcatenatedDefinition("mocam/msg/ProcessStatus"), expected);
}

TEST(Ros2DefinitionsTest, UpstreamTypesResolvePackageQualifiedAndBareNames) {
  // Odometry.msg names std_msgs/Header and geometry_msgs/PoseWithCovariance; Pose.msg names
  // bare Point and Quaternion of its own package.
  std::string expected = MsgFile("nav_msgs/msg/Odometry");
  for (const char* dep :
       {"geometry_msgs/msg/PoseWithCovariance", "geometry_msgs/msg/Pose", "geometry_msgs/msg/Point",
        "geometry_msgs/msg/Quaternion", "geometry_msgs/msg/TwistWithCovariance",
        "geometry_msgs/msg/Twist", "geometry_msgs/msg/Vector3", "std_msgs/msg/Header",
        "builtin_interfaces/msg/Time"}) {
    expected += Delimiter(dep) + MsgFile(dep);
  }
  EXPECT_EQ(ConcatenatedDefinition("nav_msgs/msg/Odometry"), expected);
}

TEST(Ros2DefinitionsTest, UnknownOrMisspelledTypesHaveNoDefinition) {
  for (const char* type :
       {"", "mocam", "mocam/msg", "mocam/RobotState", "mocam/msg/Robotstate",
        "mocam/msg/RobotState/", "/mocam/msg/RobotState", "mocam::msg::dds_::RobotState_",
        "sensor_msgs/msg/Imu", "mocam/msg/RobotState.msg"}) {
    EXPECT_EQ(ConcatenatedDefinition(type), std::nullopt) << "'" << type << "'";
  }
}

TEST(Ros2DefinitionsTest, DdsTypeNamesMapBothWays) {
  EXPECT_EQ(RosTypeOfDdsType("mocam::msg::dds_::RobotState_"), "mocam/msg/RobotState");
  EXPECT_EQ(RosTypeOfDdsType("geometry_msgs::msg::dds_::TwistStamped_"),
            "geometry_msgs/msg/TwistStamped");
  EXPECT_EQ(RosTypeOfDdsType("example_interfaces::srv::dds_::AddTwoInts_Request_"),
            "example_interfaces/srv/AddTwoInts_Request");
  EXPECT_EQ(DdsTypeOfRosType("mocam/msg/RobotState"), "mocam::msg::dds_::RobotState_");
  EXPECT_EQ(DdsTypeOfRosType("nav_msgs/msg/Odometry"), "nav_msgs::msg::dds_::Odometry_");
  for (const std::string& type : KnownRosTypes()) {
    const std::optional<std::string> dds = DdsTypeOfRosType(type);
    ASSERT_TRUE(dds.has_value()) << type;
    EXPECT_EQ(RosTypeOfDdsType(*dds), type);
  }
}

TEST(Ros2DefinitionsTest, MalformedDdsTypeNamesAreRejected) {
  for (const char* dds :
       {"", "RobotState", "mocam::msg::RobotState", "mocam::msg::dds_::RobotState",
        "mocam::msg::dds_::_", "mocam::msg::dds_::", "mocam::dds_::RobotState_",
        "x::mocam::msg::dds_::RobotState_", "mocam::msg::dds_::dds_::RobotState_",
        "Mocam::msg::dds_::RobotState_", "mocam::msg::dds_::robotState_",
        "mocam::msg::dds_::Robot State_", "mocam:msg::dds_::RobotState_",
        "mocam::msg::dds_::RobotState_::", "mocam/msg/RobotState"}) {
    EXPECT_EQ(RosTypeOfDdsType(dds), std::nullopt) << "'" << dds << "'";
  }
  for (const char* ros :
       {"", "mocam", "mocam/RobotState", "mocam/msg/RobotState/", "/mocam/msg/RobotState",
        "mocam//RobotState", "Mocam/msg/RobotState", "mocam/msg/robot_state",
        "mocam/msg/Robot-State", "a/b/c/D", "mocam::msg::dds_::RobotState_"}) {
    EXPECT_EQ(DdsTypeOfRosType(ros), std::nullopt) << "'" << ros << "'";
  }
}

TEST(Ros2DefinitionsTest, TopicNamesMapBothWays) {
  EXPECT_EQ(RosTopicOfDdsTopic("rt/mocam/scenario"), "/mocam/scenario");
  EXPECT_EQ(RosTopicOfDdsTopic("rt/mocam/robot/p1/state"), "/mocam/robot/p1/state");
  EXPECT_EQ(RosTopicOfDdsTopic("rt/odom"), "/odom");
  EXPECT_EQ(DdsTopicOfRosTopic("/mocam/scenario"), "rt/mocam/scenario");
  EXPECT_EQ(DdsTopicOfRosTopic("mocam/run_control"), "rt/mocam/run_control");
  for (const char* dds : {"rt/mocam/scenario", "rt/a", "rt/robot1/cmd_vel"}) {
    const std::optional<std::string> ros = RosTopicOfDdsTopic(dds);
    ASSERT_TRUE(ros.has_value()) << dds;
    EXPECT_EQ(DdsTopicOfRosTopic(*ros), dds);
  }
  // Not ROS 2 topics: no rt/ prefix (rq/, rr/ are services), nothing after it, or a double slash.
  for (const char* dds : {"", "rt", "rt/", "rt//mocam", "mocam/scenario", "/mocam/scenario",
                          "rq/add_two_intsRequest", "RT/mocam", "xrt/mocam"}) {
    EXPECT_EQ(RosTopicOfDdsTopic(dds), std::nullopt) << "'" << dds << "'";
  }
}

}  // namespace
}  // namespace mocam::ros2
