// Tests of services/launcher: the process supervisor with /bin/sh children (output, exit
// statuses, signals, grace and SIGKILL, reaping, exec failures, the parent-death signal), the
// run orchestration (Launch), the console, the run plan and the /dev/shm clean-up (on a
// temporary directory). No DDS. Every wait is on a condition (a line, an exit), bounded.

#include "services/launcher/process_supervisor.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "services/launcher/launch.h"
#include "services/launcher/launch_console.h"
#include "services/launcher/run_plan.h"
#include "services/launcher/shm_cleanup.h"

namespace mocam::launcher {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

/// Upper bound of every wait for a condition in these tests.
constexpr auto kWaitLimit = 5s;

ChildSpec Sh(const std::string& name, const std::string& script) {
  ChildSpec spec;
  spec.name = name;
  spec.argv = {"/bin/sh", "-c", script};
  return spec;
}

/// No child of this process is left, not even a zombie.
void ExpectNoChildren() {
  errno = 0;
  EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

/// /proc/PID exists and is a child of this process (a reaped pid is gone, or reused by a
/// stranger).
bool IsOurProcess(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) return false;
  std::string content((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const std::size_t paren = content.rfind(')');
  std::istringstream rest(content.substr(paren + 2));
  char state = 0;
  pid_t ppid = 0;
  rest >> state >> ppid;
  return ppid == ::getpid();
}

/// A temporary file whose content the test reads back.
class TempFile {
 public:
  TempFile() {
    char path[] = "/tmp/mocam-launcher-test-XXXXXX";
    fd_ = ::mkstemp(path);
    path_ = path;
  }
  ~TempFile() {
    ::close(fd_);
    ::unlink(path_.c_str());
  }
  int fd() const { return fd_; }
  std::string Read() const {
    std::ifstream in(path_, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

 private:
  int fd_ = -1;
  std::string path_;
};

class TempDir {
 public:
  TempDir() {
    char path[] = "/tmp/mocam-shm-test-XXXXXX";
    path_ = ::mkdtemp(path);
  }
  ~TempDir() { fs::remove_all(path_); }
  const std::string& path() const { return path_; }
  std::string File(const std::string& name) const { return path_ + "/" + name; }
  void Touch(const std::string& name) const { std::ofstream(File(name)) << "x"; }
  bool Has(const std::string& name) const { return fs::exists(File(name)); }

 private:
  std::string path_;
};

/// Makes this process the reaper of its orphaned descendants for one test, so that a test can
/// waitpid() for a grandchild whose parent died.
class ScopedSubreaper {
 public:
  ScopedSubreaper() { ::prctl(PR_SET_CHILD_SUBREAPER, 1); }
  ~ScopedSubreaper() { ::prctl(PR_SET_CHILD_SUBREAPER, 0); }
};

struct Line {
  std::string child;
  Stream stream;
  std::string text;
};

class ProcessSupervisorTest : public ::testing::Test {
 protected:
  void TearDown() override { ExpectNoChildren(); }

  ProcessSupervisor::Options Options(std::chrono::milliseconds grace = 5000ms,
                                     bool handle_signals = false) {
    ProcessSupervisor::Options options;
    options.grace = grace;
    options.handle_signals = handle_signals;
    options.sink = [this](const OutputLine& l) {
      lines_.push_back({l.child, l.stream, std::string(l.text)});
    };
    return options;
  }

  bool Saw(const std::string& child, const std::string& text) const {
    for (const Line& l : lines_) {
      if (l.child == child && l.text == text) return true;
    }
    return false;
  }

  std::vector<std::string> TextsOf(const std::string& child, Stream stream) const {
    std::vector<std::string> texts;
    for (const Line& l : lines_) {
      if (l.child == child && l.stream == stream) texts.push_back(l.text);
    }
    return texts;
  }

  /// Runs the loop until `child` has printed `text`.
  void RunUntilLine(ProcessSupervisor& sup, const std::string& child, const std::string& text) {
    ASSERT_TRUE(sup.RunUntil([&] { return Saw(child, text); }, Clock::now() + kWaitLimit))
        << child << " never printed '" << text << "'";
  }

  std::vector<Line> lines_;
};

TEST_F(ProcessSupervisorTest, TwoChattyChildrenKeepTheirLinesWholeAndInOrder) {
  constexpr int kLines = 3000;
  const std::string pad(90, 'x');
  TempFile out;
  ProcessSupervisor::Options options = Options();
  options.sink = [&out](const OutputLine& l) { WritePrefixedLine(out.fd(), l.child, l.text); };
  {
    ProcessSupervisor sup(options);
    for (const std::string name : {"a", "b"}) {
      sup.Spawn(Sh(name, "i=0; while [ $i -lt " + std::to_string(kLines) + " ]; do echo \"" + name +
                             "-$i-" + pad + "\"; i=$((i+1)); done"));
    }
    ASSERT_TRUE(sup.WaitAll(kWaitLimit));
  }
  // Every line must read exactly "[c] c-<i>-<pad>" with c = a or b and i counting up per child.
  int next[2] = {0, 0};
  std::istringstream text(out.Read());
  std::string line;
  while (std::getline(text, line)) {
    ASSERT_GE(line.size(), 6U) << "broken line: " << line;
    const char c = line[1];
    ASSERT_TRUE(c == 'a' || c == 'b') << "broken line: " << line;
    const int k = c == 'a' ? 0 : 1;
    const std::string expected =
        std::string("[") + c + "] " + c + "-" + std::to_string(next[k]) + "-" + pad;
    ASSERT_EQ(line, expected) << "broken or out of order";
    ++next[k];
  }
  EXPECT_EQ(next[0], kLines);
  EXPECT_EQ(next[1], kLines);
}

TEST_F(ProcessSupervisorTest, SeparatesStdoutAndStderr) {
  ProcessSupervisor sup(Options());
  sup.Spawn(Sh("c", "echo to-out; echo to-err >&2"));
  ASSERT_TRUE(sup.WaitAll(kWaitLimit));
  EXPECT_EQ(TextsOf("c", Stream::kStdout), std::vector<std::string>{"to-out"});
  EXPECT_EQ(TextsOf("c", Stream::kStderr), std::vector<std::string>{"to-err"});
}

TEST_F(ProcessSupervisorTest, FlushesAPartialLastLineAtExit) {
  ProcessSupervisor sup(Options());
  sup.Spawn(Sh("c", "printf 'first\\r\\nno newline at the end'"));
  ASSERT_TRUE(sup.WaitAll(kWaitLimit));
  EXPECT_EQ(TextsOf("c", Stream::kStdout),
            (std::vector<std::string>{"first", "no newline at the end"}));
}

TEST_F(ProcessSupervisorTest, DeliversOverlongLinesInPieces) {
  ProcessSupervisor::Options options = Options();
  options.max_line_bytes = 10;
  ProcessSupervisor sup(options);
  sup.Spawn(Sh("c", "echo 0123456789abcdefghijKLM"));
  ASSERT_TRUE(sup.WaitAll(kWaitLimit));
  EXPECT_EQ(TextsOf("c", Stream::kStdout),
            (std::vector<std::string>{"0123456789", "abcdefghij", "KLM"}));
}

TEST_F(ProcessSupervisorTest, ReportsExitStatusesAndSignalsByName) {
  ProcessSupervisor sup(Options());
  sup.Spawn(Sh("ok", "exit 0"));
  sup.Spawn(Sh("three", "exit 3"));
  sup.Spawn(Sh("segv", "kill -SEGV $$"));
  ASSERT_TRUE(sup.WaitAll(kWaitLimit));

  const ChildStatus ok = sup.Status("ok");
  EXPECT_FALSE(ok.running);
  EXPECT_TRUE(ok.exited);
  EXPECT_EQ(ok.exit_code, 0);
  EXPECT_EQ(DescribeStatus(ok), "exit 0");
  EXPECT_EQ(sup.Status("three").exit_code, 3);
  EXPECT_EQ(DescribeStatus(sup.Status("three")), "exit 3");
  const ChildStatus segv = sup.Status("segv");
  EXPECT_FALSE(segv.exited);
  EXPECT_EQ(segv.term_signal, SIGSEGV);
  EXPECT_EQ(DescribeStatus(segv), "killed by SIGSEGV");
  EXPECT_GT(segv.runtime.count(), 0);
  EXPECT_EQ(SignalName(SIGTERM), "SIGTERM");
}

TEST_F(ProcessSupervisorTest, LeavesNoZombie) {
  std::vector<pid_t> pids;
  {
    ProcessSupervisor sup(Options());
    for (int k = 0; k < 4; ++k) pids.push_back(sup.Spawn(Sh("c" + std::to_string(k), "exit 0")));
    ASSERT_TRUE(sup.WaitAll(kWaitLimit));
    for (pid_t pid : pids) EXPECT_FALSE(IsOurProcess(pid)) << "pid " << pid << " not reaped";
  }
  ExpectNoChildren();
}

TEST_F(ProcessSupervisorTest, DestructorKillsAndReapsWhatStillRuns) {
  pid_t pid = -1;
  {
    ProcessSupervisor sup(Options());
    pid = sup.Spawn(Sh("sleeper", "exec sleep 30"));
  }
  EXPECT_FALSE(IsOurProcess(pid));
}

TEST_F(ProcessSupervisorTest, ForwardsSigtermToTheChildren) {
  ProcessSupervisor sup(Options(5000ms, /*handle_signals=*/true));
  sup.Spawn(Sh("c", "trap 'echo got TERM; exit 7' TERM; echo ready; while :; do sleep 1; done"));
  RunUntilLine(sup, "c", "ready");
  const Clock::time_point t0 = Clock::now();
  ASSERT_EQ(::kill(::getpid(), SIGTERM), 0);
  ASSERT_TRUE(sup.WaitAll(kWaitLimit));
  EXPECT_LT(Clock::now() - t0, 4s) << "the child should have ended on SIGTERM, not SIGKILL";
  EXPECT_EQ(sup.received_signal(), SIGTERM);
  EXPECT_EQ(sup.signal_count(), 1);
  EXPECT_TRUE(Saw("c", "got TERM"));
  const ChildStatus s = sup.Status("c");
  EXPECT_TRUE(s.sent_sigterm);
  EXPECT_FALSE(s.sent_sigkill);
  EXPECT_EQ(s.exit_code, 7);
}

TEST_F(ProcessSupervisorTest, KillsAChildThatIgnoresSigtermAfterTheGracePeriod) {
  constexpr auto kGrace = 300ms;
  ProcessSupervisor::Options options = Options();
  std::vector<std::pair<pid_t, int>> signalled;
  options.before_signal = [&](const std::vector<pid_t>& pids, int signal_number) {
    for (pid_t p : pids) signalled.emplace_back(p, signal_number);
  };
  ProcessSupervisor sup(options);
  const pid_t pid =
      sup.Spawn(Sh("stubborn", "trap '' TERM; echo ready; while :; do sleep 1; done"));
  RunUntilLine(sup, "stubborn", "ready");
  const Clock::time_point t0 = Clock::now();
  sup.TerminateAll(kGrace);
  const auto elapsed = Clock::now() - t0;
  EXPECT_GE(elapsed, kGrace);
  EXPECT_LT(elapsed, kGrace + 3s);
  const ChildStatus s = sup.Status("stubborn");
  EXPECT_EQ(s.term_signal, SIGKILL);
  EXPECT_TRUE(s.sent_sigterm);
  EXPECT_TRUE(s.sent_sigkill);
  EXPECT_EQ(DescribeStatus(s), "killed by SIGKILL (sent by the launcher after the grace period)");
  EXPECT_EQ(signalled, (std::vector<std::pair<pid_t, int>>{{pid, SIGTERM}, {pid, SIGKILL}}));
}

TEST_F(ProcessSupervisorTest, ASecondSignalKillsAtOnce) {
  ProcessSupervisor sup(Options(std::chrono::minutes(1), /*handle_signals=*/true));
  sup.Spawn(Sh("stubborn", "trap '' TERM INT; echo ready; while :; do sleep 1; done"));
  RunUntilLine(sup, "stubborn", "ready");
  const Clock::time_point t0 = Clock::now();
  ASSERT_EQ(::kill(::getpid(), SIGINT), 0);
  ASSERT_TRUE(
      sup.RunUntil([&] { return sup.received_signal().has_value(); }, Clock::now() + kWaitLimit));
  EXPECT_TRUE(sup.Status("stubborn").sent_sigterm);
  EXPECT_TRUE(sup.IsRunning("stubborn"));
  ASSERT_EQ(::kill(::getpid(), SIGINT), 0);
  ASSERT_TRUE(sup.WaitAll(kWaitLimit));
  EXPECT_LT(Clock::now() - t0, 4s);
  EXPECT_EQ(sup.received_signal(), SIGINT);
  EXPECT_EQ(sup.signal_count(), 2);
  EXPECT_EQ(sup.Status("stubborn").term_signal, SIGKILL);
}

TEST_F(ProcessSupervisorTest, ExecFailureIsAClearErrorNotAHang) {
  ProcessSupervisor sup(Options());
  const Clock::time_point t0 = Clock::now();
  ChildSpec missing;
  missing.name = "agent ghost";
  missing.argv = {"/nonexistent/mocam-test-program", "--id", "ghost"};
  try {
    sup.Spawn(missing);
    FAIL() << "Spawn should have thrown";
  } catch (const SpawnError& e) {
    EXPECT_EQ(std::string(e.what()),
              "agent ghost: cannot execute '/nonexistent/mocam-test-program': No such file or "
              "directory");
  }
  missing.argv = {"mocam-test-no-such-program"};
  EXPECT_THROW(sup.Spawn(missing), SpawnError);
  ChildSpec bad_dir = Sh("c", "exit 0");
  bad_dir.working_dir = "/nonexistent/dir";
  try {
    sup.Spawn(bad_dir);
    FAIL() << "Spawn should have thrown";
  } catch (const SpawnError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot change to directory '/nonexistent/dir'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_LT(Clock::now() - t0, 2s);
  EXPECT_TRUE(sup.Statuses().empty());
  EXPECT_FALSE(sup.AnyRunning());
}

TEST_F(ProcessSupervisorTest, RejectsABadSpec) {
  ProcessSupervisor sup(Options());
  EXPECT_THROW(sup.Spawn(Sh("", "exit 0")), SpawnError);
  ChildSpec no_argv;
  no_argv.name = "x";
  EXPECT_THROW(sup.Spawn(no_argv), SpawnError);
  sup.Spawn(Sh("twice", "exit 0"));
  EXPECT_THROW(sup.Spawn(Sh("twice", "exit 0")), SpawnError);
  ASSERT_TRUE(sup.WaitAll(kWaitLimit));
  EXPECT_THROW(sup.Status("unknown"), std::out_of_range);
}

TEST_F(ProcessSupervisorTest, OnlyOneSupervisorAtATime) {
  ProcessSupervisor first(Options());
  EXPECT_THROW(ProcessSupervisor second(Options()), std::logic_error);
}

TEST_F(ProcessSupervisorTest, PassesEnvironmentWorkingDirectoryAndAnEmptyStdin) {
  ProcessSupervisor sup(Options());
  ChildSpec spec = Sh("c",
                      "echo \"$MOCAM_TEST_VAR\"; pwd; "
                      "if read line; then echo stdin-has-data; else echo stdin-at-eof; fi");
  spec.env = {{"MOCAM_TEST_VAR", "hello"}};
  spec.working_dir = "/";
  sup.Spawn(spec);
  ASSERT_TRUE(sup.WaitAll(kWaitLimit));
  EXPECT_EQ(TextsOf("c", Stream::kStdout),
            (std::vector<std::string>{"hello", "/", "stdin-at-eof"}));
}

TEST_F(ProcessSupervisorTest, WaitForANamedChildTimesOutThenSucceeds) {
  ProcessSupervisor sup(Options());
  sup.Spawn(Sh("sleeper", "echo ready; exec sleep 30"));
  RunUntilLine(sup, "sleeper", "ready");
  EXPECT_FALSE(sup.WaitFor("sleeper", 100ms));
  EXPECT_TRUE(sup.IsRunning("sleeper"));
  sup.SignalChild("sleeper", SIGKILL);
  EXPECT_TRUE(sup.WaitFor("sleeper", kWaitLimit));
  EXPECT_EQ(sup.Status("sleeper").term_signal, SIGKILL);
}

TEST_F(ProcessSupervisorTest, KillsWhatIsLeftOfAChildsProcessGroupWhenItEnds) {
  ScopedSubreaper subreaper;
  ProcessSupervisor sup(Options());
  sup.Spawn(Sh("parent", "sleep 30 & echo \"background $!\"; exit 0"));
  ASSERT_TRUE(sup.WaitAll(kWaitLimit));
  const std::vector<std::string> out = TextsOf("parent", Stream::kStdout);
  ASSERT_EQ(out.size(), 1U);
  const pid_t background = std::stoi(out[0].substr(std::string("background ").size()));
  // Orphaned, it was re-parented to this process (the subreaper).
  int status = 0;
  ASSERT_EQ(::waitpid(background, &status, 0), background);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGKILL);
}

TEST_F(ProcessSupervisorTest, ChildrenDieWhenTheSupervisorIsKilled) {
  ScopedSubreaper subreaper;
  int pid_pipe[2];
  ASSERT_EQ(::pipe(pid_pipe), 0);
  const pid_t helper = ::fork();
  ASSERT_GE(helper, 0);
  if (helper == 0) {
    // The supervisor under test lives in this process, which the test then SIGKILLs.
    ::close(pid_pipe[0]);
    try {
      ProcessSupervisor::Options options;
      options.handle_signals = false;
      ProcessSupervisor sup(options);
      const pid_t child = sup.Spawn(Sh("victim", "exec sleep 30"));
      [[maybe_unused]] const ssize_t n = ::write(pid_pipe[1], &child, sizeof child);
      sup.WaitAll(std::chrono::minutes(1));
    } catch (...) {
    }
    ::_exit(0);
  }
  ::close(pid_pipe[1]);
  pid_t child = -1;
  ASSERT_EQ(::read(pid_pipe[0], &child, sizeof child), static_cast<ssize_t>(sizeof child));
  ::close(pid_pipe[0]);
  ASSERT_EQ(::kill(helper, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(helper, &status, 0), helper);
  // PR_SET_PDEATHSIG: the kernel kills the child; it is re-parented here and reaped by us.
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGKILL);
}

// ---------------------------------------------------------------------------------------------
// Launch: the run orchestration with /bin/sh stand-ins for the roles.

class LaunchTest : public ::testing::Test {
 protected:
  void TearDown() override { ExpectNoChildren(); }

  /// The grace period is long by default: the stand-ins that end by themselves must never be
  /// cut short on a loaded machine; tests of the stop path pass a short one.
  LaunchResult Run(std::vector<ChildSpec> children, std::chrono::milliseconds timeout = 10s,
                   std::chrono::milliseconds grace = 5s) {
    LaunchSettings settings;
    settings.children = std::move(children);
    settings.grace = grace;
    settings.timeout = timeout;
    settings.shm_dir = shm_dir_;
    settings.domain_id = domain_id_;
    settings.handle_signals = true;
    LaunchConsole::Options console_options;
    console_options.out_fd = out_.fd();
    console_options.err_fd = err_.fd();
    console_options.tty = false;
    LaunchConsole console(console_options);
    return Launch(settings, console);
  }

  static const ChildStatus& Find(const LaunchResult& r, const std::string& name) {
    for (const ChildStatus& s : r.children) {
      if (s.name == name) return s;
    }
    throw std::out_of_range(name);
  }

  std::optional<std::string> shm_dir_;
  std::optional<int> domain_id_;
  TempFile out_;
  TempFile err_;
};

TEST_F(LaunchTest, TheCoordinatorsExitStatusIsTheRuns) {
  const LaunchResult r =
      Run({Sh("recorder", "exit 0"), Sh("agent a", "exit 0"), Sh("coordinator", "exit 3")});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_FALSE(r.timed_out);
  const std::string out = out_.Read();
  EXPECT_NE(out.find("[mocam run] coordinator  exit 3"), std::string::npos) << out;
  EXPECT_NE(out.find("[mocam run] agent a      exit 0"), std::string::npos) << out;
  EXPECT_NE(out.find("exit status 3 (the coordinator's exit status)"), std::string::npos) << out;
}

TEST_F(LaunchTest, RelaysEveryChildsLinesWithItsPrefix) {
  const LaunchResult r = Run({Sh("recorder", "echo written; echo warn >&2"),
                              Sh("coordinator", "echo done; printf partial")});
  EXPECT_EQ(r.exit_code, 0);
  const std::string out = out_.Read();
  EXPECT_NE(out.find("[recorder] written\n"), std::string::npos) << out;
  EXPECT_NE(out.find("[coordinator] done\n"), std::string::npos) << out;
  EXPECT_NE(out.find("[coordinator] partial\n"), std::string::npos) << out;
  EXPECT_NE(err_.Read().find("[recorder] warn\n"), std::string::npos);
}

TEST_F(LaunchTest, StopsTheOthersAGracePeriodAfterTheCoordinator) {
  const Clock::time_point t0 = Clock::now();
  const LaunchResult r = Run(
      {Sh("agent stuck", "trap '' TERM; while :; do sleep 1; done"), Sh("coordinator", "exit 0")},
      10s, 300ms);
  EXPECT_LT(Clock::now() - t0, 4s);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(Find(r, "agent stuck").term_signal, SIGKILL);
  EXPECT_NE(err_.Read().find("agent stuck still running"), std::string::npos);
}

TEST_F(LaunchTest, StandInsAreStoppedOnceEveryOtherProcessHasEnded) {
  LaunchSettings settings;
  settings.children = {Sh("robot r", "trap 'exit 0' TERM; while :; do sleep 0.1; done"),
                       Sh("agent a", "sleep 0.5; exit 0"), Sh("coordinator", "exit 0")};
  settings.stopped_at_end = {"robot r"};
  settings.grace = 10s;
  settings.timeout = 20s;
  settings.shm_dir = shm_dir_;
  LaunchConsole::Options console_options;
  console_options.out_fd = out_.fd();
  console_options.err_fd = err_.fd();
  console_options.tty = false;
  LaunchConsole console(console_options);
  const Clock::time_point t0 = Clock::now();
  const LaunchResult r = Launch(settings, console);
  // Well before the grace period: stopped as soon as the agent had ended, not after 10 s.
  EXPECT_LT(Clock::now() - t0, 5s);
  EXPECT_EQ(r.exit_code, 0);
  const ChildStatus& robot = Find(r, "robot r");
  EXPECT_TRUE(robot.sent_sigterm);
  EXPECT_FALSE(robot.sent_sigkill);
  EXPECT_TRUE(robot.exited);
  EXPECT_EQ(robot.exit_code, 0);
  // The agent ended by itself, after the coordinator: the stand-in waited for it.
  EXPECT_FALSE(Find(r, "agent a").sent_sigterm);
  EXPECT_EQ(err_.Read().find("still running"), std::string::npos) << err_.Read();
}

TEST_F(LaunchTest, AFailedRecorderTurnsSuccessIntoFailure) {
  const LaunchResult r = Run({Sh("recorder", "exit 1"), Sh("coordinator", "exit 0")});
  EXPECT_EQ(r.exit_code, kLaunchFailed);
  EXPECT_NE(r.reason.find("recorder did not end cleanly"), std::string::npos) << r.reason;
}

TEST_F(LaunchTest, ReportsARoleThatDiesDuringTheRun) {
  // The coordinator stand-in kills the agent and ends once the launcher has reaped it.
  TempDir dir;
  const std::string pid_file = dir.File("agent.pid");
  const LaunchResult r =
      Run({Sh("agent a", "echo $$ > " + pid_file + ".tmp && mv " + pid_file + ".tmp " + pid_file +
                             " && exec sleep 30"),
           Sh("coordinator",
              "while [ ! -e " + pid_file + " ]; do sleep 0.01; done; a=$(cat " + pid_file +
                  "); kill -KILL $a; while kill -0 $a 2>/dev/null; do sleep 0.01; done; "
                  "exit 1")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(err_.Read().find("agent a ended while the coordinator was running: killed by SIGKILL"),
            std::string::npos)
      << err_.Read();
}

TEST_F(LaunchTest, ACoordinatorKilledBySignalGives128PlusN) {
  const LaunchResult r = Run({Sh("coordinator", "kill -ABRT $$")});
  EXPECT_EQ(r.exit_code, 128 + SIGABRT);
}

TEST_F(LaunchTest, TimeoutStopsEverything) {
  const LaunchResult r =
      Run({Sh("recorder", "exec sleep 30"), Sh("coordinator", "exec sleep 30")}, 300ms);
  EXPECT_TRUE(r.timed_out);
  EXPECT_EQ(r.exit_code, kLaunchFailed);
  EXPECT_EQ(Find(r, "coordinator").term_signal, SIGTERM);
  EXPECT_NE(err_.Read().find("timeout"), std::string::npos);
}

TEST_F(LaunchTest, AProcessThatCannotStartStopsTheOthers) {
  ChildSpec missing;
  missing.name = "coordinator";
  missing.argv = {"/nonexistent/mocam"};
  const LaunchResult r = Run({Sh("recorder", "exec sleep 30"), missing});
  EXPECT_TRUE(r.start_failed);
  EXPECT_EQ(r.exit_code, kLaunchFailed);
  EXPECT_EQ(Find(r, "recorder").term_signal, SIGTERM);
  EXPECT_NE(err_.Read().find("cannot execute '/nonexistent/mocam'"), std::string::npos);
}

TEST_F(LaunchTest, CtrlCStopsTheRunWithStatus130) {
  // The coordinator stand-in sends SIGINT to its parent, the launcher, like a terminal would.
  const LaunchResult r =
      Run({Sh("agent a", "exec sleep 30"), Sh("coordinator", "kill -INT $PPID; exec sleep 30")});
  EXPECT_EQ(r.signal, SIGINT);
  EXPECT_EQ(r.exit_code, 130);
  EXPECT_EQ(Find(r, "agent a").term_signal, SIGTERM);
  EXPECT_NE(err_.Read().find("received SIGINT"), std::string::npos);
}

TEST_F(LaunchTest, RemovesTheSharedMemoryFilesOfItsChildrenOnly) {
  TempDir shm;
  shm.Touch("fastrtps_0000000000000old");
  shm_dir_ = shm.path();
  domain_id_ = 1;
  const std::string d = shm.path() + "/";
  const std::string segment = d + "fastrtps_0123456789abcdef";
  // The agent stand-in makes a segment and keeps it open until the launcher stops it, as a
  // participant does. The coordinator stand-in makes a port of domain 1, one of domain 0 and a
  // segment that it never holds open (which the launcher cannot tell from a stranger's).
  const LaunchResult r =
      Run({Sh("agent a", ": > " + segment + " && : > " + segment + "_el && exec 3<" + segment +
                             " 4<" + segment + "_el && : > " + d + "ready && exec sleep 30"),
           Sh("coordinator", "while [ ! -e " + d + "ready ]; do sleep 0.01; done; : > " + d +
                                 "fastrtps_port7661 && : > " + d +
                                 "sem.fastrtps_port7661_mutex && : > " + d +
                                 "fastrtps_port7411 && : > " + d + "fastrtps_ffffffffffffffff")},
          10s, 300ms);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(Find(r, "agent a").term_signal, SIGTERM);
  std::vector<std::string> removed = r.shm.removed;
  std::sort(removed.begin(), removed.end());
  EXPECT_EQ(removed,
            (std::vector<std::string>{"fastrtps_0123456789abcdef", "fastrtps_0123456789abcdef_el",
                                      "fastrtps_port7661", "sem.fastrtps_port7661_mutex"}));
  for (const char* kept :
       {"fastrtps_0000000000000old", "fastrtps_port7411", "fastrtps_ffffffffffffffff", "ready"}) {
    EXPECT_TRUE(shm.Has(kept)) << kept;
  }
  EXPECT_NE(out_.Read().find("removed 4 shared-memory files"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// The console.

class LaunchConsoleTest : public ::testing::Test {
 protected:
  LaunchConsole Make(bool tty) {
    LaunchConsole::Options options;
    options.out_fd = out_.fd();
    options.err_fd = err_.fd();
    options.tty = tty;
    options.progress_interval = std::chrono::hours(1);
    options.redraw_interval = 0ms;
    return LaunchConsole(options);
  }
  static void Feed(LaunchConsole& c, const std::string& child, const std::string& text,
                   Stream stream = Stream::kStdout) {
    c.OnLine(OutputLine{child, stream, text});
  }
  TempFile out_;
  TempFile err_;
};

TEST_F(LaunchConsoleTest, WithoutATerminalPrintsProgressAtMostOncePerInterval) {
  LaunchConsole c = Make(false);
  Feed(c, "coordinator", "progress: 1");
  Feed(c, "coordinator", "progress: 2");
  Feed(c, "agent a", "progress: not a progress line of the coordinator");
  Feed(c, "coordinator", "progress: 3");
  c.Message("own line", Stream::kStdout);
  c.Finish();
  EXPECT_EQ(out_.Read(),
            "[coordinator] progress: 1\n"
            "[agent a] progress: not a progress line of the coordinator\n"
            "[mocam run] own line\n"
            "[coordinator] progress: 3\n");
}

TEST_F(LaunchConsoleTest, OnATerminalRedrawsProgressInPlace) {
  LaunchConsole c = Make(true);
  Feed(c, "coordinator", "progress: 1");
  Feed(c, "agent a", "hello");
  Feed(c, "agent a", "trouble", Stream::kStderr);
  Feed(c, "coordinator", "progress: 2");
  c.Finish();
  EXPECT_EQ(out_.Read(),
            "\r\x1b[K[coordinator] progress: 1"
            "\r\x1b[K[agent a] hello\n\r\x1b[K[coordinator] progress: 1"
            "\r\x1b[K\r\x1b[K[coordinator] progress: 1"
            "\r\x1b[K[coordinator] progress: 2\n");
  EXPECT_EQ(err_.Read(), "[agent a] trouble\n");
}

// ---------------------------------------------------------------------------------------------
// The run plan.

TEST(RunPlanTest, StartsTheRecorderTheAgentsAndTheCoordinatorLast) {
  RunPlanOptions o;
  o.executable = "/proc/self/exe";
  o.argv0 = "/usr/bin/mocam";
  o.scenario_file = "/s/paper.yaml";
  o.out_dir = "/runs/a";
  o.domain_id = 123;
  o.mode = "realtime";
  o.profile = "local";
  o.rate_hz = 50.0;
  o.time_scale = 0.5;
  o.stale_timeout_ms = 400;
  const std::vector<ChildSpec> plan = BuildRunPlan(o, {"prey", "hunter"});
  ASSERT_EQ(plan.size(), 4U);
  using Args = std::vector<std::string>;
  EXPECT_EQ(plan[0].name, "recorder");
  EXPECT_EQ(plan[0].argv, (Args{"/usr/bin/mocam", "recorder", "--out", "/runs/a", "--domain", "123",
                                "--profile", "local"}));
  EXPECT_EQ(plan[1].name, "agent prey");
  EXPECT_EQ(plan[1].argv, (Args{"/usr/bin/mocam", "agent", "--id", "prey", "--domain", "123",
                                "--profile", "local"}));
  EXPECT_EQ(plan[2].name, "agent hunter");
  EXPECT_EQ(plan[3].name, "coordinator");
  EXPECT_EQ(plan[3].argv,
            (Args{"/usr/bin/mocam", "coordinator", "/s/paper.yaml", "--mode", "realtime", "--rate",
                  "50", "--time-scale", "0.5", "--stale-timeout-ms", "400", "--domain", "123",
                  "--profile", "local"}));
  for (const ChildSpec& spec : plan) EXPECT_EQ(spec.program, "/proc/self/exe");
}

TEST(RunPlanTest, LeavesUnsetOptionsToTheChildren) {
  RunPlanOptions o;
  o.executable = "mocam";
  o.scenario_file = "/s.yaml";
  o.out_dir = "/o";
  o.domain_id = 7;
  const std::vector<ChildSpec> plan = BuildRunPlan(o, {});
  ASSERT_EQ(plan.size(), 2U);
  EXPECT_EQ(plan[1].argv, (std::vector<std::string>{"mocam", "coordinator", "/s.yaml", "--mode",
                                                    "lockstep", "--domain", "7"}));
}

TEST(RunPlanTest, ChoosesTheDomainFromOptionEnvironmentOrPid) {
  auto env = [](std::optional<std::string> value) {
    return [value](const char*) { return value; };
  };
  const auto none = [](int) { return false; };
  EXPECT_EQ(ChooseDomain(5, env("9"), 1, none).domain_id, 5);
  EXPECT_EQ(ChooseDomain(5, env("9"), 1, none).origin, "--domain");
  EXPECT_EQ(ChooseDomain(std::nullopt, env("9"), 1, none).domain_id, 9);
  EXPECT_EQ(ChooseDomain(std::nullopt, env("9"), 1, none).origin, "MOCAM_DOMAIN_ID");
  for (const char* bad : {"x", "-1", "233", "12abc", " 3"}) {
    EXPECT_THROW(ChooseDomain(std::nullopt, env(bad), 1, none), LaunchConfigError) << bad;
  }
  EXPECT_THROW(ChooseDomain(300, env(std::nullopt), 1, none), LaunchConfigError);
  // Derived: within 100..149 (the tests own 150..199), spread over the PIDs.
  std::set<int> seen;
  for (pid_t pid = 0; pid < 1000; ++pid) {
    const int d = ChooseDomain(std::nullopt, env(""), pid, none).domain_id;
    ASSERT_GE(d, kFirstDerivedDomain);
    ASSERT_LE(d, kLastDerivedDomain);
    seen.insert(d);
  }
  EXPECT_EQ(seen.size(), 50U);
  EXPECT_EQ(ChooseDomain(std::nullopt, env(std::nullopt), 1234, none).domain_id, 134);
  const DomainChoice c = ChooseDomain(std::nullopt, env(std::nullopt), 4321, none);
  EXPECT_EQ(c.origin, "derived from PID 4321");
  // A domain in use is skipped.
  const DomainChoice next =
      ChooseDomain(std::nullopt, env(std::nullopt), 4321, [&](int d) { return d == c.domain_id; });
  EXPECT_NE(next.domain_id, c.domain_id);
}

TEST(RunPlanTest, RosDomainIdCountsAfterMocamDomainId) {
  auto env = [](std::optional<std::string> mocam, std::optional<std::string> ros) {
    return [mocam, ros](const char* name) -> std::optional<std::string> {
      if (std::string(name) == "MOCAM_DOMAIN_ID") return mocam;
      if (std::string(name) == "ROS_DOMAIN_ID") return ros;
      return std::nullopt;
    };
  };
  const auto none = [](int) { return false; };
  // Every combination of option, MOCAM_DOMAIN_ID, ROS_DOMAIN_ID, with and without real robots.
  for (const bool robots : {false, true}) {
    SCOPED_TRACE(robots ? "real robots" : "no real robots");
    EXPECT_EQ(ChooseDomain(5, env("9", "17"), 1, none, robots).origin, "--domain");
    EXPECT_EQ(ChooseDomain(5, env("9", "17"), 1, none, robots).domain_id, 5);
    EXPECT_EQ(ChooseDomain(std::nullopt, env("9", "17"), 1, none, robots).domain_id, 9);
    EXPECT_EQ(ChooseDomain(std::nullopt, env("", "17"), 1, none, robots).domain_id, 17);
    const DomainChoice ros = ChooseDomain(std::nullopt, env(std::nullopt, "17"), 1, none, robots);
    EXPECT_EQ(ros.domain_id, 17);
    EXPECT_EQ(ros.origin, "ROS_DOMAIN_ID");
    EXPECT_EQ(ChooseDomain(std::nullopt, env(std::nullopt, "0"), 1, none, robots).domain_id, 0);
    for (const char* bad : {"x", "-1", "233", " 3"}) {
      EXPECT_THROW(ChooseDomain(std::nullopt, env(std::nullopt, bad), 1, none, robots),
                   LaunchConfigError)
          << bad;
      // A good MOCAM_DOMAIN_ID wins; the ROS 2 variable is not read then.
      EXPECT_EQ(ChooseDomain(std::nullopt, env("9", bad), 1, none, robots).domain_id, 9) << bad;
    }
    try {
      ChooseDomain(std::nullopt, env(std::nullopt, "abc"), 1, none, robots);
    } catch (const LaunchConfigError& e) {
      EXPECT_EQ(std::string(e.what()),
                "ROS_DOMAIN_ID=\"abc\": the DDS domain id must be an integer in [0, 232]");
    }
  }
  // Neither variable: real robots are on the ROS 2 default domain; otherwise a derived one.
  const DomainChoice robots = ChooseDomain(std::nullopt, env("", ""), 1234, none, true);
  EXPECT_EQ(robots.domain_id, 0);
  EXPECT_EQ(robots.origin, "the ROS 2 default");
  // Even if this host has a participant on domain 0: that is where the robots are.
  EXPECT_EQ(ChooseDomain(
                std::nullopt, env(std::nullopt, std::nullopt), 1, [](int) { return true; }, true)
                .domain_id,
            0);
  EXPECT_EQ(
      ChooseDomain(std::nullopt, env(std::nullopt, std::nullopt), 1234, none, false).domain_id,
      134);
  EXPECT_EQ(ChooseDomain(std::nullopt, env(std::nullopt, std::nullopt), 1234, none).domain_id, 134);
}

TEST(RunPlanTest, AFleetGoesToEveryAgentAndStandInsStartBeforeTheAgents) {
  RunPlanOptions o;
  o.executable = "/proc/self/exe";
  o.argv0 = "/usr/bin/mocam";
  o.scenario_file = "/s/paper.yaml";
  o.out_dir = "/runs/a";
  o.domain_id = 0;
  o.mode = "realtime";
  o.profile = "local";
  o.log_level = "debug";
  o.fleet_file = "/f/paper.fleet.yaml";
  o.simulated_robot_ids = {"hunter"};
  const std::vector<ChildSpec> plan = BuildRunPlan(o, {"prey", "hunter"});
  ASSERT_EQ(plan.size(), 5U);
  using Args = std::vector<std::string>;
  using Env = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(plan[0].name, "recorder");
  EXPECT_EQ(plan[1].name, "robot hunter");
  EXPECT_EQ(plan[1].program, "/proc/self/exe");
  // The stand-in's command line is the one a user types; domain and profile in its environment.
  EXPECT_EQ(plan[1].argv,
            (Args{"/usr/bin/mocam", "robot", "--id", "hunter", "--fleet", "/f/paper.fleet.yaml"}));
  EXPECT_EQ(
      plan[1].env,
      (Env{{"MOCAM_LOG_PREFIX", "0"}, {"MOCAM_DOMAIN_ID", "0"}, {"MOCAM_DDS_PROFILE", "local"}}));
  EXPECT_EQ(plan[2].name, "agent prey");
  EXPECT_EQ(plan[2].argv,
            (Args{"/usr/bin/mocam", "agent", "--id", "prey", "--fleet", "/f/paper.fleet.yaml",
                  "--domain", "0", "--profile", "local", "--log-level", "debug"}));
  EXPECT_EQ(plan[3].name, "agent hunter");
  EXPECT_EQ(plan[3].argv,
            (Args{"/usr/bin/mocam", "agent", "--id", "hunter", "--fleet", "/f/paper.fleet.yaml",
                  "--domain", "0", "--profile", "local", "--log-level", "debug"}));
  EXPECT_EQ(plan[4].name, "coordinator");
  // The coordinator announces the fleet's observed shadowees in the scenario it publishes.
  EXPECT_EQ(plan[4].argv, (Args{"/usr/bin/mocam", "coordinator", "/s/paper.yaml", "--mode",
                                "realtime", "--fleet", "/f/paper.fleet.yaml", "--domain", "0",
                                "--profile", "local", "--log-level", "debug"}));

  // Without a profile the stand-in gets none; without stand-ins only the agents change.
  o.profile.clear();
  EXPECT_EQ(BuildRunPlan(o, {"hunter"})[1].env,
            (Env{{"MOCAM_LOG_PREFIX", "0"}, {"MOCAM_DOMAIN_ID", "0"}}));
  o.simulated_robot_ids.clear();
  const std::vector<ChildSpec> real = BuildRunPlan(o, {"prey", "hunter"});
  ASSERT_EQ(real.size(), 4U);
  EXPECT_EQ(real[1].name, "agent prey");
  EXPECT_EQ(real[2].name, "agent hunter");
}

TEST(RunPlanTest, DefaultTimeoutIsGenerous) {
  // Real time: 200 s at time scale 2 runs in 100 s of wall clock.
  EXPECT_DOUBLE_EQ(DefaultTimeoutSeconds("realtime", 200.0, 0.01, 2.0, 2),
                   kSetupAllowance_s + 150.0);
  // Lock-step: 20000 steps of 4 exchanges at 2 ms for up to 4 robots, twice that for 8.
  EXPECT_DOUBLE_EQ(DefaultTimeoutSeconds("lockstep", 200.0, 0.01, 1.0, 2),
                   kSetupAllowance_s + 160.0);
  EXPECT_DOUBLE_EQ(DefaultTimeoutSeconds("lockstep", 200.0, 0.01, 1.0, 8),
                   kSetupAllowance_s + 320.0);
  // 100 robots (102 processes): the setup grows with the ready timeout, 153 s instead of 60 s.
  EXPECT_DOUBLE_EQ(DefaultTimeoutSeconds("realtime", 15.0, 0.01, 1.0, 100),
                   kSetupAllowance_s + 93.0 + 22.5);
}

TEST(RunPlanTest, ReadyTimeoutGrowsPastFortyProcesses) {
  EXPECT_DOUBLE_EQ(DefaultReadyTimeoutSeconds(4), 60.0);
  EXPECT_DOUBLE_EQ(DefaultReadyTimeoutSeconds(40), 60.0);
  EXPECT_DOUBLE_EQ(DefaultReadyTimeoutSeconds(66), 99.0);
  EXPECT_DOUBLE_EQ(DefaultReadyTimeoutSeconds(102), 153.0);
}

TEST(RunPlanTest, ReadyTimeoutIsPassedToTheCoordinatorOnlyWhenSet) {
  RunPlanOptions o;
  o.executable = "/proc/self/exe";
  o.scenario_file = "/s.yaml";
  o.out_dir = "/o";
  o.mode = "realtime";
  EXPECT_EQ(BuildRunPlan(o, {}).back().argv,
            (std::vector<std::string>{"mocam", "coordinator", "/s.yaml", "--mode", "realtime",
                                      "--domain", "0"}));
  o.ready_timeout_s = 153.0;
  EXPECT_EQ(BuildRunPlan(o, {}).back().argv,
            (std::vector<std::string>{"mocam", "coordinator", "/s.yaml", "--mode", "realtime",
                                      "--ready-timeout", "153", "--domain", "0"}));
}

TEST(RunPlanTest, LogLevelIsPassedToEveryProcessOnlyWhenSet) {
  RunPlanOptions o;
  o.executable = "mocam";
  o.scenario_file = "/s.yaml";
  o.out_dir = "/o";
  using Env = std::vector<std::pair<std::string, std::string>>;
  for (const ChildSpec& spec : BuildRunPlan(o, {"prey"})) {
    EXPECT_EQ(std::count(spec.argv.begin(), spec.argv.end(), "--log-level"), 0) << spec.name;
    // The launcher prefixes the children's lines itself.
    EXPECT_EQ(spec.env, (Env{{"MOCAM_LOG_PREFIX", "0"}})) << spec.name;
  }
  o.log_level = "debug";
  const std::vector<ChildSpec> plan = BuildRunPlan(o, {"prey"});
  ASSERT_EQ(plan.size(), 3U);
  EXPECT_EQ(plan[1].argv, (std::vector<std::string>{"mocam", "agent", "--id", "prey", "--domain",
                                                    "0", "--log-level", "debug"}));
  for (const ChildSpec& spec : plan) {
    ASSERT_GE(spec.argv.size(), 2U);
    EXPECT_EQ(spec.argv[spec.argv.size() - 2], "--log-level") << spec.name;
    EXPECT_EQ(spec.argv.back(), "debug") << spec.name;
    EXPECT_EQ(spec.env, (Env{{"MOCAM_LOG_PREFIX", "0"}})) << spec.name;
  }
}

TEST(RunPlanTest, TeamGoesToEveryProcessStandInsThroughTheEnvironment) {
  RunPlanOptions o;
  o.executable = "mocam";
  o.scenario_file = "/s.yaml";
  o.out_dir = "/o";
  o.fleet_file = "/f.yaml";
  o.simulated_robot_ids = {"hunter"};
  for (const ChildSpec& spec : BuildRunPlan(o, {"prey", "hunter"})) {
    EXPECT_EQ(std::count(spec.argv.begin(), spec.argv.end(), "--team"), 0) << spec.name;
  }
  o.team = "paper-1-0badcafe";
  const std::vector<ChildSpec> plan = BuildRunPlan(o, {"prey", "hunter"});
  ASSERT_EQ(plan.size(), 5U);
  using Env = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(plan[1].name, "robot hunter");
  EXPECT_EQ(std::count(plan[1].argv.begin(), plan[1].argv.end(), "--team"), 0);
  EXPECT_EQ(plan[1].env, (Env{{"MOCAM_LOG_PREFIX", "0"},
                              {"MOCAM_DOMAIN_ID", "0"},
                              {"MOCAM_TEAM", "paper-1-0badcafe"}}));
  for (const ChildSpec& spec : plan) {
    if (spec.name == plan[1].name) continue;
    const auto team = std::find(spec.argv.begin(), spec.argv.end(), "--team");
    ASSERT_NE(team, spec.argv.end()) << spec.name;
    ASSERT_NE(team + 1, spec.argv.end()) << spec.name;
    EXPECT_EQ(*(team + 1), "paper-1-0badcafe") << spec.name;
  }
}

// ---------------------------------------------------------------------------------------------
// The /dev/shm clean-up, on a temporary directory.

TEST(ShmCleanupTest, ParsesFastDdsNames) {
  using Kind = ShmFileName::Kind;
  struct Case {
    const char* name;
    Kind kind;
    const char* object;
    bool is_lock;
    int port;
  };
  const Case cases[] = {
      {"fastrtps_0123456789abcdef", Kind::kSegment, "fastrtps_0123456789abcdef", false, -1},
      {"fastrtps_0123456789abcdef_el", Kind::kSegment, "fastrtps_0123456789abcdef", true, -1},
      {"fastrtps_port7411", Kind::kPort, "fastrtps_port7411", false, 7411},
      {"fastrtps_port7411_el", Kind::kPort, "fastrtps_port7411", true, 7411},
      {"fastrtps_port7400_sl", Kind::kPort, "fastrtps_port7400", true, 7400},
      {"sem.fastrtps_port7411_mutex", Kind::kPort, "fastrtps_port7411", false, 7411},
      {"fast_datasharing_01.0f.aa_0.0.1.3", Kind::kDataSharing, "fast_datasharing_01.0f.aa_0.0.1.3",
       false, -1},
  };
  for (const Case& c : cases) {
    const std::optional<ShmFileName> p = ParseShmFileName(c.name);
    ASSERT_TRUE(p) << c.name;
    EXPECT_EQ(p->kind, c.kind) << c.name;
    EXPECT_EQ(p->object, c.object) << c.name;
    EXPECT_EQ(p->is_lock, c.is_lock) << c.name;
    EXPECT_EQ(p->port, c.port) << c.name;
  }
  for (const char* other : {"fastrtps_", "sem.fastrtps_port7411", "sem.other_mutex", "pulse-shm-1",
                            "fastrtps_port123456"}) {
    EXPECT_FALSE(ParseShmFileName(other)) << other;
  }
}

TEST(ShmCleanupTest, RemovesOnlyNewUnusedObjectsOfTheRun) {
  TempDir dir;
  dir.Touch("fastrtps_aaaaaaaaaaaaaaaa");  // there before the run
  dir.Touch("fastrtps_aaaaaaaaaaaaaaaa_el");
  dir.Touch("unrelated");
  const ShmSnapshot before = TakeShmSnapshot(dir.path());
  EXPECT_EQ(before.inode_of.size(), 2U);

  // Made "during the run" by children that are now gone.
  for (const char* f : {"fastrtps_bbbbbbbbbbbbbbbb", "fastrtps_bbbbbbbbbbbbbbbb_el",
                        "fastrtps_port7661", "fastrtps_port7661_el", "sem.fastrtps_port7661_mutex",
                        "fastrtps_port7650", "fastrtps_port7650_sl", "sem.fastrtps_port7650_mutex",
                        "fast_datasharing_x_0.0.1.3", "unrelated-new"}) {
    dir.Touch(f);
  }
  // Of domain 0, not the run's domain 1 (7650..7899).
  dir.Touch("fastrtps_port7411");
  dir.Touch("fastrtps_port7411_el");
  // A new segment that no process of the run was seen using: it could be anybody's.
  dir.Touch("fastrtps_dddddddddddddddd");
  dir.Touch("fastrtps_dddddddddddddddd_el");
  // A new segment whose lock a live process (this one) holds.
  dir.Touch("fastrtps_cccccccccccccccc");
  dir.Touch("fastrtps_cccccccccccccccc_el");
  const int held = ::open(dir.File("fastrtps_cccccccccccccccc_el").c_str(), O_RDONLY);
  ASSERT_EQ(::flock(held, LOCK_EX | LOCK_NB), 0);
  // A new port that a live process has mapped (and no longer open).
  dir.Touch("fastrtps_port7663");
  const int mapped_fd = ::open(dir.File("fastrtps_port7663").c_str(), O_RDONLY);
  void* mapped = ::mmap(nullptr, 1, PROT_READ, MAP_SHARED, mapped_fd, 0);
  ASSERT_NE(mapped, MAP_FAILED);
  ::close(mapped_fd);

  ShmCleanupOptions options;
  options.domain_id = 1;
  options.not_after = std::chrono::system_clock::now();
  options.used_by_run = {"fastrtps_bbbbbbbbbbbbbbbb", "fast_datasharing_x_0.0.1.3",
                         "fastrtps_cccccccccccccccc", "fastrtps_aaaaaaaaaaaaaaaa_el"};
  const ShmCleanupReport report = RemoveStaleShmFiles(before, options);

  for (const char* gone :
       {"fastrtps_bbbbbbbbbbbbbbbb", "fastrtps_bbbbbbbbbbbbbbbb_el", "fastrtps_port7661",
        "fastrtps_port7661_el", "sem.fastrtps_port7661_mutex", "fastrtps_port7650",
        "fastrtps_port7650_sl", "sem.fastrtps_port7650_mutex", "fast_datasharing_x_0.0.1.3"}) {
    EXPECT_FALSE(dir.Has(gone)) << gone;
  }
  for (const char* kept :
       {"unrelated", "unrelated-new", "fastrtps_port7411", "fastrtps_port7411_el",
        "fastrtps_dddddddddddddddd", "fastrtps_dddddddddddddddd_el", "fastrtps_cccccccccccccccc",
        "fastrtps_cccccccccccccccc_el", "fastrtps_port7663"}) {
    EXPECT_TRUE(dir.Has(kept)) << kept;
  }
  // There before the run, but used by it (a stale segment its processes mapped): removed too.
  EXPECT_FALSE(dir.Has("fastrtps_aaaaaaaaaaaaaaaa"));
  EXPECT_FALSE(dir.Has("fastrtps_aaaaaaaaaaaaaaaa_el"));
  EXPECT_EQ(report.removed.size(), 11U);
  EXPECT_EQ(report.kept_in_use,
            (std::vector<std::string>{"fastrtps_cccccccccccccccc", "fastrtps_port7663"}));
  EXPECT_TRUE(report.errors.empty());
  ::munmap(mapped, 1);
  ::close(held);
}

TEST(ShmCleanupTest, KeepsFilesChangedAfterTheRunAndTreatsRecreatedFilesAsNew) {
  TempDir dir;
  dir.Touch("fastrtps_port7411");
  // Held open, so that the file made again below cannot get the same inode number.
  const int old_fd = ::open(dir.File("fastrtps_port7411").c_str(), O_RDONLY);
  const ShmSnapshot before = TakeShmSnapshot(dir.path());
  ::unlink(dir.File("fastrtps_port7411").c_str());
  dir.Touch("fastrtps_port7411");  // same name, new file
  ::close(old_fd);
  const auto run_end = std::chrono::system_clock::now();

  ShmCleanupOptions options;
  options.not_after = run_end - 1h;  // as if the run had ended an hour before these files
  EXPECT_TRUE(RemoveStaleShmFiles(before, options).removed.empty());
  EXPECT_TRUE(dir.Has("fastrtps_port7411"));

  options.not_after = run_end;
  EXPECT_EQ(RemoveStaleShmFiles(before, options).removed,
            std::vector<std::string>{"fastrtps_port7411"});
}

TEST_F(ProcessSupervisorTest, FilesUsedByNamesWhatAChildHasOpen) {
  TempDir dir;
  dir.Touch("fastrtps_0123456789abcdef");
  dir.Touch("fastrtps_port7411");
  ProcessSupervisor sup(Options());
  const pid_t pid = sup.Spawn(
      Sh("c", "exec 3<" + dir.File("fastrtps_0123456789abcdef") + "; echo ready; exec sleep 30"));
  RunUntilLine(sup, "c", "ready");
  EXPECT_EQ(FilesUsedBy({pid}, dir.path()), std::set<std::string>{"fastrtps_0123456789abcdef"});
  EXPECT_EQ(FilesInUseUnder(dir.path()).count("fastrtps_0123456789abcdef"), 1U);
  sup.SignalChild("c", SIGKILL);
  ASSERT_TRUE(sup.WaitFor("c", kWaitLimit));
  EXPECT_TRUE(FilesUsedBy({pid}, dir.path()).empty());
}

TEST(ShmCleanupTest, ADomainIsInUseWhileAPortLockOfItIsHeld) {
  TempDir dir;
  dir.Touch("fastrtps_port7661_el");  // domain 1
  EXPECT_FALSE(ShmDomainInUse(1, dir.path()));
  const int fd = ::open(dir.File("fastrtps_port7661_el").c_str(), O_RDONLY);
  ASSERT_EQ(::flock(fd, LOCK_SH), 0);
  EXPECT_TRUE(ShmDomainInUse(1, dir.path()));
  EXPECT_FALSE(ShmDomainInUse(0, dir.path()));
  ::close(fd);
  EXPECT_FALSE(ShmDomainInUse(1, dir.path()));
}

}  // namespace
}  // namespace mocam::launcher
