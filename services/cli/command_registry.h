#pragma once

/// @file
/// Sub-commands of the `mocam` binary register themselves here, one source file each, so that
/// main.cc does not have to know them.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace mocam::cli {

/// Exit statuses shared by every sub-command.
enum ExitStatus : int {
  kExitOk = 0,
  kExitFailure = 1,   ///< the run itself failed (did not converge, a robot was lost, …)
  kExitBadInput = 2,  ///< a bad command line or scenario file; nothing was run
  kExitInternal = 3,  ///< a bug: an unexpected exception
};

/// Adds the sub-command's options to `app` and returns the function that runs it once parsed.
using CommandSetup = std::function<std::function<int()>(CLI::App& app)>;

struct CommandSpec {
  std::string name;
  std::string description;
  int order = 0;  ///< position in `mocam --help`
  CommandSetup setup;
};

std::vector<CommandSpec>& Commands();

/// Static registrar: `static const RegisterCommand kReg{{"validate", "…", 10, Setup}};`
struct RegisterCommand {
  explicit RegisterCommand(CommandSpec spec) { Commands().push_back(std::move(spec)); }
};

}  // namespace mocam::cli
