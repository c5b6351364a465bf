#pragma once

/// @file
/// Writer<Msg>: a DataWriter of one mocam message type on one topic, with its own listener.
///
///     auto participant = Participant::Create({.name = AgentParticipantName("r1")});
///     Writer<msg::RobotState> state(participant, RobotStateTopic("r1"),
///                                   RobotStateQos({.deadline = run.stale_timeout}).writer);
///     state.Write(ToMessage(sample));

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "common/dds/callback_gate.h"
#include "common/dds/matched_count.h"
#include "common/dds/message_types.h"
#include "common/dds/participant.h"
#include "common/dds/qos.h"

namespace mocam::dds {

template <typename Msg>
class Writer {
 public:
  /// Status events, called on Fast DDS threads (must not block, must not destroy the Writer).
  struct Callbacks {
    std::function<void(const eprosima::fastdds::dds::PublicationMatchedStatus&)> on_matched;
    std::function<void(const eprosima::fastdds::dds::OfferedDeadlineMissedStatus&)>
        on_deadline_missed;
    std::function<void(const eprosima::fastdds::dds::LivelinessLostStatus&)> on_liveliness_lost;
    /// Also logged as a warning: incompatible QoS means the endpoints never match.
    std::function<void(const eprosima::fastdds::dds::OfferedIncompatibleQosStatus&)>
        on_incompatible_qos;
  };

  /// Creates the DataWriter. Throws DdsConfigError.
  Writer(std::shared_ptr<Participant> participant, const std::string& topic,
         const eprosima::fastdds::dds::DataWriterQos& qos, Callbacks callbacks = {})
      : participant_(std::move(participant)),
        topic_(topic),
        listener_(this),
        callbacks_(std::move(callbacks)) {
    eprosima::fastdds::dds::Topic* t = participant_->GetTopic(topic_, MakeTypeSupport<Msg>());
    writer_ = participant_->publisher(MessageTraits<Msg>::kScope)
                  ->create_datawriter(t, LimitDataSharing(qos, participant_->data_sharing()),
                                      &listener_, eprosima::fastdds::dds::StatusMask::all());
    if (writer_ == nullptr) {
      throw DdsConfigError("could not create a writer on '" + topic_ + "' (inconsistent QoS?)");
    }
    guid_ = ToGuid(writer_->guid());
  }

  ~Writer() {
    gate_.Close();
    participant_->publisher(MessageTraits<Msg>::kScope)->delete_datawriter(writer_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Publishes a copy of `sample`. Returns false if Fast DDS refused it (never throws).
  bool Write(const Msg& sample) { return writer_->write(const_cast<Msg*>(&sample)); }

  /// Asserts the liveliness of a MANUAL_BY_TOPIC writer (every write does too); call more
  /// often than the lease while not writing. False if Fast DDS refused.
  bool AssertLiveliness() {
    return writer_->assert_liveliness() == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

  /// Readers currently matched.
  std::size_t matched() const { return matched_.get(); }

  /// Waits until at least `readers` readers are matched; false on timeout.
  bool WaitForMatched(std::size_t readers, std::chrono::milliseconds timeout) const {
    return matched_.WaitFor(readers, timeout);
  }

  /// Waits until every matched reliable reader acknowledged every sample; false on timeout.
  bool WaitForAcknowledgments(std::chrono::milliseconds timeout) {
    return writer_->wait_for_acknowledgments(ToDuration(timeout)) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

  const std::string& topic() const { return topic_; }
  /// GUID of the DataWriter (what readers see as SampleInfo::publication_handle).
  const Guid& guid() const { return guid_; }
  eprosima::fastdds::dds::DataWriter* get() const { return writer_; }

 private:
  class Listener : public eprosima::fastdds::dds::DataWriterListener {
   public:
    explicit Listener(Writer* owner) : owner_(owner) {}
    void on_publication_matched(
        eprosima::fastdds::dds::DataWriter*,
        const eprosima::fastdds::dds::PublicationMatchedStatus& s) override {
      owner_->gate_.Run([&] {
        owner_->matched_.Set(s.current_count);
        if (owner_->callbacks_.on_matched) owner_->callbacks_.on_matched(s);
      });
    }
    void on_offered_deadline_missed(
        eprosima::fastdds::dds::DataWriter*,
        const eprosima::fastdds::dds::OfferedDeadlineMissedStatus& s) override {
      owner_->gate_.Run([&] {
        if (owner_->callbacks_.on_deadline_missed) owner_->callbacks_.on_deadline_missed(s);
      });
    }
    void on_liveliness_lost(eprosima::fastdds::dds::DataWriter*,
                            const eprosima::fastdds::dds::LivelinessLostStatus& s) override {
      owner_->gate_.Run([&] {
        if (owner_->callbacks_.on_liveliness_lost) owner_->callbacks_.on_liveliness_lost(s);
      });
    }
    void on_offered_incompatible_qos(
        eprosima::fastdds::dds::DataWriter*,
        const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& s) override {
      owner_->gate_.Run([&] {
        internal::WarnIncompatibleQos(internal::EndpointKind::kWriter, owner_->topic_,
                                      s.last_policy_id);
        if (owner_->callbacks_.on_incompatible_qos) owner_->callbacks_.on_incompatible_qos(s);
      });
    }

   private:
    Writer* owner_;
  };

  std::shared_ptr<Participant> participant_;
  std::string topic_;
  Listener listener_;
  Callbacks callbacks_;
  internal::CallbackGate gate_;
  internal::MatchedCount matched_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  Guid guid_{};
};

}  // namespace mocam::dds
