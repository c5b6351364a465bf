#include "services/dds/replay_service.h"

#include <algorithm>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <map>
#include <memory>
#include <optional>
#include <thread>

#include "common/bag/bag.h"
#include "common/core/index.h"
#include "common/dds/bag_topics.h"
#include "common/dds/cdr_codec.h"
#include "common/dds/identity.h"
#include "common/dds/qos.h"
#include "common/dds/topics.h"
#include "common/ros2/definitions.h"
#include "services/dds/bag_order.h"
#include "services/dds/participant_factory.h"
#include "services/dds/raw_type.h"
#include "services/dds/signals_and_log.h"
#include "services/dds/wait_for_scenario.h"

namespace mocam::services {
namespace {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

/// rosbag2's QoS profile as a DataWriterQos: reliability, durability and history (deadline,
/// lifespan and liveliness are left at their defaults: a replayed writer keeps its own pace).
fdds::DataWriterQos WriterQosOf(const std::vector<bag::QosProfile>& offered) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  bag::QosProfile p;  // ROS 2's default: reliable, volatile, keep last 10
  p.depth = 10;
  if (!offered.empty()) p = offered.front();
  q.reliability().kind = p.reliability == dds::kRmwBestEffort ? fdds::BEST_EFFORT_RELIABILITY_QOS
                                                              : fdds::RELIABLE_RELIABILITY_QOS;
  q.durability().kind = p.durability == dds::kRmwTransientLocal
                            ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS
                            : fdds::VOLATILE_DURABILITY_QOS;
  q.history().kind = p.history == 2 ? fdds::KEEP_ALL_HISTORY_QOS : fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = std::max(1, p.depth);
  return q;
}

/// One replayed topic: its writer and whether a reader was waited for yet.
struct Track {
  fdds::DataWriter* writer = nullptr;
  std::string name;  // ROS name
  bool first = true;
};

/// Sleeps until `when`, in steps short enough to notice a stop signal; false if stopped.
bool SleepUntil(Clock::time_point when) {
  while (Clock::now() < when) {
    if (StopRequested()) return false;
    std::this_thread::sleep_for(
        std::min<Clock::duration>(when - Clock::now(), std::chrono::milliseconds(50)));
  }
  return !StopRequested();
}

}  // namespace

int RunReplay(const ReplayOptions& options) {
  if (!(options.rate > 0.0)) {
    LogError("--rate " + std::to_string(options.rate) + ": must be > 0");
    return 2;
  }
  std::unique_ptr<bag::BagReader> reader;
  try {
    reader = std::make_unique<bag::BagReader>(options.bag);
  } catch (const bag::BagError& e) {
    LogError(e.what());
    return 2;
  }
  const bag::BagInfo& info = reader->info();

  std::vector<int> selected;
  if (options.topics.empty()) {
    for (std::size_t i = 0; i < info.topics.size(); ++i) selected.push_back(static_cast<int>(i));
  } else {
    for (const std::string& t : options.topics) {
      const std::string name = !t.empty() && t[0] == '/' ? t : "/" + t;
      const std::optional<int> index = reader->TopicIndex(name);
      if (!index) {
        std::string known;
        for (const bag::TopicInfo& ti : info.topics) known += " " + ti.topic.name;
        LogError("--topics: " + options.bag + " has no topic " + name + " (it has:" + known + ")");
        return 2;
      }
      selected.push_back(*index);
    }
  }

  // What the writers need before the first message: each type's largest sample (the writers'
  // payload pools) and the run's settings (the state topics' QoS).
  std::map<std::string, std::uint32_t> max_size;  // by ROS type
  dds::RunSettings run;
  bool have_run = false;
  const std::optional<int> scenario_topic = reader->TopicIndex("/mocam/scenario");
  std::uint64_t count = 0;
  reader->ForEach(selected, [&](const bag::Message& m) {
    ++count;
    std::uint32_t& size = max_size[info.topics[core::Idx(m.topic)].topic.type];
    size = std::max(size, static_cast<std::uint32_t>(m.data.size()));
    if (!have_run && scenario_topic && m.topic == *scenario_topic) {
      msg::Scenario s;
      if (dds::FromCdr(m.data.data(), m.data.size(), &s)) {
        try {
          run = CheckedRunOfScenario(s).run;
          have_run = true;
        } catch (const std::exception& e) {
          LogWarn(std::string("a scenario of the bag is not valid (") + e.what() +
                  "): the state topics get the QoS of a default run");
        }
      }
    }
    return true;
  });

  InstallStopSignals();
  std::map<std::string, std::shared_ptr<dds::Participant>> participants;  // by name
  const auto participant = [&](const std::string& name) {
    auto& p = participants[name];
    if (!p) p = MakeParticipant(options.dds, name);
    return p;
  };
  std::map<int, Track> tracks;
  try {
    for (int index : selected) {
      const bag::Topic& topic = info.topics[core::Idx(index)].topic;
      const std::string dds_topic = ros2::DdsTopicOfRosTopic(topic.name);
      const std::optional<std::string> dds_type = ros2::DdsTypeOfRosType(topic.type);
      if (!dds_type || topic.serialization_format != "cdr") {
        LogError(options.bag + ": topic " + topic.name + " has type '" + topic.type + "' (" +
                 topic.serialization_format + "), not a ROS 2 type in CDR: cannot replay it");
        return 2;
      }
      std::string publisher = "mocam/replay";
      fdds::DataWriterQos qos;
      if (dds_topic == dds::kScenarioTopic) {
        qos = dds::ScenarioQos().writer;
      } else if (dds_topic == dds::kRunControlTopic) {
        qos = dds::RunControlQos().writer;
      } else if (dds_topic == dds::kProcessStatusTopic) {
        qos = dds::StatusQos(dds::ProcessRole::kAgent).writer;
      } else if (const auto id = dds::RobotIdOfStateTopic(dds_topic)) {
        qos = dds::StateQosForRun(run).writer;
        // The recorder admits a robot's state only from that robot's agent.
        publisher = dds::AgentParticipantName(*id);
      } else {
        qos = WriterQosOf(topic.offered_qos);
      }
      const std::shared_ptr<dds::Participant> p = participant(publisher);
      const fdds::TypeSupport type(new RawType(*dds_type, max_size[topic.type]));
      fdds::Topic* t = p->GetTopic(dds_topic, type);
      fdds::DataWriter* w =
          p->publisher(dds::ScopeOfDdsType(*dds_type))
              ->create_datawriter(t, dds::LimitDataSharing(qos, p->data_sharing()));
      if (w == nullptr) {
        LogError("could not create a writer on " + topic.name + " (" + *dds_type + ")");
        return 2;
      }
      tracks[index] = {w, topic.name, true};
    }
  } catch (const dds::DdsConfigError& e) {
    LogError(e.what());
    return 2;
  }

  Log("replaying " + std::to_string(count) + " messages of " + std::to_string(tracks.size()) +
      " topics from " + options.bag + " at rate " + std::to_string(options.rate));
  // A robot's states in its writer's order (bag_order.h), each no earlier than the one before.
  const std::vector<bag::Message> messages = MessagesInDeliveryOrder(*reader, selected);
  std::uint64_t sent = 0;
  std::uint64_t failed = 0;
  do {
    std::optional<std::int64_t> first_ns;
    std::int64_t at_ns = 0;
    Clock::time_point start = Clock::now();
    for (const bag::Message& m : messages) {
      if (!first_ns) first_ns = m.receive_ns;
      at_ns = std::max(at_ns, m.receive_ns);
      Track& track = tracks.at(m.topic);
      if (track.first && options.wait_for_readers.count() > 0) {
        const Clock::time_point waited_from = Clock::now();
        const Clock::time_point deadline = waited_from + options.wait_for_readers;
        fdds::PublicationMatchedStatus matched;
        while (Clock::now() < deadline && !StopRequested()) {
          track.writer->get_publication_matched_status(matched);
          if (matched.current_count > 0) break;
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        // The wait is no part of the run's timing.
        start += Clock::now() - waited_from;
      }
      track.first = false;
      const auto offset = std::chrono::duration<double>(static_cast<double>(at_ns - *first_ns) *
                                                        1e-9 / options.rate);
      if (!SleepUntil(start + std::chrono::duration_cast<Clock::duration>(offset))) break;
      RawSample sample{m.data};
      if (track.writer->write(&sample)) {
        ++sent;
      } else if (failed++ == 0) {
        LogWarn("a write on " + track.name + " failed (counted, not repeated)");
      }
    }
  } while (options.loop && !StopRequested());

  // Let every reader have what was sent (a late joiner meanwhile gets the transient-local ones).
  const Clock::time_point linger_end = Clock::now() + options.linger;
  for (auto& [index, track] : tracks) {
    const auto left = linger_end - Clock::now();
    if (left <= Clock::duration::zero()) break;
    track.writer->wait_for_acknowledgments(
        eprosima::fastrtps::Duration_t(std::chrono::duration<double>(left).count()));
  }
  SleepUntil(linger_end);
  Log("replayed " + std::to_string(sent) + " messages" +
      (failed > 0 ? " (" + std::to_string(failed) + " writes failed)" : "") +
      (StopRequested() ? "; stopped by a signal" : ""));
  return 0;
}

}  // namespace mocam::services
