#pragma once

/// @file
/// The bag recorder: every ROS 2 topic of the run into a rosbag2 bag (docs/OUTPUTS.md, "The
/// bag"). It learns the topics from discovery (dds::Participant::SetWriterDiscoveryCallback), so
/// it needs no scenario or fleet file: any writer of a type mocam decodes and embeds a definition
/// of is recorded — every robot's state, the scenario, run control, process status, and the
/// command and pose topics of ROS 2 robots whatever their names. What is recorded and how it is
/// named is dds::PlanBagTopic's decision.
///
/// Fast DDS threads only serialise a sample (dds::ToCdr) and queue it; the recorder's own thread
/// creates the readers and writes the bag, which commits in batches (bag::WriterOptions).
///
/// Topics its process already reads (the recorder's robot states, scenario and run control) are
/// not read twice: with `tapped`, their samples come through Tap (Inbox::SetTap) and the bag only
/// notes their writers' QoS. A second reliable reader of every state writer would cost each
/// writer its heartbeats and acknowledgements once more (docs/PERFORMANCE.md, "Recording").

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "common/bag/bag.h"
#include "common/dds/discovered_writer.h"
#include "common/dds/participant.h"
#include "services/dds/inbox.h"

namespace mocam::services {

class BagRecording {
 public:
  /// Creates the bag directory `dir` and starts recording on `participant`. Throws
  /// bag::BagError (e.g. `dir` exists).
  /// `tapped`: the robots' state topics, the scenario and run control are fed through Tap.
  BagRecording(std::shared_ptr<dds::Participant> participant, const std::filesystem::path& dir,
               bag::WriterOptions options = {}, bool tapped = false);
  /// Close().
  ~BagRecording();
  BagRecording(const BagRecording&) = delete;
  BagRecording& operator=(const BagRecording&) = delete;

  /// Stops subscribing, writes every sample already received and closes the bag. Idempotent.
  void Close();

  /// An event of the inbox that the process reads those topics into (Inbox::SetTap): a state
  /// sample of a robot's state topic, a scenario or a run command is recorded; others are not.
  /// Any thread; does not block.
  void Tap(const InboxEvent& event);

  /// Messages written so far (exact after Close).
  std::uint64_t messages_written() const { return written_.load(); }

  /// Erased reader of one topic (defined in the .cc).
  class TopicReader;

 private:
  struct Sample {
    int topic = -1;  ///< -1: a tapped sample, of dds_topic
    std::string dds_topic;
    std::string dds_type;
    std::int64_t receive_ns = 0;
    std::int64_t publish_ns = 0;
    std::vector<std::uint8_t> data;
  };
  using Item = std::variant<dds::DiscoveredWriter, Sample>;

  void Push(Item item);
  void Run();
  void OnWriter(const dds::DiscoveredWriter& writer);
  /// The bag topic of `dds_topic`, added on first use; -1 if it is not recorded.
  int TopicOf(const std::string& dds_topic, const std::string& dds_type);
  bool Tapped(const std::string& dds_topic) const;

  std::shared_ptr<dds::Participant> participant_;
  bag::BagWriter writer_;

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Item> queue_;
  bool stop_ = false;
  const bool tapped_;

  // Recorder thread only.
  std::map<std::string, int> topic_index_;  // by DDS topic name; -1: not recorded
  std::set<dds::Guid> writers_seen_;
  std::set<std::string> skipped_;  // DDS topics logged as not recorded
  std::vector<std::unique_ptr<TopicReader>> readers_;

  std::atomic<std::uint64_t> written_{0};
  bool closed_ = false;
  std::thread thread_;
};

/// Starts recording into `dir`, tapped (the caller feeds Tap from the inbox of its state and
/// control readers), replacing a bag a previous run left there (a directory of only
/// metadata.yaml and .db3 files); nullptr, with the error logged, if `dir` is something else or
/// the bag cannot be created.
std::unique_ptr<BagRecording> StartRunBag(std::shared_ptr<dds::Participant> participant,
                                          const std::filesystem::path& dir,
                                          bag::WriterOptions options = {});

}  // namespace mocam::services
