#pragma once

/// @file
/// Internal: lets an endpoint's destructor wait for its listener callbacks to finish.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <mutex>

namespace mocam::dds::internal {

/// Callbacks enter through the gate (concurrently, without serialising each other); Close()
/// refuses new entries and waits until the running ones have left. ~Writer and ~Reader close
/// the gate before deleting their Fast DDS entity, so a user callback never runs on a
/// half-destroyed endpoint. A callback must not destroy its own endpoint.
class CallbackGate {
 public:
  /// Runs `f` unless the gate is closed.
  template <typename F>
  void Run(F&& f) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (closed_) return;
      ++active_;
    }
    struct Leave {
      CallbackGate* gate;
      ~Leave() {
        std::lock_guard<std::mutex> lock(gate->mutex_);
        if (--gate->active_ == 0) gate->idle_.notify_all();
      }
    } leave{this};
    f();
  }

  /// True once Close() has begun: a callback looping over many samples should stop early.
  bool closing() const { return closing_.load(); }

  void Close() {
    closing_.store(true);
    std::unique_lock<std::mutex> lock(mutex_);
    closed_ = true;
    idle_.wait(lock, [&] { return active_ == 0; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable idle_;
  std::size_t active_ = 0;
  bool closed_ = false;
  std::atomic<bool> closing_{false};
};

}  // namespace mocam::dds::internal
