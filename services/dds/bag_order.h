#pragma once

/// @file
/// A bag's messages in the order a live reader was handed them. A bag orders its messages by
/// receive time, but a reliable reader delivers a writer's samples in the writer's order: a
/// sample lost and repaired arrives after the ones behind it and is delivered before them, so
/// its receive time is later than theirs. Sorting by receive time would hand a robot's states
/// out of order (the admission filter rejects those). So each robot state topic
/// (/mocam/robot/<id>/state) is put in its writer's order (incarnations as first seen, then
/// sequence_number), and the topics are merged by receive time, a message waiting for the
/// earlier ones of its own topic; every other topic keeps the bag's order.

#include <vector>

#include "common/bag/bag.h"

namespace mocam::services {

/// The messages of `topics` (indices; empty: all) in delivery order. Reads the whole selection
/// into memory. Throws bag::BagError.
std::vector<bag::Message> MessagesInDeliveryOrder(const bag::BagReader& reader,
                                                  const std::vector<int>& topics);

}  // namespace mocam::services
