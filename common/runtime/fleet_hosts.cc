#include "common/runtime/fleet_hosts.h"

#include "common/runtime/fleet_summary.h"

namespace mocam::runtime {
namespace {

const char* const kAcrossHosts =
    "required for a run across test-bed hosts (deploy/netns/run_across.sh --fleet): ";

[[noreturn]] void Missing(const Fleet& fleet, const std::string& path, const std::string& what) {
  throw core::ScenarioError(fleet.where.Find(path), path, "",
                            std::string("required key is missing; ") + kAcrossHosts + what);
}

}  // namespace

std::vector<std::string> FleetHostLines(const Fleet& fleet, const core::Scenario& scenario) {
  ValidateFleetAgainst(fleet, scenario);
  if (!fleet.coordinator_host) {
    Missing(fleet, "coordinator", "the coordinator's host, coordinator: {host: hN}");
  }
  if (!fleet.recorder_host) Missing(fleet, "recorder", "the recorder's host, recorder: {host: hN}");
  std::vector<std::string> lines = {"coordinator " + *fleet.coordinator_host,
                                    "recorder " + *fleet.recorder_host};
  if (fleet.discovery_server_host) {
    lines.push_back("discovery_server " + *fleet.discovery_server_host);
  }
  std::vector<std::string> ids;
  for (const core::Shadowee& e : scenario.shadowees) ids.push_back(e.id);
  for (const core::Shadower& h : scenario.shadowers) ids.push_back(h.id);
  for (const std::string& id : ids) {
    const auto it = fleet.robots.find(id);
    if (it == fleet.robots.end()) {
      throw core::ScenarioError(fleet.where.Find("robots"), "robots." + id, "",
                                std::string("robot of the scenario not listed; ") + kAcrossHosts +
                                    "the host of its agent, " + id + ": {host: hN}");
    }
    if (!it->second.host) {
      Missing(fleet, "robots." + id + ".host", "the host h1..h64 of its agent");
    }
    lines.push_back("robot " + id + " " + *it->second.host + " " + PlantName(it->second.plant));
  }
  return lines;
}

}  // namespace mocam::runtime
