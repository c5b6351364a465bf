#include "services/dds/wait_for_scenario.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "common/core/scenario_validation.h"
#include "services/dds/signals_and_log.h"

namespace mocam::services {

dds::ScenarioAndRun CheckedRunOfScenario(const msg::Scenario& message) {
  dds::ScenarioAndRun run = dds::FromMessage(message);
  core::ValidateScenario(run.scenario);
  const std::vector<std::string> errors = dds::ValidateRunSettings(run.run);
  if (!errors.empty()) throw std::invalid_argument(errors.front());
  // The message carries the run's settings apart from the scenario; checks of the scenario's
  // run block (runtime::ValidateFleetAgainst) must see the run as it is.
  run.scenario.run.mode =
      run.run.mode == dds::RunMode::kRealtime ? core::RunMode::kRealtime : core::RunMode::kLockstep;
  run.scenario.run.control_rate_hz = run.run.control_rate_hz;
  run.scenario.run.time_scale = run.run.time_scale;
  run.scenario.run.stale_timeout_ms = static_cast<int>(run.run.stale_timeout.count());
  return run;
}

std::optional<dds::ScenarioAndRun> WaitForScenario(Inbox* inbox,
                                                   std::chrono::steady_clock::time_point deadline,
                                                   std::vector<InboxEvent>* pending) {
  std::vector<InboxEvent> events;
  while (!StopRequested() && std::chrono::steady_clock::now() < deadline) {
    events.clear();
    inbox->WaitAndDrain(
        std::min(deadline, std::chrono::steady_clock::now() + std::chrono::milliseconds(100)),
        &events);
    std::optional<dds::ScenarioAndRun> found;
    for (InboxEvent& e : events) {
      if (const auto* m = std::get_if<msg::Scenario>(&e)) {
        try {
          found = CheckedRunOfScenario(*m);
        } catch (const std::exception& error) {
          LogWarn(std::string("rejected a scenario sample: ") + error.what());
        }
      } else {
        pending->push_back(std::move(e));
      }
    }
    if (found) return found;
  }
  return std::nullopt;
}

}  // namespace mocam::services
