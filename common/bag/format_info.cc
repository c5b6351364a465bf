// FormatInfo: the text of `ros2 bag info` (Jazzy's rosbag2_py/format_bag_metadata.cpp), line
// for line: the same labels, 19-column indent, local-time dates and service-event split.

#include <ctime>
#include <iomanip>
#include <sstream>

#include "common/bag/bag.h"

namespace mocam::bag {
namespace {

constexpr int kIndent = 19;  // "Topic information: " and the columns under it
constexpr std::int64_t kNsPerSec = 1'000'000'000;

std::string Seconds(std::int64_t ns) {
  std::ostringstream out;
  out << ns / kNsPerSec << "." << std::setw(9) << std::setfill('0') << ns % kNsPerSec;
  return out.str();
}

// "Apr  9 2020 06:27:36.763032325 (1586406456.763032325)" in the local time zone, as ros2 does.
std::string TimePoint(std::int64_t ns) {
  const std::time_t seconds = static_cast<std::time_t>(ns / kNsPerSec);
  std::tm local{};
  localtime_r(&seconds, &local);
  std::ostringstream out;
  out << std::put_time(&local, "%b %e %Y") << " " << std::put_time(&local, "%H:%M:%S") << "."
      << std::setw(9) << std::setfill('0') << ns % kNsPerSec << " (" << Seconds(ns) << ")";
  return out.str();
}

std::string FileSize(std::uint64_t bytes) {
  static const char* const kUnits[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  double size = static_cast<double>(bytes);
  int unit = 0;
  while (size >= 1024 && unit < 4) {
    size /= 1024;
    ++unit;
  }
  std::ostringstream out;
  out << std::fixed << std::setprecision(unit == 0 ? 0 : 1) << size << " " << kUnits[unit];
  return out.str();
}

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// rosbag2_cpp::is_service_event_topic: "<service>/_service_event" of a "pkg/srv/X_Event".
bool IsServiceEvent(const Topic& t) {
  return EndsWith(t.name, "/_service_event") && t.type.find("/srv/") != std::string::npos &&
         EndsWith(t.type, "_Event");
}

}  // namespace

std::string FormatInfo(const BagInfo& info, const std::filesystem::path& /*bag_path*/) {
  const std::string pad(kIndent, ' ');
  std::ostringstream out;
  std::uint64_t service_messages = 0;
  std::vector<const TopicInfo*> topics;
  std::vector<const TopicInfo*> services;
  for (const TopicInfo& t : info.topics) {
    if (IsServiceEvent(t.topic)) {
      services.push_back(&t);
      service_messages += t.message_count;
    } else {
      topics.push_back(&t);
    }
  }
  out << "\n";
  out << "Files:             ";
  for (std::size_t i = 0; i < info.relative_file_paths.size(); ++i) {
    out << (i == 0 ? "" : pad) << info.relative_file_paths[i] << "\n";
  }
  if (info.relative_file_paths.empty()) out << "\n";
  out << "Bag size:          " << FileSize(info.bag_size) << "\n";
  out << "Storage id:        " << info.storage_identifier << "\n";
  out << "ROS Distro:        " << (info.ros_distro.empty() ? "unknown" : info.ros_distro) << "\n";
  out << "Duration:          " << Seconds(info.duration_ns) << "s\n";
  out << "Start:             " << TimePoint(info.starting_time_ns) << "\n";
  out << "End:               " << TimePoint(info.starting_time_ns + info.duration_ns) << "\n";
  out << "Messages:          " << info.message_count - service_messages << "\n";
  out << "Topic information: ";
  for (std::size_t i = 0; i < topics.size(); ++i) {
    const TopicInfo& t = *topics[i];
    out << (i == 0 ? "" : pad) << "Topic: " << t.topic.name << " | Type: " << t.topic.type
        << " | Count: " << t.message_count
        << " | Serialization Format: " << t.topic.serialization_format << "\n";
  }
  if (topics.empty()) out << "\n";
  out << "Service:           " << services.size() << "\n";
  out << "Service information: ";
  for (std::size_t i = 0; i < services.size(); ++i) {
    const Topic& t = services[i]->topic;
    const std::string name =
        t.name.substr(0, t.name.size() - std::string("/_service_event").size());
    const std::string type = t.type.substr(0, t.type.size() - std::string("_Event").size());
    out << (i == 0 ? "" : std::string(kIndent + 2, ' ')) << "Service: " << name
        << " | Type: " << type << " | Event Count: " << services[i]->message_count
        << " | Serialization Format: " << t.serialization_format << "\n";
  }
  return out.str();
}

}  // namespace mocam::bag
