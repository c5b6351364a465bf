#include "common/dds/identity.h"

#include <stdexcept>

#include "common/dds/topics.h"

namespace mocam::dds {

namespace {

constexpr std::string_view kRoot = "mocam/";

bool IsValidInstance(std::string_view s) {
  if (s.empty() || s.size() > 32) return false;
  for (char c : s) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

std::string_view ToString(ProcessRole role) {
  switch (role) {
    case ProcessRole::kCoordinator:
      return "coordinator";
    case ProcessRole::kAgent:
      return "agent";
    case ProcessRole::kRecorder:
      return "recorder";
    case ProcessRole::kLauncher:
      return "launcher";
  }
  return "unknown";
}

std::string ParticipantName(const ProcessIdentity& identity) {
  std::string name(kRoot);
  name += ToString(identity.role);
  switch (identity.role) {
    case ProcessRole::kAgent:
      if (!IsValidRobotId(identity.robot_id)) {
        throw std::invalid_argument("agent identity needs a valid robot id, got '" +
                                    identity.robot_id + "'");
      }
      name += '/';
      name += identity.robot_id;
      return name;
    case ProcessRole::kCoordinator:
    case ProcessRole::kRecorder:
    case ProcessRole::kLauncher:
      if (!identity.robot_id.empty()) {
        throw std::invalid_argument("only an agent identity carries a robot id");
      }
      if (!identity.instance.empty()) {
        if (!IsValidInstance(identity.instance)) {
          throw std::invalid_argument("identity instance '" + identity.instance +
                                      "' must be 1..32 characters [A-Za-z0-9_-]");
        }
        name += '/';
        name += identity.instance;
      }
      return name;
  }
  throw std::invalid_argument("unknown process role");
}

std::string AgentParticipantName(std::string_view robot_id) {
  return ParticipantName({ProcessRole::kAgent, std::string(robot_id), {}});
}

std::optional<ProcessIdentity> ParseParticipantName(std::string_view name) {
  if (name.substr(0, kRoot.size()) != kRoot) return std::nullopt;
  name.remove_prefix(kRoot.size());
  const std::size_t slash = name.find('/');
  const std::string_view role_text = name.substr(0, slash);
  const std::string_view rest =
      slash == std::string_view::npos ? std::string_view{} : name.substr(slash + 1);
  const bool has_rest = slash != std::string_view::npos;
  for (ProcessRole role : {ProcessRole::kCoordinator, ProcessRole::kAgent, ProcessRole::kRecorder,
                           ProcessRole::kLauncher}) {
    if (role_text != ToString(role)) continue;
    ProcessIdentity id;
    id.role = role;
    if (role == ProcessRole::kAgent) {
      if (!has_rest || !IsValidRobotId(rest)) return std::nullopt;
      id.robot_id = std::string(rest);
    } else if (has_rest) {
      if (!IsValidInstance(rest)) return std::nullopt;
      id.instance = std::string(rest);
    }
    return id;
  }
  return std::nullopt;
}

}  // namespace mocam::dds
