// `mocam validate FILE [--fleet FLEET]`: load a scenario file (and a fleet file checked against
// it) with the strict loaders and report the first error.

#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "common/core/scenario_loader.h"
#include "common/runtime/fleet.h"
#include "common/runtime/fleet_summary.h"
#include "services/cli/command_registry.h"

namespace mocam::cli {
namespace {

std::function<int()> SetupValidate(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  app.add_option("file", *file, "Scenario file (YAML, format version 1, docs/SCENARIO_FORMAT.md)")
      ->required();
  auto robots = std::make_shared<bool>(false);
  app.add_flag("--robots", *robots,
               "Print the robot ids instead, one per line (shadowees, then shadowers), e.g. to "
               "start one `mocam agent --id` per robot");
  auto fleet_file = std::make_shared<std::string>();
  app.add_option("--fleet", *fleet_file,
                 "Fleet file (YAML, docs/ROBOTS.md): how each robot is embodied; checked against "
                 "the scenario, then summarised one robot per line");
  app.footer(
      "Exit status: 0 if the file is valid (one line describing it on stdout; with --fleet, the\n"
      "fleet's summary after it), 2 if not (the first error on stderr as\n"
      "FILE:LINE:COLUMN: key.path = value: rule).");
  return [file, robots, fleet_file]() {
    // A ScenarioError propagates to main(), which prints "mocam: error: ..." and exits with 2.
    const core::Scenario scenario = core::LoadScenarioFile(*file);
    std::optional<runtime::Fleet> fleet;
    if (!fleet_file->empty()) {
      fleet = runtime::LoadFleetFile(*fleet_file);
      runtime::ValidateFleetAgainst(*fleet, scenario);
    }
    if (*robots) {
      for (const auto& s : scenario.shadowees) std::cout << s.id << "\n";
      for (const auto& s : scenario.shadowers) std::cout << s.id << "\n";
      return kExitOk;
    }
    std::cout << core::DescribeScenario(scenario) << ": valid\n";
    if (fleet) std::cout << runtime::DescribeFleet(*fleet, scenario);
    return kExitOk;
  };
}

const RegisterCommand kRegisterValidate{
    {"validate", "Check a scenario file against the format and the rules of the mathematics", 10,
     SetupValidate}};

}  // namespace
}  // namespace mocam::cli
