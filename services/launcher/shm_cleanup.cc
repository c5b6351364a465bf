#include "services/launcher/shm_cleanup.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>

namespace mocam::launcher {
namespace {

constexpr std::string_view kSemPrefix = "sem.";
constexpr std::string_view kMutexSuffix = "_mutex";
constexpr std::string_view kPortPrefix = "fastrtps_port";
constexpr std::string_view kSegmentPrefix = "fastrtps_";
constexpr std::string_view kDataSharingPrefix = "fast_datasharing_";

bool StartsWith(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && s.substr(0, prefix.size()) == prefix;
}
bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

/// Names of the entries of `dir` (no "." and ".."); empty if it cannot be read.
std::vector<std::string> ListDir(const std::string& dir) {
  std::vector<std::string> names;
  std::unique_ptr<DIR, int (*)(DIR*)> d(::opendir(dir.c_str()), ::closedir);
  if (!d) return names;
  while (const dirent* e = ::readdir(d.get())) {
    const std::string_view n = e->d_name;
    if (n == "." || n == "..") continue;
    names.emplace_back(n);
  }
  return names;
}

bool IsAllDigits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

std::string RealDir(const std::string& dir) {
  std::unique_ptr<char, void (*)(void*)> real(::realpath(dir.c_str(), nullptr), std::free);
  return real ? std::string(real.get()) : dir;
}

bool PortInDomain(int port, int domain_id) {
  const int first = kRtpsPortBase + kRtpsDomainGain * domain_id;
  return port >= first && port < first + kRtpsDomainGain;
}

/// An open lock file: -1 if it is missing or held by someone else; otherwise an fd that holds
/// the lock exclusively until closed.
struct LockProbe {
  enum class Result { kMissing, kHeld, kFree };
  Result result = Result::kMissing;
  int fd = -1;
  LockProbe() = default;
  LockProbe(const LockProbe&) = delete;
  LockProbe& operator=(const LockProbe&) = delete;
  LockProbe(LockProbe&& o) noexcept : result(o.result), fd(o.fd) { o.fd = -1; }
  ~LockProbe() {
    if (fd >= 0) ::close(fd);  // releases the flock
  }
};

LockProbe ProbeLock(const std::string& path) {
  LockProbe probe;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) return probe;
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
    probe.result = LockProbe::Result::kFree;
    probe.fd = fd;
    return probe;
  }
  // EWOULDBLOCK: a live process holds it. Anything else: treat as held, never remove blindly.
  ::close(fd);
  probe.result = LockProbe::Result::kHeld;
  return probe;
}

std::chrono::system_clock::time_point ChangeTime(const struct stat& st) {
  return std::chrono::system_clock::time_point(
      std::chrono::duration_cast<std::chrono::system_clock::duration>(
          std::chrono::seconds(st.st_ctim.tv_sec) + std::chrono::nanoseconds(st.st_ctim.tv_nsec)));
}

}  // namespace

std::optional<ShmFileName> ParseShmFileName(std::string_view name) {
  std::string_view base = name;
  bool sem = false;
  if (StartsWith(base, kSemPrefix)) {
    base.remove_prefix(kSemPrefix.size());
    if (!EndsWith(base, kMutexSuffix)) return std::nullopt;
    base.remove_suffix(kMutexSuffix.size());
    sem = true;
  }
  ShmFileName parsed;
  if (!sem && (EndsWith(base, "_el") || EndsWith(base, "_sl"))) {
    base.remove_suffix(3);
    parsed.is_lock = true;
  }
  if (StartsWith(base, kPortPrefix) && IsAllDigits(base.substr(kPortPrefix.size()))) {
    const std::string_view digits = base.substr(kPortPrefix.size());
    if (digits.size() > 5) return std::nullopt;
    parsed.kind = ShmFileName::Kind::kPort;
    parsed.port = std::atoi(std::string(digits).c_str());
  } else if (StartsWith(base, kDataSharingPrefix) && base.size() > kDataSharingPrefix.size()) {
    parsed.kind = ShmFileName::Kind::kDataSharing;
  } else if (StartsWith(base, kSegmentPrefix) && base.size() > kSegmentPrefix.size()) {
    parsed.kind = ShmFileName::Kind::kSegment;
  } else {
    return std::nullopt;
  }
  parsed.object = std::string(base);
  return parsed;
}

ShmSnapshot TakeShmSnapshot(const std::string& dir) {
  ShmSnapshot snapshot;
  snapshot.dir = dir;
  for (const std::string& name : ListDir(dir)) {
    if (!ParseShmFileName(name)) continue;
    struct stat st {};
    if (::lstat((dir + "/" + name).c_str(), &st) == 0) snapshot.inode_of[name] = st.st_ino;
  }
  return snapshot;
}

namespace {

/// Adds to `used` the names of files directly in `dir` that process `pid` has open or mapped.
void AddFilesUsedBy(const std::string& pid, const std::string& prefix,
                    std::set<std::string>* used) {
  auto note = [&](std::string_view path) {
    if (!StartsWith(path, prefix)) return;
    const std::string_view rest = path.substr(prefix.size());
    if (rest.empty() || rest.find('/') != std::string_view::npos) return;
    used->emplace(rest);
  };
  const std::string proc = "/proc/" + pid;
  for (const std::string& fd : ListDir(proc + "/fd")) {
    char target[4096];
    const ssize_t n = ::readlink((proc + "/fd/" + fd).c_str(), target, sizeof target - 1);
    if (n > 0) note(std::string_view(target, static_cast<std::size_t>(n)));
  }
  std::ifstream maps(proc + "/maps");
  std::string line;
  while (std::getline(maps, line)) {
    // "address perms offset dev inode   /path": the path is all after the first '/'.
    const std::size_t slash = line.find('/');
    if (slash != std::string::npos) note(std::string_view(line).substr(slash));
  }
}

}  // namespace

std::set<std::string> FilesInUseUnder(const std::string& dir) {
  const std::string prefix = RealDir(dir) + "/";
  std::set<std::string> used;
  for (const std::string& pid : ListDir("/proc")) {
    if (IsAllDigits(pid)) AddFilesUsedBy(pid, prefix, &used);
  }
  return used;
}

std::set<std::string> FilesUsedBy(const std::vector<pid_t>& pids, const std::string& dir) {
  const std::string prefix = RealDir(dir) + "/";
  std::set<std::string> used;
  for (const pid_t pid : pids) AddFilesUsedBy(std::to_string(pid), prefix, &used);
  return used;
}

ShmCleanupReport RemoveStaleShmFiles(const ShmSnapshot& before, const ShmCleanupOptions& options) {
  ShmCleanupReport report;
  const std::string& dir = before.dir;

  struct Object {
    std::vector<std::string> files;
    std::vector<std::string> locks;
    bool is_runs = false;  // rule 1
  };
  std::map<std::string, Object> objects;
  for (const std::string& name : ListDir(dir)) {
    const std::optional<ShmFileName> parsed = ParseShmFileName(name);
    if (!parsed) continue;
    if (parsed->kind == ShmFileName::Kind::kPort && options.domain_id &&
        !PortInDomain(parsed->port, *options.domain_id)) {
      continue;
    }
    struct stat st {};
    if (::lstat((dir + "/" + name).c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    Object& object = objects[parsed->object];
    (parsed->is_lock ? object.locks : object.files).push_back(name);
    const auto it = before.inode_of.find(name);
    const bool is_new = it == before.inode_of.end() || it->second != st.st_ino;
    const bool in_time = !options.not_after || ChangeTime(st) <= *options.not_after;
    const bool is_port = parsed->kind == ShmFileName::Kind::kPort;
    if (options.used_by_run.count(name) > 0 || (is_port && is_new && in_time)) {
      object.is_runs = true;
    }
  }

  const bool any_candidate =
      std::any_of(objects.begin(), objects.end(), [](const auto& o) { return o.second.is_runs; });
  if (!any_candidate) return report;
  // Scanned before the lock probes below open lock files themselves.
  const std::set<std::string> in_use = FilesInUseUnder(dir);

  for (const auto& [base, object] : objects) {
    if (!object.is_runs) continue;
    bool busy = false;
    for (const auto* names : {&object.files, &object.locks}) {
      for (const std::string& n : *names) busy = busy || in_use.count(n) > 0;
    }
    std::vector<LockProbe> held_by_us;
    for (const std::string& lock : object.locks) {
      if (busy) break;
      LockProbe probe = ProbeLock(dir + "/" + lock);
      if (probe.result == LockProbe::Result::kHeld) busy = true;
      if (probe.result == LockProbe::Result::kFree) held_by_us.push_back(std::move(probe));
    }
    if (busy) {
      report.kept_in_use.push_back(base);
      continue;
    }
    // Data first, the locks last (still held through `held_by_us` while they are unlinked).
    for (const auto* names : {&object.files, &object.locks}) {
      for (const std::string& n : *names) {
        if (::unlink((dir + "/" + n).c_str()) == 0) {
          report.removed.push_back(n);
        } else if (errno != ENOENT) {
          report.errors.push_back(n + ": " + std::strerror(errno));
        }
      }
    }
  }
  return report;
}

bool ShmDomainInUse(int domain_id, const std::string& dir) {
  for (const std::string& name : ListDir(dir)) {
    const std::optional<ShmFileName> parsed = ParseShmFileName(name);
    if (!parsed || !parsed->is_lock || parsed->kind != ShmFileName::Kind::kPort) continue;
    if (!PortInDomain(parsed->port, domain_id)) continue;
    if (ProbeLock(dir + "/" + name).result == LockProbe::Result::kHeld) return true;
  }
  return false;
}

}  // namespace mocam::launcher
