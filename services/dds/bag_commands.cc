// The bag sub-commands of mocam that need DDS types: `mocam summary BAG` (the run rebuilt from
// its bag), `mocam replay BAG` (its messages published again), and the bag side of
// `mocam plot`. Compiled into the mocam binary, like commands.cc, so that the static
// registrations are kept by the linker.

#include <functional>
#include <memory>
#include <string>

#include "common/dds/participant.h"
#include "common/log/log.h"
#include "services/cli/bag_source.h"
#include "services/cli/command_registry.h"
#include "services/cli/dds_options.h"
#include "services/cli/log_option.h"
#include "services/dds/replay_service.h"
#include "services/dds/run_from_bag.h"

namespace mocam::cli {
namespace {

int RebuildFromBag(const std::string& bag, const std::string& out_dir, bool plot) {
  return services::RunFromBag({bag, out_dir, plot});
}

std::function<int()> SetupSummary(CLI::App& app) {
  auto o = std::make_shared<services::RunFromBagOptions>();
  app.add_option("BAG", o->bag, "a run's bag (DIR/bag of `mocam run --out DIR`, or its .db3)")
      ->required();
  app.add_option("--out", o->out_dir,
                 "directory for trace.csv, summary.json, scenario.yaml (and samples.csv, figures)")
      ->required();
  app.add_flag("!--no-plot", o->plot, "do not draw the figures");
  auto level = std::make_shared<std::string>();
  AddLogLevelOption(app, level.get());
  app.footer(
      "Rebuilds the run's files from its bag by the recorder's own logic, fed the bag's messages\n"
      "in receive order with their receive times (docs/OUTPUTS.md, \"Rebuilding a run from its\n"
      "bag\"). Exit status: 0 written, 1 a file could not be written, 2 the bag cannot be read\n"
      "or holds no valid scenario.");
  return [o, level] {
    log::Init("summary", "", ParsedLogLevel(*level));
    return services::RunFromBag(*o);
  };
}

std::function<int()> SetupReplay(CLI::App& app) {
  auto o = std::make_shared<services::ReplayOptions>();
  app.add_option("BAG", o->bag, "a bag directory (metadata.yaml and .db3) or a .db3 file")
      ->required();
  app.add_option("--rate", o->rate, "playback speed: receive-time gaps divided by it (default 1)")
      ->check(CLI::PositiveNumber);
  app.add_option("--topics", o->topics, "only these topics (ROS names), comma-separated")
      ->delimiter(',');
  auto loop = std::make_shared<std::string>("no");
  app.add_option("--loop", *loop, "yes: start again at the end, until a stop signal (default no)")
      ->check(CLI::IsMember({"yes", "no"}));
  auto wait = std::make_shared<double>(0.0);
  app.add_option("--wait-for-readers", *wait,
                 "seconds to wait before a topic's first message for a reader of it (a recorder "
                 "makes its state readers once it has the scenario; default 0)")
      ->check(CLI::Range(0.0, 3600.0));
  auto linger = std::make_shared<double>(1.0);
  app.add_option("--linger", *linger,
                 "seconds to keep the writers after the last message, for every reader to "
                 "acknowledge (default 1)")
      ->check(CLI::Range(0.0, 3600.0));
  services::AddDdsOptions(app, &o->dds);
  auto level = std::make_shared<std::string>();
  AddLogLevelOption(app, level.get());
  app.footer(
      "Publishes the bag's messages again with their original timing, each topic under its\n"
      "recorded ROS type (the stored CDR verbatim) with mocam's QoS for mocam's topics and the\n"
      "recorded offered QoS for the others; robot states from a participant named as the\n"
      "robot's agent (docs/DDS.md, \"mocam replay\"). Exit status: 0 played, 2 a bad bag, an\n"
      "unknown topic or a bad DDS option.");
  return [o, loop, wait, linger, level] {
    log::Init("replay", "", ParsedLogLevel(*level));
    o->loop = *loop == "yes";
    o->wait_for_readers = std::chrono::milliseconds(static_cast<long>(*wait * 1000.0));
    o->linger = std::chrono::milliseconds(static_cast<long>(*linger * 1000.0));
    try {
      return services::RunReplay(*o);
    } catch (const dds::DdsConfigError& e) {
      log::Error(e.what());
      return int{kExitBadInput};
    }
  };
}

const bool kBagHookSet = [] {
  RunFromBag() = RebuildFromBag;
  return true;
}();

const RegisterCommand kSummary{
    {"summary", "Rebuild a run's trace, summary and figures from its bag", 45, SetupSummary}};
const RegisterCommand kReplay{
    {"replay", "Publish a bag's messages again with their original timing (DDS)", 46, SetupReplay}};

}  // namespace
}  // namespace mocam::cli
