#include "common/dds/topics.h"

#include <stdexcept>

namespace mocam::dds {

namespace {
constexpr std::string_view kStatePrefix = "rt/mocam/robot/";
constexpr std::string_view kStateSuffix = "/state";

bool IsAsciiLetter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
bool IsAsciiDigit(char c) { return c >= '0' && c <= '9'; }

/// `rt/mocam/robot/<robot_id><suffix>`; throws std::invalid_argument unless IsValidRobotId.
std::string RobotTopic(std::string_view robot_id, std::string_view suffix) {
  if (!IsValidRobotId(robot_id)) {
    throw std::invalid_argument("robot id '" + std::string(robot_id) +
                                "' cannot name a DDS topic: it must be 1..64 characters "
                                "[A-Za-z][A-Za-z0-9_]*");
  }
  std::string topic(kStatePrefix);
  topic += robot_id;
  topic += suffix;
  return topic;
}
}  // namespace

bool IsValidRobotId(std::string_view id) {
  if (id.empty() || id.size() > kMaxRobotIdLength || !IsAsciiLetter(id.front())) return false;
  for (char c : id) {
    if (!IsAsciiLetter(c) && !IsAsciiDigit(c) && c != '_') return false;
  }
  return true;
}

std::string RobotStateTopic(std::string_view robot_id) {
  return RobotTopic(robot_id, kStateSuffix);
}

std::string RobotStageTopic(std::string_view robot_id) { return RobotTopic(robot_id, "/stage"); }

std::string RobotResumeTopic(std::string_view robot_id) { return RobotTopic(robot_id, "/resume"); }

std::string RobotCmdVelTopic(std::string_view robot_id) { return RobotTopic(robot_id, "/cmd_vel"); }

std::string RobotPoseTopic(std::string_view robot_id) { return RobotTopic(robot_id, "/pose"); }

std::optional<std::string> RobotIdOfStateTopic(std::string_view topic) {
  if (topic.size() <= kStatePrefix.size() + kStateSuffix.size() ||
      topic.substr(0, kStatePrefix.size()) != kStatePrefix ||
      topic.substr(topic.size() - kStateSuffix.size()) != kStateSuffix) {
    return std::nullopt;
  }
  std::string_view id =
      topic.substr(kStatePrefix.size(), topic.size() - kStatePrefix.size() - kStateSuffix.size());
  if (!IsValidRobotId(id)) return std::nullopt;
  return std::string(id);
}

}  // namespace mocam::dds
