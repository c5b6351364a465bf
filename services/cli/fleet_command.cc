// `mocam fleet hosts FILE --scenario S`: the test-bed host of every process of a run, from a
// fleet file, one `role host` line each, for deploy/netns/run_across.sh --fleet.

#include <iostream>
#include <memory>
#include <string>

#include "common/core/scenario_loader.h"
#include "common/runtime/fleet.h"
#include "common/runtime/fleet_hosts.h"
#include "services/cli/command_registry.h"

namespace mocam::cli {
namespace {

std::function<int()> SetupFleet(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto scenario_file = std::make_shared<std::string>();
  app.require_subcommand(1, 1);
  CLI::App* hosts = app.add_subcommand(
      "hosts", "Print where each process of a run across test-bed hosts runs (docs/TESTBED.md)");
  hosts->add_option("file", *file, "Fleet file (YAML, docs/ROBOTS.md)")->required();
  hosts->add_option("--scenario", *scenario_file, "The scenario the fleet runs")->required();
  hosts->footer(
      "Prints 'coordinator HOST', 'recorder HOST', 'discovery_server HOST' (if given) and\n"
      "'robot ID HOST PLANT' for every robot of the scenario. Exit status 0; 2 if the fleet does\n"
      "not fit the scenario or a process has no host (the error on stderr as\n"
      "FILE:LINE:COLUMN: key.path = value: rule).");
  return [file, scenario_file]() {
    // A ScenarioError propagates to main(), which prints "mocam: error: ..." and exits with 2.
    const core::Scenario scenario = core::LoadScenarioFile(*scenario_file);
    const runtime::Fleet fleet = runtime::LoadFleetFile(*file);
    for (const std::string& line : runtime::FleetHostLines(fleet, scenario)) {
      std::cout << line << "\n";
    }
    return kExitOk;
  };
}

const RegisterCommand kRegisterFleet{
    {"fleet", "Read a fleet file: the test-bed host of every process (fleet hosts)", 12,
     SetupFleet}};

}  // namespace
}  // namespace mocam::cli
