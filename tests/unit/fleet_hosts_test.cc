// Tests of the host of every process of a run across test-bed hosts (runtime/fleet_hosts.h).

#include "common/runtime/fleet_hosts.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/core/scenario_loader.h"

namespace mocam::runtime {
namespace {

using Lines = std::vector<std::string>;

core::Scenario Paper1() {
  return core::LoadScenarioFile(std::string(MOCAM_SOURCE_DIR) +
                                "/deploy/scenarios/paper-scenario-1.yaml");
}

/// The message of the error FleetHostLines raises for `text` (a test failure if none).
std::string HostsError(const std::string& text, const core::Scenario& scenario) {
  try {
    FleetHostLines(ParseFleet(text, "f.yaml"), scenario);
  } catch (const core::ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

TEST(FleetHostsTest, OneLinePerProcessInTheScenarioOrder) {
  const Fleet fleet = ParseFleet(
      "robots:\n  hunter: {host: h3}\n  prey: {host: h2}\ncoordinator: {host: h1}\n"
      "recorder: {host: h4}\n",
      "f.yaml");
  EXPECT_EQ(FleetHostLines(fleet, Paper1()),
            (Lines{"coordinator h1", "recorder h4", "robot prey h2 sim", "robot hunter h3 sim"}));
  const Fleet with_server = ParseFleet(
      "coordinator: {host: h1}\nrecorder: {host: h1}\ndiscovery_server: {host: h5}\n"
      "robots: {prey: {host: h2}, hunter: {host: h2}}\n",
      "f.yaml");
  EXPECT_EQ(FleetHostLines(with_server, Paper1()),
            (Lines{"coordinator h1", "recorder h1", "discovery_server h5", "robot prey h2 sim",
                   "robot hunter h2 sim"}));
}

TEST(FleetHostsTest, TheDeployedFleetsPlaceEveryProcess) {
  const std::string root = MOCAM_SOURCE_DIR;
  const Fleet fleet =
      LoadFleetFile(root + "/deploy/fleets/paper-scenario-2-unicycle-hunter.fleet.yaml");
  const core::Scenario scenario = core::LoadScenarioFile(
      root + "/deploy/scenarios/paper-scenario-2-unicycle-hunter-realtime.yaml");
  EXPECT_EQ(FleetHostLines(fleet, scenario),
            (Lines{"coordinator h1", "recorder h1", "robot prey h2 sim", "robot hunter h3 ros2"}));
  const Fleet mixed = LoadFleetFile(root + "/deploy/fleets/mixed-team-speed-limits.fleet.yaml");
  const core::Scenario team =
      core::LoadScenarioFile(root + "/deploy/scenarios/mixed-team-speed-limits-realtime.yaml");
  EXPECT_EQ(FleetHostLines(mixed, team).size(), 7u);
}

TEST(FleetHostsTest, EveryProcessNeedsAHost) {
  const core::Scenario scenario = Paper1();
  EXPECT_EQ(HostsError("recorder: {host: h1}\nrobots: {prey: {host: h2}, hunter: {host: h3}}\n",
                       scenario),
            "f.yaml:1:1: coordinator: required key is missing; required for a run across "
            "test-bed hosts (deploy/netns/run_across.sh --fleet): the coordinator's host, "
            "coordinator: {host: hN}");
  EXPECT_EQ(
      HostsError("coordinator: {host: h1}\nrobots: {prey: {host: h2}, hunter: {host: h3}}\n",
                 scenario),
      "f.yaml:1:1: recorder: required key is missing; required for a run across test-bed hosts "
      "(deploy/netns/run_across.sh --fleet): the recorder's host, recorder: {host: hN}");
  EXPECT_EQ(HostsError("coordinator: {host: h1}\nrecorder: {host: h1}\nrobots:\n  prey: {host: "
                       "h2}\n  hunter: {plant: sim}\n",
                       scenario),
            "f.yaml:5:11: robots.hunter.host: required key is missing; required for a run across "
            "test-bed hosts (deploy/netns/run_across.sh --fleet): the host h1..h64 of its agent");
  EXPECT_EQ(HostsError("coordinator: {host: h1}\nrecorder: {host: h1}\nrobots:\n  prey: {host: "
                       "h2}\n",
                       scenario),
            "f.yaml:4:3: robots.hunter: robot of the scenario not listed; required for a run "
            "across test-bed hosts (deploy/netns/run_across.sh --fleet): the host of its agent, "
            "hunter: {host: hN}");
  // The fleet is checked against the scenario first.
  const std::string message = HostsError(
      "coordinator: {host: h1}\nrecorder: {host: h1}\nrobots: {wolf: {host: h2}}\n", scenario);
  EXPECT_NE(message.find("robots.wolf: no robot of the scenario"), std::string::npos) << message;
}

}  // namespace
}  // namespace mocam::runtime
