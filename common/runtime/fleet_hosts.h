#pragma once

/// @file
/// Where each process of a run across test-bed hosts runs, from a fleet file (docs/TESTBED.md):
/// what `mocam fleet hosts` prints for deploy/netns/run_across.sh --fleet.

#include <string>
#include <vector>

#include "common/core/scenario.h"
#include "common/runtime/fleet.h"

namespace mocam::runtime {

/// One line per process, in this order:
///   coordinator HOST
///   recorder HOST
///   discovery_server HOST          (only if the file gives one)
///   robot ID HOST PLANT            (every robot of `scenario`, shadowees first; PLANT sim, ros2
///                                   or observed: the robots that get a stand-in)
/// The fleet is checked against the scenario first (ValidateFleetAgainst). Throws
/// core::ScenarioError at the fleet's own key when the coordinator, the recorder or a robot of
/// the scenario has no host: across hosts every process needs one.
std::vector<std::string> FleetHostLines(const Fleet& fleet, const core::Scenario& scenario);

}  // namespace mocam::runtime
