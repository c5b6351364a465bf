// The QoS policy of the state and process-status topics (common/dds/qos.h): what each run mode
// and reader use gets, and that every pair of sides still matches (requested ≤ offered). QoS
// objects only; no participant is created.

#include "common/dds/qos.h"

#include <gtest/gtest.h>

namespace mocam::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

RunSettings SettingsOf(RunMode mode) {
  RunSettings run;
  run.mode = mode;
  run.stale_timeout = std::chrono::milliseconds(700);
  return run;
}

TEST(StateQos, LockstepKeepsEverySampleOfOneInstance) {
  const TopicQos q = StateQosForRun(SettingsOf(RunMode::kLockstep));
  EXPECT_EQ(q.writer.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(q.writer.history().depth, kLockstepStateDepth);
  EXPECT_EQ(q.reader.history().kind, fdds::KEEP_ALL_HISTORY_QOS);
  for (const auto* r : {&q.writer.resource_limits(), &q.reader.resource_limits()}) {
    EXPECT_EQ(r->max_instances, 1);
    EXPECT_EQ(r->max_samples, kLockstepStateDepth);
    EXPECT_EQ(r->max_samples_per_instance, kLockstepStateDepth);
  }
  EXPECT_EQ(q.reader.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  // A controller of a lock-step run needs every stage sample too.
  EXPECT_EQ(StateQosForRun(SettingsOf(RunMode::kLockstep), StateReaderUse::kControl)
                .reader.reliability()
                .kind,
            fdds::RELIABLE_RELIABILITY_QOS);
}

TEST(StateQos, RealtimeKeepsTheLatestSamples) {
  const TopicQos q = StateQosForRun(SettingsOf(RunMode::kRealtime));
  EXPECT_EQ(q.writer.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(q.reader.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(q.writer.history().depth, 32);
  for (const auto* r : {&q.writer.resource_limits(), &q.reader.resource_limits()}) {
    EXPECT_EQ(r->max_instances, 1);  // the type has no key
    EXPECT_EQ(r->max_samples, 32);
  }
  EXPECT_EQ(q.reader.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  const TopicQos control = StateQosForRun(SettingsOf(RunMode::kRealtime), StateReaderUse::kControl);
  EXPECT_EQ(control.reader.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(control.reader.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
  // The writer side is the same for every use, so watchers and controllers match one writer.
  EXPECT_EQ(control.writer.reliability().kind, q.writer.reliability().kind);
  EXPECT_EQ(control.writer.durability().kind, q.writer.durability().kind);
}

TEST(StateQos, BothModesShareLivelinessDeadlineAndRepair) {
  for (const RunMode mode : {RunMode::kLockstep, RunMode::kRealtime}) {
    const TopicQos q = StateQosForRun(SettingsOf(mode));
    EXPECT_EQ(q.writer.liveliness().kind, fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS);
    EXPECT_EQ(q.reader.liveliness().kind, fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS);
    EXPECT_EQ(q.writer.deadline().period, ToDuration(std::chrono::milliseconds(700)));
    EXPECT_EQ(q.reader.deadline().period, ToDuration(std::chrono::milliseconds(700)));
    EXPECT_EQ(q.writer.reliable_writer_qos().times.nackResponseDelay, ToDuration({}));
    EXPECT_EQ(q.reader.reliable_reader_qos().times.heartbeatResponseDelay, ToDuration({}));
  }
}

// Lock-step repairs within 10 ms (every agent waits for each stage); a real-time writer
// heartbeats every kRealtimeHeartbeatPeriods control periods, never faster than lock-step.
TEST(StateQos, RepairPeriodFollowsTheModeAndTheControlRate) {
  EXPECT_EQ(StateQosForRun(SettingsOf(RunMode::kLockstep))
                .writer.reliable_writer_qos()
                .times.heartbeatPeriod,
            ToDuration(std::chrono::milliseconds(10)));
  for (const double rate_hz : {20.0, 50.0, 1000.0}) {
    RunSettings run = SettingsOf(RunMode::kRealtime);
    run.control_rate_hz = rate_hz;
    const auto expected = std::max<std::chrono::nanoseconds>(
        std::chrono::milliseconds(10),
        std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / rate_hz)) *
            kRealtimeHeartbeatPeriods);
    EXPECT_EQ(StateQosForRun(run).writer.reliable_writer_qos().times.heartbeatPeriod,
              ToDuration(expected))
        << rate_hz << " Hz";
  }
}

TEST(StatusQos, OnlyTheRecordersWriterIsWatched) {
  const TopicQos reader = StatusQos(std::nullopt);
  EXPECT_EQ(reader.reader.liveliness().lease_duration, eprosima::fastrtps::c_TimeInfinite);
  const TopicQos recorder = StatusQos(ProcessRole::kRecorder);
  EXPECT_EQ(recorder.writer.liveliness().kind, fdds::AUTOMATIC_LIVELINESS_QOS);
  EXPECT_EQ(recorder.writer.liveliness().lease_duration,
            ToDuration(std::chrono::milliseconds(500)));
  for (const ProcessRole role :
       {ProcessRole::kCoordinator, ProcessRole::kAgent, ProcessRole::kLauncher}) {
    EXPECT_EQ(StatusQos(role).writer.liveliness().lease_duration,
              eprosima::fastrtps::c_TimeInfinite);
  }
}

// Process status is unkeyed: one writer per process keeps its latest status, and a reader's one
// shared history holds the latest of every process a late joiner is handed at once.
TEST(StatusQos, ReadersKeepTheLatestStatusOfEveryProcess) {
  for (const std::optional<ProcessRole> role :
       {std::optional<ProcessRole>(), std::optional<ProcessRole>(ProcessRole::kRecorder),
        std::optional<ProcessRole>(ProcessRole::kAgent)}) {
    const TopicQos q = StatusQos(role);
    EXPECT_EQ(q.writer.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
    EXPECT_EQ(q.writer.history().depth, 1);
    EXPECT_EQ(q.writer.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
    EXPECT_EQ(q.reader.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
    EXPECT_EQ(q.reader.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
    EXPECT_GE(q.reader.history().depth, kMaxStatusProcesses);
    EXPECT_GE(q.reader.resource_limits().max_samples, kMaxStatusProcesses);
    EXPECT_GE(q.reader.resource_limits().max_samples_per_instance, kMaxStatusProcesses);
  }
  EXPECT_GE(kMaxStatusProcesses, 1024);
}

// Data-sharing: allowed on the state topics in both modes and for every reader, off on the
// others; LimitDataSharing turns it off for a participant that does not allow it.
TEST(StateQos, DataSharingIsAllowedOnStateTopicsOnly) {
  for (const RunMode mode : {RunMode::kLockstep, RunMode::kRealtime}) {
    for (const StateReaderUse use : {StateReaderUse::kWatch, StateReaderUse::kControl}) {
      const TopicQos q = StateQosForRun(SettingsOf(mode), use);
      EXPECT_EQ(q.writer.data_sharing().kind(), fdds::AUTO);
      EXPECT_EQ(q.reader.data_sharing().kind(), fdds::AUTO);
      EXPECT_EQ(LimitDataSharing(q.writer, false).data_sharing().kind(), fdds::OFF);
      EXPECT_EQ(LimitDataSharing(q.reader, false).data_sharing().kind(), fdds::OFF);
      EXPECT_EQ(LimitDataSharing(q.writer, true).data_sharing().kind(), fdds::AUTO);
      EXPECT_EQ(LimitDataSharing(q.reader, true).data_sharing().kind(), fdds::AUTO);
      // Fast DDS shares only a preallocated history.
      EXPECT_NE(q.writer.endpoint().history_memory_policy,
                eprosima::fastrtps::rtps::DYNAMIC_RESERVE_MEMORY_MODE);
    }
  }
  for (const TopicQos& q : {ScenarioQos(), RunControlQos(), ResumeQos(), ProcessStatusQos(),
                            CmdVelQos(), MeasuredPoseQos()}) {
    EXPECT_EQ(q.writer.data_sharing().kind(), fdds::OFF);
    EXPECT_EQ(q.reader.data_sharing().kind(), fdds::OFF);
    EXPECT_EQ(LimitDataSharing(q.writer, true).data_sharing().kind(), fdds::OFF);
  }
}

}  // namespace
}  // namespace mocam::dds
