#pragma once

/// @file
/// The log of a mocam process: one line per event on stderr, with the process's role and id
/// and the event's level (spdlog underneath; this header does not expose it):
///
///   [agent/hunter] ready: lock-step, 2 robots          (info: no level word)
///   [agent/hunter] warning: not every reader acknowledged the last states within 5 s
///   [coordinator] error: not ready: mocam/agent/prey
///
/// Before Init (the command-line front end: `mocam validate`, `simulate`, `plot`, a bad
/// command line) the prefix is the program's, "mocam: error: ...". A process started by
/// `mocam run` has MOCAM_LOG_PREFIX=0 in its environment and leaves the prefix out: the
/// launcher puts "[agent hunter] " before every line of its children itself.
///
/// Thread-safe: any thread may log. Init runs once, before the threads that log start.

#include <iosfwd>
#include <string>
#include <string_view>

#include "common/log/level.h"
#include "common/log/rate_limiter.h"

namespace mocam::log {

struct Options {
  /// "agent", "coordinator", "recorder", "robot", "mocam run".
  std::string role;
  /// The instance, e.g. the robot id of an agent or a driver; empty for a role with one process
  /// per run. The prefix is "[role/id] ", or "[role] " without an id.
  std::string id;
  Level level = Level::kInfo;
  /// Start each line with the prefix.
  bool prefix = true;
  /// Where the lines go; nullptr: stderr. Must outlive the logging (tests pass a string stream).
  std::ostream* out = nullptr;
};

/// Replaces the process's log.
void Init(const Options& options);

/// Init for a service: the prefix is left out when the environment has MOCAM_LOG_PREFIX=0.
void Init(std::string_view role, std::string_view id, Level level);

/// "[role/id] ", "[role] ", "mocam: " before Init, "" without a prefix.
std::string Prefix();

/// The process's level.
Level CurrentLevel();

/// Whether an event of `level` is logged: test it before building an expensive debug line.
bool Enabled(Level level);

/// One event. A `level` of kOff logs nothing.
void Write(Level level, std::string_view message);

inline void Trace(std::string_view message) { Write(Level::kTrace, message); }
inline void Debug(std::string_view message) { Write(Level::kDebug, message); }
inline void Info(std::string_view message) { Write(Level::kInfo, message); }
inline void Warn(std::string_view message) { Write(Level::kWarn, message); }
inline void Error(std::string_view message) { Write(Level::kError, message); }

/// A repeated event: logs `message` if `limiter` lets this occurrence through now (steady
/// clock), followed by the number suppressed since the previous line (WithSuppressed).
/// Returns whether it was let through.
bool Limited(RateLimiter& limiter, Level level, std::string_view message);
/// The same at `now` (tests).
bool Limited(RateLimiter& limiter, Level level, std::string_view message,
             RateLimiter::Clock::time_point now);

}  // namespace mocam::log
