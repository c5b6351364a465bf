#include "common/runtime/resume_history.h"

namespace mocam::runtime {

void ResumeHistory::Keep(const RobotSample& sample) {
  if (!lockstep_) {
    kept_.assign(1, sample);
    return;
  }
  if (sample.stage != 0) return;
  // Republications and replays repeat steps: keep each step once, in order.
  if (!kept_.empty() && sample.step <= kept_.back().step) return;
  kept_.push_back(sample);
  while (kept_.size() > kKeptSteps) kept_.pop_front();
}

std::optional<RobotSample> ResumeHistory::Choose(std::optional<std::uint64_t> first_missing) const {
  if (kept_.empty()) return std::nullopt;
  if (!lockstep_ || !first_missing) return kept_.back();
  // The latest committed state at or before the first step the recorder lacks; if every kept
  // one is later (the history does not reach back so far), the oldest.
  for (auto it = kept_.rbegin(); it != kept_.rend(); ++it) {
    if (it->step <= *first_missing) return *it;
  }
  return kept_.front();
}

}  // namespace mocam::runtime
