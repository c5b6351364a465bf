#include "common/core/team.h"

#include <cstdio>

namespace mocam::core {

std::string TeamNameProblem(std::string_view team) {
  if (team.empty()) return "a team name must not be empty";
  if (team.size() > kMaxTeamNameLength) {
    return "a team name has at most " + std::to_string(kMaxTeamNameLength) +
           " characters, this one " + std::to_string(team.size());
  }
  for (std::size_t i = 0; i < team.size(); ++i) {
    const char c = team[i];
    const std::string at = " (character " + std::to_string(i + 1) + ")";
    if (c == '*' || c == '?' || c == '[' || c == ']' || c == '\\') {
      return std::string("'") + c + "'" + at +
             " is a DDS partition wildcard or escape; it would match other teams' partitions";
    }
    // Printable ASCII without space: a name that survives shells, logs and environment files.
    if (c <= ' ' || c > '~') {
      return "only printable ASCII characters other than space are allowed, not byte " +
             std::to_string(static_cast<unsigned char>(c)) + at;
    }
  }
  return "";
}

std::string PrivateTeamName(std::string_view scenario_name, std::uint32_t random) {
  char suffix[10];
  std::snprintf(suffix, sizeof suffix, "-%08x", static_cast<unsigned>(random));
  const std::size_t room = kMaxTeamNameLength - (sizeof suffix - 1);
  std::string team;
  for (char c : scenario_name.substr(0, room)) {
    const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                       c == '_' || c == '.' || c == '-';
    team += plain ? c : '_';
  }
  if (team.empty()) team = std::string(kDefaultTeam);
  return team + suffix;
}

}  // namespace mocam::core
