// `mocam bag info BAG`: what `ros2 bag info BAG` prints, for a rosbag2 SQLite bag (a directory
// or a .db3 file; common/bag/bag.h).

#include <iostream>
#include <memory>
#include <string>

#include "common/bag/bag.h"
#include "common/log/log.h"
#include "services/cli/command_registry.h"

namespace mocam::cli {
namespace {

std::function<int()> SetupBag(CLI::App& app) {
  app.require_subcommand(1);
  CLI::App* info = app.add_subcommand(
      "info", "Print what `ros2 bag info` prints: files, size, duration, start, end, topics");
  auto path = std::make_shared<std::string>();
  info->add_option("bag", *path, "Bag directory (metadata.yaml and .db3 files) or one .db3 file")
      ->required();
  info->footer(
      "Exit status: 0 with the bag's summary on stdout, 2 if it is not a bag mocam reads (the\n"
      "file and what is wrong on stderr). Without a current metadata.yaml (a killed recorder),\n"
      "the counts come from the database.");
  app.footer("Reads rosbag2 bags in SQLite storage, metadata versions 4 to 9 (docs/OUTPUTS.md).");
  return [info, path]() {
    if (!info->parsed()) return static_cast<int>(kExitBadInput);
    try {
      const bag::BagReader reader(*path);
      std::cout << bag::FormatInfo(reader.info(), *path) << "\n";
    } catch (const bag::BagError& e) {
      log::Error(e.what());
      return static_cast<int>(kExitBadInput);
    }
    return static_cast<int>(kExitOk);
  };
}

const RegisterCommand kRegisterBag{
    {"bag", "Inspect a rosbag2 bag (`mocam bag info BAG`, as `ros2 bag info`)", 32, SetupBag}};

}  // namespace
}  // namespace mocam::cli
