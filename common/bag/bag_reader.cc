// BagReader: the SQLite storage of rosbag2 (schema versions 1 to 4) with metadata.yaml of
// versions 4 to 9, or without one.

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <system_error>

#include "common/bag/bag.h"
#include "common/bag/metadata_yaml.h"
#include "common/bag/sqlite_db.h"

namespace mocam::bag {

using internal::Database;
using internal::Statement;

namespace {

bool Has(const std::vector<std::string>& columns, const std::string& column) {
  return std::find(columns.begin(), columns.end(), column) != columns.end();
}

void RequireColumns(Database& db, const std::string& table,
                    const std::vector<std::string>& required) {
  const std::vector<std::string> columns = db.Columns(table);
  if (columns.empty()) throw BagError(db.file().string() + ": table '" + table + "' is missing");
  for (const std::string& column : required) {
    if (!Has(columns, column)) {
      throw BagError(db.file().string() + ": table '" + table + "' has no column '" + column + "'");
    }
  }
}

// A database in WAL mode (header bytes 18 and 19 are 2) without a -wal file holds everything
// in the file itself, and no writer has it open (a writer in WAL mode keeps a -wal file).
// Opened normally, SQLite would still create -wal and -shm files beside it; opened immutable,
// it leaves the bag's directory as it was (the test bags of the repository among them).
bool IdleWal(const std::filesystem::path& file) {
  std::error_code error;
  if (std::filesystem::exists(file.string() + "-wal", error)) return false;
  std::ifstream in(file, std::ios::binary);
  char header[20] = {};
  if (!in.read(header, sizeof header)) return false;
  return std::memcmp(header, "SQLite format 3", 16) == 0 && header[18] == 2 && header[19] == 2;
}

struct DbTopic {
  std::int64_t id = 0;
  Topic topic;
};

struct TopicStats {
  std::uint64_t count = 0;
  std::int64_t min_ns = 0;
  std::int64_t max_ns = 0;
};

}  // namespace

struct BagReader::Impl {
  struct File {
    std::unique_ptr<Database> db;
    std::vector<DbTopic> topics;              // the topics table, by id
    std::map<std::int64_t, int> topic_index;  // topics.id → index into info.topics
  };
  BagInfo info;
  std::vector<File> files;
  std::vector<MessageDefinition> definitions;

  /// Opens the bag at `path` (BagReader's constructor).
  void Load(const std::filesystem::path& path);

  // Opens and checks one database; reads its topics, definitions and schema.
  File Open(const std::filesystem::path& path) {
    File f;
    f.db = std::make_unique<Database>(
        path, IdleWal(path) ? Database::Mode::kImmutable : Database::Mode::kReadOnly);
    Database& db = *f.db;
    try {
      db.Exec("PRAGMA schema_version;");
    } catch (const BagError&) {
      if (db.LastErrorWasNotADatabase()) {
        throw BagError(path.string() + ": not an SQLite database");
      }
      throw BagError(path.string() + ": cannot read the database: " + db.ErrorMessage());
    }
    RequireColumns(db, "topics", {"id", "name", "type", "serialization_format"});
    RequireColumns(db, "messages", {"id", "topic_id", "timestamp", "data"});
    const std::vector<std::string> columns = db.Columns("topics");
    const bool has_qos = Has(columns, "offered_qos_profiles");
    const bool has_hash = Has(columns, "type_description_hash");
    Statement s =
        db.Prepare(std::string("SELECT id, name, type, serialization_format, ") +
                   (has_qos ? "offered_qos_profiles" : "''") + ", " +
                   (has_hash ? "type_description_hash" : "''") + " FROM topics ORDER BY id;");
    while (s.Step()) {
      DbTopic t;
      t.id = s.ColumnInt(0);
      t.topic.name = s.ColumnText(1);
      t.topic.type = s.ColumnText(2);
      t.topic.serialization_format = s.ColumnText(3);
      t.topic.offered_qos = internal::ParseQosText(
          s.ColumnText(4),
          path.string() + ": topics row id " + std::to_string(t.id) + ": offered_qos_profiles");
      t.topic.type_description_hash = s.ColumnText(5);
      f.topics.push_back(std::move(t));
    }
    if (db.TableExists("message_definitions")) {
      RequireColumns(
          db, "message_definitions",
          {"topic_type", "encoding", "encoded_message_definition", "type_description_hash"});
      Statement d = db.Prepare(
          "SELECT topic_type, encoding, encoded_message_definition, type_description_hash "
          "FROM message_definitions ORDER BY id;");
      while (d.Step()) {
        MessageDefinition def{d.ColumnText(0), d.ColumnText(1), d.ColumnText(2), d.ColumnText(3)};
        const bool known =
            std::any_of(definitions.begin(), definitions.end(),
                        [&](const MessageDefinition& m) { return m.topic_type == def.topic_type; });
        if (!known) definitions.push_back(std::move(def));
      }
    }
    return f;
  }

  static std::uint64_t CountMessages(Database& db) {
    Statement s = db.Prepare("SELECT COUNT(*) FROM messages;");
    s.Step();
    return static_cast<std::uint64_t>(s.ColumnInt(0));
  }

  // Per topics.id: count, first and last timestamp. A topic_id not in `topics` is an error.
  static std::map<std::int64_t, TopicStats> Stats(File& f) {
    std::map<std::int64_t, TopicStats> stats;
    Statement s = f.db->Prepare(
        "SELECT topic_id, COUNT(*), MIN(timestamp), MAX(timestamp), MIN(id) FROM messages "
        "GROUP BY topic_id;");
    while (s.Step()) {
      const std::int64_t id = s.ColumnInt(0);
      const bool known = std::any_of(f.topics.begin(), f.topics.end(),
                                     [&](const DbTopic& t) { return t.id == id; });
      if (!known) {
        throw BagError(f.db->file().string() + ": messages row id " +
                       std::to_string(s.ColumnInt(4)) + ": topic_id " + std::to_string(id) +
                       " is not in the topics table");
      }
      stats[id] = {static_cast<std::uint64_t>(s.ColumnInt(1)), s.ColumnInt(2), s.ColumnInt(3)};
    }
    return stats;
  }

  // Maps every file's topics onto info.topics by name, adding the ones info lacks; false if
  // metadata.yaml lacked one (then it is stale).
  bool MapTopics() {
    bool complete = true;
    for (File& f : files) {
      for (const DbTopic& t : f.topics) {
        auto it = std::find_if(info.topics.begin(), info.topics.end(),
                               [&](const TopicInfo& ti) { return ti.topic.name == t.topic.name; });
        if (it == info.topics.end()) {
          complete = false;
          info.topics.push_back({t.topic, 0});
          it = info.topics.end() - 1;
        }
        // metadata.yaml before version 7 has no hash; the topics table may.
        if (it->topic.type_description_hash.empty()) {
          it->topic.type_description_hash = t.topic.type_description_hash;
        }
        f.topic_index[t.id] = static_cast<int>(it - info.topics.begin());
      }
    }
    return complete;
  }

  // Counts and times from the databases themselves.
  void FromDatabase() {
    info.from_database = true;
    info.message_count = 0;
    for (TopicInfo& t : info.topics) t.message_count = 0;
    bool any = false;
    std::int64_t min_ns = 0;
    std::int64_t max_ns = 0;
    for (File& f : files) {
      for (const auto& [id, st] : Stats(f)) {
        info.topics[static_cast<std::size_t>(f.topic_index.at(id))].message_count += st.count;
        info.message_count += st.count;
        min_ns = any ? std::min(min_ns, st.min_ns) : st.min_ns;
        max_ns = any ? std::max(max_ns, st.max_ns) : st.max_ns;
        any = true;
      }
    }
    info.starting_time_ns = any ? min_ns : 0;
    info.duration_ns = any ? max_ns - min_ns : 0;
  }

  void ReadSchema(File& f) {
    Database& db = *f.db;
    if (db.TableExists("schema") && Has(db.Columns("schema"), "ros_distro")) {
      Statement s = db.Prepare("SELECT ros_distro FROM schema;");
      if (s.Step()) info.ros_distro = s.ColumnText(0);
    }
    if (info.version == 0 && db.TableExists("metadata") &&
        Has(db.Columns("metadata"), "metadata_version")) {
      Statement s = db.Prepare("SELECT metadata_version FROM metadata ORDER BY id DESC LIMIT 1;");
      if (s.Step()) info.version = static_cast<int>(s.ColumnInt(0));
    }
  }
};

BagReader::BagReader(const std::filesystem::path& path) : impl_(std::make_unique<Impl>()) {
  try {
    impl_->Load(path);
  } catch (const std::filesystem::filesystem_error& e) {
    // A directory that vanishes or turns unreadable while it is listed.
    throw BagError(path.string() + ": " + e.code().message());
  }
}

void BagReader::Impl::Load(const std::filesystem::path& path) {
  Impl& r = *this;
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) {
    throw BagError(path.string() + ": no such file or directory");
  }
  std::filesystem::path dir = path;
  if (!std::filesystem::is_directory(status)) {
    if (path.filename() == "metadata.yaml") {
      dir = path.parent_path();
    } else {
      r.info.storage_identifier = "sqlite3";
      r.info.relative_file_paths = {path.filename().string()};
      r.files.push_back(r.Open(path));
      r.ReadSchema(r.files.front());
      r.MapTopics();
      r.FromDatabase();
      r.info.bag_size = std::filesystem::file_size(path, error);
      if (error) r.info.bag_size = 0;
      return;
    }
  }

  const std::filesystem::path yaml = dir / "metadata.yaml";
  std::vector<std::filesystem::path> db_files;
  const bool has_yaml = std::filesystem::exists(yaml, error);
  if (has_yaml) {
    r.info = internal::ReadMetadataFile(yaml);
    if (r.info.storage_identifier != "sqlite3") {
      throw BagError(yaml.string() + ": storage_identifier '" + r.info.storage_identifier +
                     "' is not sqlite3 (mocam reads SQLite bags only)");
    }
    if (!r.info.compression_format.empty()) {
      throw BagError(yaml.string() + ": the bag is compressed (" + r.info.compression_format +
                     "); mocam reads uncompressed bags only");
    }
    if (r.info.relative_file_paths.empty()) {
      throw BagError(yaml.string() + ": relative_file_paths lists no file");
    }
    for (const std::string& name : r.info.relative_file_paths) {
      // Bags of older rosbag2 list paths relative to the bag's parent, "<bag>/<file>".
      std::filesystem::path file = dir / name;
      if (!std::filesystem::exists(file, error)) {
        file = dir / std::filesystem::path(name).filename();
      }
      if (!std::filesystem::exists(file, error)) {
        throw BagError((dir / name).string() + ": listed in metadata.yaml but missing");
      }
      db_files.push_back(file);
    }
  } else {
    for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
      if (entry.path().extension() == ".db3") db_files.push_back(entry.path());
    }
    if (db_files.empty()) {
      throw BagError(dir.string() + ": no metadata.yaml and no .db3 file: not a bag");
    }
    std::sort(db_files.begin(), db_files.end());
    r.info.storage_identifier = "sqlite3";
    for (const auto& file : db_files) {
      r.info.relative_file_paths.push_back(file.filename().string());
    }
  }
  for (const auto& file : db_files) r.files.push_back(r.Open(file));
  if (!has_yaml) r.ReadSchema(r.files.front());

  // metadata.yaml is current when it knows every topic and its total is the databases' one; a
  // writer killed between its commit and the rename of metadata.yaml leaves a stale one.
  const std::uint64_t yaml_total = r.info.message_count;
  std::uint64_t yaml_topic_total = 0;
  for (const TopicInfo& t : r.info.topics) yaml_topic_total += t.message_count;
  const bool complete = r.MapTopics();
  std::uint64_t db_total = 0;
  for (auto& f : r.files) db_total += Impl::CountMessages(*f.db);
  if (!has_yaml || !complete || yaml_total != db_total || yaml_topic_total != db_total) {
    r.FromDatabase();
  }

  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    if (entry.is_regular_file(error)) r.info.bag_size += entry.file_size(error);
  }
}

BagReader::~BagReader() = default;

const BagInfo& BagReader::info() const { return impl_->info; }

const std::vector<MessageDefinition>& BagReader::definitions() const { return impl_->definitions; }

std::optional<MessageDefinition> BagReader::Definition(std::string_view type) const {
  for (const MessageDefinition& d : impl_->definitions) {
    if (d.topic_type == type) return d;
  }
  return std::nullopt;
}

std::optional<int> BagReader::TopicIndex(std::string_view name) const {
  const auto& topics = impl_->info.topics;
  for (std::size_t i = 0; i < topics.size(); ++i) {
    if (topics[i].topic.name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

void BagReader::ForEach(const std::vector<int>& topics,
                        const std::function<bool(const Message&)>& visit) const {
  // One cursor per file, merged by (timestamp, file, id): the files of a split bag are
  // consecutive spans of time, but nothing forbids them to overlap.
  struct Cursor {
    const Impl::File* file;
    Statement statement;
    bool has_row;
  };
  std::vector<Cursor> cursors;
  for (const Impl::File& f : impl_->files) {
    std::string where;
    for (const auto& [id, index] : f.topic_index) {
      if (!topics.empty() && std::find(topics.begin(), topics.end(), index) == topics.end()) {
        continue;
      }
      where += (where.empty() ? "" : ",") + std::to_string(id);
    }
    const bool filtered = !topics.empty();
    if (filtered && where.empty()) continue;
    Statement s = f.db->Prepare("SELECT id, topic_id, timestamp, data FROM messages" +
                                (filtered ? " WHERE topic_id IN (" + where + ")" : "") +
                                " ORDER BY timestamp, id;");
    const bool has_row = s.Step();
    cursors.push_back({&f, std::move(s), has_row});
  }
  Message m;
  for (;;) {
    Cursor* next = nullptr;
    for (Cursor& c : cursors) {
      if (c.has_row &&
          (next == nullptr || c.statement.ColumnInt(2) < next->statement.ColumnInt(2))) {
        next = &c;
      }
    }
    if (next == nullptr) return;
    const Statement& s = next->statement;
    const std::int64_t topic_id = s.ColumnInt(1);
    const auto it = next->file->topic_index.find(topic_id);
    if (it == next->file->topic_index.end()) {
      throw BagError(next->file->db->file().string() + ": messages row id " +
                     std::to_string(s.ColumnInt(0)) + ": topic_id " + std::to_string(topic_id) +
                     " is not in the topics table");
    }
    m.topic = it->second;
    m.receive_ns = s.ColumnInt(2);
    m.publish_ns = 0;
    s.ColumnBlob(3, m.data);
    if (!visit(m)) return;
    next->has_row = next->statement.Step();
  }
}

}  // namespace mocam::bag
