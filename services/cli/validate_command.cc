// `mocam validate FILE`: load a scenario file with the strict loader and report the first error.

#include <iostream>
#include <memory>
#include <string>

#include "common/core/scenario_loader.h"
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
  app.footer(
      "Exit status: 0 if the file is valid (one line describing it on stdout), 2 if not (the\n"
      "first error on stderr as FILE:LINE:COLUMN: key.path = value: rule).");
  return [file, robots]() {
    // A ScenarioError propagates to main(), which prints "mocam: error: ..." and exits with 2.
    const core::Scenario scenario = core::LoadScenarioFile(*file);
    if (*robots) {
      for (const auto& s : scenario.shadowees) std::cout << s.id << "\n";
      for (const auto& s : scenario.shadowers) std::cout << s.id << "\n";
      return kExitOk;
    }
    std::cout << core::DescribeScenario(scenario) << ": valid\n";
    return kExitOk;
  };
}

const RegisterCommand kRegisterValidate{
    {"validate", "Check a scenario file against the format and the rules of the mathematics", 10,
     SetupValidate}};

}  // namespace
}  // namespace mocam::cli
