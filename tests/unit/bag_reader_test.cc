// BagReader on bags that `ros2 bag` itself wrote (tests/data/rosbag2, from ros2/rosbag2): the
// expected values are those of each bag's metadata.yaml, cross-checked with the sqlite3 shell
// (COUNT, MIN and MAX of messages.timestamp per topic). FormatInfo against ros2 bag info's text.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/bag/bag.h"

namespace mocam::bag {
namespace {

namespace fs = std::filesystem;

fs::path Fixture(const std::string& name) {
  return fs::path(MOCAM_SOURCE_DIR) / "tests/data/rosbag2" / name;
}

struct ExpectedTopic {
  std::string name;
  std::string type;
  std::uint64_t count;
};

void ExpectTopics(const BagInfo& info, const std::vector<ExpectedTopic>& expected) {
  ASSERT_EQ(info.topics.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(info.topics[i].topic.name, expected[i].name) << i;
    EXPECT_EQ(info.topics[i].topic.type, expected[i].type) << i;
    EXPECT_EQ(info.topics[i].topic.serialization_format, "cdr") << i;
    EXPECT_EQ(info.topics[i].message_count, expected[i].count) << i;
  }
}

TEST(RosbagFixtures, CdrTestVersion7) {
  const BagReader r(Fixture("cdr_test"));
  const BagInfo& info = r.info();
  EXPECT_EQ(info.version, 7);
  EXPECT_FALSE(info.from_database);
  EXPECT_EQ(info.storage_identifier, "sqlite3");
  EXPECT_EQ(info.relative_file_paths, std::vector<std::string>{"cdr_test_0.db3"});
  EXPECT_EQ(info.starting_time_ns, 1586406456763032325);
  EXPECT_EQ(info.duration_ns, 151137181);
  EXPECT_EQ(info.message_count, 7u);
  EXPECT_EQ(info.ros_distro, "");  // version 7 has no ros_distro key
  ExpectTopics(info, {{"/array_topic", "test_msgs/msg/Arrays", 4},
                      {"/test_topic", "test_msgs/msg/BasicTypes", 3}});
  ASSERT_EQ(info.topics[0].topic.offered_qos.size(), 1u);
  const QosProfile& q = info.topics[0].topic.offered_qos[0];
  EXPECT_EQ(q.history, 3);
  EXPECT_EQ(q.depth, 4);
  EXPECT_EQ(q.reliability, 1);
  EXPECT_EQ(q.durability, 1);
  EXPECT_EQ(q.deadline_ns, 0);
  EXPECT_EQ(q.liveliness, 1);
  EXPECT_FALSE(q.avoid_ros_namespace_conventions);

  ASSERT_EQ(r.definitions().size(), 2u);
  const auto basic = r.Definition("test_msgs/msg/BasicTypes");
  ASSERT_TRUE(basic.has_value());
  EXPECT_EQ(basic->encoding, "ros2msg");
  EXPECT_EQ(basic->text.size(), 240u);
  EXPECT_EQ(basic->text.rfind("bool bool_value\nbyte byte_value\n", 0), 0u);
  EXPECT_EQ(r.Definition("test_msgs/msg/Arrays")->text.size(), 2462u);

  // sqlite3: ORDER BY timestamp gives topic ids 1 2 1 2 1 2 2 (1 = /test_topic, 52 bytes;
  // 2 = /array_topic, 696 bytes), the first at 1586406456763032325, the last at …914169506.
  const std::vector<int> topics = {1, 0, 1, 0, 1, 0, 0};
  std::vector<Message> seen;
  r.ForEach({}, [&](const Message& m) {
    seen.push_back(m);
    return true;
  });
  ASSERT_EQ(seen.size(), 7u);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].topic, topics[i]) << i;
    EXPECT_EQ(seen[i].data.size(), topics[i] == 1 ? 52u : 696u) << i;
    ASSERT_GE(seen[i].data.size(), 4u);
    EXPECT_EQ(seen[i].data[1], 1) << "CDR little-endian encapsulation";
    if (i > 0) {
      EXPECT_LE(seen[i - 1].receive_ns, seen[i].receive_ns);
    }
  }
  EXPECT_EQ(seen.front().receive_ns, 1586406456763032325);
  EXPECT_EQ(seen.back().receive_ns, 1586406456914169506);
}

TEST(RosbagFixtures, TalkerVersion4) {
  const BagReader r(Fixture("talker"));
  const BagInfo& info = r.info();
  EXPECT_EQ(info.version, 4);
  EXPECT_FALSE(info.from_database);
  EXPECT_EQ(info.starting_time_ns, 1585866235112411371);
  EXPECT_EQ(info.duration_ns, 4531096768);
  EXPECT_EQ(info.message_count, 20u);
  ExpectTopics(info, {{"/topic", "std_msgs/msg/String", 10},
                      {"/rosout", "rcl_interfaces/msg/Log", 10},
                      {"/parameter_events", "rcl_interfaces/msg/ParameterEvent", 0}});
  EXPECT_EQ(info.topics[1].topic.offered_qos.at(0).lifespan_ns, 10'000'000'000);
  EXPECT_EQ(info.topics[1].topic.offered_qos.at(0).durability, 1);
  // Its database (since rewritten upstream) carries schema 4: definitions with dummy hashes,
  // topics with empty ones.
  EXPECT_EQ(r.Definition("std_msgs/msg/String")->text, "string data");
  EXPECT_EQ(r.Definition("std_msgs/msg/String")->type_description_hash, "hash1");
  EXPECT_EQ(info.topics[0].topic.type_description_hash, "");
  int topic_messages = 0;
  r.ForEach({0}, [&](const Message& m) {
    EXPECT_EQ(m.topic, 0);
    ++topic_messages;
    return true;
  });
  EXPECT_EQ(topic_messages, 10);
}

TEST(RosbagFixtures, TalkerDatabaseAlone) {
  // The .db3 without its metadata.yaml: counts, times and topics (in table order) from the
  // database; QoS from the topics table, whose Fast DDS Foxy "infinite" (2147483647 s,
  // 4294967295 ns) reads as infinite; ros_distro from the schema table.
  const BagReader r(Fixture("talker") / "talker.db3");
  const BagInfo& info = r.info();
  EXPECT_TRUE(info.from_database);
  EXPECT_EQ(info.version, 0);  // no metadata table rows
  EXPECT_EQ(info.ros_distro, "rolling");
  EXPECT_EQ(info.relative_file_paths, std::vector<std::string>{"talker.db3"});
  EXPECT_EQ(info.starting_time_ns, 1585866235112411371);
  EXPECT_EQ(info.duration_ns, 1585866239643508139 - 1585866235112411371);
  EXPECT_EQ(info.message_count, 20u);
  ExpectTopics(info, {{"/rosout", "rcl_interfaces/msg/Log", 10},
                      {"/parameter_events", "rcl_interfaces/msg/ParameterEvent", 0},
                      {"/topic", "std_msgs/msg/String", 10}});
  ASSERT_EQ(info.topics[2].topic.offered_qos.size(), 1u);
  EXPECT_EQ(info.topics[2].topic.offered_qos[0].deadline_ns, -1);
  EXPECT_EQ(info.topics[2].topic.offered_qos[0].liveliness_lease_duration_ns, -1);
  EXPECT_EQ(info.bag_size, 28672u);
  // talker.db3 is in WAL mode: reading it leaves no -wal or -shm file in the repository.
  EXPECT_FALSE(fs::exists(Fixture("talker") / "talker.db3-wal"));
  EXPECT_FALSE(fs::exists(Fixture("talker") / "talker.db3-shm"));
}

TEST(RosbagFixtures, ConvertAVersion5WithoutSchemaTable) {
  const BagReader r(Fixture("convert_a"));
  const BagInfo& info = r.info();
  EXPECT_EQ(info.version, 5);
  EXPECT_FALSE(info.from_database);
  EXPECT_EQ(info.relative_file_paths, std::vector<std::string>{"rewriter_a_0.db3"});
  EXPECT_EQ(info.starting_time_ns, 0);
  EXPECT_EQ(info.duration_ns, 100000000);
  EXPECT_EQ(info.message_count, 150u);
  ExpectTopics(info, {{"a_empty", "test_msgs/msg/Empty", 100},
                      {"b_basictypes", "test_msgs/msg/BasicTypes", 50}});
  const std::vector<QosProfile>& qos = info.topics[0].topic.offered_qos;
  ASSERT_EQ(qos.size(), 2u);
  EXPECT_EQ(qos[0].deadline_ns, -1);  // 9223372036 s 854775807 ns: RMW_DURATION_INFINITE
  EXPECT_EQ(qos[1].depth, 2);
  EXPECT_EQ(qos[1].reliability, 2);
  EXPECT_TRUE(r.definitions().empty());  // schema 2: no message_definitions table
  std::int64_t last = -1;
  std::uint64_t n = 0;
  r.ForEach({}, [&](const Message& m) {
    EXPECT_LE(last, m.receive_ns);
    last = m.receive_ns;
    ++n;
    return true;
  });
  EXPECT_EQ(n, 150u);
  EXPECT_EQ(last, 100000000);
}

TEST(RosbagFixtures, ServiceEventsVersion8) {
  const BagReader r(Fixture("bag_with_topics_and_service_events"));
  const BagInfo& info = r.info();
  EXPECT_EQ(info.version, 8);
  EXPECT_EQ(info.starting_time_ns, 1699345836023194036);
  EXPECT_EQ(info.duration_ns, 70633730);
  EXPECT_EQ(info.message_count, 10u);
  EXPECT_EQ(info.ros_distro, "");
  ExpectTopics(info, {{"/events/write_split", "rosbag2_interfaces/msg/WriteSplitEvent", 0},
                      {"/test_service1/_service_event", "test_msgs/srv/BasicTypes_Event", 4},
                      {"/test_service2/_service_event", "test_msgs/srv/BasicTypes_Event", 4},
                      {"/test_topic1", "test_msgs/msg/Strings", 1},
                      {"/test_topic2", "test_msgs/msg/Strings", 1}});
  EXPECT_EQ(info.topics[3].topic.type_description_hash,
            "RIHS01_eee55533636293ac7c94c62432eedb5777eb849847d2a17b4dcead8c4a20ab32");
  EXPECT_EQ(r.definitions().size(), 3u);
  EXPECT_EQ(r.Definition("test_msgs/msg/Strings")->type_description_hash,
            "RIHS01_eee55533636293ac7c94c62432eedb5777eb849847d2a17b4dcead8c4a20ab32");
}

// No fixture of version 9 (Jazzy's): its metadata.yaml as rosbag2_storage/yaml.hpp encodes it,
// offered_qos_profiles a YAML list with rmw's policy names, over a database BagWriter wrote.
TEST(RosbagFixtures, Version9AsJazzyWritesIt) {
  const fs::path dir = fs::temp_directory_path() / ("mocam-bag-v9-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  {
    BagWriter w(dir / "v9");
    const int t = w.AddTopic({"/chatter", "std_msgs/msg/String", "cdr", {}, ""},
                             {"std_msgs/msg/String", "ros2msg", "string data\n", ""});
    const std::uint8_t data[] = {0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0};
    w.Write(t, 1700000000000000000, 0, data, sizeof data);
    w.Write(t, 1700000000250000000, 0, data, sizeof data);
  }
  {
    std::ofstream yaml(dir / "v9/metadata.yaml", std::ios::trunc);
    yaml << R"(rosbag2_bagfile_information:
  version: 9
  storage_identifier: sqlite3
  duration:
    nanoseconds: 250000000
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  message_count: 2
  topics_with_message_count:
    - topic_metadata:
        name: /chatter
        type: std_msgs/msg/String
        serialization_format: cdr
        offered_qos_profiles:
          - history: keep_last
            depth: 7
            reliability: best_effort
            durability: transient_local
            deadline:
              sec: 9223372036
              nsec: 854775807
            lifespan:
              sec: 1
              nsec: 500000000
            liveliness: manual_by_topic
            liveliness_lease_duration:
              sec: 9223372036
              nsec: 854775807
            avoid_ros_namespace_conventions: true
        type_description_hash: RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18
      message_count: 2
  compression_format: ""
  compression_mode: ""
  relative_file_paths:
    - v9_0.db3
  files:
    - path: v9_0.db3
      starting_time:
        nanoseconds_since_epoch: 1700000000000000000
      duration:
        nanoseconds: 250000000
      message_count: 2
  custom_data: ~
  ros_distro: jazzy
)";
  }
  const BagReader r(dir / "v9");
  const BagInfo& info = r.info();
  EXPECT_EQ(info.version, 9);
  EXPECT_FALSE(info.from_database);
  EXPECT_EQ(info.ros_distro, "jazzy");
  EXPECT_EQ(info.duration_ns, 250000000);
  ExpectTopics(info, {{"/chatter", "std_msgs/msg/String", 2}});
  EXPECT_EQ(info.topics[0].topic.type_description_hash,
            "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18");
  ASSERT_EQ(info.topics[0].topic.offered_qos.size(), 1u);
  const QosProfile& q = info.topics[0].topic.offered_qos[0];
  EXPECT_EQ(q.history, 1);
  EXPECT_EQ(q.depth, 7);
  EXPECT_EQ(q.reliability, 2);
  EXPECT_EQ(q.durability, 1);
  EXPECT_EQ(q.deadline_ns, -1);
  EXPECT_EQ(q.lifespan_ns, 1500000000);
  EXPECT_EQ(q.liveliness, 3);
  EXPECT_EQ(q.liveliness_lease_duration_ns, -1);
  EXPECT_TRUE(q.avoid_ros_namespace_conventions);
  fs::remove_all(dir);
}

class FormatInfoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* tz = std::getenv("TZ");
    if (tz != nullptr) saved_ = tz;
    had_ = tz != nullptr;
    ::setenv("TZ", "UTC", 1);
    ::tzset();
  }
  void TearDown() override {
    if (had_) {
      ::setenv("TZ", saved_.c_str(), 1);
    } else {
      ::unsetenv("TZ");
    }
    ::tzset();
  }

 private:
  std::string saved_;
  bool had_ = false;
};

TEST_F(FormatInfoTest, CdrTestAsRos2BagInfo) {
  const fs::path bag = Fixture("cdr_test");
  const BagReader r(bag);
  // Bag size: cdr_test_0.db3 (28672 B) + metadata.yaml (1430 B) = 30102 B = 29.4 KiB.
  EXPECT_EQ(FormatInfo(r.info(), bag),
            "\n"
            "Files:             cdr_test_0.db3\n"
            "Bag size:          29.4 KiB\n"
            "Storage id:        sqlite3\n"
            "ROS Distro:        unknown\n"
            "Duration:          0.151137181s\n"
            "Start:             Apr  9 2020 04:27:36.763032325 (1586406456.763032325)\n"
            "End:               Apr  9 2020 04:27:36.914169506 (1586406456.914169506)\n"
            "Messages:          7\n"
            "Topic information: Topic: /array_topic | Type: test_msgs/msg/Arrays | Count: 4 | "
            "Serialization Format: cdr\n"
            "                   Topic: /test_topic | Type: test_msgs/msg/BasicTypes | Count: 3 | "
            "Serialization Format: cdr\n"
            "Service:           0\n"
            "Service information: ");
}

TEST_F(FormatInfoTest, ServiceEventsApart) {
  const fs::path bag = Fixture("bag_with_topics_and_service_events");
  const BagReader r(bag);
  // 28672 B + 3544 B = 32216 B = 31.5 KiB; the 8 service events are not "Messages".
  EXPECT_EQ(FormatInfo(r.info(), bag),
            "\n"
            "Files:             bag_with_topics_and_service_events.db3\n"
            "Bag size:          31.5 KiB\n"
            "Storage id:        sqlite3\n"
            "ROS Distro:        unknown\n"
            "Duration:          0.070633730s\n"
            "Start:             Nov  7 2023 08:30:36.023194036 (1699345836.023194036)\n"
            "End:               Nov  7 2023 08:30:36.093827766 (1699345836.093827766)\n"
            "Messages:          2\n"
            "Topic information: Topic: /events/write_split | Type: "
            "rosbag2_interfaces/msg/WriteSplitEvent | Count: 0 | Serialization Format: cdr\n"
            "                   Topic: /test_topic1 | Type: test_msgs/msg/Strings | Count: 1 | "
            "Serialization Format: cdr\n"
            "                   Topic: /test_topic2 | Type: test_msgs/msg/Strings | Count: 1 | "
            "Serialization Format: cdr\n"
            "Service:           2\n"
            "Service information: Service: /test_service1 | Type: test_msgs/srv/BasicTypes | "
            "Event Count: 4 | Serialization Format: cdr\n"
            "                     Service: /test_service2 | Type: test_msgs/srv/BasicTypes | "
            "Event Count: 4 | Serialization Format: cdr\n");
}

}  // namespace
}  // namespace mocam::bag
