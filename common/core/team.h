#pragma once

/// @file
/// The team of a run: the name that keeps several runs on one DDS domain apart (every mocam
/// endpoint of a team lives in the DDS partition of that name; docs/DDS.md, "Teams"). Its rule,
/// its default, and the private team `mocam run` gives its processes. Pure, no DDS.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace mocam::core {

/// The team when neither --team nor MOCAM_TEAM names one. A constant, not derived from the
/// scenario: an agent started by hand learns the scenario over DDS, so it must know its team
/// before it knows the scenario, and processes started by hand agree only on a fixed name.
inline constexpr std::string_view kDefaultTeam = "mocam";

/// Longest team name. DDS sets no limit, but the partition travels in the discovery data of
/// every endpoint, and a name is typed and logged.
inline constexpr std::size_t kMaxTeamNameLength = 64;

/// Why `team` cannot be a team name; empty if it can. A team is a DDS partition name that must
/// match literally: 1..kMaxTeamNameLength printable ASCII characters other than space, without
/// the partition wildcards `*`, `?`, `[`, `]` (a wildcard would match other teams' partitions)
/// and without `\` (their escape).
std::string TeamNameProblem(std::string_view team);

/// The private team of one `mocam run`: "<scenario name>-<8 hex digits of `random`>", the name
/// cut so that the whole fits kMaxTeamNameLength and any character outside [A-Za-z0-9_.-] (none,
/// for a valid scenario name) replaced by '_'. Distinct runs of one scenario get distinct teams
/// (unless their random numbers collide); the name says in logs which scenario a team runs.
std::string PrivateTeamName(std::string_view scenario_name, std::uint32_t random);

}  // namespace mocam::core
