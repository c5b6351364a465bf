#pragma once

/// @file
/// One supervised run of a set of children in which one child, the *main* one (the
/// coordinator), decides the end: start them all, relay their output, wait for the main child,
/// give the others a grace period to end by themselves, stop what is left, remove the
/// shared-memory files they left, and report. `mocam run` is this with the plan of run_plan.h;
/// the tests run it with /bin/sh children.
///
/// Exit status: the main child's exit status; 128 + N if it was killed by signal N; 130 / 143 /
/// 129 if the launcher got SIGINT / SIGTERM / SIGHUP; 1 if a child could not be started, the run
/// exceeded its timeout, or the main child exited 0 but the outputs child (the recorder) did
/// not.

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "services/launcher/launch_console.h"
#include "services/launcher/process_supervisor.h"
#include "services/launcher/shm_cleanup.h"

namespace mocam::launcher {

/// Exit status for a run that failed in the launcher (start failure, timeout, outputs lost).
inline constexpr int kLaunchFailed = 1;

struct LaunchSettings {
  /// Started in this order.
  std::vector<ChildSpec> children;
  /// The child whose end ends the run and whose status is the run's. Must be in `children`.
  std::string main_child = "coordinator";
  /// If set, a main-child 0 becomes kLaunchFailed unless this child also exits 0.
  std::string outputs_child = "recorder";
  /// Children that run until they are stopped (the stand-in robots of --simulate-robots): once
  /// the main child and every other child have ended, they get SIGTERM at once, as a real
  /// robot's driver would be switched off, instead of the grace period and a warning.
  std::vector<std::string> stopped_at_end;
  /// How long the others may take to end by themselves after the main child ended, and how
  /// long a child gets between SIGTERM and SIGKILL.
  std::chrono::milliseconds grace{5000};
  /// Wall-clock bound of the whole run, from the first start.
  std::chrono::milliseconds timeout{std::chrono::hours(1)};
  /// Where to remove the children's Fast DDS files afterwards (shm_cleanup.h); nullopt: no
  /// clean-up.
  std::optional<std::string> shm_dir = std::string(kShmDir);
  /// The run's DDS domain: only its ports are cleaned up.
  std::optional<int> domain_id;
  /// SIGINT / SIGTERM / SIGHUP stop the run (ProcessSupervisor::Options::handle_signals).
  bool handle_signals = true;
};

struct LaunchResult {
  int exit_code = 0;
  /// Why the run ended as it did, one phrase ("the coordinator's exit status", "timeout").
  std::string reason;
  bool timed_out = false;
  bool start_failed = false;
  /// The first SIGINT / SIGTERM / SIGHUP the launcher received.
  std::optional<int> signal;
  std::vector<ChildStatus> children;
  ShmCleanupReport shm;
};

/// Runs `settings` and writes the children's output and the final report (one line per child:
/// name, how it ended, runtime) through `console`. Throws std::invalid_argument if main_child
/// is not among the children.
LaunchResult Launch(const LaunchSettings& settings, LaunchConsole& console);

}  // namespace mocam::launcher
