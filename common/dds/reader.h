#pragma once

/// @file
/// Reader<Msg>: a DataReader of one mocam message type on one topic, with its own listener,
/// that tells for every sample which process published it.
///
/// Two ways to consume samples:
///  * callback: set Callbacks::on_sample; the listener takes every sample and calls it on a
///    Fast DDS thread (synchronise with your own thread);
///  * take loop: leave on_sample empty and call WaitForData() / Take() from your thread.
///
/// SampleMeta::sender is the name of the participant whose writer published the sample
/// (SampleInfo::publication_handle → writer GUID → participant prefix → discovered name);
/// feed it to StateFilter through ToOrigin().

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "common/dds/callback_gate.h"
#include "common/dds/matched_count.h"
#include "common/dds/message_types.h"
#include "common/dds/participant.h"
#include "common/dds/qos.h"
#include "common/dds/state_filter.h"

namespace mocam::dds {

/// Who sent a sample, and when.
struct SampleMeta {
  /// GUID of the publishing DataWriter.
  Guid writer{};
  /// Name of the publishing participant (e.g. "mocam/agent/r1"); nullopt if its participant
  /// was not discovered within the grace period (such a sample should be rejected).
  std::optional<std::string> sender;
  /// When this process took the sample (monotonic).
  std::chrono::steady_clock::time_point received{};
  /// The writer's source timestamp, ns since the Unix epoch (the writer's clock).
  std::int64_t source_unix_ns = 0;
  /// When this process received it, ns since the Unix epoch (SampleInfo::reception_timestamp,
  /// or the wall clock at the take where Fast DDS leaves it unset).
  std::int64_t reception_unix_ns = 0;
};

/// The admission filter's view of a received state sample.
inline SampleOrigin ToOrigin(const SampleMeta& meta, std::string topic_robot_id) {
  return SampleOrigin{std::move(topic_robot_id), meta.sender, meta.writer, meta.received};
}
/// As above, taking the sender's name from `meta` instead of copying it: a participant name is
/// longer than std::string keeps inline, so each copy is a heap allocation on the per-sample path.
inline SampleOrigin ToOrigin(SampleMeta&& meta, std::string topic_robot_id) {
  return SampleOrigin{std::move(topic_robot_id), std::move(meta.sender), meta.writer,
                      meta.received};
}

template <typename Msg>
class Reader {
 public:
  struct Sample {
    Msg data;
    SampleMeta meta;
  };

  /// Events, called on Fast DDS threads (must not block long, must not destroy the Reader).
  struct Callbacks {
    /// If set, every valid sample is taken by the listener and passed here. The callback may
    /// move from both (the next take overwrites every field), e.g. to queue them without a copy.
    std::function<void(Msg&, SampleMeta&)> on_sample;
    std::function<void(const eprosima::fastdds::dds::SubscriptionMatchedStatus&)> on_matched;
    /// `writer` is the writer whose liveliness changed (last_publication_handle); a positive
    /// not_alive_count_change means it was lost (see also on_writer_lost).
    std::function<void(const eprosima::fastdds::dds::LivelinessChangedStatus&, const Guid& writer)>
        on_liveliness_changed;
    std::function<void(const eprosima::fastdds::dds::RequestedDeadlineMissedStatus&)>
        on_deadline_missed;
    /// Also logged as a warning: incompatible QoS means the endpoints never match.
    std::function<void(const eprosima::fastdds::dds::RequestedIncompatibleQosStatus&)>
        on_incompatible_qos;
    std::function<void(const eprosima::fastdds::dds::SampleLostStatus&)> on_sample_lost;
    /// A writer stopped: its liveliness was lost (a killed process, after the lease) or it was
    /// unmatched (a cleanly deleted writer or participant, at once). Feed it to
    /// StateFilter::OnWriterLost. May be called twice for one writer.
    std::function<void(const Guid& writer)> on_writer_lost;
  };

  /// Creates the DataReader. Throws DdsConfigError.
  Reader(std::shared_ptr<Participant> participant, const std::string& topic,
         const eprosima::fastdds::dds::DataReaderQos& qos, Callbacks callbacks = {})
      : participant_(std::move(participant)),
        topic_(topic),
        listener_(this),
        callbacks_(std::move(callbacks)) {
    eprosima::fastdds::dds::Topic* t = participant_->GetTopic(topic_, MakeTypeSupport<Msg>());
    reader_ = participant_->subscriber(MessageTraits<Msg>::kScope)
                  ->create_datareader(t, LimitDataSharing(qos, participant_->data_sharing()),
                                      &listener_, eprosima::fastdds::dds::StatusMask::all());
    if (reader_ == nullptr) {
      throw DdsConfigError("could not create a reader on '" + topic_ + "' (inconsistent QoS?)");
    }
  }

  ~Reader() {
    gate_.Close();
    participant_->subscriber(MessageTraits<Msg>::kScope)->delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  /// Take loop: appends up to `max_samples` valid samples to `out`; returns how many.
  std::size_t Take(std::vector<Sample>* out,
                   std::size_t max_samples = std::numeric_limits<std::size_t>::max()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      data_available_ = false;
    }
    std::size_t n = 0;
    while (n < max_samples) {
      // A fresh Sample per take: a moved-from one holds unspecified values, and TakeOne
      // assigns only the fields it knows of.
      Sample s;
      if (!TakeOne(reader_, &s.data, &s.meta)) break;
      out->push_back(std::move(s));
      ++n;
    }
    return n;
  }

  /// Take loop: waits until data may be available (Take may still return none); false on
  /// timeout. Not for callback mode.
  bool WaitForData(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return data_available_; });
  }

  /// Writers currently matched.
  std::size_t matched() const { return matched_.get(); }
  /// Matched writers currently alive (liveliness).
  std::size_t alive_writers() const { return alive_.load(); }

  /// Waits until at least `writers` writers are matched; false on timeout.
  bool WaitForMatched(std::size_t writers, std::chrono::milliseconds timeout) const {
    return matched_.WaitFor(writers, timeout);
  }

  const std::string& topic() const { return topic_; }
  eprosima::fastdds::dds::DataReader* get() const { return reader_; }

 private:
  // Takes the next valid sample of `reader` (skipping dispose/unregister notifications). The
  // listener passes the reader it was called for: callbacks can run before create_datareader
  // has returned and reader_ is set (a transient-local sample arrives during creation).
  bool TakeOne(eprosima::fastdds::dds::DataReader* reader, Msg* data, SampleMeta* meta) {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(data, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      meta->received = std::chrono::steady_clock::now();
      meta->writer = ToGuid(info.publication_handle);
      meta->sender = participant_->SenderOf(info.publication_handle);
      meta->source_unix_ns = static_cast<std::int64_t>(info.source_timestamp.to_ns());
      meta->reception_unix_ns = static_cast<std::int64_t>(info.reception_timestamp.to_ns());
      if (meta->reception_unix_ns <= 0) {
        meta->reception_unix_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                      std::chrono::system_clock::now().time_since_epoch())
                                      .count();
      }
      return true;
    }
    return false;
  }

  class Listener : public eprosima::fastdds::dds::DataReaderListener {
   public:
    explicit Listener(Reader* owner) : owner_(owner) {}

    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
      owner_->gate_.Run([&] {
        if (owner_->callbacks_.on_sample) {
          Msg data;
          SampleMeta meta;
          // Stop early when the reader is being destroyed: a backlog of samples from departed
          // writers (each waiting SenderOf's grace) would otherwise hold its destructor.
          while (!owner_->gate_.closing() && owner_->TakeOne(reader, &data, &meta)) {
            owner_->callbacks_.on_sample(data, meta);
          }
          return;
        }
        {
          std::lock_guard<std::mutex> lock(owner_->mutex_);
          owner_->data_available_ = true;
        }
        owner_->changed_.notify_all();
      });
    }
    void on_subscription_matched(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
      owner_->gate_.Run([&] {
        owner_->matched_.Set(s.current_count);
        if (owner_->callbacks_.on_matched) owner_->callbacks_.on_matched(s);
        if (s.current_count_change < 0 && owner_->callbacks_.on_writer_lost) {
          owner_->callbacks_.on_writer_lost(ToGuid(s.last_publication_handle));
        }
      });
    }
    void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::LivelinessChangedStatus& s) override {
      owner_->gate_.Run([&] {
        owner_->alive_.store(static_cast<std::size_t>(s.alive_count));
        const Guid writer = ToGuid(s.last_publication_handle);
        if (owner_->callbacks_.on_liveliness_changed) {
          owner_->callbacks_.on_liveliness_changed(s, writer);
        }
        if (s.not_alive_count_change > 0 && owner_->callbacks_.on_writer_lost) {
          owner_->callbacks_.on_writer_lost(writer);
        }
      });
    }
    void on_requested_deadline_missed(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& s) override {
      owner_->gate_.Run([&] {
        if (owner_->callbacks_.on_deadline_missed) owner_->callbacks_.on_deadline_missed(s);
      });
    }
    void on_requested_incompatible_qos(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& s) override {
      owner_->gate_.Run([&] {
        internal::WarnIncompatibleQos(internal::EndpointKind::kReader, owner_->topic_,
                                      s.last_policy_id);
        if (owner_->callbacks_.on_incompatible_qos) owner_->callbacks_.on_incompatible_qos(s);
      });
    }
    void on_sample_lost(eprosima::fastdds::dds::DataReader*,
                        const eprosima::fastdds::dds::SampleLostStatus& s) override {
      owner_->gate_.Run([&] {
        if (owner_->callbacks_.on_sample_lost) owner_->callbacks_.on_sample_lost(s);
      });
    }

   private:
    Reader* owner_;
  };

  std::shared_ptr<Participant> participant_;
  std::string topic_;
  Listener listener_;
  Callbacks callbacks_;
  internal::CallbackGate gate_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  bool data_available_ = false;
  internal::MatchedCount matched_;
  std::atomic<std::size_t> alive_{0};
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace mocam::dds
