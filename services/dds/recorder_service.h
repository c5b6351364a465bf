#pragma once

/// @file
/// `mocam recorder --out DIR`: subscribes to every robot's state, and writes DIR/trace.csv,
/// DIR/summary.json, DIR/scenario.yaml and the figures in exactly the format of
/// `mocam simulate`, and every topic of the run into the bag DIR/bag (BagRecording), computing the
/// global L(t) and the measures from the recorded states with the core. A lock-step run is recorded
/// at every committed step (rows at the record interval), so its files equal those of `mocam
/// simulate` with the same step; a real-time run is sampled at the record interval from the latest
/// state of every robot.

#include <chrono>
#include <string>

#include "services/cli/dds_options.h"

namespace mocam::services {

struct RecorderOptions {
  std::string out_dir;
  DdsCliOptions dds;
  bool plot = true;
  /// Also record every topic into the rosbag2 bag DIR/bag (services/dds/bag_recording.h).
  bool bag = true;
  std::chrono::seconds scenario_timeout{120};
};

int RunRecorder(const RecorderOptions& options);

}  // namespace mocam::services
