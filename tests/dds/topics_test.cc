// Topic names of a run.

#include "common/dds/topics.h"

#include <gtest/gtest.h>

namespace mocam::dds {
namespace {

TEST(Topics, StateTopicPerRobot) {
  EXPECT_EQ(RobotStateTopic("r1"), "rt/mocam/robot/r1/state");
  EXPECT_EQ(RobotIdOfStateTopic("rt/mocam/robot/hunter_3/state"), "hunter_3");
  EXPECT_FALSE(RobotIdOfStateTopic("rt/mocam/robot//state").has_value());
  EXPECT_FALSE(RobotIdOfStateTopic("rt/mocam/robot/a/b/state").has_value());
  EXPECT_FALSE(RobotIdOfStateTopic("rt/mocam/scenario").has_value());
}

TEST(Topics, StageAndResumeTopicsPerRobotAreNotStateTopics) {
  EXPECT_EQ(RobotStageTopic("r1"), "rt/mocam/robot/r1/stage");
  EXPECT_EQ(RobotResumeTopic("hunter_3"), "rt/mocam/robot/hunter_3/resume");
  EXPECT_FALSE(RobotIdOfStateTopic(RobotStageTopic("r1")).has_value());
  EXPECT_FALSE(RobotIdOfStateTopic(RobotResumeTopic("r1")).has_value());
  EXPECT_THROW(RobotStageTopic("1r"), std::invalid_argument);
  EXPECT_EQ(RobotCmdVelTopic("prey"), "rt/mocam/robot/prey/cmd_vel");
  EXPECT_EQ(RobotPoseTopic("prey"), "rt/mocam/robot/prey/pose");
  EXPECT_FALSE(RobotIdOfStateTopic(RobotCmdVelTopic("r1")).has_value());
  EXPECT_FALSE(RobotIdOfStateTopic(RobotPoseTopic("r1")).has_value());
  EXPECT_THROW(RobotCmdVelTopic("a/b"), std::invalid_argument);
  EXPECT_THROW(RobotPoseTopic(""), std::invalid_argument);
}

TEST(Topics, RobotIdsAreRos2NameTokens) {
  for (const char* ok : {"a", "r1", "Prey_2", "x_"}) EXPECT_TRUE(IsValidRobotId(ok)) << ok;
  for (const char* bad : {"", "1r", "_r", "r-1", "r 1", "r/1", "r.1", "é"}) {
    EXPECT_FALSE(IsValidRobotId(bad)) << bad;
    EXPECT_THROW(RobotStateTopic(bad), std::invalid_argument) << bad;
  }
  EXPECT_TRUE(IsValidRobotId(std::string(64, 'a')));
  EXPECT_FALSE(IsValidRobotId(std::string(65, 'a')));
}

TEST(Topics, FixedTopicsUseTheRos2Prefix) {
  for (std::string_view t : {kScenarioTopic, kRunControlTopic, kProcessStatusTopic}) {
    EXPECT_EQ(t.substr(0, 9), "rt/mocam/");
  }
}

}  // namespace
}  // namespace mocam::dds
