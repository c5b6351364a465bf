// BagWriter: rosbag2's SQLite layout (rosbag2_storage_sqlite3, schema 4), metadata version 8
// (metadata_yaml.h says why), committed in transactions, metadata.yaml replaced at each commit.

#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <set>
#include <system_error>

#include "common/bag/bag.h"
#include "common/bag/metadata_yaml.h"
#include "common/bag/sqlite_db.h"
#include "common/log/log.h"

namespace mocam::bag {

using internal::Database;
using internal::Statement;

namespace {

// The tables exactly as rosbag2_storage_sqlite3's SqliteStorage::initialize creates them.
constexpr const char* kCreateTables =
    "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY,ros_distro TEXT NOT NULL);"
    "CREATE TABLE metadata(id INTEGER PRIMARY KEY,metadata_version INTEGER NOT NULL,"
    "metadata TEXT NOT NULL);"
    "CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,"
    "serialization_format TEXT NOT NULL,offered_qos_profiles TEXT NOT NULL,"
    "type_description_hash TEXT NOT NULL);"
    "CREATE TABLE message_definitions(id INTEGER PRIMARY KEY,topic_type TEXT NOT NULL,"
    "encoding TEXT NOT NULL,encoded_message_definition TEXT NOT NULL,"
    "type_description_hash TEXT NOT NULL);"
    "CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,"
    "timestamp INTEGER NOT NULL, data BLOB NOT NULL);"
    "CREATE INDEX timestamp_idx ON messages (timestamp ASC);";

std::filesystem::path BagName(const std::filesystem::path& dir) {
  std::filesystem::path normal = dir.lexically_normal();
  if (normal.filename().empty()) normal = normal.parent_path();
  return normal.filename();
}

}  // namespace

struct BagWriter::Impl {
  std::filesystem::path dir;
  std::filesystem::path db_file;
  WriterOptions options;
  std::optional<Database> db;
  std::optional<Statement> insert_message;
  std::optional<Statement> update_metadata;
  BagInfo info;
  std::vector<std::int64_t> topic_ids;  // the topics table's id of each topic
  std::vector<std::string> qos_texts;   // QosText of each topic, as in its topics row
  std::set<std::string> defined_types;
  bool in_transaction = false;
  std::size_t transaction_messages = 0;
  std::chrono::steady_clock::time_point transaction_start;
  std::int64_t min_ns = 0;
  std::int64_t max_ns = 0;
  bool closed = false;

  void Begin() {
    if (in_transaction) return;
    db->Exec("BEGIN TRANSACTION;");
    in_transaction = true;
    transaction_messages = 0;
    transaction_start = std::chrono::steady_clock::now();
  }

  std::vector<internal::FileInfo> Files() const {
    return {{info.relative_file_paths.front(), info.starting_time_ns, info.duration_ns,
             info.message_count}};
  }

  void WriteMetadataFile(const std::string& metadata_text) const {
    const std::filesystem::path file = dir / "metadata.yaml";
    const std::filesystem::path temp = dir / "metadata.yaml.tmp";
    {
      std::ofstream out(temp, std::ios::trunc);
      out << internal::WrapMetadata(metadata_text);
      out.close();
      if (!out) throw BagError(temp.string() + ": cannot write");
    }
    // rename(2) replaces the old file atomically: a reader sees the old or the new one, whole.
    std::error_code error;
    std::filesystem::rename(temp, file, error);
    if (error) throw BagError(file.string() + ": cannot replace: " + error.message());
  }

  // Without an open transaction nothing changed since metadata.yaml was last written.
  void Commit() {
    if (closed || !in_transaction) return;
    const std::string text = internal::MetadataText(info, Files(), qos_texts);
    update_metadata->Bind(1, text);
    update_metadata->Run();
    db->Exec("COMMIT;");
    in_transaction = false;
    WriteMetadataFile(text);
  }
};

BagWriter::BagWriter(const std::filesystem::path& dir, WriterOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.dir = dir;
  w.options = options;
  std::error_code error;
  if (std::filesystem::exists(dir, error)) {
    throw BagError(dir.string() + ": already exists (a bag is written into a new directory)");
  }
  std::filesystem::create_directories(dir, error);
  if (error) throw BagError(dir.string() + ": cannot create the directory: " + error.message());
  const std::string file_name = BagName(dir).string() + "_0.db3";
  w.db_file = dir / file_name;
  w.db.emplace(w.db_file, Database::Mode::kCreate);
  // WAL, as rosbag2's "resilient" preset: a commit is in the -wal file when COMMIT returns, so a
  // killed writer leaves every committed transaction and none of the open one; the last
  // connection's close folds the WAL back into the .db3. NORMAL syncs at checkpoints only: that
  // risks the last commits on power loss, never on a killed process.
  Statement mode = w.db->Prepare("PRAGMA journal_mode=WAL;");
  if (!mode.Step() || mode.ColumnText(0) != "wal") w.db->Fail("cannot switch to WAL journal");
  w.db->Exec("PRAGMA synchronous=NORMAL;");
  w.db->Exec(kCreateTables);
  Statement schema =
      w.db->Prepare("INSERT INTO schema (schema_version, ros_distro) VALUES (?, ?);");
  schema.Bind(1, static_cast<std::int64_t>(internal::kWrittenSchemaVersion));
  schema.Bind(2, std::string());
  schema.Run();

  w.info.version = internal::kWrittenMetadataVersion;
  w.info.storage_identifier = "sqlite3";
  w.info.relative_file_paths = {file_name};
  Statement metadata =
      w.db->Prepare("INSERT INTO metadata (metadata_version, metadata) VALUES (?, ?);");
  metadata.Bind(1, static_cast<std::int64_t>(internal::kWrittenMetadataVersion));
  const std::string text = internal::MetadataText(w.info, w.Files());
  metadata.Bind(2, text);
  metadata.Run();
  const std::int64_t metadata_id = w.db->LastInsertId();

  w.insert_message.emplace(
      w.db->Prepare("INSERT INTO messages (timestamp, topic_id, data) VALUES (?, ?, ?);"));
  w.update_metadata.emplace(w.db->Prepare(
      "UPDATE metadata SET metadata = ? WHERE id = " + std::to_string(metadata_id) + ";"));
  w.WriteMetadataFile(text);
}

BagWriter::~BagWriter() {
  try {
    Close();
  } catch (const std::exception& e) {
    log::Error(e.what());
  }
}

int BagWriter::AddTopic(const Topic& topic, const MessageDefinition& definition) {
  Impl& w = *impl_;
  if (w.closed) throw BagError(w.db_file.string() + ": AddTopic after Close");
  for (std::size_t i = 0; i < w.info.topics.size(); ++i) {
    const Topic& known = w.info.topics[i].topic;
    if (known.name != topic.name) continue;
    if (known.type != topic.type) {
      throw BagError(w.db_file.string() + ": topic " + topic.name + " added as " + known.type +
                     " and again as " + topic.type);
    }
    return static_cast<int>(i);
  }
  w.Begin();
  Statement insert = w.db->Prepare(
      "INSERT INTO topics (name, type, serialization_format, offered_qos_profiles, "
      "type_description_hash) VALUES (?, ?, ?, ?, ?);");
  insert.Bind(1, topic.name);
  insert.Bind(2, topic.type);
  insert.Bind(3, topic.serialization_format);
  w.qos_texts.push_back(internal::QosText(topic.offered_qos));
  insert.Bind(4, w.qos_texts.back());
  insert.Bind(5, topic.type_description_hash);
  insert.Run();
  w.topic_ids.push_back(w.db->LastInsertId());
  w.info.topics.push_back({topic, 0});

  const std::string type = definition.topic_type.empty() ? topic.type : definition.topic_type;
  if (!definition.text.empty() && w.defined_types.count(type) == 0) {
    Statement define = w.db->Prepare(
        "INSERT INTO message_definitions (topic_type, encoding, encoded_message_definition, "
        "type_description_hash) VALUES (?, ?, ?, ?);");
    define.Bind(1, type);
    define.Bind(2, definition.encoding);
    define.Bind(3, definition.text);
    define.Bind(4, definition.type_description_hash.empty() ? topic.type_description_hash
                                                            : definition.type_description_hash);
    define.Run();
    w.defined_types.insert(type);
  }
  return static_cast<int>(w.info.topics.size() - 1);
}

void BagWriter::AddOfferedQos(int topic, const QosProfile& qos) {
  Impl& w = *impl_;
  if (w.closed) throw BagError(w.db_file.string() + ": AddOfferedQos after Close");
  if (topic < 0 || static_cast<std::size_t>(topic) >= w.info.topics.size()) {
    throw BagError(w.db_file.string() + ": no topic " + std::to_string(topic));
  }
  const auto index = static_cast<std::size_t>(topic);
  std::vector<QosProfile>& offered = w.info.topics[index].topic.offered_qos;
  offered.push_back(qos);
  w.Begin();
  Statement update = w.db->Prepare("UPDATE topics SET offered_qos_profiles = ? WHERE id = ?;");
  w.qos_texts[index] = internal::QosText(offered);
  update.Bind(1, w.qos_texts[index]);
  update.Bind(2, w.topic_ids[index]);
  update.Run();
}

void BagWriter::Write(int topic, std::int64_t receive_ns, std::int64_t /*publish_ns*/,
                      const std::uint8_t* data, std::size_t size) {
  // rosbag2's SQLite storage has no column for the publish time (messages holds the receive
  // time only), so publish_ns is not kept; bag.h says so.
  Impl& w = *impl_;
  if (w.closed) throw BagError(w.db_file.string() + ": Write after Close");
  if (topic < 0 || static_cast<std::size_t>(topic) >= w.info.topics.size()) {
    throw BagError(w.db_file.string() + ": no topic " + std::to_string(topic));
  }
  const auto index = static_cast<std::size_t>(topic);
  w.Begin();
  w.insert_message->Bind(1, receive_ns);
  w.insert_message->Bind(2, w.topic_ids[index]);
  w.insert_message->BindBlob(3, data, size);
  w.insert_message->Run();
  if (w.info.message_count == 0) {
    w.min_ns = w.max_ns = receive_ns;
  } else {
    w.min_ns = std::min(w.min_ns, receive_ns);
    w.max_ns = std::max(w.max_ns, receive_ns);
  }
  ++w.info.message_count;
  ++w.info.topics[index].message_count;
  w.info.starting_time_ns = w.min_ns;
  w.info.duration_ns = w.max_ns - w.min_ns;
  ++w.transaction_messages;
  const auto open_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                           std::chrono::steady_clock::now() - w.transaction_start)
                           .count();
  if (w.transaction_messages >= w.options.commit_messages ||
      open_ns >= w.options.commit_interval_ns) {
    w.Commit();
  }
}

void BagWriter::Commit() { impl_->Commit(); }

void BagWriter::Close() {
  Impl& w = *impl_;
  if (w.closed) return;
  w.Commit();
  w.closed = true;
  w.insert_message.reset();
  w.update_metadata.reset();
  // Back to a rollback journal: the closed bag is one self-contained .db3, as ros2 bag's own,
  // which read-only media and read-only openers read without a -shm file. Best effort: while
  // another process has the bag open SQLite keeps WAL, and the bag is as good.
  try {
    w.db->Exec("PRAGMA journal_mode=DELETE;");
  } catch (const BagError& e) {
    log::Debug(e.what());
  }
  w.db.reset();
}

std::uint64_t BagWriter::messages_written() const { return impl_->info.message_count; }

}  // namespace mocam::bag
