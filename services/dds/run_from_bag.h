#pragma once

/// @file
/// `mocam summary BAG` and `mocam plot BAG`: a run's trace.csv, summary.json, scenario.yaml
/// (samples.csv in real time) and figures rebuilt from the bag its recorder wrote
/// (docs/OUTPUTS.md, "Rebuilding a run from its bag"), by the recorder's own logic
/// (RunRecording) fed the bag's messages in receive order with the bag's receive timestamps as
/// the clock. No DDS participant.
///
/// What the bag cannot hold, and how it is stood in for:
///  * the publishing participant of a state sample (no sender GUID in a bag): every sample of
///    /mocam/robot/<id>/state is taken as published by that robot's agent, so the admission
///    filter's sender check (StateFilter check 6) cannot apply; its other checks do;
///  * the writer of a sample: one per robot and incarnation, so a restarted agent is a new
///    source;
///  * liveliness (no topic): a sample of a new incarnation comes with the loss of the robot's
///    previous source just before it, where live the recorder admitted the new agent only
///    once the old writer's loss was seen.

#include <string>

namespace mocam::services {

struct RunFromBagOptions {
  std::string bag;      ///< a bag directory (metadata.yaml and .db3) or a .db3 file
  std::string out_dir;  ///< created if missing
  bool plot = true;
};

/// Rebuilds the run files; logs what it wrote. Exit status: 0 written, 1 a file could not be
/// written, 2 the bag cannot be read or holds no valid scenario (the error names the bag and
/// what is wrong).
int RunFromBag(const RunFromBagOptions& options);

}  // namespace mocam::services
