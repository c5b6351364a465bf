#pragma once

/// @file
/// The events a DDS service receives and the inbox that moves them from Fast DDS threads to
/// the service's own thread (where the admission filter and the control law run,
/// single-threaded).

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "common/dds/guid.h"
#include "common/dds/reader.h"
#include "idl/mocam.h"

namespace mocam::services {

/// A state sample as it arrived, before admission.
struct StateArrival {
  msg::RobotState data;
  dds::SampleMeta meta;
  std::string topic_robot_id;
  bool stage_topic = false;  ///< came on the robot's stage topic, not its state topic
};
/// A writer of a robot's state topic lost liveliness (killed process, cut link).
struct WriterLost {
  dds::Guid writer;
  std::string topic_robot_id;
  bool stage_topic = false;  ///< a writer of the robot's stage topic
};

/// A resume point on this agent's dds::RobotResumeTopic, as it arrived.
struct ResumeArrival {
  msg::RobotState data;
  dds::SampleMeta meta;
};

/// The status writer of process `process_name` lost liveliness or was unmatched (the process
/// died or left).
struct ProcessLost {
  std::string process_name;
};

using InboxEvent = std::variant<StateArrival, WriterLost, msg::RunControl, msg::Scenario,
                                msg::ProcessStatus, ProcessLost, ResumeArrival>;

/// Thread-safe queue of events from Fast DDS listener threads to the service thread.
class Inbox {
 public:
  /// Sees every event as it is pushed, on the pushing thread (the bag recorder's copy of the
  /// samples the service reads: services/dds/bag_recording.h). Must not block.
  using Tap = std::function<void(const InboxEvent& event)>;
  /// Set before anything pushes (before the readers that feed this inbox exist).
  void SetTap(Tap tap) { tap_ = std::move(tap); }

  void Push(InboxEvent event);
  /// Waits until an event is queued or `deadline`; moves every queued event to `out`.
  void WaitAndDrain(std::chrono::steady_clock::time_point deadline, std::vector<InboxEvent>* out);

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<InboxEvent> queue_;
  Tap tap_;
};

/// The run-control command of `run_id` in `event`, if it is one.
std::optional<msg::RunControl> ControlOf(const InboxEvent& event, std::uint64_t run_id);

}  // namespace mocam::services
