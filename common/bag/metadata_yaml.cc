#include "common/bag/metadata_yaml.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>

namespace mocam::bag::internal {
namespace {

// rmw's RMW_DURATION_INFINITE as rosbag2 writes it, and the Foxy-era "infinite" values that
// rosbag2 reads as infinite too (rosbag2_storage/src/rosbag2_storage/qos.cpp).
constexpr std::int64_t kInfiniteSec = 9223372036;
constexpr std::int64_t kInfiniteNsec = 854775807;
constexpr std::int64_t kNsPerSec = 1'000'000'000;

YAML::Node DurationNode(std::int64_t ns) {
  YAML::Node node;
  if (ns < 0) {
    node["sec"] = kInfiniteSec;
    node["nsec"] = kInfiniteNsec;
  } else {
    node["sec"] = ns / kNsPerSec;
    node["nsec"] = ns % kNsPerSec;
  }
  return node;
}

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  if (node.IsNull()) return "null";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  return "a map";
}

// A required key of a map: BagError "<where>.<key>: missing" if absent.
YAML::Node Child(const YAML::Node& map, const std::string& key, const std::string& where) {
  if (!map.IsMap()) throw BagError(where + ": expected a map, got " + Describe(map));
  YAML::Node child = map[key];
  if (!child.IsDefined()) throw BagError(where + "." + key + ": missing");
  return child;
}

template <typename T>
T As(const YAML::Node& node, const std::string& where, const char* expected) {
  if (!node.IsScalar()) {
    throw BagError(where + ": expected " + expected + ", got " + Describe(node));
  }
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw BagError(where + ": expected " + expected + ", got " + Describe(node));
  }
}

std::string Text(const YAML::Node& map, const std::string& key, const std::string& where) {
  const YAML::Node node = Child(map, key, where);
  if (node.IsNull()) return "";
  return As<std::string>(node, where + "." + key, "a string");
}

std::int64_t Int(const YAML::Node& map, const std::string& key, const std::string& where) {
  return As<std::int64_t>(Child(map, key, where), where + "." + key, "an integer");
}

std::uint64_t Count(const YAML::Node& map, const std::string& key, const std::string& where) {
  const YAML::Node node = Child(map, key, where);
  const std::string path = where + "." + key;
  const auto value = As<std::int64_t>(node, path, "a count");
  if (value < 0) throw BagError(path + ": expected a count, got " + Describe(node));
  return static_cast<std::uint64_t>(value);
}

std::int64_t Nanoseconds(const YAML::Node& map, const std::string& key, const char* field,
                         const std::string& where) {
  const std::string path = where + "." + key;
  const auto value = Int(Child(map, key, where), field, path);
  if (value < 0) throw BagError(path + "." + field + ": negative");
  return value;
}

std::int64_t RmwDuration(const YAML::Node& map, const std::string& key, const std::string& where) {
  const std::string path = where + "." + key;
  const YAML::Node node = Child(map, key, where);
  const std::int64_t sec = Int(node, "sec", path);
  const std::int64_t nsec = Int(node, "nsec", path);
  const bool infinite = (sec == kInfiniteSec && nsec == kInfiniteNsec) ||
                        (sec == 0x7FFFFFFFLL && (nsec == 0xFFFFFFFFLL || nsec == 0x7FFFFFFFLL));
  if (infinite) return -1;
  if (sec < 0 || nsec < 0 || sec > kInfiniteSec) {
    throw BagError(path + ": not a duration (sec " + std::to_string(sec) + ", nsec " +
                   std::to_string(nsec) + ")");
  }
  return sec * kNsPerSec + nsec;
}

// A QoS policy: an integer (metadata ≤ 8) or, in metadata 9, rmw's name for it.
int Policy(const YAML::Node& map, const std::string& key, const std::string& where,
           const std::vector<std::string_view>& names) {
  const std::string path = where + "." + key;
  const YAML::Node node = Child(map, key, where);
  if (!node.IsScalar()) throw BagError(path + ": expected a QoS policy, got " + Describe(node));
  int value = 0;
  if (YAML::convert<int>::decode(node, value)) return value;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!names[i].empty() && node.Scalar() == names[i]) return static_cast<int>(i);
  }
  throw BagError(path + ": unknown QoS policy " + Describe(node));
}

QosProfile ParseQos(const YAML::Node& node, const std::string& where) {
  QosProfile q;
  q.history =
      Policy(node, "history", where, {"system_default", "keep_last", "keep_all", "unknown"});
  q.depth = static_cast<int>(Int(node, "depth", where));
  q.reliability =
      Policy(node, "reliability", where,
             {"system_default", "reliable", "best_effort", "unknown", "best_available"});
  q.durability =
      Policy(node, "durability", where,
             {"system_default", "transient_local", "volatile", "unknown", "best_available"});
  q.deadline_ns = RmwDuration(node, "deadline", where);
  q.lifespan_ns = RmwDuration(node, "lifespan", where);
  q.liveliness =
      Policy(node, "liveliness", where,
             {"system_default", "automatic", "", "manual_by_topic", "unknown", "best_available"});
  q.liveliness_lease_duration_ns = RmwDuration(node, "liveliness_lease_duration", where);
  const YAML::Node avoid = Child(node, "avoid_ros_namespace_conventions", where);
  q.avoid_ros_namespace_conventions =
      As<bool>(avoid, where + ".avoid_ros_namespace_conventions", "true or false");
  return q;
}

std::vector<QosProfile> ParseQosList(const YAML::Node& list, const std::string& where) {
  std::vector<QosProfile> profiles;
  if (list.IsNull()) return profiles;
  if (!list.IsSequence()) throw BagError(where + ": expected a list, got " + Describe(list));
  for (std::size_t i = 0; i < list.size(); ++i) {
    profiles.push_back(ParseQos(list[i], where + "[" + std::to_string(i) + "]"));
  }
  return profiles;
}

YAML::Node TimeNode(const char* field, std::int64_t ns) {
  YAML::Node node;
  node[field] = ns;
  return node;
}

}  // namespace

std::string QosText(const std::vector<QosProfile>& profiles) {
  // No profile: "[]", as rosbag2's YAML::Dump of an empty list.
  YAML::Node list(YAML::NodeType::Sequence);
  for (const QosProfile& q : profiles) {
    YAML::Node node;
    node["history"] = q.history;
    node["depth"] = q.depth;
    node["reliability"] = q.reliability;
    node["durability"] = q.durability;
    node["deadline"] = DurationNode(q.deadline_ns);
    node["lifespan"] = DurationNode(q.lifespan_ns);
    node["liveliness"] = q.liveliness;
    node["liveliness_lease_duration"] = DurationNode(q.liveliness_lease_duration_ns);
    node["avoid_ros_namespace_conventions"] = q.avoid_ros_namespace_conventions;
    list.push_back(node);
  }
  YAML::Emitter out;
  out << list;
  return out.c_str();
}

std::vector<QosProfile> ParseQosText(const std::string& text, const std::string& where) {
  if (text.empty()) return {};
  YAML::Node list;
  try {
    list = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw BagError(where + ": not YAML: " + e.msg);
  }
  return ParseQosList(list, where);
}

std::string MetadataText(const BagInfo& info, const std::vector<FileInfo>& files,
                         const std::vector<std::string>& qos_texts) {
  YAML::Node node;
  node["version"] = kWrittenMetadataVersion;
  node["storage_identifier"] = info.storage_identifier;
  node["duration"] = TimeNode("nanoseconds", info.duration_ns);
  node["starting_time"] = TimeNode("nanoseconds_since_epoch", info.starting_time_ns);
  node["message_count"] = info.message_count;
  YAML::Node topics(YAML::NodeType::Sequence);
  for (std::size_t i = 0; i < info.topics.size(); ++i) {
    const TopicInfo& t = info.topics[i];
    YAML::Node metadata;
    metadata["name"] = t.topic.name;
    metadata["type"] = t.topic.type;
    metadata["serialization_format"] = t.topic.serialization_format;
    metadata["offered_qos_profiles"] =
        i < qos_texts.size() ? qos_texts[i] : QosText(t.topic.offered_qos);
    metadata["type_description_hash"] = t.topic.type_description_hash;
    YAML::Node entry;
    entry["topic_metadata"] = metadata;
    entry["message_count"] = t.message_count;
    topics.push_back(entry);
  }
  node["topics_with_message_count"] = topics;
  node["compression_format"] = "";
  node["compression_mode"] = "";
  YAML::Node paths(YAML::NodeType::Sequence);
  for (const std::string& p : info.relative_file_paths) paths.push_back(p);
  node["relative_file_paths"] = paths;
  YAML::Node file_list(YAML::NodeType::Sequence);
  for (const FileInfo& f : files) {
    YAML::Node file;
    file["path"] = f.path;
    file["starting_time"] = TimeNode("nanoseconds_since_epoch", f.starting_time_ns);
    file["duration"] = TimeNode("nanoseconds", f.duration_ns);
    file["message_count"] = f.message_count;
    file_list.push_back(file);
  }
  node["files"] = file_list;
  node["custom_data"] = YAML::Node(YAML::NodeType::Null);
  node["ros_distro"] = info.ros_distro;
  YAML::Emitter out;
  out << node;
  return std::string(out.c_str()) + "\n";
}

std::string WrapMetadata(const std::string& metadata_text) {
  // yaml-cpp indents a nested block map by 2 and its scalars here are one line each (strings
  // with a newline are emitted quoted, "\n" escaped): indenting every line is the nested form.
  std::string out = "rosbag2_bagfile_information:\n";
  out.reserve(metadata_text.size() + metadata_text.size() / 8 + 32);
  std::size_t begin = 0;
  while (begin < metadata_text.size()) {
    std::size_t end = metadata_text.find('\n', begin);
    if (end == std::string::npos) end = metadata_text.size();
    out += "  ";
    out.append(metadata_text, begin, end - begin);
    out += '\n';
    begin = end + 1;
  }
  return out;
}

BagInfo ReadMetadataFile(const std::filesystem::path& file) {
  const std::string name = file.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(name);
  } catch (const YAML::BadFile&) {
    throw BagError(name + ": cannot read the file");
  } catch (const YAML::Exception& e) {
    throw BagError(name + ": not YAML: " + e.what());
  }
  const std::string top = name + ": rosbag2_bagfile_information";
  if (!root.IsMap() || !root["rosbag2_bagfile_information"].IsDefined()) {
    throw BagError(top + ": missing");
  }
  const YAML::Node m = root["rosbag2_bagfile_information"];
  if (!m.IsMap()) throw BagError(top + ": expected a map, got " + Describe(m));

  BagInfo info;
  info.version = static_cast<int>(Int(m, "version", top));
  if (info.version < kOldestReadVersion || info.version > kNewestReadVersion) {
    throw BagError(top + ".version: " + std::to_string(info.version) +
                   " is not a metadata version mocam reads (4 to 9)");
  }
  info.storage_identifier = Text(m, "storage_identifier", top);
  info.duration_ns = Nanoseconds(m, "duration", "nanoseconds", top);
  info.starting_time_ns = Nanoseconds(m, "starting_time", "nanoseconds_since_epoch", top);
  info.message_count = Count(m, "message_count", top);
  info.compression_format = Text(m, "compression_format", top);
  const YAML::Node paths = Child(m, "relative_file_paths", top);
  if (!paths.IsSequence()) {
    throw BagError(top + ".relative_file_paths: expected a list, got " + Describe(paths));
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {
    info.relative_file_paths.push_back(As<std::string>(
        paths[i], top + ".relative_file_paths[" + std::to_string(i) + "]", "a file name"));
  }
  const YAML::Node topics = Child(m, "topics_with_message_count", top);
  if (!topics.IsSequence() && !topics.IsNull()) {
    throw BagError(top + ".topics_with_message_count: expected a list, got " + Describe(topics));
  }
  for (std::size_t i = 0; topics.IsSequence() && i < topics.size(); ++i) {
    const std::string where = top + ".topics_with_message_count[" + std::to_string(i) + "]";
    const YAML::Node entry = topics[i];
    const YAML::Node t = Child(entry, "topic_metadata", where);
    const std::string tw = where + ".topic_metadata";
    TopicInfo ti;
    ti.topic.name = Text(t, "name", tw);
    ti.topic.type = Text(t, "type", tw);
    ti.topic.serialization_format = Text(t, "serialization_format", tw);
    const YAML::Node qos = Child(t, "offered_qos_profiles", tw);
    if (info.version >= 9 || qos.IsSequence()) {
      ti.topic.offered_qos = ParseQosList(qos, tw + ".offered_qos_profiles");
    } else {
      ti.topic.offered_qos =
          ParseQosText(Text(t, "offered_qos_profiles", tw), tw + ".offered_qos_profiles");
    }
    if (info.version >= 7) ti.topic.type_description_hash = Text(t, "type_description_hash", tw);
    ti.message_count = Count(entry, "message_count", where);
    info.topics.push_back(std::move(ti));
  }
  if (info.version >= 8) info.ros_distro = Text(m, "ros_distro", top);
  return info;
}

}  // namespace mocam::bag::internal
