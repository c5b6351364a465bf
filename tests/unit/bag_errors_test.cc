// The bad-bag catalogue: each defect of a bag gives a BagError with its exact message, naming
// the file and what is wrong; none crashes. Also a stale metadata.yaml, which is not an error:
// the counts come from the database.

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "common/bag/bag.h"

namespace mocam::bag {
namespace {

namespace fs = std::filesystem;

class BagErrors : public ::testing::Test {
 protected:
  BagErrors()
      : root_(fs::temp_directory_path() / ("mocam-bag-errors-" + std::to_string(::getpid()))) {
    fs::remove_all(root_);
    fs::create_directories(root_);
    bag_ = root_ / "b";
    db_ = bag_ / "b_0.db3";
    yaml_ = bag_ / "metadata.yaml";
    BagWriter w(bag_);
    const int t = w.AddTopic({"/t", "std_msgs/msg/String", "cdr", {QosProfile{}}, ""},
                             {"std_msgs/msg/String", "ros2msg", "string data\n", ""});
    const std::uint8_t data[] = {0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0};
    w.Write(t, 100, 0, data, sizeof data);
    w.Write(t, 200, 0, data, sizeof data);
  }
  ~BagErrors() override { fs::remove_all(root_); }

  void Sql(const fs::path& file, const std::string& sql) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    char* error = nullptr;
    const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error);
    const std::string message = error != nullptr ? error : "";
    sqlite3_free(error);
    sqlite3_close(db);
    ASSERT_EQ(rc, SQLITE_OK) << message;
  }

  std::string ReadYaml() const {
    std::ifstream in(yaml_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  void WriteFile(const fs::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::trunc);
    out << text;
  }

  // Replaces `from` (which must occur) by `to` in metadata.yaml.
  void EditYaml(const std::string& from, const std::string& to) {
    std::string text = ReadYaml();
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    WriteFile(yaml_, text);
  }

  static std::string OpenError(const fs::path& path) {
    try {
      const BagReader r(path);
      r.ForEach({}, [](const Message&) { return true; });
    } catch (const BagError& e) {
      return e.what();
    }
    return "no error";
  }

  fs::path root_;
  fs::path bag_;
  fs::path db_;
  fs::path yaml_;
};

TEST_F(BagErrors, TheGoodBagOpens) { EXPECT_EQ(OpenError(bag_), "no error"); }

TEST_F(BagErrors, MissingPath) {
  EXPECT_EQ(OpenError(root_ / "nope"), (root_ / "nope").string() + ": no such file or directory");
}

TEST_F(BagErrors, DirectoryWithoutBag) {
  fs::create_directories(root_ / "empty");
  EXPECT_EQ(OpenError(root_ / "empty"),
            (root_ / "empty").string() + ": no metadata.yaml and no .db3 file: not a bag");
}

TEST_F(BagErrors, NotSqlite) {
  WriteFile(root_ / "junk.db3", "this is not a database, only some text long enough\n");
  EXPECT_EQ(OpenError(root_ / "junk.db3"),
            (root_ / "junk.db3").string() + ": not an SQLite database");
}

TEST_F(BagErrors, MissingTable) {
  Sql(db_, "DROP TABLE messages;");
  EXPECT_EQ(OpenError(bag_), db_.string() + ": table 'messages' is missing");
}

TEST_F(BagErrors, MissingColumn) {
  Sql(root_ / "old.db3",
      "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT, serialization_format TEXT);"
      "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER, timestamp INTEGER,"
      " data BLOB);");
  EXPECT_EQ(OpenError(root_ / "old.db3"),
            (root_ / "old.db3").string() + ": table 'topics' has no column 'type'");
}

TEST_F(BagErrors, UnknownTopicIdWhenWalking) {
  Sql(db_, "UPDATE messages SET topic_id = 9 WHERE id = 2;");
  EXPECT_EQ(OpenError(bag_),
            db_.string() + ": messages row id 2: topic_id 9 is not in the topics table");
}

TEST_F(BagErrors, UnknownTopicIdWhenCounting) {
  Sql(db_, "UPDATE messages SET topic_id = 9 WHERE id = 2;");
  fs::remove(yaml_);
  EXPECT_EQ(OpenError(bag_),
            db_.string() + ": messages row id 2: topic_id 9 is not in the topics table");
}

TEST_F(BagErrors, BadQosInTopicsTable) {
  Sql(db_, "UPDATE topics SET offered_qos_profiles = '- history: keep_sometimes';");
  fs::remove(yaml_);
  EXPECT_EQ(OpenError(db_), db_.string() +
                                ": topics row id 1: offered_qos_profiles[0].history: unknown QoS "
                                "policy 'keep_sometimes'");
}

TEST_F(BagErrors, YamlKeyOfTheWrongType) {
  EditYaml("\n  message_count: 2\n", "\n  message_count: abc\n");
  EXPECT_EQ(
      OpenError(bag_),
      yaml_.string() + ": rosbag2_bagfile_information.message_count: expected a count, got 'abc'");
}

TEST_F(BagErrors, YamlListThatIsNot) {
  EditYaml("relative_file_paths:\n    - b_0.db3", "relative_file_paths: b_0.db3");
  EXPECT_EQ(OpenError(bag_), yaml_.string() +
                                 ": rosbag2_bagfile_information.relative_file_paths: expected a "
                                 "list, got 'b_0.db3'");
}

TEST_F(BagErrors, YamlQosWithoutDepth) {
  EditYaml("offered_qos_profiles: \"- history: 1\\n  depth: 1\\n",
           "offered_qos_profiles: \"- history: 1\\n");
  EXPECT_EQ(OpenError(bag_), yaml_.string() +
                                 ": rosbag2_bagfile_information.topics_with_message_count[0]."
                                 "topic_metadata.offered_qos_profiles[0].depth: missing");
}

TEST_F(BagErrors, YamlWithoutTopics) {
  EditYaml("topics_with_message_count:", "topics_with_message_cnt:");
  EXPECT_EQ(OpenError(bag_),
            yaml_.string() + ": rosbag2_bagfile_information.topics_with_message_count: missing");
}

TEST_F(BagErrors, NotYaml) {
  WriteFile(yaml_, "rosbag2_bagfile_information: [unclosed\n");
  EXPECT_EQ(OpenError(bag_).rfind(yaml_.string() + ": not YAML: ", 0), 0u) << OpenError(bag_);
}

TEST_F(BagErrors, NotBagMetadata) {
  WriteFile(yaml_, "something_else: 1\n");
  EXPECT_EQ(OpenError(bag_), yaml_.string() + ": rosbag2_bagfile_information: missing");
}

TEST_F(BagErrors, UnsupportedVersion) {
  EditYaml("version: 8", "version: 3");
  EXPECT_EQ(OpenError(bag_), yaml_.string() +
                                 ": rosbag2_bagfile_information.version: 3 is not a metadata "
                                 "version mocam reads (4 to 9)");
}

TEST_F(BagErrors, Compressed) {
  EditYaml("compression_format: \"\"", "compression_format: zstd");
  EXPECT_EQ(OpenError(bag_),
            yaml_.string() + ": the bag is compressed (zstd); mocam reads uncompressed bags only");
}

TEST_F(BagErrors, OtherStorage) {
  EditYaml("storage_identifier: sqlite3", "storage_identifier: mcap");
  EXPECT_EQ(OpenError(bag_), yaml_.string() +
                                 ": storage_identifier 'mcap' is not sqlite3 (mocam reads SQLite "
                                 "bags only)");
}

TEST_F(BagErrors, ListedFileMissing) {
  fs::remove(db_);
  EXPECT_EQ(OpenError(bag_), db_.string() + ": listed in metadata.yaml but missing");
}

TEST_F(BagErrors, StaleMetadataReadsTheDatabase) {
  EditYaml("\n  message_count: 2\n", "\n  message_count: 1\n");
  const BagReader r(bag_);
  EXPECT_TRUE(r.info().from_database);
  EXPECT_EQ(r.info().version, 8);
  EXPECT_EQ(r.info().message_count, 2u);
  ASSERT_EQ(r.info().topics.size(), 1u);
  EXPECT_EQ(r.info().topics[0].message_count, 2u);
  EXPECT_EQ(r.info().starting_time_ns, 100);
  EXPECT_EQ(r.info().duration_ns, 100);
}

}  // namespace
}  // namespace mocam::bag
