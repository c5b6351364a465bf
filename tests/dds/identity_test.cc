// Participant names (who published a sample) and their parsing.

#include "common/dds/identity.h"

#include <gtest/gtest.h>

namespace mocam::dds {
namespace {

TEST(Identity, NamesOfEveryRole) {
  EXPECT_EQ(AgentParticipantName("r1"), "mocam/agent/r1");
  EXPECT_EQ(ParticipantName({ProcessRole::kCoordinator, "", ""}), "mocam/coordinator");
  EXPECT_EQ(ParticipantName({ProcessRole::kRecorder, "", "2"}), "mocam/recorder/2");
  EXPECT_EQ(ParticipantName({ProcessRole::kLauncher, "", ""}), "mocam/launcher");
}

TEST(Identity, RefusesIdentitiesThatCannotBeNamed) {
  EXPECT_THROW(AgentParticipantName(""), std::invalid_argument);
  EXPECT_THROW(AgentParticipantName("r/1"), std::invalid_argument);
  EXPECT_THROW(ParticipantName({ProcessRole::kCoordinator, "r1", ""}), std::invalid_argument);
  EXPECT_THROW(ParticipantName({ProcessRole::kRecorder, "", "a b"}), std::invalid_argument);
}

TEST(Identity, ParseIsTheInverse) {
  const ProcessIdentity ids[] = {{ProcessRole::kAgent, "hunter_2", ""},
                                 {ProcessRole::kCoordinator, "", ""},
                                 {ProcessRole::kRecorder, "", "x-1"},
                                 {ProcessRole::kLauncher, "", ""}};
  for (const auto& id : ids) {
    auto parsed = ParseParticipantName(ParticipantName(id));
    ASSERT_TRUE(parsed.has_value()) << ParticipantName(id);
    EXPECT_EQ(*parsed, id);
  }
  for (const char* bad :
       {"", "mocam", "mocam/", "mocam/agent", "mocam/agent/", "mocam/agent/1x", "mocam/pilot",
        "ros/agent/r1", "mocam/agent/r1/extra", "mocam/coordinatorX"}) {
    EXPECT_FALSE(ParseParticipantName(bad).has_value()) << bad;
  }
}

}  // namespace
}  // namespace mocam::dds
