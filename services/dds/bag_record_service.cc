#include "services/dds/bag_record_service.h"

#include <optional>

#include "common/dds/identity.h"
#include "services/dds/bag_recording.h"
#include "services/dds/control_readers.h"
#include "services/dds/inbox.h"
#include "services/dds/participant_factory.h"
#include "services/dds/signals_and_log.h"

namespace mocam::services {

int RunRecord(const RecordOptions& options) {
  using Clock = std::chrono::steady_clock;
  InstallStopSignals();
  // A recorder's name with an instance of its own: nothing waits for `mocam/recorder/bag`
  // (the coordinator and the agents wait for `mocam/recorder`).
  auto participant =
      MakeParticipant(options.dds, dds::ParticipantName({dds::ProcessRole::kRecorder, "", "bag"}));
  std::unique_ptr<BagRecording> bag;
  try {
    bag = std::make_unique<BagRecording>(participant, options.out_dir);
  } catch (const bag::BagError& e) {
    LogError(std::string("--out: ") + e.what());
    return 2;
  }
  Inbox inbox;
  ControlReaders control(participant, &inbox, /*scenario=*/true, /*control=*/true,
                         /*status=*/false);
  Log("recording into " + options.out_dir);
  std::optional<std::uint64_t> run_id;  // of the newest scenario
  std::optional<Clock::time_point> end_at;
  std::vector<InboxEvent> events;
  while (!StopRequested() && !(end_at && Clock::now() >= *end_at)) {
    inbox.WaitAndDrain(Clock::now() + std::chrono::milliseconds(100), &events);
    for (const InboxEvent& e : events) {
      if (const auto* s = std::get_if<msg::Scenario>(&e)) {
        if (run_id != s->run_id()) Log("run " + std::to_string(s->run_id()));
        run_id = s->run_id();
      } else if (const auto* c = std::get_if<msg::RunControl>(&e)) {
        const bool last = c->command() == msg::COMMAND_DONE || c->command() == msg::COMMAND_STOP;
        if (last && (!run_id || c->run_id() == *run_id) && !end_at) {
          Log(std::string(c->command() == msg::COMMAND_DONE ? "DONE" : "STOP") + " of run " +
              std::to_string(c->run_id()) + ": " + c->reason().to_string());
          end_at = Clock::now() + options.end_grace;
        }
      }
    }
    events.clear();
  }
  bag->Close();
  Log("wrote " + std::to_string(bag->messages_written()) + " messages into " + options.out_dir +
      (StopRequested() ? " (stopped by a signal)" : ""));
  return 0;
}

}  // namespace mocam::services
