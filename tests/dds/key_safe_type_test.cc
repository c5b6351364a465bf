// dds::KeySafeType: the generated getKey, callable from several threads at once.

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "common/dds/message_types.h"

namespace mocam::dds {
namespace {

using eprosima::fastrtps::rtps::InstanceHandle_t;

// ProcessStatus is keyed by process name (RobotState has no key).
msg::ProcessStatus StatusOf(const std::string& process_name) {
  msg::ProcessStatus s;
  s.process_name(process_name);
  s.run_id(7);
  return s;
}

InstanceHandle_t KeyOf(eprosima::fastdds::dds::TopicDataType& type, msg::ProcessStatus& s) {
  InstanceHandle_t h;
  EXPECT_TRUE(type.getKey(&s, &h, false));
  return h;
}

TEST(KeySafeTypeTest, GivesTheGeneratedTypesHandles) {
  msg::ProcessStatusPubSubType generated;
  KeySafeType<msg::ProcessStatusPubSubType> safe;
  for (const char* id : {"mocam/agent/prey", "mocam/agent/hunter", "mocam/recorder",
                         "mocam/agent/a-robot-id-longer-than-sixteen-bytes"}) {
    msg::ProcessStatus s = StatusOf(id);
    EXPECT_EQ(KeyOf(safe, s), KeyOf(generated, s)) << id;
  }
  EXPECT_STREQ(safe.getName(), generated.getName());  // the same type on the wire
  EXPECT_TRUE(safe.m_isGetKeyDefined);
}

// The generated type keeps the key's buffer and MD5 state in the object; with it this test
// fails (handles of one robot computed with another's bytes: checked when KeySafeType was
// written). Each thread computes its own robot's key on the one shared object.
TEST(KeySafeTypeTest, ConcurrentKeysAreEachThreadsOwn) {
  KeySafeType<msg::ProcessStatusPubSubType> shared;
  const std::array<std::string, 4> ids = {"mocam/agent/prey", "mocam/agent/hunter",
                                          "mocam/coordinator", "mocam/recorder"};
  std::array<InstanceHandle_t, 4> expected;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    msg::ProcessStatus s = StatusOf(ids[i]);
    msg::ProcessStatusPubSubType alone;
    expected[i] = KeyOf(alone, s);
  }
  std::atomic<int> wrong{0};
  std::atomic<bool> go{false};
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    threads.emplace_back([&, i] {
      msg::ProcessStatus s = StatusOf(ids[i]);
      while (!go.load()) std::this_thread::yield();
      for (int k = 0; k < 200000; ++k) {
        InstanceHandle_t h;
        shared.getKey(&s, &h, false);
        if (!(h == expected[i])) ++wrong;
      }
    });
  }
  go.store(true);
  for (auto& t : threads) t.join();
  EXPECT_EQ(wrong.load(), 0);
}

// RobotState has no key and a bounded size: what Fast DDS 2.x requires for data-sharing.
TEST(KeySafeTypeTest, RobotStateIsKeylessAndBounded) {
  msg::RobotStatePubSubType state;
  EXPECT_FALSE(state.m_isGetKeyDefined);
  EXPECT_TRUE(state.is_bounded());
}

}  // namespace
}  // namespace mocam::dds
