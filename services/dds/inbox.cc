#include "services/dds/inbox.h"

namespace mocam::services {

void Inbox::Push(InboxEvent event) {
  if (tap_) tap_(event);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(event));
  }
  cv_.notify_one();
}

void Inbox::WaitAndDrain(std::chrono::steady_clock::time_point deadline,
                         std::vector<InboxEvent>* out) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_until(lock, deadline, [&] { return !queue_.empty(); });
  while (!queue_.empty()) {
    out->push_back(std::move(queue_.front()));
    queue_.pop_front();
  }
}

std::optional<msg::RunControl> ControlOf(const InboxEvent& event, std::uint64_t run_id) {
  const auto* c = std::get_if<msg::RunControl>(&event);
  if (c == nullptr || c->run_id() != run_id) return std::nullopt;
  return *c;
}

}  // namespace mocam::services
