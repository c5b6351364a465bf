#include "common/runtime/recorder_window.h"

namespace mocam::runtime {

RecorderWindow::RecorderWindow(bool enabled, std::uint64_t window_steps)
    : enabled_(enabled), window_(window_steps) {}

void RecorderWindow::OnRecorded(std::uint64_t step) {
  if (step + 1 <= first_missing_) return;  // reports may arrive late or repeated
  first_missing_ = step + 1;
  while (!kept_.empty() && kept_.front().step < first_missing_) kept_.pop_front();
}

void RecorderWindow::OnRecorderGone() {
  gone_ = true;
  kept_.clear();
}

bool RecorderWindow::Allows(std::uint64_t step) const {
  return !active() || step <= last_allowed();
}

void RecorderWindow::Keep(const RobotSample& sample) {
  if (!active() || sample.step < first_missing_) return;
  kept_.push_back(sample);
}

std::vector<RobotSample> RecorderWindow::FirstMissingStep() const {
  std::vector<RobotSample> out;
  for (const RobotSample& s : kept_) {
    if (s.step == first_missing_) out.push_back(s);
  }
  return out;
}

}  // namespace mocam::runtime
