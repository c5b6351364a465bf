#pragma once

/// @file
/// Names of the participants this process has discovered, by GUID prefix, so that a receiver
/// can tell which process published a sample (its writer GUID starts with the publishing
/// participant's prefix). Thread-safe: discovery callbacks write, reader threads look up.

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "common/dds/guid.h"

namespace mocam::dds {

class SenderRegistry {
 public:
  /// Records (or renames) the participant `prefix` as `name` and marks it alive.
  void Add(const GuidPrefix& prefix, const std::string& name);

  /// Marks the participant as gone. Its name is kept: samples it sent before it left may still
  /// be waiting in a reader and must still be attributed to it.
  void MarkGone(const GuidPrefix& prefix);

  /// The name of participant `prefix`, if it has been discovered.
  std::optional<std::string> Find(const GuidPrefix& prefix) const;

  /// Like Find, but waits up to `timeout` for the participant to be discovered. Used for the
  /// first sample of a new writer, which can overtake the discovery callback of its participant
  /// by microseconds (the callback runs after the endpoints were matched).
  std::optional<std::string> WaitFind(const GuidPrefix& prefix,
                                      std::chrono::milliseconds timeout) const;

  /// Waits until a participant called `name` is discovered and alive; false on timeout.
  bool WaitForName(const std::string& name, std::chrono::milliseconds timeout) const;

  /// Names of the participants currently alive, sorted.
  std::vector<std::string> AliveNames() const;

 private:
  struct Entry {
    std::string name;
    bool alive = true;
  };
  bool IsNameAlive(const std::string& name) const;  // requires mutex_

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::map<GuidPrefix, Entry> entries_;
};

}  // namespace mocam::dds
