#include "common/dds/sender_registry.h"

#include <algorithm>

namespace mocam::dds {

void SenderRegistry::Add(const GuidPrefix& prefix, const std::string& name) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Entry& e = entries_[prefix];
    e.name = name;
    e.alive = true;
  }
  changed_.notify_all();
}

void SenderRegistry::MarkGone(const GuidPrefix& prefix) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = entries_.find(prefix);
    if (it != entries_.end()) it->second.alive = false;
  }
  changed_.notify_all();
}

std::optional<std::string> SenderRegistry::Find(const GuidPrefix& prefix) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = entries_.find(prefix);
  if (it == entries_.end()) return std::nullopt;
  return it->second.name;
}

std::optional<std::string> SenderRegistry::WaitFind(const GuidPrefix& prefix,
                                                    std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  auto it = entries_.end();
  changed_.wait_for(lock, timeout, [&] {
    it = entries_.find(prefix);
    return it != entries_.end();
  });
  if (it == entries_.end()) return std::nullopt;
  return it->second.name;
}

bool SenderRegistry::IsNameAlive(const std::string& name) const {
  return std::any_of(entries_.begin(), entries_.end(),
                     [&](const auto& kv) { return kv.second.alive && kv.second.name == name; });
}

bool SenderRegistry::WaitForName(const std::string& name, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return IsNameAlive(name); });
}

std::vector<std::string> SenderRegistry::AliveNames() const {
  std::vector<std::string> names;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [prefix, e] : entries_) {
      if (e.alive) names.push_back(e.name);
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace mocam::dds
