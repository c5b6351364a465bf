#include "services/launcher/launch.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <set>
#include <stdexcept>

namespace mocam::launcher {
namespace {

using std::chrono::duration;

/// How often the shared-memory files of the running children are sampled (shm_cleanup.h).
constexpr std::chrono::milliseconds kShmSampleInterval{250};

std::string Seconds(Clock::duration d) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", duration<double>(d).count());
  return text;
}

std::string Seconds(std::chrono::milliseconds d) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", duration<double>(d).count());
  return text;
}

std::string Join(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) {
    if (!text.empty()) text += ", ";
    text += item;
  }
  return text;
}

std::vector<std::string> RunningNames(const ProcessSupervisor& supervisor) {
  std::vector<std::string> names;
  for (const ChildStatus& s : supervisor.Statuses()) {
    if (s.running) names.push_back(s.name);
  }
  return names;
}

bool EndedCleanly(const ChildStatus& s) { return !s.running && s.exited && s.exit_code == 0; }

/// Runs the children; returns with all of them reaped. `sample` is called every
/// kShmSampleInterval while the loop waits for the run.
void Supervise(const LaunchSettings& settings, LaunchConsole& console, ProcessSupervisor& sup,
               const std::function<void()>& sample, LaunchResult& result) {
  for (const ChildSpec& spec : settings.children) {
    try {
      sup.Spawn(spec);
    } catch (const SpawnError& e) {
      console.Message(std::string("cannot start the run: ") + e.what());
      result.start_failed = true;
      if (sup.AnyRunning()) sup.TerminateAll();
      return;
    }
  }

  auto run_until = [&](const std::function<bool()>& done, Clock::time_point deadline) {
    for (;;) {
      if (sup.RunUntil(done, std::min(deadline, Clock::now() + kShmSampleInterval))) return true;
      if (Clock::now() >= deadline) return false;
      sample();
    }
  };

  const std::string& main = settings.main_child;
  const Clock::time_point deadline = Clock::now() + settings.timeout;
  const bool main_ended = run_until(
      [&] { return !sup.IsRunning(main) || sup.received_signal().has_value(); }, deadline);

  auto on_signal = [&] {
    console.Message("received " + SignalName(*sup.received_signal()) +
                    ": stopping every process (SIGTERM, SIGKILL after " + Seconds(settings.grace) +
                    "; a second signal kills at once)");
    sup.WaitAll();
  };

  if (sup.received_signal()) {
    on_signal();
    return;
  }
  if (!main_ended) {
    result.timed_out = true;
    console.Message("timeout: the run is still going after " + Seconds(settings.timeout) +
                    " (--timeout); stopping " + Join(RunningNames(sup)));
    sup.TerminateAll();
    return;
  }
  // The main child has ended: the others normally follow within moments.
  const auto others_running = [&] {
    for (const ChildSpec& spec : settings.children) {
      const bool stopped_at_end =
          std::find(settings.stopped_at_end.begin(), settings.stopped_at_end.end(), spec.name) !=
          settings.stopped_at_end.end();
      if (!stopped_at_end && sup.IsRunning(spec.name)) return true;
    }
    return false;
  };
  const bool all_ended =
      run_until([&] { return !others_running() || sup.received_signal().has_value(); },
                Clock::now() + settings.grace);
  if (sup.received_signal()) {
    on_signal();
  } else if (!all_ended) {
    console.Message(Join(RunningNames(sup)) + " still running " + Seconds(settings.grace) +
                    " after the " + main + " ended; stopping them");
    sup.TerminateAll();
  } else if (sup.AnyRunning()) {
    sup.TerminateAll();  // the stand-ins only: their expected end
  }
}

void Report(const LaunchResult& result, LaunchConsole& console) {
  std::size_t width = 0;
  for (const ChildStatus& s : result.children) width = std::max(width, s.name.size());
  for (const ChildStatus& s : result.children) {
    std::string line = s.name;
    line.append(width - s.name.size() + 2, ' ');
    std::string status = DescribeStatus(s);
    line += status;
    if (status.size() < 16) line.append(16 - status.size(), ' ');
    line += "  " + Seconds(s.runtime);
    console.Message(line, Stream::kStdout);
  }
  if (!result.shm.removed.empty()) {
    console.Message(
        "removed " + std::to_string(result.shm.removed.size()) +
            " shared-memory files the processes left behind: " + Join(result.shm.removed),
        Stream::kStdout);
  }
  if (!result.shm.kept_in_use.empty()) {
    console.Message("kept shared-memory objects still used by other processes: " +
                    Join(result.shm.kept_in_use));
  }
  for (const std::string& e : result.shm.errors) {
    console.Message("could not remove a shared-memory file: " + e);
  }
  console.Message("exit status " + std::to_string(result.exit_code) + " (" + result.reason + ")",
                  Stream::kStdout);
}

}  // namespace

LaunchResult Launch(const LaunchSettings& settings, LaunchConsole& console) {
  const bool has_main =
      std::any_of(settings.children.begin(), settings.children.end(),
                  [&](const ChildSpec& c) { return c.name == settings.main_child; });
  if (!has_main) {
    throw std::invalid_argument("Launch: no child named '" + settings.main_child + "'");
  }

  LaunchResult result;
  std::set<std::string> used_by_run;
  std::optional<ShmSnapshot> snapshot;
  if (settings.shm_dir) snapshot = TakeShmSnapshot(*settings.shm_dir);

  {
    ProcessSupervisor::Options options;
    options.grace = settings.grace;
    options.handle_signals = settings.handle_signals;
    options.sink = [&console](const OutputLine& line) { console.OnLine(line); };
    // Reported as it happens (the final report has it too): a role that dies during the run
    // usually explains what the coordinator says next.
    bool stopping = false;
    ProcessSupervisor* sup_ptr = nullptr;
    options.on_exit = [&](const ChildStatus& s) {
      if (stopping || sup_ptr == nullptr || s.name == settings.main_child || EndedCleanly(s)) {
        return;
      }
      if (sup_ptr->received_signal()) return;
      const std::vector<ChildStatus> all = sup_ptr->Statuses();
      const bool main_running = std::any_of(all.begin(), all.end(), [&](const ChildStatus& c) {
        return c.name == settings.main_child && c.running;
      });
      if (!main_running) return;
      console.Message(s.name + " ended while the " + settings.main_child +
                      " was running: " + DescribeStatus(s));
    };
    // What the children have open or mapped in the shared-memory directory, learnt while
    // they run and just before they are signalled (a killed child cannot be asked any more).
    auto sample_pids = [&](const std::vector<pid_t>& pids) {
      if (!settings.shm_dir) return;
      std::set<std::string> files = FilesUsedBy(pids, *settings.shm_dir);
      used_by_run.insert(files.begin(), files.end());
    };
    options.before_signal = [&](const std::vector<pid_t>& pids, int) { sample_pids(pids); };
    ProcessSupervisor sup(options);
    sup_ptr = &sup;
    auto sample_running = [&] {
      std::vector<pid_t> pids;
      for (const ChildStatus& s : sup.Statuses()) {
        if (s.running) pids.push_back(s.pid);
      }
      sample_pids(pids);
    };
    Supervise(settings, console, sup, sample_running, result);
    stopping = true;
    result.signal = sup.received_signal();
    result.children = sup.Statuses();
  }
  console.Finish();
  const auto all_reaped = std::chrono::system_clock::now();

  if (snapshot) {
    ShmCleanupOptions options;
    options.not_after = all_reaped;
    options.domain_id = settings.domain_id;
    options.used_by_run = std::move(used_by_run);
    result.shm = RemoveStaleShmFiles(*snapshot, options);
  }

  const auto main_it =
      std::find_if(result.children.begin(), result.children.end(),
                   [&](const ChildStatus& s) { return s.name == settings.main_child; });
  const auto outputs_it =
      std::find_if(result.children.begin(), result.children.end(),
                   [&](const ChildStatus& s) { return s.name == settings.outputs_child; });
  if (result.signal) {
    result.exit_code = 128 + *result.signal;
    result.reason = "interrupted by " + SignalName(*result.signal);
  } else if (result.start_failed) {
    result.exit_code = kLaunchFailed;
    result.reason = "a process could not be started";
  } else if (result.timed_out) {
    result.exit_code = kLaunchFailed;
    result.reason = "timeout";
  } else if (main_it != result.children.end() && !main_it->exited) {
    result.exit_code = 128 + main_it->term_signal;
    result.reason =
        "the " + settings.main_child + " was killed by " + SignalName(main_it->term_signal);
  } else if (main_it != result.children.end()) {
    result.exit_code = main_it->exit_code;
    result.reason = "the " + settings.main_child + "'s exit status";
    if (result.exit_code == 0 && !settings.outputs_child.empty() &&
        outputs_it != result.children.end() && !EndedCleanly(*outputs_it)) {
      result.exit_code = kLaunchFailed;
      result.reason = "the " + settings.outputs_child + " did not end cleanly (" +
                      DescribeStatus(*outputs_it) + "); its outputs may be incomplete";
    }
  }
  Report(result, console);
  return result;
}

}  // namespace mocam::launcher
