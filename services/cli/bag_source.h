#pragma once

/// @file
/// What `mocam plot` needs to take a bag: reading a bag decodes DDS messages, which only the
/// DDS part of the binary can (services/dds/bag_commands.cc sets the hook at start-up); a
/// build without DDS leaves it empty and `mocam plot BAG` says so.

#include <functional>
#include <string>

namespace mocam::cli {

/// Rebuilds a run directory `out_dir` from the bag at `bag` (figures drawn if `plot`);
/// returns the exit status (services::RunFromBag).
using RunFromBagHook =
    std::function<int(const std::string& bag, const std::string& out_dir, bool plot)>;
RunFromBagHook& RunFromBag();

/// True if `path` looks like a rosbag2 bag: a directory holding metadata.yaml or a .db3 file,
/// or a .db3 file.
bool LooksLikeBag(const std::string& path);

}  // namespace mocam::cli
