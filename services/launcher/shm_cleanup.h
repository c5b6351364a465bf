#pragma once

/// @file
/// Removal of the Fast DDS shared-memory files that the children of one run left in /dev/shm.
///
/// Fast DDS 2.9 (SHM transport) keeps, per participant, a segment `fastrtps_<16 chars>` with its
/// lock `fastrtps_<16 chars>_el`, and per shared-memory port `fastrtps_port<N>`, its named mutex
/// `sem.fastrtps_port<N>_mutex` and a lock `fastrtps_port<N>_el` (the one reader of a unicast
/// port holds it exclusively) or `fastrtps_port<N>_sl` (the readers of a multicast port hold it
/// shared); the port number N follows the RTPS port formula, so it belongs to one domain.
/// Data-sharing writers add `fast_datasharing_<guid>` files. A live owner holds its lock with
/// flock(2); a killed one leaves every file behind, unlocked.
///
/// `fastdds shm clean` (fastdds-tools 2.9.1) removes unlocked segments and `_el` ports of
/// everybody, but its pattern `^fastrtps_port\d{,5}_el|_sl` never matches a `..._sl` name
/// (the `|` binds loosely), so multicast ports and their mutexes stay, and it does not know
/// data-sharing files. This module removes, instead, only objects of one run (an object: the
/// files that share one base name), after the run's processes are gone:
///
///   1. the object is the run's: one of its files was seen open or mapped by one of the run's
///      processes (FilesUsedBy, sampled while they ran and just before they were signalled);
///      or, for a port only, one of its files is new (not in the snapshot taken before the
///      first process started, compared by name and inode, with a change time not after the
///      end of the run) and the port is in the run's domain (7400 + 250 d ... + 249), which no
///      other run uses. Segment names are random, so a segment is the run's only if seen used;
///   2. a port object is in the run's domain range;
///   3. no live process holds one of its locks (probed with flock(LOCK_EX | LOCK_NB), which
///      works across PID namespaces), and no process that this one can inspect has one of its
///      files open or mapped (/proc/PID/fd, /proc/PID/maps).
///
/// Only files of those objects are touched; the lock of an object is held while its files are
/// unlinked (as with `fastdds shm clean`, a Fast DDS process opening that very port at that
/// instant finds it taken). A segment made by a process that died before it was ever sampled
/// stays: the safe way to fail.

#include <sys/types.h>

#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace mocam::launcher {

/// Where Fast DDS 2.9 keeps its shared-memory files on Linux.
inline constexpr const char* kShmDir = "/dev/shm";

/// RTPS well-known port formula (PB = 7400, DG = 250): domain d owns ports [7400 + 250 d,
/// 7400 + 250 d + 250).
inline constexpr int kRtpsPortBase = 7400;
inline constexpr int kRtpsDomainGain = 250;

/// A Fast DDS shared-memory file name taken apart.
struct ShmFileName {
  enum class Kind {
    kSegment,      ///< fastrtps_<id>[_el]
    kPort,         ///< fastrtps_port<N>[_el|_sl], sem.fastrtps_port<N>_mutex
    kDataSharing,  ///< fast_datasharing_<guid>[...]
  };
  Kind kind = Kind::kSegment;
  /// The base name shared by the object's files ("fastrtps_port7411").
  std::string object;
  /// The file is the object's lock (`_el` or `_sl`).
  bool is_lock = false;
  /// kPort: N.
  int port = -1;
};

/// nullopt for names that are not Fast DDS shared-memory files.
std::optional<ShmFileName> ParseShmFileName(std::string_view name);

/// The Fast DDS files of a directory at one instant.
struct ShmSnapshot {
  std::string dir;
  std::map<std::string, ino_t> inode_of;  ///< file name → inode
};

/// Lists the Fast DDS files of `dir` (empty if it cannot be read).
ShmSnapshot TakeShmSnapshot(const std::string& dir = kShmDir);

struct ShmCleanupOptions {
  /// Files changed after this instant are not the run's (take it after the last child was
  /// reaped). nullopt: no time bound.
  std::optional<std::chrono::system_clock::time_point> not_after;
  /// Port objects only of this domain's port range. nullopt: any port.
  std::optional<int> domain_id;
  /// Names of the files the run's processes were seen to have open or mapped.
  std::set<std::string> used_by_run;
};

struct ShmCleanupReport {
  std::vector<std::string> removed;      ///< file names removed
  std::vector<std::string> kept_in_use;  ///< new objects kept because a live process uses them
  std::vector<std::string> errors;       ///< "name: reason" for files that could not be removed
};

/// Removes the objects of `before.dir` that the rules of this file's comment identify as left
/// by the run that started after `before` was taken and whose processes used
/// `options.used_by_run`.
ShmCleanupReport RemoveStaleShmFiles(const ShmSnapshot& before,
                                     const ShmCleanupOptions& options = {});

/// True if a live process holds the lock of a shared-memory port of `domain_id` in `dir`: a
/// participant of that domain with shared memory runs on this host.
bool ShmDomainInUse(int domain_id, const std::string& dir = kShmDir);

/// Names of the files directly in `dir` that some process this one can inspect has open or
/// mapped (every process as root; only one's own otherwise).
std::set<std::string> FilesInUseUnder(const std::string& dir);

/// Names of the files directly in `dir` that the processes `pids` have open or mapped (those
/// that exist and can be inspected).
std::set<std::string> FilesUsedBy(const std::vector<pid_t>& pids, const std::string& dir = kShmDir);

}  // namespace mocam::launcher
