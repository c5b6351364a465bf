#pragma once

/// @file
/// The coordinator's decisions about the processes of a run: who is ready (the ready check),
/// done or failed, how far the recorder has got, which robots are silent and when a silence
/// stops the run, whether a run is already under way (a restarted coordinator adopts it), and
/// the words of the end. Pure: the shell passes process statuses and the clock.

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/core/measures.h"
#include "common/runtime/process_state.h"

namespace mocam::runtime {

class ProcessRoll {
 public:
  /// `expected`: the processes that must be ready before START (participant names);
  /// `recorder`: the recorder's participant name.
  ProcessRoll(std::set<std::string> expected, std::string recorder);

  /// What a status says that the shell reports.
  struct Note {
    bool first_failure = false;  ///< this process failed, and had not before
    bool holding = false;        ///< this process holds
  };
  /// A status of this run from process `name`; `step`: its progress (the recorder's last
  /// recorded step).
  Note OnStatus(const std::string& name, ProcessState state, std::uint64_t step);

  /// The ready check: every expected process said READY (and the caller's readers matched).
  bool AllReady() const;
  /// The expected processes not ready, each preceded by a space.
  std::string NotReady() const;
  /// The first failed process (by name), if any.
  std::optional<std::string> Failed() const;
  bool done(const std::string& name) const { return done_.count(name) > 0; }
  bool failed(const std::string& name) const { return failed_.count(name) > 0; }
  /// The first step the recorder lacks, from its progress reports (0: no report yet).
  std::uint64_t recorder_first_missing() const { return recorder_first_missing_; }
  std::size_t expected() const { return expected_.size(); }

 private:
  std::set<std::string> expected_;
  std::string recorder_;
  std::set<std::string> ready_;
  std::set<std::string> done_;
  std::set<std::string> failed_;
  std::uint64_t recorder_first_missing_ = 0;
};

/// Robots gone silent during a run: each reported once, reported back when fresh again, and
/// the run stopped when one stays silent longer than the lost timeout.
class SilenceWatch {
 public:
  using Clock = std::chrono::steady_clock;
  explicit SilenceWatch(std::chrono::seconds lost_timeout) : lost_timeout_(lost_timeout) {}

  struct Report {
    std::vector<std::string> silent;  ///< newly silent
    std::vector<std::string> back;    ///< fresh again
    std::optional<std::string> stop;  ///< silent longer than the lost timeout: stop the run
  };
  /// At `now`: `stale` the robots stale now that have published before (a robot that has not
  /// started publishing is not silent), `is_stale(id)` whether a robot is stale now.
  Report Update(Clock::time_point now, const std::vector<std::string>& stale,
                const std::function<bool(const std::string&)>& is_stale);

  std::chrono::seconds lost_timeout() const { return lost_timeout_; }

 private:
  std::chrono::seconds lost_timeout_;
  std::map<std::string, Clock::time_point> silent_since_;
};

/// A restarted coordinator's question: is a run of these agents already under way? The first
/// status of one of `agents` that is running or holding in a run gives its id; once every agent
/// was heard and none runs, there is none.
class RunUnderWayFinder {
 public:
  explicit RunUnderWayFinder(std::set<std::string> agents) : agents_(std::move(agents)) {}
  /// A status of `name`; the run's id if it shows a run under way.
  std::optional<std::uint64_t> OnStatus(const std::string& name, ProcessState state,
                                        std::uint64_t run_id);
  /// Every agent was heard, none running: no need to wait longer.
  bool heard_all() const { return heard_.size() >= agents_.size(); }

 private:
  std::set<std::string> agents_;
  std::set<std::string> heard_;
};

/// DONE's reason: "converged at t = 12.3 s", core::DescribeStall's text for a run that ends
/// stalled, or "t_max reached without convergence at t = ...".
std::string DoneReason(const core::Scenario& scenario, const core::RunSummary& summary);
/// STOP's reason for a robot silent too long.
std::string SilentReason(const std::string& robot_id, std::chrono::seconds lost_timeout);

}  // namespace mocam::runtime
