#include "services/cli/dds_options.h"

#include <CLI/CLI.hpp>

#include "common/core/team.h"
#include "common/dds/participant_options.h"
#include "common/dds/topics.h"
#include "services/dds/signals_and_log.h"

namespace mocam::services {
namespace {

CLI::Validator TeamNameValidator() {
  return CLI::Validator([](std::string& team) { return core::TeamNameProblem(team); }, "TEAM",
                        "team name");
}

}  // namespace

void AddDdsOptions(CLI::App& app, DdsCliOptions* options) {
  app.add_option("--profile", options->profile,
                 "DDS profile: local (default; loopback + shared memory), lan, discovery-server "
                 "[env MOCAM_DDS_PROFILE]");
  app.add_option("--domain", options->domain,
                 "DDS domain id 0..232 [env MOCAM_DOMAIN_ID, then ROS_DOMAIN_ID, then 0]")
      ->check(CLI::Range(0, dds::kMaxDomainId));
  app.add_option("--interface", options->interface,
                 "network interface for the lan profile [env MOCAM_DDS_INTERFACE]");
  app.add_option("--discovery-server", options->discovery_server,
                 "HOST:PORT[;HOST:PORT...] for the discovery-server profile "
                 "[env MOCAM_DISCOVERY_SERVER]");
  app.add_option("--team", options->team,
                 "team: the DDS partition of this process's mocam topics; only processes of one "
                 "team hear each other (ROS 2 robot topics excepted) [env MOCAM_TEAM, else " +
                     std::string(core::kDefaultTeam) + "; docs/DDS.md]")
      ->check(TeamNameValidator());
}

bool CheckRobotIdOption(const std::string& id) {
  if (dds::IsValidRobotId(id)) return true;
  Log("error: --id " + id +
      ": must be 1..64 characters [A-Za-z][A-Za-z0-9_]* (a robot id of the scenario)");
  return false;
}

}  // namespace mocam::services
