#include "services/dds/bag_recording.h"

#include <chrono>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <functional>

#include "common/dds/bag_topics.h"
#include "common/dds/cdr_codec.h"
#include "common/dds/message_types.h"
#include "common/dds/reader.h"
#include "common/dds/topics.h"
#include "common/log/log.h"

namespace mocam::services {
namespace {

namespace fdds = eprosima::fastdds::dds;

/// Samples a bag reader keeps per instance: its listener takes every sample at once, so this
/// only bounds a burst (a late joiner's transient-local history: lock-step state writers keep
/// dds::kLockstepStateDepth).
constexpr std::int32_t kReaderDepth = dds::kLockstepStateDepth;

/// A reader that matches `offered`: the same reliability and durability (asking more than a
/// writer offers would not match it), no deadline, any liveliness.
fdds::DataReaderQos ReaderQosFor(const dds::OfferedQos& offered) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  q.reliability().kind =
      offered.reliable ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind = offered.transient_local ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS
                                                : fdds::VOLATILE_DURABILITY_QOS;
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = kReaderDepth;
  q.resource_limits().max_instances = 1024;  // ProcessStatus: one per process
  q.resource_limits().max_samples_per_instance = kReaderDepth;
  q.resource_limits().max_samples =
      q.resource_limits().max_instances * q.resource_limits().max_samples_per_instance;
  q.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
  q.liveliness().lease_duration = eprosima::fastrtps::c_TimeInfinite;
  return q;
}

template <typename Msg>
std::string DdsTypeName() {
  return typename dds::MessageTraits<Msg>::PubSubType().getName();
}

}  // namespace

class BagRecording::TopicReader {
 public:
  virtual ~TopicReader() = default;
};

namespace {

using SampleSink = std::function<void(std::int64_t receive_ns, std::int64_t publish_ns,
                                      std::vector<std::uint8_t> data)>;

template <typename Msg>
class TypedReader : public BagRecording::TopicReader {
 public:
  TypedReader(const std::shared_ptr<dds::Participant>& participant, const std::string& topic,
              const fdds::DataReaderQos& qos, SampleSink sink) {
    typename dds::Reader<Msg>::Callbacks callbacks;
    callbacks.on_sample = [sink = std::move(sink)](Msg& data, dds::SampleMeta& meta) {
      sink(meta.reception_unix_ns, meta.source_unix_ns, dds::ToCdr(data));
    };
    reader_ = std::make_unique<dds::Reader<Msg>>(participant, topic, qos, std::move(callbacks));
  }

 private:
  std::unique_ptr<dds::Reader<Msg>> reader_;
};

using ReaderFactory = std::function<std::unique_ptr<BagRecording::TopicReader>(
    const std::shared_ptr<dds::Participant>&, const std::string&, const fdds::DataReaderQos&,
    SampleSink)>;

template <typename Msg>
std::pair<std::string, ReaderFactory> FactoryOf() {
  return {DdsTypeName<Msg>(),
          [](const std::shared_ptr<dds::Participant>& p, const std::string& topic,
             const fdds::DataReaderQos& qos, SampleSink sink) {
            return std::make_unique<TypedReader<Msg>>(p, topic, qos, std::move(sink));
          }};
}

/// The DDS types the recorder decodes (dds::MessageTraits), by DDS type name.
const std::map<std::string, ReaderFactory>& Factories() {
  static const std::map<std::string, ReaderFactory> factories = {
      FactoryOf<msg::Scenario>(),
      FactoryOf<msg::RobotState>(),
      FactoryOf<msg::RunControl>(),
      FactoryOf<msg::ProcessStatus>(),
      FactoryOf<geometry_msgs::msg::Twist>(),
      FactoryOf<geometry_msgs::msg::TwistStamped>(),
      FactoryOf<geometry_msgs::msg::PoseStamped>(),
      FactoryOf<nav_msgs::msg::Odometry>(),
  };
  return factories;
}

}  // namespace

BagRecording::BagRecording(std::shared_ptr<dds::Participant> participant,
                           const std::filesystem::path& dir, bag::WriterOptions options,
                           bool tapped)
    : participant_(std::move(participant)), writer_(dir, options), tapped_(tapped) {
  thread_ = std::thread([this] { Run(); });
  // Replays the writers already discovered, then reports new ones on Fast DDS threads.
  participant_->SetWriterDiscoveryCallback([this](const dds::DiscoveredWriter& w) { Push(w); });
}

BagRecording::~BagRecording() { Close(); }

void BagRecording::Close() {
  if (closed_) return;
  closed_ = true;
  participant_->SetWriterDiscoveryCallback(nullptr);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_one();
  thread_.join();
}

namespace {

std::int64_t WallNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

bool BagRecording::Tapped(const std::string& dds_topic) const {
  return tapped_ && (dds_topic == dds::kScenarioTopic || dds_topic == dds::kRunControlTopic ||
                     dds::RobotIdOfStateTopic(dds_topic).has_value());
}

void BagRecording::Tap(const InboxEvent& event) {
  Sample s;
  if (const auto* a = std::get_if<StateArrival>(&event)) {
    if (a->stage_topic || !dds::IsValidRobotId(a->topic_robot_id)) return;
    s.dds_topic = dds::RobotStateTopic(a->topic_robot_id);
    s.dds_type = DdsTypeName<msg::RobotState>();
    s.receive_ns = a->meta.reception_unix_ns;
    s.publish_ns = a->meta.source_unix_ns;
    s.data = dds::ToCdr(a->data);
  } else if (const auto* scenario = std::get_if<msg::Scenario>(&event)) {
    // The control readers pass the message alone: received now.
    s.dds_topic = std::string(dds::kScenarioTopic);
    s.dds_type = DdsTypeName<msg::Scenario>();
    s.receive_ns = WallNowNs();
    s.data = dds::ToCdr(*scenario);
  } else if (const auto* control = std::get_if<msg::RunControl>(&event)) {
    s.dds_topic = std::string(dds::kRunControlTopic);
    s.dds_type = DdsTypeName<msg::RunControl>();
    s.receive_ns = WallNowNs();
    s.data = dds::ToCdr(*control);
  } else {
    return;
  }
  Push(std::move(s));
}

int BagRecording::TopicOf(const std::string& dds_topic, const std::string& dds_type) {
  const auto known = topic_index_.find(dds_topic);
  if (known != topic_index_.end()) return known->second;
  const dds::BagTopicDecision decision = dds::PlanBagTopic(dds_topic, dds_type);
  const int index =
      decision.plan ? writer_.AddTopic(decision.plan->topic, decision.plan->definition) : -1;
  topic_index_.emplace(dds_topic, index);
  return index;
}

void BagRecording::Push(Item item) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(item));
  }
  cv_.notify_one();
}

void BagRecording::Run() {
  std::deque<Item> items;
  bool stopping = false;
  std::uint64_t uncommitted = 0;
  auto last_commit = std::chrono::steady_clock::now();
  constexpr auto kIdleCommit = std::chrono::milliseconds(500);
  auto write_all = [&] {
    for (Item& item : items) {
      if (auto* s = std::get_if<Sample>(&item)) {
        if (s->topic < 0) s->topic = TopicOf(s->dds_topic, s->dds_type);
        if (s->data.empty() || s->topic < 0) continue;  // not serialised, or not recorded
        try {
          writer_.Write(s->topic, s->receive_ns, s->publish_ns, s->data.data(), s->data.size());
          ++written_;
          ++uncommitted;
        } catch (const bag::BagError& e) {
          log::Error(std::string("bag: ") + e.what());
        }
      } else if (!stopping) {
        OnWriter(std::get<dds::DiscoveredWriter>(item));
      }
    }
    items.clear();
  };
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait_for(lock, kIdleCommit, [&] { return stop_ || !queue_.empty(); });
      items.swap(queue_);
      stopping = stop_;
    }
    write_all();
    // A quiet recorder still commits what it holds within kIdleCommit, so a killed process
    // loses at most that much (the writer commits a busy one by itself).
    const auto now = std::chrono::steady_clock::now();
    if (uncommitted > 0 && now - last_commit >= kIdleCommit) {
      try {
        writer_.Commit();
      } catch (const bag::BagError& e) {
        log::Error(std::string("bag: ") + e.what());
      }
      uncommitted = 0;
      last_commit = now;
    }
    if (stopping) break;
  }
  // No more samples once the readers are gone; then the last ones queued before.
  readers_.clear();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    items.swap(queue_);
  }
  write_all();
  try {
    writer_.Close();
  } catch (const bag::BagError& e) {
    log::Error(std::string("bag: ") + e.what());
  }
  std::size_t topics = 0;
  for (const auto& [name, index] : topic_index_) topics += index >= 0 ? 1 : 0;
  log::Info("bag: wrote " + std::to_string(written_.load()) + " messages on " +
            std::to_string(topics) + " topics");
}

void BagRecording::OnWriter(const dds::DiscoveredWriter& w) {
  if (!w.alive) return;
  if (Tapped(w.topic)) {
    // Read by the process itself: its samples come through Tap; the bag notes the writer.
    const int index = TopicOf(w.topic, w.type);
    if (index >= 0 && writers_seen_.insert(w.guid).second) {
      writer_.AddOfferedQos(index, dds::BagQosOf(w.qos));
    }
    return;
  }
  const auto known = topic_index_.find(w.topic);
  if (known != topic_index_.end()) {
    if (known->second >= 0 && writers_seen_.insert(w.guid).second) {
      writer_.AddOfferedQos(known->second, dds::BagQosOf(w.qos));
    }
    return;
  }
  dds::BagTopicDecision decision = dds::PlanBagTopic(w.topic, w.type);
  const auto factory = Factories().find(w.type);
  if (!decision.plan || factory == Factories().end()) {
    if (skipped_.insert(w.topic).second) {
      log::Debug("bag: not recording " + w.topic + " (" + w.type + "): " +
                 (decision.plan ? "a type mocam does not decode" : dds::ToString(decision.skip)));
    }
    return;
  }
  decision.plan->topic.offered_qos.push_back(dds::BagQosOf(w.qos));
  const int index = writer_.AddTopic(decision.plan->topic, decision.plan->definition);
  topic_index_.emplace(w.topic, index);
  writers_seen_.insert(w.guid);
  try {
    readers_.push_back(
        factory->second(participant_, w.topic, ReaderQosFor(w.qos),
                        [this, index](std::int64_t receive_ns, std::int64_t publish_ns,
                                      std::vector<std::uint8_t> data) {
                          Sample s;
                          s.topic = index;
                          s.receive_ns = receive_ns;
                          s.publish_ns = publish_ns;
                          s.data = std::move(data);
                          Push(std::move(s));
                        }));
  } catch (const std::exception& e) {
    log::Error("bag: cannot subscribe to " + w.topic + ": " + e.what());
    return;
  }
  log::Debug("bag: recording " + w.topic + " as " + decision.plan->topic.name + " (" +
             decision.plan->topic.type + ")");
}

namespace {

/// A directory holding only what a bag writer leaves: metadata.yaml and .db3 files (with their
/// SQLite journals).
bool IsBagDirectory(const std::filesystem::path& dir, std::string* why) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const bool bag_file = name == "metadata.yaml" || name.find(".db3") != std::string::npos;
    if (!entry.is_regular_file() || !bag_file) {
      *why = "it holds " + name + ", which no bag writer leaves";
      return false;
    }
  }
  if (ec) *why = ec.message();
  return !ec;
}

}  // namespace

std::unique_ptr<BagRecording> StartRunBag(std::shared_ptr<dds::Participant> participant,
                                          const std::filesystem::path& dir,
                                          bag::WriterOptions options) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec)) {
    std::string why = "it is not a directory";
    if (!std::filesystem::is_directory(dir, ec) || !IsBagDirectory(dir, &why)) {
      log::Error("bag " + dir.string() + ": will not replace it: " + why);
      return nullptr;
    }
    std::filesystem::remove_all(dir, ec);
    if (ec) {
      log::Error("bag " + dir.string() + ": cannot remove the previous bag: " + ec.message());
      return nullptr;
    }
    log::Info("bag " + dir.string() + ": replacing the previous run's bag");
  }
  try {
    return std::make_unique<BagRecording>(std::move(participant), dir, options, /*tapped=*/true);
  } catch (const bag::BagError& e) {
    log::Error(std::string("bag: ") + e.what());
    return nullptr;
  }
}

}  // namespace mocam::services
