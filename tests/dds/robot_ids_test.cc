// Robot ids and indices as the services map them (services/dds/service_support.h): RobotIndex,
// RobotId (through ToWire) read the scenario in place, and must agree with RobotIds' order
// (shadowees, then shadowers) for every robot.

#include <gtest/gtest.h>

#include "common/core/scenario_loader.h"
#include "services/dds/service_support.h"

namespace mocam::services {
namespace {

TEST(RobotIdsTest, IndexAndWireIdFollowRobotIdsOrder) {
  const core::Scenario scenario =
      core::LoadScenarioFile(MOCAM_SOURCE_DIR "/deploy/scenarios/eight-robots-obstacles.yaml");
  const std::vector<std::string> ids = RobotIds(scenario);
  ASSERT_EQ(ids.size(), 8u);
  for (int i = 0; i < static_cast<int>(ids.size()); ++i) {
    EXPECT_EQ(RobotIndex(scenario, ids[static_cast<std::size_t>(i)]), i);
    runtime::RobotSample sample;
    sample.robot = i;
    const dds::RobotStateSample wire = ToWire(scenario, sample, false);
    EXPECT_EQ(wire.robot_id, ids[static_cast<std::size_t>(i)]);
    EXPECT_EQ(wire.role,
              i < scenario.num_shadowees() ? dds::RobotRole::kShadowee : dds::RobotRole::kShadower);
  }
  EXPECT_EQ(RobotIndex(scenario, "prey_5"), -1);
  EXPECT_EQ(RobotIndex(scenario, ""), -1);
  EXPECT_EQ(RobotIndex(scenario, "rock_1"), -1);  // an obstacle, not a robot
}

}  // namespace
}  // namespace mocam::services
