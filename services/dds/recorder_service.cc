#include "services/dds/recorder_service.h"

#include <filesystem>
#include <memory>
#include <vector>

#include "common/core/index.h"
#include "common/dds/conversions.h"
#include "common/io/run_directory.h"
#include "common/runtime/recording_end.h"
#include "services/dds/bag_recording.h"
#include "services/dds/control_readers.h"
#include "services/dds/inbox.h"
#include "services/dds/participant_factory.h"
#include "services/dds/run_recording.h"
#include "services/dds/signals_and_log.h"
#include "services/dds/state_readers.h"
#include "services/dds/status_writer.h"
#include "services/dds/wait_for_scenario.h"

namespace mocam::services {
namespace {

using Clock = std::chrono::steady_clock;

/// The live recorder: the robots' state readers and the status writer around RunRecording,
/// which gets every event with the time it is taken from the inbox.
class Recorder {
 public:
  Recorder(const RecorderOptions& options, const std::shared_ptr<dds::Participant>& participant,
           StatusWriter* status, Inbox* inbox, dds::ScenarioAndRun run)
      : options_(options),
        status_(status),
        inbox_(inbox),
        recording_({options.out_dir, options.plot}, std::move(run), Clock::now()) {
    const core::Scenario& scenario = recording_.scenario();
    std::vector<int> all;
    all.reserve(core::Idx(scenario.num_robots()));
    for (int i = 0; i < scenario.num_robots(); ++i) all.push_back(i);
    readers_ = std::make_unique<StateReaders>(participant, scenario, all,
                                              dds::StateQosForRun(recording_.run().run), inbox_);
  }

  int Run() {
    bool ready_sent = false;
    std::vector<InboxEvent> events;
    while (!StopRequested() && !recording_.ended()) {
      inbox_->WaitAndDrain(Clock::now() + RunRecording::kIdleWake, &events);
      // One event at a time, each followed by Advance, as `mocam summary BAG` replays them: the
      // files are a function of the events and their times, not of how they were batched.
      for (InboxEvent& e : events) {
        const Clock::time_point now = Clock::now();
        recording_.OnEvent(e, now);
        recording_.Advance(now);
        if (recording_.ended()) break;
      }
      events.clear();
      if (!ready_sent && readers_->AllMatched()) {
        status_->Publish(msg::PROCESS_READY, "matched every robot");
        Log("ready: recording " + std::to_string(recording_.scenario().num_robots()) +
            " robots into " + options_.out_dir);
        ready_sent = true;
      }
      recording_.Advance(Clock::now());
      if (recording_.observer().lockstep() && reports_.Poll(recording_.recorded(), Clock::now())) {
        status_->Publish(msg::PROCESS_RUNNING, "", *recording_.recorded(),
                         recording_.observer().filter().rejected());
      }
    }
    const bool success = recording_.Finish(StopRequested() ? "stopped by a signal" : "");
    const std::string& stop_reason = recording_.stop_reason();
    status_->Publish(msg::PROCESS_DONE, stop_reason, 0, recording_.observer().filter().rejected());
    // The coordinator waits for this DONE: let it arrive before the writer goes.
    if (!status_->WaitForAcknowledgments(std::chrono::seconds(2))) {
      LogWarn("the DONE status was not acknowledged within 2 s");
    }
    Log("wrote " + std::to_string(recording_.rows_written()) + " rows" +
        (recording_.observer().lockstep()
             ? ""
             : " and " + std::to_string(recording_.samples_written()) + " samples") +
        "; " + stop_reason);
    Log(recording_.observer().AdmissionReport());
    return success ? 0 : 1;
  }

 private:
  const RecorderOptions& options_;
  StatusWriter* status_;
  Inbox* inbox_;
  RunRecording recording_;
  std::unique_ptr<StateReaders> readers_;
  runtime::ProgressReports reports_;  // of the steps recorded to the agents (RecorderWindow)
};

}  // namespace

int RunRecorder(const RecorderOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec || !std::filesystem::is_directory(options.out_dir)) {
    LogError("--out " + options.out_dir + ": cannot create the directory (" + ec.message() + ")");
    return 2;
  }
  InstallStopSignals();
  auto participant =
      MakeParticipant(options.dds, dds::ParticipantName({dds::ProcessRole::kRecorder, "", ""}));
  std::unique_ptr<BagRecording> bag;
  if (options.bag) {
    bag = StartRunBag(participant, io::RunFile(options.out_dir, io::kBagDirName));
    if (!bag) return 2;
  }
  Inbox inbox;
  if (bag) inbox.SetTap([&bag](const InboxEvent& e) { bag->Tap(e); });
  StatusWriter status(participant, dds::ProcessRole::kRecorder, "");
  ControlReaders control(participant, &inbox, /*scenario=*/true, /*control=*/true,
                         /*status=*/false);
  status.Publish(msg::PROCESS_JOINED, "waiting for the scenario");
  std::vector<InboxEvent> pending;
  std::optional<dds::ScenarioAndRun> run =
      WaitForScenario(&inbox, Clock::now() + options.scenario_timeout, &pending);
  if (!run) {
    LogError("no valid scenario received");
    return 1;
  }
  status.set_run_id(run->run.run_id);
  for (InboxEvent& e : pending) inbox.Push(std::move(e));  // START may already be among them
  Recorder recorder(options, participant, &status, &inbox, std::move(*run));
  return recorder.Run();
}

}  // namespace mocam::services
