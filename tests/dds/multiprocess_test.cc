// Two processes: a killed agent (SIGKILL) is noticed through liveliness and deadline, what it
// leaves in /dev/shm is reported and removed, and its restart (new incarnation) takes over.
// Readiness is waited on (samples admitted), never slept for.

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <condition_variable>
#include <cstdio>
#include <functional>
#include <mutex>

#include "common/dds/conversions.h"
#include "common/dds/identity.h"
#include "common/dds/qos.h"
#include "common/dds/reader.h"
#include "common/dds/state_filter.h"
#include "common/dds/topics.h"
#include "common/dds/writer.h"
#include "tests/dds/dds_test_support.h"
#include "tests/support/paper_scenarios.h"

extern char** environ;

namespace mocam::dds {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;
using test::Ms;

constexpr milliseconds kTimeout{15000};
constexpr std::uint64_t kRun = 5;

// A child process in its own process group, killed (group-wide) if still running at the end.
// `program` is looked up in PATH unless it contains a slash.
class ChildProcess {
 public:
  explicit ChildProcess(std::vector<std::string> args, std::string program = MOCAM_DDS_TEST_CHILD) {
    std::vector<char*> argv;
    argv.push_back(program.data());
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, 0);
    if (posix_spawnp(&pid_, program.c_str(), nullptr, &attr, argv.data(), environ) != 0) {
      pid_ = -1;
    }
    posix_spawnattr_destroy(&attr);
  }
  ~ChildProcess() {
    if (pid_ > 0) {
      kill(-pid_, SIGKILL);
      Wait();
    }
  }
  pid_t pid() const { return pid_; }
  void Signal(int sig) { kill(pid_, sig); }
  // Waits for the child; its exit status (or 128 + signal).
  int Wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  pid_t pid_ = -1;
};

std::vector<std::string> PublisherArgs() {
  return {"publish", "--domain", std::to_string(test::kDomainKillAndRestart),
          "--robot", "r1",       "--period-ms",
          "10",      "--run-id", std::to_string(kRun)};
}

class MultiProcessTest : public test::ConfinedDdsTest {};

TEST_F(MultiProcessTest, KilledAgentIsNoticedAndItsRestartTakesOver) {
  core::Scenario scenario = testing::PaperScenario1();
  scenario.shadowees[0].id = "r1";
  scenario.shadowers.clear();

  std::mutex mutex;
  std::condition_variable changed;
  StateFilter filter(scenario, {kRun, milliseconds(500), {}});
  std::map<std::uint64_t, std::size_t> admitted;  // by incarnation
  std::size_t new_sources = 0;
  std::uint64_t latest_incarnation = 0;
  std::optional<Clock::time_point> lost_at, deadline_at, first_new_at;
  Reader<msg::RobotState>::Callbacks callbacks;
  callbacks.on_sample = [&](const msg::RobotState& m, const SampleMeta& meta) {
    std::lock_guard<std::mutex> lock(mutex);
    const Admission a = filter.Admit(FromMessage(m), ToOrigin(meta, "r1"));
    if (!a.accepted()) return;
    ++admitted[m.incarnation()];
    if (a.new_source) {
      ++new_sources;
      latest_incarnation = m.incarnation();
      first_new_at = meta.received;
    }
    changed.notify_all();
  };
  callbacks.on_writer_lost = [&](const Guid& writer) {
    std::lock_guard<std::mutex> lock(mutex);
    filter.OnWriterLost(writer);
    if (!lost_at) lost_at = Clock::now();
    changed.notify_all();
  };
  callbacks.on_deadline_missed = [&](const eprosima::fastdds::dds::RequestedDeadlineMissedStatus&) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!deadline_at) deadline_at = Clock::now();
  };
  auto wait_until = [&](auto pred) {
    std::unique_lock<std::mutex> lock(mutex);
    return changed.wait_for(lock, kTimeout, pred);
  };

  auto coordinator = Make("mocam/coordinator", test::kDomainKillAndRestart);
  auto reader = std::make_unique<Reader<msg::RobotState>>(coordinator, RobotStateTopic("r1"),
                                                          RobotStateQos().reader, callbacks);

  // First agent process: wait until its samples are admitted.
  ChildProcess first(PublisherArgs());
  ASSERT_GT(first.pid(), 0);
  ASSERT_TRUE(wait_until([&] { return new_sources == 1 && admitted[latest_incarnation] >= 20; }));
  const std::set<std::string> child_shm = test::ShmFilesUsedBy(first.pid());
  // Whatever happens below, remove what the killed process leaves (after our participant is
  // deleted, since it maps some of those files too); the test reports it at the end.
  std::set<std::string> killed_left;
  struct AtExit {
    std::function<void()> run;
    ~AtExit() { run(); }
  } remove_leftovers{[&] {
    reader.reset();
    participants_.clear();
    killed_left = test::ExistingShmFiles(child_shm);
    for (const auto& n : killed_left) unlink(("/dev/shm/" + n).c_str());
  }};
  const std::vector<std::string> child_sockets = test::UdpSocketsOf(first.pid());
  EXPECT_FALSE(child_sockets.empty());
  for (const auto& s : child_sockets) EXPECT_EQ(s.rfind("127.0.0.1:", 0), 0u) << s;

  // SIGKILL: no goodbye; only liveliness (500 ms lease) and the deadline can tell.
  {
    std::lock_guard<std::mutex> lock(mutex);
    deadline_at.reset();
  }
  const auto t_kill = Clock::now();
  first.Signal(SIGKILL);
  EXPECT_EQ(first.Wait(), 128 + SIGKILL);
  ASSERT_TRUE(wait_until([&] { return lost_at.has_value(); }));
  {
    std::lock_guard<std::mutex> lock(mutex);
    const double lost_ms = Ms(*lost_at - t_kill);
    std::printf("SIGKILLed agent: liveliness lost after %.1f ms, first deadline miss after %s ms\n",
                lost_ms, deadline_at ? std::to_string(Ms(*deadline_at - t_kill)).c_str() : "-");
    EXPECT_LT(lost_ms, 1000.0);
    EXPECT_TRUE(filter.IsStale("r1", Clock::now()));
  }

  // Restart: a new process, a new incarnation, takes over at once.
  const auto t_restart = Clock::now();
  ChildProcess second(PublisherArgs());
  ASSERT_GT(second.pid(), 0);
  ASSERT_TRUE(wait_until([&] { return new_sources == 2; }));
  ASSERT_TRUE(wait_until([&] { return admitted[latest_incarnation] >= 20; }));
  {
    std::lock_guard<std::mutex> lock(mutex);
    std::printf("restarted agent admitted %.1f ms after its spawn\n",
                Ms(*first_new_at - t_restart));
    for (std::uint64_t c : filter.rejected()) EXPECT_EQ(c, 0u);
  }

  // A clean stop (SIGTERM → participant deleted) leaves nothing of its own in /dev/shm.
  const std::set<std::string> second_shm = test::ShmFilesUsedBy(second.pid());
  second.Signal(SIGTERM);
  EXPECT_EQ(second.Wait(), 0);

  // Delete our side too, then look at what the two agents left.
  remove_leftovers.run();
  remove_leftovers.run = [] {};
  // Fast DDS does not unlink a port whose file another process (here this one, which sent to
  // it) has open when its listener closes; the restarted agent has a port of its own (it picks
  // a participant id away from the killed one's port, participant_id.h), so that file stays
  // and is the supervisor's to remove (the launcher does). Its segment must be gone.
  std::set<std::string> second_left;
  for (const auto& n : test::ExistingShmFiles(second_shm)) {
    const bool port = n.rfind("fastrtps_port", 0) == 0 || n.rfind("sem.fastrtps_port", 0) == 0;
    std::printf("left by the cleanly stopped agent: %s%s\n", n.c_str(),
                port ? " (a port another process had open; removed)" : "");
    if (port) {
      unlink(("/dev/shm/" + n).c_str());
    } else {
      second_left.insert(n);
    }
  }
  EXPECT_TRUE(second_left.empty());
  std::printf("left in /dev/shm by the SIGKILLed agent (%zu of the %zu files it used), removed:\n",
              killed_left.size(), child_shm.size());
  for (const auto& n : killed_left) std::printf("  %s\n", n.c_str());
  EXPECT_TRUE(test::ExistingShmFiles(child_shm).empty());
}

TEST_F(MultiProcessTest, ThousandStatesReachAnotherProcessInOrder) {
  auto coordinator = Make("mocam/coordinator", test::kDomainKillAndRestart + 10);
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t received = 0, in_order = 0;
  std::uint64_t last = 0;
  Reader<msg::RobotState>::Callbacks callbacks;
  callbacks.on_sample = [&](const msg::RobotState& m, const SampleMeta& meta) {
    std::lock_guard<std::mutex> lock(mutex);
    ++received;
    if (m.sequence_number() == last + 1 && meta.sender == "mocam/agent/r1") ++in_order;
    last = m.sequence_number();
    changed.notify_all();
  };
  Reader<msg::RobotState> reader(coordinator, RobotStateTopic("r1"), RobotStateQos().reader,
                                 callbacks);
  const auto t0 = Clock::now();
  ChildProcess child({"publish", "--domain", std::to_string(test::kDomainKillAndRestart + 10),
                      "--robot", "r1", "--period-ms", "1", "--count", "1000", "--wait-readers",
                      "1"});
  ASSERT_GT(child.pid(), 0);
  EXPECT_EQ(child.Wait(), 0);
  std::unique_lock<std::mutex> lock(mutex);
  ASSERT_TRUE(changed.wait_for(lock, kTimeout, [&] { return received == 1000; }))
      << "received " << received;
  std::printf("1000 states from another process in %.1f ms (including its start)\n",
              Ms(Clock::now() - t0));
  EXPECT_EQ(in_order, 1000u);
}

TEST_F(MultiProcessTest, DiscoveryServerClientsExchangeStatesOnLoopback) {
  if (system("command -v fast-discovery-server > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "fast-discovery-server (fastdds-tools) is not installed";
  }
  // A server confined to 127.0.0.1 (the host profile of deploy/profiles/discovery-server.xml),
  // on a port of this test's own.
  const int port = 11800 + test::kDomainDiscoveryServer;
  ChildProcess server(
      {"-x", "mocam.discovery_server.host@" MOCAM_DDS_PROFILES_SOURCE_DIR "/discovery-server.xml",
       "-l", "127.0.0.1", "-p", std::to_string(port)},
      "fast-discovery-server");
  ASSERT_GT(server.pid(), 0);

  auto make_client = [&](const std::string& name) {
    ParticipantOptions options;
    options.profile = Profile::kDiscoveryServer;
    options.discovery_server = "127.0.0.1:" + std::to_string(port);
    options.domain_id = test::kDomainDiscoveryServer;
    options.name = name;
    participants_.push_back(Participant::Create(options));
    return participants_.back();
  };
  const auto t0 = Clock::now();
  auto coordinator = make_client("mocam/coordinator");
  auto agent = make_client(AgentParticipantName("r1"));

  std::mutex mutex;
  std::condition_variable changed;
  std::size_t received = 0;
  std::string sender;
  Reader<msg::RobotState>::Callbacks callbacks;
  callbacks.on_sample = [&](const msg::RobotState&, const SampleMeta& meta) {
    std::lock_guard<std::mutex> lock(mutex);
    ++received;
    sender = meta.sender.value_or("?");
    changed.notify_all();
  };
  {
    // A discovery server (v2) tells a client only about participants it shares a topic with:
    // readiness is the endpoints matching, not the participant names.
    Reader<msg::RobotState> reader(coordinator, RobotStateTopic("r1"), RobotStateQos().reader,
                                   callbacks);
    Writer<msg::RobotState> writer(agent, RobotStateTopic("r1"), RobotStateQos().writer);
    ASSERT_TRUE(writer.WaitForMatched(1, kTimeout));
    ASSERT_TRUE(reader.WaitForMatched(1, kTimeout));
    std::printf("clients of the discovery server matched after %.1f ms\n", Ms(Clock::now() - t0));
    RobotStateSample s;
    s.robot_id = "r1";
    for (std::uint64_t seq = 1; seq <= 10; ++seq) {
      s.sequence_number = seq;
      ASSERT_TRUE(writer.Write(ToMessage(s)));
    }
    std::unique_lock<std::mutex> lock(mutex);
    ASSERT_TRUE(changed.wait_for(lock, kTimeout, [&] { return received == 10; }));
    EXPECT_EQ(sender, "mocam/agent/r1");
  }
  for (const std::string& socket : test::UdpSocketsOf(server.pid())) {
    EXPECT_EQ(socket.rfind("127.0.0.1:", 0), 0u) << "server socket " << socket;
  }
  server.Signal(SIGTERM);
  server.Wait();
}

}  // namespace
}  // namespace mocam::dds
