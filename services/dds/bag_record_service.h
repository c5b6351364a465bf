#pragma once

/// @file
/// `mocam record --out BAG_DIR`: records a running team into a bag on its own (BagRecording),
/// also a team started by hand or one it joins late (the scenario, the last run commands and
/// each process's status are transient local; so are the robots' recent states). Passive: it
/// publishes nothing, so no process waits for it (a lock-step run is paced by the run's own
/// recorder only, runtime::RecorderWindow). It ends on the run's DONE or STOP, or SIGINT/SIGTERM,
/// and closes the bag.

#include <chrono>
#include <string>

#include "services/cli/dds_options.h"

namespace mocam::services {

struct RecordOptions {
  std::string out_dir;  ///< the bag directory; must not exist
  DdsCliOptions dds;
  /// After DONE or STOP, samples still arriving (the processes' last statuses) for this long.
  std::chrono::milliseconds end_grace{1000};
};

/// 0 when the run ended (DONE or STOP) or a signal stopped the recording with the bag closed;
/// 2 when the bag cannot be created.
int RunRecord(const RecordOptions& options);

}  // namespace mocam::services
