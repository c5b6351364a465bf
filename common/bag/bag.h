#pragma once

/// @file
/// rosbag2 bags in SQLite storage (docs/OUTPUTS.md, "The bag"): a directory with
/// `metadata.yaml` and one `.db3` file whose `topics`, `messages`, `schema` and
/// `message_definitions` tables are laid out as rosbag2 lays them out, so that `ros2 bag info`
/// and `ros2 bag play` read the bags mocam writes, and mocam reads the bags `ros2 bag` wrote
/// (metadata versions 4 to 9). Pure C++ on SQLite and yaml-cpp: payloads are opaque bytes (CDR
/// with its 4-byte encapsulation header, as rosbag2 stores them); decoding is the caller's.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace mocam::bag {

/// A bag that cannot be read or written; what() names the file (and the row or key) and what
/// is wrong with it.
class BagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One offered QoS profile of a topic's publisher, as rosbag2 records it (rmw_qos_profile_t
/// values: history 1 keep last / 2 keep all, reliability 1 reliable / 2 best effort, durability
/// 1 transient local / 2 volatile, liveliness 1 automatic / 3 manual by topic; durations in s
/// and ns, the rmw "infinite" as rosbag2 writes it).
struct QosProfile {
  int history = 1;
  int depth = 1;
  int reliability = 1;
  int durability = 2;
  std::int64_t deadline_ns = -1;  // -1: infinite
  std::int64_t lifespan_ns = -1;
  int liveliness = 1;
  std::int64_t liveliness_lease_duration_ns = -1;
  bool avoid_ros_namespace_conventions = false;
};

/// A topic of a bag (rosbag2 TopicMetadata).
struct Topic {
  std::string name;  // ROS name, e.g. "/mocam/robot/a/state"
  std::string type;  // ROS type, e.g. "mocam/msg/RobotState"
  std::string serialization_format = "cdr";
  std::vector<QosProfile> offered_qos;  // one per publisher seen; may be empty
  std::string type_description_hash;    // "RIHS01_…" when known, else empty
};

/// The definition of a message type as rosbag2 embeds it (table `message_definitions`):
/// encoding "ros2msg", the type's `.msg` text followed by every type it uses, each after a line
/// of 80 '=' and a line "MSG: pkg/msg/Type" (the ROS 2 concatenated form Foxglove reads too).
struct MessageDefinition {
  std::string topic_type;  // "mocam/msg/RobotState"
  std::string encoding = "ros2msg";
  std::string text;
  std::string type_description_hash;
};

/// One message. `receive_ns` is what rosbag2 calls the message's timestamp (when the recorder
/// received it, ns since the Unix epoch); `publish_ns` the publisher's source timestamp when
/// the storage keeps it, else 0. rosbag2's SQLite storage keeps none (its `messages` table has
/// the receive time only; only MCAP has a publish time), so BagWriter drops it and BagReader
/// gives 0.
struct Message {
  int topic = -1;  // index into BagInfo::topics
  std::int64_t receive_ns = 0;
  std::int64_t publish_ns = 0;
  std::vector<std::uint8_t> data;  // the serialized message, CDR encapsulation header included
};

struct TopicInfo {
  Topic topic;
  std::uint64_t message_count = 0;
};

/// What `ros2 bag info` prints, read from metadata.yaml (or from the database when a killed
/// writer left none or a stale one; then `from_database` is true).
struct BagInfo {
  int version = 0;                 // metadata.yaml version
  std::string storage_identifier;  // "sqlite3"
  std::vector<std::string> relative_file_paths;
  std::int64_t starting_time_ns = 0;  // earliest message timestamp
  std::int64_t duration_ns = 0;       // latest − earliest
  std::uint64_t message_count = 0;
  std::vector<TopicInfo> topics;   // in the bag's order
  std::string compression_format;  // empty: not compressed (mocam reads only those)
  std::string ros_distro;          // version ≥ 8, else empty
  bool from_database = false;
  std::uint64_t bag_size = 0;  // bytes of the bag's files (of its directory), as ros2 bag info
};

/// `ros2 bag info`'s text for `info` (bag_path as given).
std::string FormatInfo(const BagInfo& info, const std::filesystem::path& bag_path);

struct WriterOptions {
  /// Messages are committed in transactions of at most this many messages or this much time,
  /// whichever comes first; a killed writer loses at most the open transaction. The time
  /// (steady clock, since the transaction's first change) is checked at each Write: a writer
  /// that may fall silent calls Commit() on its own clock.
  std::size_t commit_messages = 1000;
  std::int64_t commit_interval_ns = 1'000'000'000;
};

/// Writes a new bag directory `dir` (which must not exist) holding `<dir name>_0.db3` and
/// metadata.yaml; metadata.yaml is rewritten at every commit, so a killed writer's bag opens in
/// `ros2 bag info` too. Not thread-safe: one thread writes. Layout: metadata version 8 over
/// rosbag2's SQLite schema 4, WAL journal while writing (docs/OUTPUTS.md, "The bag", says why).
/// Errors (a full disk, a topic index out of range) throw BagError.
class BagWriter {
 public:
  /// Throws BagError if `dir` exists or cannot be created.
  BagWriter(const std::filesystem::path& dir, WriterOptions options = {});
  ~BagWriter();  // Close(), errors logged, not thrown
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  /// Adds a topic and (once per type) its definition; returns its index for Write. A name
  /// added again returns the first index (BagError if its type differs). An empty
  /// `definition.text` embeds nothing; an empty `definition.topic_type` means `topic.type`.
  int AddTopic(const Topic& topic, const MessageDefinition& definition);
  /// Adds one more offered QoS profile to topic `topic` (a publisher discovered later).
  void AddOfferedQos(int topic, const QosProfile& qos);
  void Write(int topic, std::int64_t receive_ns, std::int64_t publish_ns, const std::uint8_t* data,
             std::size_t size);
  /// Commits the open transaction and rewrites metadata.yaml.
  void Commit();
  /// Commits and closes; later calls do nothing.
  void Close();

  std::uint64_t messages_written() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Reads a bag: a directory with metadata.yaml and its .db3 files, or a single .db3 file.
class BagReader {
 public:
  /// Throws BagError naming the file and what is wrong.
  explicit BagReader(const std::filesystem::path& path);
  ~BagReader();
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  const BagInfo& info() const;
  /// Every embedded definition (table `message_definitions`, schema ≥ 4), in table order.
  const std::vector<MessageDefinition>& definitions() const;
  /// The embedded definition of `type`, if the bag carries one.
  std::optional<MessageDefinition> Definition(std::string_view type) const;
  /// The index of topic `name` in info().topics, if any.
  std::optional<int> TopicIndex(std::string_view name) const;

  /// Calls `visit` for every message of the topics `topics` (indices; empty: all), in receive
  /// time order (ties in storage order). Returning false from `visit` stops the walk. The
  /// Message passed is reused between calls: copy what must outlive the call. Throws BagError on
  /// a message whose topic_id is not in the topics table.
  void ForEach(const std::vector<int>& topics,
               const std::function<bool(const Message&)>& visit) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mocam::bag
