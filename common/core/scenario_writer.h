#pragma once

/// @file
/// Writes a Scenario as a version-1 scenario file (docs/SCENARIO_FORMAT.md) with every value
/// explicit, so that LoadScenarioString(ScenarioToYaml(s)) gives s back exactly. The recorder of
/// a distributed run uses it to leave DIR/scenario.yaml beside its trace, as `simulate` does.

#include <string>

#include "common/core/scenario.h"

namespace mocam::core {

std::string ScenarioToYaml(const Scenario& scenario);

}  // namespace mocam::core
