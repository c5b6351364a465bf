#pragma once

/// @file
/// The one way a mocam process creates a DDS DomainParticipant.
///
/// Participant::Create loads the chosen profile of deploy/profiles (built into the library),
/// applies the options, and for the `local` profile checks that the result is confined to this
/// host (UDP only on 127.0.0.1, shared memory, no multicast locator, loopback initial peers,
/// builtin transports off, SIMPLE discovery); it refuses to create anything else. There is no
/// other constructor: no mocam participant can be created unconfined by accident.
///
/// Its endpoints are created by two publisher/subscriber pairs: the team pair, whose Partition
/// QoS is the team (ResolvedParticipantOptions::team), for every mocam topic, and the ROS 2 pair,
/// in the default (empty) partition, for the topics of ROS 2 robots (EndpointScope). Partitions
/// only decide which endpoints match; participants of every team still discover each other.
///
/// A Participant also keeps the names of the remote participants it discovers (SenderRegistry),
/// so that a reader can tell which process published a sample (SenderOf).
///
/// Lifetime: Writer and Reader hold a shared_ptr to their Participant, which therefore outlives
/// them. The participant listener handles discovery only (status mask none): every reader and
/// writer has its own listener (Fast DDS 2.9.1 crashes when the participant listener receives
/// a deadline event of an entity without one).

#include <chrono>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "common/dds/discovered_writer.h"
#include "common/dds/guid.h"
#include "common/dds/message_types.h"
#include "common/dds/participant_options.h"
#include "common/dds/participant_qos.h"
#include "common/dds/sender_registry.h"

namespace mocam::dds {

/// Converts a Fast DDS GUID or instance handle to the plain form.
Guid ToGuid(const eprosima::fastrtps::rtps::GUID_t& guid);
Guid ToGuid(const eprosima::fastrtps::rtps::InstanceHandle_t& handle);

class Participant : public std::enable_shared_from_this<Participant> {
 public:
  /// A remote participant appeared (alive = true) or left / was dropped (alive = false).
  using DiscoveryCallback = std::function<void(const std::string& name, bool alive)>;
  /// A remote writer was discovered (alive) or removed (not alive).
  using WriterDiscoveryCallback = std::function<void(const DiscoveredWriter& writer)>;

  /// Resolves `options` against the environment and creates the participant.
  /// Throws DdsConfigError (bad option, refused or failed creation).
  static std::shared_ptr<Participant> Create(const ParticipantOptions& options);
  /// Creates the participant of already resolved options. Throws DdsConfigError.
  static std::shared_ptr<Participant> Create(const ResolvedParticipantOptions& options);

  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  const std::string& name() const { return options_.name; }
  int domain_id() const { return options_.domain_id; }
  Profile profile() const { return options_.profile; }
  /// The team: the partition of its EndpointScope::kTeam endpoints.
  const std::string& team() const { return options_.team; }
  /// Whether its state endpoints may use data-sharing (ResolvedParticipantOptions).
  bool data_sharing() const { return options_.data_sharing; }
  /// This participant's GUID prefix.
  const GuidPrefix& prefix() const { return prefix_; }

  /// Remote participants by prefix (and this one); thread-safe.
  const SenderRegistry& senders() const { return senders_; }

  /// Name of the participant that owns the writer `publication_handle` (SampleInfo), waiting
  /// up to `grace` if it is not discovered yet; nullopt if still unknown.
  std::optional<std::string> SenderOf(
      const eprosima::fastrtps::rtps::InstanceHandle_t& publication_handle,
      std::chrono::milliseconds grace = std::chrono::milliseconds(100)) const;

  /// Waits until a participant called `name` is discovered; false on timeout.
  bool WaitForParticipant(const std::string& name, std::chrono::milliseconds timeout) const {
    return senders_.WaitForName(name, timeout);
  }

  /// Called from a Fast DDS thread for every remote participant discovered or lost. Set it
  /// before creating endpoints; it must not block.
  void SetDiscoveryCallback(DiscoveryCallback callback);

  /// Calls `callback` for every remote writer discovered so far (kept from the participant's
  /// creation, so none is missed however late this is set), then from a Fast DDS thread for
  /// every writer discovered or removed later. It must not block nor create or delete entities.
  void SetWriterDiscoveryCallback(WriterDiscoveryCallback callback);

  /// The topic `topic_name` of type `type` (registered on first use); one Topic per name.
  /// Throws DdsConfigError if the name is in use with another type.
  eprosima::fastdds::dds::Topic* GetTopic(const std::string& topic_name,
                                          const eprosima::fastdds::dds::TypeSupport& type);

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }
  /// The publisher (subscriber) of the endpoints of `scope`: in the team's partition or in the
  /// default one.
  eprosima::fastdds::dds::Publisher* publisher(EndpointScope scope) const {
    return scope == EndpointScope::kTeam ? team_publisher_ : ros2_publisher_;
  }
  eprosima::fastdds::dds::Subscriber* subscriber(EndpointScope scope) const {
    return scope == EndpointScope::kTeam ? team_subscriber_ : ros2_subscriber_;
  }

 private:
  class Listener;
  explicit Participant(ResolvedParticipantOptions options);

  ResolvedParticipantOptions options_;
  SenderRegistry senders_;
  std::unique_ptr<Listener> listener_;
  mutable std::mutex mutex_;
  DiscoveryCallback discovery_callback_;
  std::map<Guid, DiscoveredWriter> writers_;  // remote writers alive, by GUID
  WriterDiscoveryCallback writer_callback_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* team_publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* team_subscriber_ = nullptr;
  eprosima::fastdds::dds::Publisher* ros2_publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* ros2_subscriber_ = nullptr;
  GuidPrefix prefix_{};
};

}  // namespace mocam::dds
