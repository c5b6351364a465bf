// `mocam replay` publishes a type mocam does not know (std_msgs/msg/String of the rosbag2
// `talker` fixture) byte for byte under its ROS 2 DDS name, and a reader of that name on the
// replayed topic receives every message of the bag, in order, with the stored bytes; domain 146.
// Also RawType alone: a sample's bytes round-trip through serialize/deserialize.

#include <fastdds/rtps/common/SerializedPayload.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "common/bag/bag.h"
#include "services/dds/raw_type.h"
#include "tests/dds/dds_test_support.h"

extern char** environ;

namespace mocam::services {
namespace {

namespace fdds = eprosima::fastdds::dds;
constexpr int kDomainReplay = 146;
const std::string kTalker = std::string(MOCAM_SOURCE_DIR) + "/tests/data/rosbag2/talker";

TEST(RawType, BytesRoundTrip) {
  RawType type("std_msgs::msg::dds_::String_", 64);
  EXPECT_EQ(std::string(type.getName()), "std_msgs::msg::dds_::String_");
  RawSample in{{0, 1, 0, 0, 3, 0, 0, 0, 'h', 'i', 0, 0}};
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&in)());
  ASSERT_TRUE(type.serialize(&in, &payload));
  EXPECT_EQ(payload.encapsulation, CDR_LE);
  RawSample out;
  ASSERT_TRUE(type.deserialize(&payload, &out));
  EXPECT_EQ(out.bytes, in.bytes);
  RawSample too_short{{0, 1}};
  EXPECT_FALSE(type.serialize(&too_short, &payload));
}

TEST(Replay, AnUnknownTypeArrivesByteForByte) {
  // The bag's messages of /topic, as stored.
  std::vector<std::vector<std::uint8_t>> expected;
  std::uint32_t largest = 0;
  {
    const bag::BagReader reader(kTalker);
    const std::optional<int> topic = reader.TopicIndex("/topic");
    ASSERT_TRUE(topic);
    reader.ForEach({*topic}, [&](const bag::Message& m) {
      expected.push_back(m.data);
      largest = std::max(largest, static_cast<std::uint32_t>(m.data.size()));
      return true;
    });
  }
  ASSERT_EQ(expected.size(), 10u);

  auto participant = dds::test::LocalParticipant("replay_test", kDomainReplay);
  fdds::Topic* topic = participant->GetTopic(
      "rt/topic", fdds::TypeSupport(new RawType("std_msgs::msg::dds_::String_", largest)));
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  fdds::DataReader* reader =
      participant->subscriber(dds::EndpointScope::kRos2)->create_datareader(topic, qos);
  ASSERT_NE(reader, nullptr);

  const std::string log = (std::filesystem::temp_directory_path() / "mocam_replay_test.log");
  std::vector<std::string> args = {MOCAM_BINARY,
                                   "replay",
                                   kTalker,
                                   "--topics",
                                   "/topic",
                                   "--rate",
                                   "10",
                                   "--wait-for-readers",
                                   "20",
                                   "--domain",
                                   std::to_string(kDomainReplay)};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  ASSERT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);

  std::vector<std::vector<std::uint8_t>> received;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (received.size() < expected.size() && std::chrono::steady_clock::now() < deadline) {
    RawSample s;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&s, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) received.push_back(s.bytes);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "see " << log;
  participant->subscriber(dds::EndpointScope::kRos2)->delete_datareader(reader);
  EXPECT_EQ(received, expected);
}

}  // namespace
}  // namespace mocam::services
