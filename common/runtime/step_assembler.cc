#include "common/runtime/step_assembler.h"

namespace mocam::runtime {

StepAssembler::StepAssembler(const core::Scenario& scenario) : layout_(scenario) {}

void StepAssembler::Add(const RobotSample& sample) {
  if (sample.stage != 0 || sample.step < next_) return;
  if (sample.robot < 0 || sample.robot >= layout_.num_robots()) return;
  steps_[sample.step][sample.robot] = sample;
}

std::optional<StepAssembler::Step> StepAssembler::Next() {
  const auto it = steps_.find(next_);
  if (it == steps_.end() || static_cast<int>(it->second.size()) < layout_.num_robots()) {
    return std::nullopt;
  }
  Step step;
  step.n = next_;
  step.x.assign(layout_.size(), 0.0);
  for (const auto& [robot, s] : it->second) {
    step.t_s = s.t_s;
    if (layout_.is_shadower(robot)) {
      const int j = robot - layout_.num_shadowees();
      step.x[layout_.r(j)] = s.r;
      step.x[layout_.theta(j)] = s.theta;
    } else {
      step.x[layout_.p(robot)] = s.position.x();
      step.x[layout_.p(robot) + 1] = s.position.y();
    }
    if (layout_.is_unicycle(robot)) step.x[layout_.heading(robot)] = s.heading;
  }
  steps_.erase(it);
  ++next_;
  return step;
}

std::optional<StepAssembler::Step> StepAssembler::NextSkippingGaps(std::uint64_t* skipped) {
  *skipped = 0;
  if (auto step = Next()) return step;
  for (const auto& [n, robots] : steps_) {
    if (static_cast<int>(robots.size()) < layout_.num_robots()) continue;
    *skipped = n - next_;
    steps_.erase(steps_.begin(), steps_.find(n));
    next_ = n;
    return Next();
  }
  return std::nullopt;
}

std::vector<int> StepAssembler::MissingRobots() const {
  std::vector<int> missing;
  const auto it = steps_.find(next_);
  for (int i = 0; i < layout_.num_robots(); ++i) {
    if (it == steps_.end() || it->second.count(i) == 0) missing.push_back(i);
  }
  return missing;
}

}  // namespace mocam::runtime
