#include "common/runtime/run_supervisor.h"

#include <algorithm>
#include <sstream>

namespace mocam::runtime {

ProcessRoll::ProcessRoll(std::set<std::string> expected, std::string recorder)
    : expected_(std::move(expected)), recorder_(std::move(recorder)) {}

ProcessRoll::Note ProcessRoll::OnStatus(const std::string& name, ProcessState state,
                                        std::uint64_t step) {
  Note note;
  if (name == recorder_ && state == ProcessState::kRunning) {
    recorder_first_missing_ = std::max(recorder_first_missing_, step + 1);
  }
  if (state == ProcessState::kReady) ready_.insert(name);
  if (state == ProcessState::kDone) done_.insert(name);
  if (state == ProcessState::kFailed) note.first_failure = failed_.insert(name).second;
  note.holding = state == ProcessState::kHolding;
  return note;
}

bool ProcessRoll::AllReady() const {
  return std::all_of(expected_.begin(), expected_.end(),
                     [&](const std::string& name) { return ready_.count(name) > 0; });
}

std::string ProcessRoll::NotReady() const {
  std::string missing;
  for (const std::string& name : expected_) {
    if (ready_.count(name) == 0) missing += " " + name;
  }
  return missing;
}

std::optional<std::string> ProcessRoll::Failed() const {
  if (failed_.empty()) return std::nullopt;
  return *failed_.begin();
}

SilenceWatch::Report SilenceWatch::Update(Clock::time_point now,
                                          const std::vector<std::string>& stale,
                                          const std::function<bool(const std::string&)>& is_stale) {
  Report report;
  for (const std::string& id : stale) {
    const auto [it, fresh] = silent_since_.emplace(id, now);
    if (fresh) report.silent.push_back(id);
    if (now - it->second > lost_timeout_) {
      report.stop = id;
      return report;
    }
  }
  for (auto it = silent_since_.begin(); it != silent_since_.end();) {
    if (!is_stale(it->first)) {
      report.back.push_back(it->first);
      it = silent_since_.erase(it);
    } else {
      ++it;
    }
  }
  return report;
}

std::optional<std::uint64_t> RunUnderWayFinder::OnStatus(const std::string& name,
                                                         ProcessState state, std::uint64_t run_id) {
  if (agents_.count(name) == 0) return std::nullopt;
  if ((state == ProcessState::kRunning || state == ProcessState::kHolding) && run_id != 0) {
    return run_id;
  }
  heard_.insert(name);
  return std::nullopt;
}

std::string DoneReason(const core::Scenario& scenario, const core::RunSummary& summary) {
  if (!summary.converged && summary.stall && summary.stall->t == summary.t_end) {
    return core::DescribeStall(scenario, *summary.stall);
  }
  std::ostringstream why;
  why << (summary.converged ? "converged" : "t_max reached without convergence")
      << " at t = " << summary.t_end << " s";
  return why.str();
}

std::string SilentReason(const std::string& robot_id, std::chrono::seconds lost_timeout) {
  return "robot " + robot_id + " silent for more than " + std::to_string(lost_timeout.count()) +
         " s";
}

}  // namespace mocam::runtime
