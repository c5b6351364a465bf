#pragma once

/// @file
/// The command-line options every DDS role shares (--profile, --domain, --interface,
/// --discovery-server, --team) and the check of a robot id given with --id. The options struct is
/// plain data, so the DDS services take it without depending on CLI11.

#include <optional>
#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace mocam::services {

/// --profile, --domain, --interface, --discovery-server, --team (each falls back to the
/// environment: MOCAM_DDS_PROFILE, MOCAM_DOMAIN_ID / ROS_DOMAIN_ID, MOCAM_DDS_INTERFACE,
/// MOCAM_DISCOVERY_SERVER, MOCAM_TEAM; docs/DDS.md).
struct DdsCliOptions {
  std::string profile;
  std::optional<int> domain;
  std::string interface;
  std::string discovery_server;
  /// The team (DDS partition) of the process; empty: MOCAM_TEAM, else core::kDefaultTeam.
  std::string team;
};

/// Adds the options above to `app`, filling `options`.
void AddDdsOptions(CLI::App& app, DdsCliOptions* options);

/// Whether `id` (the value of --id) can be a robot id (dds::IsValidRobotId); logs the error
/// if not.
bool CheckRobotIdOption(const std::string& id);

}  // namespace mocam::services
