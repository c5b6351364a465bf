#include "services/dds/run_from_bag.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "common/bag/bag.h"
#include "common/core/index.h"
#include "common/dds/cdr_codec.h"
#include "common/dds/identity.h"
#include "common/dds/topics.h"
#include "common/io/io_error.h"
#include "services/dds/bag_order.h"
#include "services/dds/run_recording.h"
#include "services/dds/signals_and_log.h"
#include "services/dds/wait_for_scenario.h"

namespace mocam::services {
namespace {

using Clock = RunRecording::Clock;

/// After the bag's last message the recording is advanced at the live loop's idle wake-ups
/// for at most this long: past the longest wait of runtime::RecordingEnd (lock-step give-up).
constexpr std::chrono::seconds kDrainAfterBag =
    runtime::RecordingEnd::kLockstepGiveUp + std::chrono::seconds(1);

enum class TopicKind { kScenario, kRunControl, kState };

/// The bag's receive timestamp on the recording's clock: only differences matter.
Clock::time_point AtOf(std::int64_t receive_ns) {
  return Clock::time_point(
      std::chrono::duration_cast<Clock::duration>(std::chrono::nanoseconds(receive_ns)));
}

/// A writer GUID standing for robot `robot`'s agent of incarnation `incarnation` (a bag keeps
/// no GUID; these never collide with each other).
dds::Guid StandInWriter(std::size_t robot, std::uint64_t incarnation) {
  dds::Guid g{};
  g[0] = 0x6d;  // 'm'
  for (std::size_t b = 0; b < 4; ++b) g[1 + b] = static_cast<std::uint8_t>(robot >> (8 * b));
  for (std::size_t b = 0; b < 8; ++b) g[5 + b] = static_cast<std::uint8_t>(incarnation >> (8 * b));
  g[15] = 0x02;
  return g;
}

/// Feeds a bag's messages to a RunRecording once its scenario arrived, as the live loop
/// would: each message at its receive time, and the idle wake-ups between them.
class BagFeed {
 public:
  explicit BagFeed(RunRecording::Options options) : options_(std::move(options)) {}

  /// False once the recording has ended (the rest of the bag is not needed).
  bool OnMessage(InboxEvent event, Clock::time_point at) {
    if (!recording_) {
      if (const auto* m = std::get_if<msg::Scenario>(&event)) {
        try {
          recording_.emplace(options_, CheckedRunOfScenario(*m), at);
        } catch (const std::exception& error) {
          LogWarn(std::string("rejected a scenario sample: ") + error.what());
          return true;
        }
        // The live recorder handles what came before the scenario right after it.
        for (auto& [e, e_at] : pending_) Feed(e, at);
        pending_.clear();
        next_wake_ = at + RunRecording::kIdleWake;
      } else {
        pending_.emplace_back(std::move(event), at);
      }
      return true;
    }
    Wake(at);
    if (!recording_->ended()) Feed(event, at);
    return !recording_->ended();
  }

  /// After the last message: the idle wake-ups until the recording ends or gives up.
  void Drain(Clock::time_point last) {
    if (recording_) Wake(last + kDrainAfterBag);
  }

  std::optional<RunRecording>& recording() { return recording_; }
  /// The state samples that came with a new incarnation of an agent.
  std::uint64_t restarts() const { return restarts_; }

 private:
  void Wake(Clock::time_point until) {
    while (next_wake_ < until && !recording_->ended()) {
      recording_->Advance(next_wake_);
      next_wake_ += RunRecording::kIdleWake;
    }
  }

  void Feed(InboxEvent& event, Clock::time_point at) {
    if (auto* a = std::get_if<StateArrival>(&event)) {
      a->meta.received = at;
      auto& source = sources_[a->topic_robot_id];
      const std::uint64_t incarnation = a->data.incarnation();
      const dds::Guid writer = StandInWriter(source.robot, incarnation);
      if (source.incarnation && *source.incarnation != incarnation) {
        recording_->OnEvent(
            WriterLost{StandInWriter(source.robot, *source.incarnation), a->topic_robot_id, false},
            at);
        ++restarts_;
      }
      source.incarnation = incarnation;
      a->meta.writer = writer;
    }
    recording_->OnEvent(event, at);
    recording_->Advance(at);
    next_wake_ = at + RunRecording::kIdleWake;
  }

  struct Source {
    std::size_t robot = 0;
    std::optional<std::uint64_t> incarnation;
  };
  RunRecording::Options options_;
  std::optional<RunRecording> recording_;
  std::vector<std::pair<InboxEvent, Clock::time_point>> pending_;
  std::map<std::string, Source> sources_;
  Clock::time_point next_wake_{};
  std::uint64_t restarts_ = 0;

 public:
  /// Robot topics get their stand-in writer index in the order they are first seen.
  void NoteRobot(const std::string& id) {
    if (sources_.count(id) == 0) sources_[id].robot = sources_.size() - 1;
  }
};

}  // namespace

int RunFromBag(const RunFromBagOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec || !std::filesystem::is_directory(options.out_dir)) {
    LogError("--out " + options.out_dir + ": cannot create the directory (" + ec.message() + ")");
    return 2;
  }
  try {
    const bag::BagReader reader(options.bag);
    const bag::BagInfo& info = reader.info();
    std::map<int, std::pair<TopicKind, std::string>> kinds;  // topic index → kind, robot id
    BagFeed feed({options.out_dir, options.plot});
    for (std::size_t i = 0; i < info.topics.size(); ++i) {
      const std::string& name = info.topics[i].topic.name;
      const std::string dds_name = "rt" + (name.empty() || name[0] != '/' ? "/" + name : name);
      if (dds_name == dds::kScenarioTopic) {
        kinds[static_cast<int>(i)] = {TopicKind::kScenario, ""};
      } else if (dds_name == dds::kRunControlTopic) {
        kinds[static_cast<int>(i)] = {TopicKind::kRunControl, ""};
      } else if (auto id = dds::RobotIdOfStateTopic(dds_name)) {
        kinds[static_cast<int>(i)] = {TopicKind::kState, *id};
        feed.NoteRobot(*id);
      }
    }
    bool has_scenario = false;
    for (const auto& [index, kind] : kinds) has_scenario |= kind.first == TopicKind::kScenario;
    if (!has_scenario) {
      LogError(options.bag + ": no topic /mocam/scenario: not the bag of a mocam run");
      return 2;
    }
    std::vector<int> wanted;
    wanted.reserve(kinds.size());
    for (const auto& [index, kind] : kinds) wanted.push_back(index);
    std::map<int, std::uint64_t> undecodable;  // per topic
    std::int64_t last_ns = std::numeric_limits<std::int64_t>::min();
    // A robot's states in its writer's order (bag_order.h); the clock never runs back.
    for (const bag::Message& m : MessagesInDeliveryOrder(reader, wanted)) {
      last_ns = std::max(last_ns, m.receive_ns);
      const auto& [kind, robot_id] = kinds.at(m.topic);
      std::optional<InboxEvent> event;
      if (kind == TopicKind::kScenario) {
        msg::Scenario s;
        if (dds::FromCdr(m.data.data(), m.data.size(), &s)) event = std::move(s);
      } else if (kind == TopicKind::kRunControl) {
        msg::RunControl c;
        if (dds::FromCdr(m.data.data(), m.data.size(), &c)) event = std::move(c);
      } else {
        StateArrival a;
        if (dds::FromCdr(m.data.data(), m.data.size(), &a.data)) {
          a.topic_robot_id = robot_id;
          a.meta.sender = dds::AgentParticipantName(robot_id);
          a.meta.source_unix_ns = m.publish_ns;
          event = std::move(a);
        }
      }
      if (!event) {
        if (undecodable[m.topic]++ == 0) {
          LogWarn(options.bag + ": a message of " + info.topics[core::Idx(m.topic)].topic.name +
                  " at " + std::to_string(m.receive_ns) + " ns is not a " +
                  info.topics[core::Idx(m.topic)].topic.type + " (skipped, as are the like)");
        }
        continue;
      }
      if (!feed.OnMessage(std::move(*event), AtOf(last_ns))) break;
    }
    std::optional<RunRecording>& recording = feed.recording();
    if (!recording) {
      LogError(options.bag + ": no valid scenario on /mocam/scenario");
      return 2;
    }
    feed.Drain(AtOf(last_ns));
    const bool ended = recording->ended();
    recording->Finish(ended ? "" : "the bag ends before the run did");
    for (const auto& [topic, n] : undecodable) {
      LogWarn(options.bag + ": skipped " + std::to_string(n) + " undecodable messages of " +
              info.topics[core::Idx(topic)].topic.name);
    }
    if (feed.restarts() > 0) {
      Log("a restarted agent's first sample was taken as the loss of its previous writer (" +
          std::to_string(feed.restarts()) + " times)");
    }
    Log("wrote " + std::to_string(recording->rows_written()) + " rows into " + options.out_dir +
        "; " + recording->stop_reason());
    Log(recording->observer().AdmissionReport());
    return 0;
  } catch (const bag::BagError& e) {
    LogError(e.what());
    return 2;
  } catch (const io::IoError& e) {
    LogError(e.what());
    return 1;
  }
}

}  // namespace mocam::services
