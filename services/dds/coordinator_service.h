#pragma once

/// @file
/// `mocam coordinator FILE`: owns the scenario. Loads and validates it with the core's loader,
/// publishes it (reliable, transient local: late and restarted processes receive it), waits
/// until every robot of the scenario — and the recorder — has announced itself ready (a ready
/// check on their status, never a sleep), starts the run, watches its progress (arrival,
/// capture, the end of the run, robots gone silent), publishes the end, and exits 0 when the run
/// converged, 1 when it did not or failed, 2 on bad input. It computes nothing of the law.

#include <chrono>
#include <optional>
#include <string>

#include "services/cli/dds_options.h"

namespace mocam::services {

struct CoordinatorOptions {
  std::string scenario_file;
  /// A fleet file (docs/ROBOTS.md): checked against the run; its observed shadowees are marked
  /// so in the published scenario (runtime::ApplyFleet). Empty: every robot simulated.
  std::string fleet_file;
  DdsCliOptions dds;
  // Unset: the scenario's `run` block (core::RunOptions) decides.
  std::optional<std::string> mode;         ///< lockstep | realtime
  std::optional<double> control_rate_hz;   ///< real time: each agent's control rate
  std::optional<double> time_scale;        ///< real time: scenario seconds per wall second
  std::optional<int> stale_timeout_ms;     ///< a robot silent this long is stale
  bool expect_recorder = true;             ///< wait for the recorder's ready and its files
  std::chrono::seconds ready_timeout{60};  ///< give up when not everyone is ready by then
  /// How long a starting coordinator listens for a run under way to adopt (a restart).
  std::chrono::milliseconds adopt_wait{5000};
  std::chrono::seconds lost_timeout{30};  ///< stop the run when a robot stays silent this long
};

int RunCoordinator(const CoordinatorOptions& options);

}  // namespace mocam::services
