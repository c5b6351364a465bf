// dds::KeySafeType over the generated types, none of which has a key.

#include <gtest/gtest.h>

#include "common/dds/message_types.h"

namespace mocam::dds {
namespace {

// No mocam type has a key (rmw_fastrtps matches only unkeyed topics, docs/DDS.md): Fast DDS
// then never calls getKey, and KeySafeType only forwards the type's name and properties.
TEST(KeySafeTypeTest, NoMocamTypeIsKeyed) {
  EXPECT_FALSE(msg::ScenarioPubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(msg::RobotStatePubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(msg::RunControlPubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(msg::ProcessStatusPubSubType().m_isGetKeyDefined);
  KeySafeType<msg::ProcessStatusPubSubType> safe;
  msg::ProcessStatusPubSubType generated;
  EXPECT_STREQ(safe.getName(), generated.getName());  // the same type on the wire
  EXPECT_FALSE(safe.m_isGetKeyDefined);
  EXPECT_EQ(safe.m_typeSize, generated.m_typeSize);
}

// RobotState has no key and a bounded size: what Fast DDS 2.x requires for data-sharing.
TEST(KeySafeTypeTest, RobotStateIsKeylessAndBounded) {
  msg::RobotStatePubSubType state;
  EXPECT_FALSE(state.m_isGetKeyDefined);
  EXPECT_TRUE(state.is_bounded());
}

}  // namespace
}  // namespace mocam::dds
