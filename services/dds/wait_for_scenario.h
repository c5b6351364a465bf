#pragma once

/// @file
/// The first step of every service but the coordinator: wait for the published scenario.

#include <chrono>
#include <optional>
#include <vector>

#include "common/dds/conversions.h"
#include "services/dds/inbox.h"

namespace mocam::services {

/// The run a scenario message announces, converted and checked with core::ValidateScenario, its
/// run block set to the run's settings (as WaitForScenario returns it). Throws
/// std::exception (dds::ConversionError, core::ScenarioError, std::invalid_argument) naming
/// what is wrong.
dds::ScenarioAndRun CheckedRunOfScenario(const msg::Scenario& message);

/// Waits for a valid scenario (converted and checked with core::ValidateScenario); a bad one is
/// logged and ignored. The scenario's run block is set to the run's settings (mode, rate, time
/// scale, stale timeout: what the coordinator runs, command-line overrides included). Other
/// events that arrive meanwhile are appended to `pending` in order.
/// nullopt on timeout or a stop signal.
std::optional<dds::ScenarioAndRun> WaitForScenario(Inbox* inbox,
                                                   std::chrono::steady_clock::time_point deadline,
                                                   std::vector<InboxEvent>* pending);

}  // namespace mocam::services
