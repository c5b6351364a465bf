#include "common/dds/participant.h"

#include <cstdio>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "common/dds/participant_id.h"
#include "common/dds/participant_qos.h"
#include "common/log/log.h"

namespace mocam::dds {

namespace fdds = eprosima::fastdds::dds;
namespace frtps = eprosima::fastrtps::rtps;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;

Guid ToGuid(const frtps::GUID_t& guid) {
  Guid g{};
  std::memcpy(g.data(), guid.guidPrefix.value, 12);
  std::memcpy(g.data() + 12, guid.entityId.value, 4);
  return g;
}

Guid ToGuid(const frtps::InstanceHandle_t& handle) { return ToGuid(frtps::iHandle2GUID(handle)); }

namespace {

std::int64_t DurationNs(const eprosima::fastrtps::Duration_t& d) {
  if (d == eprosima::fastrtps::c_TimeInfinite) return -1;
  return static_cast<std::int64_t>(d.seconds) * 1'000'000'000 + d.nanosec;
}

OfferedQos OfferedQosOf(const eprosima::fastdds::dds::WriterQos& q) {
  OfferedQos o;
  o.reliable = q.m_reliability.kind == fdds::RELIABLE_RELIABILITY_QOS;
  o.transient_local = q.m_durability.kind != fdds::VOLATILE_DURABILITY_QOS;
  o.deadline_ns = DurationNs(q.m_deadline.period);
  o.lifespan_ns = DurationNs(q.m_lifespan.duration);
  switch (q.m_liveliness.kind) {
    case fdds::AUTOMATIC_LIVELINESS_QOS:
      o.liveliness = OfferedQos::Liveliness::kAutomatic;
      break;
    case fdds::MANUAL_BY_PARTICIPANT_LIVELINESS_QOS:
      o.liveliness = OfferedQos::Liveliness::kManualByParticipant;
      break;
    case fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS:
      o.liveliness = OfferedQos::Liveliness::kManualByTopic;
      break;
  }
  o.liveliness_lease_ns = DurationNs(q.m_liveliness.lease_duration);
  return o;
}

}  // namespace

// Discovery only: the status mask of the participant is none, so entity events never reach it.
class Participant::Listener : public fdds::DomainParticipantListener {
 public:
  explicit Listener(Participant* owner) : owner_(owner) {}

  void on_participant_discovery(fdds::DomainParticipant*,
                                frtps::ParticipantDiscoveryInfo&& info) override {
    GuidPrefix prefix{};
    std::memcpy(prefix.data(), info.info.m_guid.guidPrefix.value, prefix.size());
    const std::string name = info.info.m_participantName.to_string();
    bool alive = true;
    switch (info.status) {
      case frtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
      case frtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT:
        owner_->senders_.Add(prefix, name);
        break;
      case frtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
      case frtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT:
        owner_->senders_.MarkGone(prefix);
        alive = false;
        break;
    }
    DiscoveryCallback callback;
    {
      std::lock_guard<std::mutex> lock(owner_->mutex_);
      callback = owner_->discovery_callback_;
    }
    if (callback) callback(name, alive);
  }

  void on_publisher_discovery(fdds::DomainParticipant*,
                              frtps::WriterDiscoveryInfo&& info) override {
    DiscoveredWriter w;
    w.guid = ToGuid(info.info.guid());
    w.topic = info.info.topicName().to_string();
    w.type = info.info.typeName().to_string();
    w.qos = OfferedQosOf(info.info.m_qos);
    w.alive = info.status == frtps::WriterDiscoveryInfo::DISCOVERED_WRITER ||
              info.status == frtps::WriterDiscoveryInfo::CHANGED_QOS_WRITER;
    // Under the lock, so that SetWriterDiscoveryCallback's replay and this call never overlap.
    std::lock_guard<std::mutex> lock(owner_->mutex_);
    if (w.alive) {
      owner_->writers_[w.guid] = w;
    } else {
      owner_->writers_.erase(w.guid);
    }
    if (owner_->writer_callback_) owner_->writer_callback_(w);
  }

 private:
  Participant* owner_;
};

Participant::Participant(ResolvedParticipantOptions options)
    : options_(std::move(options)), listener_(std::make_unique<Listener>(this)) {}

std::shared_ptr<Participant> Participant::Create(const ParticipantOptions& options) {
  return Create(ResolveParticipantOptions(options));
}

namespace {
/// Participant ids the local and lan profiles reach by their initial peers
/// (maxInitialPeersRange 120 in deploy/profiles/local.xml).
constexpr int kParticipantIdsPerHost = 120;
/// Explicit ids tried before leaving the choice to Fast DDS.
constexpr std::size_t kParticipantIdTries = 8;
}  // namespace

std::shared_ptr<Participant> Participant::Create(const ResolvedParticipantOptions& options) {
  if (options.drop_percent && options.profile != Profile::kLocal) {
    throw DdsConfigError("refusing to create DDS participant '" + options.name +
                         "': message loss is injected with profile local only");
  }
  fdds::DomainParticipantQos qos = ParticipantQosFor(options);
  if (options.profile == Profile::kLocal) {
    const std::vector<std::string> violations = ConfinementViolations(qos);
    if (!violations.empty()) {
      std::string text = "refusing to create DDS participant '" + options.name +
                         "': the local profile is not confined to this host:";
      for (const auto& v : violations) text += "\n  - " + v;
      throw DdsConfigError(text);
    }
  }
  if (options.drop_percent) {
    // Fault injection is never silent: every process of a lossy run says so in its log.
    log::Warn("DDS participant '" + options.name + "' drops " +
              std::to_string(*options.drop_percent) +
              " % of the RTPS messages it sends (MOCAM_DDS_DROP_PERCENT; test UDPv4 transport on "
              "127.0.0.1 only, no shared memory)");
  }
  std::shared_ptr<Participant> p(new Participant(options));
  // A participant id none of whose shared-memory ports exists, live or left by a killed
  // process (participant_id.h); Fast DDS's own choice (-1) if every candidate fails.
  std::vector<int> ids = ParticipantIdsWithoutShmPorts(options.domain_id, kParticipantIdsPerHost);
  if (ids.size() > kParticipantIdTries) ids.resize(kParticipantIdTries);
  ids.push_back(-1);
  for (int id : ids) {
    qos.wire_protocol().participant_id = id;
    p->participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(
        static_cast<fdds::DomainId_t>(options.domain_id), qos, p->listener_.get(),
        fdds::StatusMask::none());
    if (p->participant_ != nullptr) break;
  }
  if (p->participant_ == nullptr) {
    throw DdsConfigError("Fast DDS could not create participant '" + options.name + "' in domain " +
                         std::to_string(options.domain_id) + " with profile " +
                         std::string(ToString(options.profile)) + " (see its log above)");
  }
  std::memcpy(p->prefix_.data(), p->participant_->guid().guidPrefix.value, p->prefix_.size());
  p->senders_.Add(p->prefix_, options.name);
  // One place for the partitions: every Writer and Reader takes its publisher or subscriber
  // from here by the EndpointScope of its message type.
  fdds::PublisherQos team_publisher_qos = fdds::PUBLISHER_QOS_DEFAULT;
  team_publisher_qos.partition().push_back(options.team.c_str());
  fdds::SubscriberQos team_subscriber_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
  team_subscriber_qos.partition().push_back(options.team.c_str());
  p->team_publisher_ =
      p->participant_->create_publisher(team_publisher_qos, nullptr, fdds::StatusMask::none());
  p->team_subscriber_ =
      p->participant_->create_subscriber(team_subscriber_qos, nullptr, fdds::StatusMask::none());
  p->ros2_publisher_ = p->participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT, nullptr,
                                                         fdds::StatusMask::none());
  p->ros2_subscriber_ = p->participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT, nullptr,
                                                           fdds::StatusMask::none());
  if (p->team_publisher_ == nullptr || p->team_subscriber_ == nullptr ||
      p->ros2_publisher_ == nullptr || p->ros2_subscriber_ == nullptr) {
    throw DdsConfigError("Fast DDS could not create the publishers/subscribers of '" +
                         options.name + "' (team '" + options.team + "')");
  }
  return p;
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  participant_ = nullptr;
}

std::optional<std::string> Participant::SenderOf(const frtps::InstanceHandle_t& publication_handle,
                                                 std::chrono::milliseconds grace) const {
  const GuidPrefix prefix = PrefixOf(ToGuid(publication_handle));
  if (auto name = senders_.Find(prefix)) return name;
  if (grace.count() <= 0) return std::nullopt;
  return senders_.WaitFind(prefix, grace);
}

void Participant::SetWriterDiscoveryCallback(WriterDiscoveryCallback callback) {
  std::lock_guard<std::mutex> lock(mutex_);
  writer_callback_ = std::move(callback);
  if (!writer_callback_) return;
  for (const auto& [guid, writer] : writers_) writer_callback_(writer);
}

void Participant::SetDiscoveryCallback(DiscoveryCallback callback) {
  std::lock_guard<std::mutex> lock(mutex_);
  discovery_callback_ = std::move(callback);
}

fdds::Topic* Participant::GetTopic(const std::string& topic_name, const fdds::TypeSupport& type) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = topics_.find(topic_name);
  if (it != topics_.end()) {
    if (it->second->get_type_name() != type.get_type_name()) {
      throw DdsConfigError("topic '" + topic_name + "' exists with type " +
                           it->second->get_type_name() + ", not " + type.get_type_name());
    }
    return it->second;
  }
  if (participant_->find_type(type.get_type_name()).empty() &&
      type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw DdsConfigError("could not register type " + type.get_type_name());
  }
  fdds::Topic* topic =
      participant_->create_topic(topic_name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw DdsConfigError("could not create topic '" + topic_name + "'");
  topics_.emplace(topic_name, topic);
  return topic;
}

}  // namespace mocam::dds
