#pragma once

/// @file
/// What a restarted agent resumes from (docs/RELIABILITY.md, "An agent killed mid-run").
///
/// The coordinator receives every robot's states. When a robot's process dies, the coordinator
/// serves it a resume point, chosen here from the states it kept:
///  * lock-step: a committed state x_m (stage 0) the robot published. The restarted agent
///    recomputes the steps from m on with the peers' stage samples, which it receives from their
///    writers' histories (transient local, 1024 samples); lock-step determinism makes that replay
///    produce exactly the samples the dead process published or would have published. The point
///    is the latest committed state, but no later than the first step the recorder lacks, so the
///    replay gives the recorder the steps the dead process took with it;
///  * real time: the robot's latest state (there is nothing to replay: the plant moves on).

#include <cstdint>
#include <deque>
#include <optional>

#include "common/runtime/robot_sample.h"

namespace mocam::runtime {

class ResumeHistory {
 public:
  /// Committed states kept per robot (lock-step): 4 times RecorderWindow's 64 steps, inside
  /// the 256 steps of the peers' histories.
  static constexpr std::size_t kKeptSteps = 256;

  explicit ResumeHistory(bool lockstep) : lockstep_(lockstep) {}

  /// Keeps an admitted sample of the robot (lock-step: committed states only).
  void Keep(const RobotSample& sample);

  /// The resume point; `first_missing`: the first step the recorder lacks (lock-step, if a
  /// recorder reports). nullopt if nothing was kept.
  std::optional<RobotSample> Choose(std::optional<std::uint64_t> first_missing) const;

  std::size_t size() const { return kept_.size(); }

 private:
  bool lockstep_;
  std::deque<RobotSample> kept_;  // lock-step: by increasing step
};

}  // namespace mocam::runtime
