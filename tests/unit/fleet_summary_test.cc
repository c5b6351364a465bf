// Tests of the fleet's text for `mocam validate --fleet` and `mocam run` (runtime/fleet_summary.h).

#include "common/runtime/fleet_summary.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/core/scenario_loader.h"

namespace mocam::runtime {
namespace {

std::string SourcePath(const std::string& relative) {
  return std::string(MOCAM_SOURCE_DIR) + "/" + relative;
}

TEST(FleetSummaryTest, OneLinePerScenarioRobotThenTheHosts) {
  const core::Scenario scenario =
      core::LoadScenarioFile(SourcePath("tests/fleets/scenarios/realtime-mixed.yaml"));
  const Fleet fleet = LoadFleetFile(SourcePath("tests/fleets/good/every-key.yaml"));
  const std::string f = fleet.file;
  EXPECT_EQ(DescribeFleet(fleet, scenario),
            "fleet " + f +
                ": 2 ros2, 2 observed, 2 sim\n"
                "  prey_a: observed; pose geometry_msgs/msg/PoseStamped frame_id world on "
                "/walker/pose\n"
                "  prey_b: observed; pose nav_msgs/msg/Odometry frame_id odom on /mower/odom; "
                "host h4\n"
                "  hunter_u: ros2; command geometry_msgs/msg/TwistStamped body frame_id "
                "base_footprint on /tb3_1/cmd_vel; pose nav_msgs/msg/Odometry frame_id odom on "
                "/tb3_1/odom, origin (0.5, -2, 1.5707963267948966); host h3\n"
                "  hunter_h: ros2; command geometry_msgs/msg/Twist world on /omni/cmd_vel; pose "
                "geometry_msgs/msg/PoseStamped frame_id map on /omni/pose\n"
                "  hunter_free: sim (simulated inside its agent); host h5\n"
                "  hunter_u_free_turn: sim (simulated inside its agent)\n"
                "  coordinator: host h1\n"
                "  recorder: host h2\n"
                "  discovery_server: host h64\n");
  EXPECT_EQ(AwaitedPoses(fleet, scenario),
            (std::vector<std::string>{"prey_a on /walker/pose", "prey_b on /mower/odom",
                                      "hunter_u on /tb3_1/odom", "hunter_h on /omni/pose"}));
  // In the scenario's order, not the file's.
  EXPECT_EQ(NonSimRobotIds(fleet, scenario),
            (std::vector<std::string>{"prey_a", "prey_b", "hunter_u", "hunter_h"}));
}

TEST(FleetSummaryTest, AnEmptyFleetIsAllSim) {
  const core::Scenario scenario =
      core::LoadScenarioFile(SourcePath("deploy/scenarios/paper-scenario-1.yaml"));
  const Fleet fleet = ParseFleet("robots: {}\n", "f.yaml");
  EXPECT_EQ(DescribeFleet(fleet, scenario),
            "fleet f.yaml: 0 ros2, 0 observed, 2 sim\n"
            "  prey: sim (simulated inside its agent)\n"
            "  hunter: sim (simulated inside its agent)\n");
  EXPECT_TRUE(AwaitedPoses(fleet, scenario).empty());
  EXPECT_TRUE(NonSimRobotIds(fleet, scenario).empty());
}

TEST(FleetSummaryTest, RosTypeNames) {
  EXPECT_STREQ(RosTypeName(CommandType::kTwist), "geometry_msgs/msg/Twist");
  EXPECT_STREQ(RosTypeName(CommandType::kTwistStamped), "geometry_msgs/msg/TwistStamped");
  EXPECT_STREQ(RosTypeName(PoseType::kPoseStamped), "geometry_msgs/msg/PoseStamped");
  EXPECT_STREQ(RosTypeName(PoseType::kOdometry), "nav_msgs/msg/Odometry");
  EXPECT_STREQ(PlantName(PlantType::kObserved), "observed");
}

}  // namespace
}  // namespace mocam::runtime
