#pragma once

/// @file
/// `mocam replay BAG`: publishes a bag's messages onto DDS again with their original timing
/// (receive-time differences divided by the rate), each topic under its recorded ROS type
/// (the stored CDR sent verbatim, services::RawType), so that a live recorder, a view or a
/// ROS 2 node watches a past run (docs/DDS.md, "mocam replay"). mocam's topics get mocam's QoS;
/// any other topic the first offered profile the bag recorded for it (else ROS 2's default:
/// reliable, volatile, keep last 10).
///
/// A robot's state is published from a participant named as that robot's agent
/// (mocam/agent/<id>), so that a recorder's admission filter, which admits a state only from
/// the robot's own process, admits the replayed run; every other topic from `mocam/replay`.

#include <chrono>
#include <string>
#include <vector>

#include "services/cli/dds_options.h"

namespace mocam::services {

struct ReplayOptions {
  std::string bag;
  double rate = 1.0;                ///< > 0: 2 plays twice as fast
  std::vector<std::string> topics;  ///< ROS names to replay; empty: every topic
  bool loop = false;                ///< start again at the end, until a stop signal
  /// Before a topic's first message, wait up to this long for a reader of it to match (a
  /// recorder creates its state readers only once it has the scenario).
  std::chrono::milliseconds wait_for_readers{0};
  /// After the last message, keep the writers this long for every reader to acknowledge (a
  /// transient-local scenario stays available to late joiners meanwhile).
  std::chrono::milliseconds linger{1000};
  DdsCliOptions dds;
};

/// Exit status: 0 played to the end (or stopped by a signal), 2 a bad bag, an unknown topic in
/// `topics` or a bad DDS option (the error names which).
int RunReplay(const ReplayOptions& options);

}  // namespace mocam::services
