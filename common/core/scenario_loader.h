#pragma once

/// @file
/// The strict loader of scenario files (format version 1, docs/SCENARIO_FORMAT.md).
///
/// Strict means: unknown keys, duplicate keys, missing required keys, wrong types, quoted numbers,
/// non-finite and out-of-range numbers are all errors, and so is every semantic rule of
/// ValidateScenario (scenario_validation.h). Every error is a ScenarioError whose what() reads
///   "FILE:LINE:COLUMN: key.path = value: rule"
/// with a 1-based line and column, also for the semantic errors found after parsing. Nothing the
/// file contains makes the loader crash or throw anything other than ScenarioError.

#include <string>

#include "common/core/scenario.h"
#include "common/core/scenario_error.h"
#include "common/core/scenario_validation.h"

namespace mocam::core {

/// Largest scenario file accepted, bytes (a real one is a few kB).
inline constexpr std::size_t kMaxScenarioFileBytes = 1 << 20;

/// Reads, parses and validates the scenario file at `path`; Scenario::source is set to `path`.
/// Throws ScenarioError, naming the file, if it cannot be read.
Scenario LoadScenarioFile(const std::string& path);

/// As LoadScenarioFile, from text; `source_name` stands for the file name in messages and in
/// Scenario::source ("<string>" if empty).
Scenario LoadScenarioString(const std::string& yaml_text, const std::string& source_name);

/// One line for logs and `mocam validate`, e.g.
/// "paper-scenario-1: 1 shadowee, 1 shadower, 0 obstacles; rk4 h=0.01 s, t_max=200 s".
std::string DescribeScenario(const Scenario& s);

}  // namespace mocam::core
