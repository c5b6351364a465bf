#include "common/ros2/definitions.h"

#include <algorithm>
#include <cstddef>
#include <functional>
#include <set>

#include "common/ros2/embedded_msgs.h"

namespace mocam::ros2 {
namespace {

constexpr std::string_view kDdsInfix = "::dds_::";
constexpr std::string_view kTopicPrefix = "rt/";

// rosbag2's list (rosbag2_cpp local_message_definition_source.cpp): field types that are not
// messages. Bounded strings ("string<=64") never reach it: their type token is not followed by
// white space, as in rosbag2's pattern.
const std::set<std::string_view, std::less<>>& Primitives() {
  static const std::set<std::string_view, std::less<>> primitives = {
      "bool",   "byte",  "char",   "float32", "float64", "int8",   "uint8",  "int16",
      "uint16", "int32", "uint32", "int64",   "uint64",  "string", "wstring"};
  return primitives;
}

bool IsLower(char c) { return c >= 'a' && c <= 'z'; }
bool IsUpper(char c) { return c >= 'A' && c <= 'Z'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// A ROS 2 package or namespace name: [a-z][a-z0-9_]*.
bool IsPackageName(std::string_view s) {
  if (s.empty() || !IsLower(s.front())) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return IsLower(c) || IsDigit(c) || c == '_'; });
}

// A ROS 2 type name: [A-Z][A-Za-z0-9_]* (the underscore for service Request/Response types).
bool IsTypeName(std::string_view s) {
  if (s.empty() || !IsUpper(s.front())) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return IsLower(c) || IsUpper(c) || IsDigit(c) || c == '_'; });
}

// Splits "a/b/c" on '/' (empty parts kept, so "a//c" has three).
std::vector<std::string_view> Split(std::string_view s, std::string_view sep) {
  std::vector<std::string_view> parts;
  std::size_t from = 0;
  while (true) {
    const std::size_t at = s.find(sep, from);
    parts.push_back(
        s.substr(from, at == std::string_view::npos ? std::string_view::npos : at - from));
    if (at == std::string_view::npos) return parts;
    from = at + sep.size();
  }
}

const internal::EmbeddedMsg* Find(std::string_view ros_type) {
  const internal::EmbeddedMsg* begin = internal::kEmbeddedMsgs;
  const internal::EmbeddedMsg* end = begin + internal::kEmbeddedMsgCount;
  const internal::EmbeddedMsg* it = std::lower_bound(
      begin, end, ros_type,
      [](const internal::EmbeddedMsg& m, std::string_view t) { return m.type < t; });
  return it != end && it->type == ros_type ? it : nullptr;
}

// The message types a .msg text uses, named as rosbag2 names them ("pkg/Type"; a bare "Type" is
// of `package`), sorted (rosbag2 keeps them in a std::set): the first token of every line that
// is a type followed by an optional array suffix and white space, and not a primitive.
std::set<std::string> Dependencies(std::string_view text, std::string_view package) {
  std::set<std::string> deps;
  for (std::string_view line : Split(text, "\n")) {
    std::size_t i = line.find_first_not_of(" \t\r");
    if (i == std::string_view::npos) continue;
    const std::size_t start = i;
    while (i < line.size() && (IsLower(line[i]) || IsUpper(line[i]) || IsDigit(line[i]) ||
                               line[i] == '_' || line[i] == '/')) {
      ++i;
    }
    if (i == start) continue;  // a comment or not a field
    const std::string_view type = line.substr(start, i - start);
    if (i < line.size() && line[i] == '[') {
      const std::size_t close = line.find(']', i);
      if (close == std::string_view::npos) continue;
      i = close + 1;
    }
    if (i >= line.size() || (line[i] != ' ' && line[i] != '\t')) continue;
    if (Primitives().count(type) > 0) continue;
    if (type.find('/') == std::string_view::npos) {
      deps.insert(std::string(package) + "/" + std::string(type));
    } else {
      deps.insert(std::string(type));
    }
  }
  return deps;
}

// "pkg/Type" → "pkg/msg/Type", the key of the embedded table; other forms unchanged.
std::string FullName(const std::string& name) {
  const std::vector<std::string_view> parts = Split(name, "/");
  if (parts.size() != 2) return name;
  return std::string(parts[0]) + "/msg/" + std::string(parts[1]);
}

}  // namespace

std::optional<std::string> ConcatenatedDefinition(std::string_view ros_type) {
  const internal::EmbeddedMsg* root = Find(ros_type);
  if (root == nullptr) return std::nullopt;
  // Depth-first, each dependency once, in the order and with the "MSG: pkg/Type" names that
  // rosbag2's get_full_text writes (its documentation shows pkg/msg/Type, but its writer names
  // a dependency as the .msg spells it, and @foxglove/rosmsg resolves "std_msgs/Header" only so).
  std::set<std::string> seen;
  bool complete = true;
  std::function<std::string(const internal::EmbeddedMsg&)> append =
      [&](const internal::EmbeddedMsg& msg) {
        std::string out = msg.text;
        const std::string_view type = msg.type;
        for (const std::string& dep : Dependencies(msg.text, type.substr(0, type.find('/')))) {
          if (!seen.insert(FullName(dep)).second) continue;
          const internal::EmbeddedMsg* found = Find(FullName(dep));
          if (found == nullptr) {
            complete = false;
            continue;
          }
          out += "\n" + std::string(80, '=') + "\nMSG: " + dep + "\n" + append(*found);
        }
        return out;
      };
  std::string text = append(*root);
  // A definition missing a type it uses would not decode: not known, rather than half known.
  if (!complete) return std::nullopt;
  return text;
}

std::optional<std::string> RosTypeOfDdsType(std::string_view dds_type) {
  // pkg::ns::dds_::Type_
  const std::size_t infix = dds_type.find(kDdsInfix);
  if (infix == std::string_view::npos) return std::nullopt;
  const std::vector<std::string_view> head = Split(dds_type.substr(0, infix), "::");
  std::string_view name = dds_type.substr(infix + kDdsInfix.size());
  if (head.size() != 2 || !IsPackageName(head[0]) || !IsPackageName(head[1])) {
    return std::nullopt;
  }
  if (name.size() < 2 || name.back() != '_') return std::nullopt;
  name.remove_suffix(1);
  if (!IsTypeName(name)) return std::nullopt;
  return std::string(head[0]) + "/" + std::string(head[1]) + "/" + std::string(name);
}

std::optional<std::string> DdsTypeOfRosType(std::string_view ros_type) {
  const std::vector<std::string_view> parts = Split(ros_type, "/");
  if (parts.size() != 3 || !IsPackageName(parts[0]) || !IsPackageName(parts[1]) ||
      !IsTypeName(parts[2])) {
    return std::nullopt;
  }
  return std::string(parts[0]) + "::" + std::string(parts[1]) + std::string(kDdsInfix) +
         std::string(parts[2]) + "_";
}

std::optional<std::string> RosTopicOfDdsTopic(std::string_view dds_topic) {
  if (dds_topic.size() <= kTopicPrefix.size() ||
      dds_topic.substr(0, kTopicPrefix.size()) != kTopicPrefix) {
    return std::nullopt;
  }
  const std::string_view rest = dds_topic.substr(kTopicPrefix.size());
  if (rest.front() == '/') return std::nullopt;  // "rt//x" is no ROS 2 name
  return "/" + std::string(rest);
}

std::string DdsTopicOfRosTopic(std::string_view ros_topic) {
  if (!ros_topic.empty() && ros_topic.front() == '/') ros_topic.remove_prefix(1);
  return std::string(kTopicPrefix) + std::string(ros_topic);
}

std::vector<std::string> KnownRosTypes() {
  std::vector<std::string> types;
  for (std::size_t i = 0; i < internal::kEmbeddedMsgCount; ++i) {
    types.emplace_back(internal::kEmbeddedMsgs[i].type);
  }
  return types;
}

}  // namespace mocam::ros2
