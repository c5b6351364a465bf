// mocam: motion camouflage for teams of robots. One binary, one sub-command per service.

#include <algorithm>
#include <exception>
#include <iostream>
#include <map>

#include "common/core/scenario_error.h"
#include "services/cli/command_registry.h"

namespace mocam::cli {

std::vector<CommandSpec>& Commands() {
  static std::vector<CommandSpec> commands;
  return commands;
}

}  // namespace mocam::cli

int main(int argc, char** argv) {
  using namespace mocam::cli;
  CLI::App app{"mocam: motion camouflage for teams of robots (Lyapunov-based control, paper (6))"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mocam 0.1.0");

  auto specs = Commands();
  std::sort(specs.begin(), specs.end(),
            [](const CommandSpec& a, const CommandSpec& b) { return a.order < b.order; });
  std::map<const CLI::App*, std::function<int()>> runners;
  for (const CommandSpec& spec : specs) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.description);
    runners[sub] = spec.setup(*sub);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and the usage hint
    return kExitBadInput;
  }

  try {
    for (const auto& [sub, run] : runners) {
      if (sub->parsed()) return run();
    }
    return kExitBadInput;
  } catch (const mocam::core::ScenarioError& e) {
    std::cerr << "mocam: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "mocam: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
