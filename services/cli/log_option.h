#pragma once

/// @file
/// `--log-level LEVEL` on the command line of every role (coordinator, agent, recorder, robot,
/// run), validated strictly: any other word is a bad command line (exit status 2, CLI11 names
/// the option and the value).

#include <CLI/CLI.hpp>
#include <string>

#include "common/log/log.h"

namespace mocam::cli {

/// Adds `--log-level` to `app`; the value lands in `*level` (default "info").
CLI::Option* AddLogLevelOption(CLI::App& app, std::string* level);

/// The level of a value AddLogLevelOption accepted.
log::Level ParsedLogLevel(const std::string& level);

}  // namespace mocam::cli
