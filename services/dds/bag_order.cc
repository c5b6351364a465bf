#include "services/dds/bag_order.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "common/core/index.h"
#include "common/dds/cdr_codec.h"
#include "common/dds/topics.h"

namespace mocam::services {

std::vector<bag::Message> MessagesInDeliveryOrder(const bag::BagReader& reader,
                                                  const std::vector<int>& topics) {
  const bag::BagInfo& info = reader.info();
  std::vector<std::vector<bag::Message>> per_topic(info.topics.size());
  reader.ForEach(topics, [&](const bag::Message& m) {
    per_topic[core::Idx(m.topic)].push_back(m);
    return true;
  });
  for (std::size_t t = 0; t < per_topic.size(); ++t) {
    const std::string& name = info.topics[t].topic.name;
    if (!dds::RobotIdOfStateTopic("rt" + name)) continue;
    // The writer's order: incarnation as first seen, then sequence_number; an undecodable
    // message keeps its place after the one before it.
    std::map<std::uint64_t, std::size_t> incarnation_rank;
    std::vector<std::pair<std::pair<std::size_t, std::uint64_t>, std::size_t>> keys;
    std::pair<std::size_t, std::uint64_t> last{0, 0};
    for (std::size_t i = 0; i < per_topic[t].size(); ++i) {
      const bag::Message& m = per_topic[t][i];
      msg::RobotState s;
      if (dds::FromCdr(m.data.data(), m.data.size(), &s)) {
        const auto rank = incarnation_rank.emplace(s.incarnation(), incarnation_rank.size());
        last = {rank.first->second, s.sequence_number()};
      }
      keys.push_back({last, i});
    }
    std::stable_sort(keys.begin(), keys.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<bag::Message> sorted;
    sorted.reserve(keys.size());
    for (const auto& k : keys) sorted.push_back(std::move(per_topic[t][k.second]));
    per_topic[t] = std::move(sorted);
  }
  // Merge: the head of smallest receive time next (ties: the lower topic index).
  std::vector<std::size_t> next(per_topic.size(), 0);
  std::size_t total = 0;
  for (const auto& v : per_topic) total += v.size();
  std::vector<bag::Message> out;
  out.reserve(total);
  while (out.size() < total) {
    std::optional<std::size_t> best;
    for (std::size_t t = 0; t < per_topic.size(); ++t) {
      if (next[t] == per_topic[t].size()) continue;
      if (!best || per_topic[t][next[t]].receive_ns < per_topic[*best][next[*best]].receive_ns) {
        best = t;
      }
    }
    out.push_back(std::move(per_topic[*best][next[*best]++]));
  }
  return out;
}

}  // namespace mocam::services
