// `mocam summary BAG` rebuilds a run's files equal byte for byte to those the recorder's logic
// writes live: a lock-step run of the paper's scenario 1 (two robots over an in-memory bus of
// LockstepSessions), its messages fed once to RunRecording as the live recorder would, once
// written to a bag (BagWriter, CDR) and rebuilt by RunFromBag. No participant.

#include "services/dds/run_from_bag.h"

#include <gtest/gtest.h>

#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "common/bag/bag.h"
#include "common/dds/cdr_codec.h"
#include "common/dds/conversions.h"
#include "common/dds/identity.h"
#include "common/dds/topics.h"
#include "common/io/run_directory.h"
#include "common/runtime/lockstep_session.h"
#include "services/dds/run_recording.h"
#include "services/dds/wait_for_scenario.h"
#include "tests/support/paper_scenarios.h"

namespace mocam::services {
namespace {

namespace fs = std::filesystem;
using Clock = RunRecording::Clock;
using std::chrono::milliseconds;

constexpr std::uint64_t kRunId = 77;

/// One message of the run as the recorder receives it: its ROS topic and its arrival.
struct Received {
  std::string topic;
  InboxEvent event;
  Clock::time_point at;
};

/// The run: scenario, START, every committed state of every robot, DONE, 1 ms apart.
std::vector<Received> LockstepRun(const core::Scenario& scenario) {
  dds::RunSettings settings;
  settings.run_id = kRunId;
  settings.recorded = true;
  std::vector<Received> run;
  Clock::time_point at = Clock::time_point(std::chrono::hours(1));
  const auto next = [&] { return at += milliseconds(1); };
  run.push_back({"/mocam/scenario", dds::ToMessage(scenario, settings), next()});
  const auto control = [&](std::uint8_t command, double t, const char* reason) {
    msg::RunControl c;
    c.run_id(kRunId);
    c.command(command);
    c.t(t);
    c.reason(reason);
    run.push_back({"/mocam/run_control", c, next()});
  };
  control(msg::COMMAND_START, 0.0, "");

  const core::LyapunovFunction L(scenario);
  std::deque<runtime::RobotSample> queue;
  std::vector<std::unique_ptr<runtime::LockstepSession>> sessions;
  for (int i = 0; i < L.num_robots(); ++i) {
    sessions.push_back(std::make_unique<runtime::LockstepSession>(
        L, i, /*recorded=*/false, milliseconds(500),
        [&queue](const runtime::RobotSample& s) {
          queue.push_back(s);
          return true;
        },
        [](int robot) { return "robot" + std::to_string(robot); }));
  }
  const Clock::time_point t0 = at;
  for (auto& s : sessions) s->Start(std::nullopt, t0);
  std::vector<std::uint64_t> sequence(sessions.size(), 0);
  double t_end = 0.0;
  while (!queue.empty()) {
    const runtime::RobotSample s = queue.front();
    queue.pop_front();
    for (std::size_t i = 0; i < sessions.size(); ++i) {
      if (static_cast<int>(i) == s.robot) continue;
      sessions[i]->Receive(s, 0);
      sessions[i]->Advance(t0);
    }
    if (s.stage != 0) continue;  // stages go on the stage topic, which the recorder reads not
    StateArrival a;
    a.data = dds::ToMessage(scenario, s, /*lockstep=*/true);
    a.data.run_id(kRunId);
    a.data.incarnation(1);
    a.data.sequence_number(++sequence[static_cast<std::size_t>(s.robot)]);
    a.topic_robot_id = a.data.robot_id().to_string();
    // As the live reader tells them: the agent's participant, one writer per robot.
    a.meta.sender = dds::AgentParticipantName(a.topic_robot_id);
    a.meta.writer[0] = static_cast<std::uint8_t>(1 + s.robot);
    a.meta.received = next();
    run.push_back({"/mocam/robot/" + a.topic_robot_id + "/state", a, a.meta.received});
    t_end = std::max(t_end, s.t_s);
  }
  control(msg::COMMAND_DONE, t_end, "t_max");
  return run;
}

bag::Topic TopicOf(const std::string& name, const std::string& type) {
  bag::Topic t;
  t.name = name;
  t.type = type;
  return t;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class RunFromBagTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("mocam_run_from_bag_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static core::Scenario ShortScenario() {
    core::Scenario s = testing::PaperScenario1();
    s.integration.t_max_s = 400 * s.integration.step_s;
    s.integration.stop_when_converged = false;
    return s;
  }

  /// The live recorder's way: every event at its arrival, Advance after each, then idle
  /// wake-ups until the recording ends.
  static void RecordLive(const std::vector<Received>& run, const fs::path& out) {
    const auto* scenario = std::get_if<msg::Scenario>(&run.front().event);
    ASSERT_NE(scenario, nullptr);
    fs::create_directories(out);
    RunRecording rec({out.string(), false}, CheckedRunOfScenario(*scenario), run.front().at);
    Clock::time_point now = run.front().at;
    for (std::size_t i = 1; i < run.size(); ++i) {
      now = run[i].at;
      rec.OnEvent(run[i].event, now);
      rec.Advance(now);
    }
    for (int k = 0; k < 100 && !rec.ended(); ++k) rec.Advance(now += RunRecording::kIdleWake);
    ASSERT_TRUE(rec.ended());
    rec.Finish("");
  }

  static void WriteBag(const std::vector<Received>& run, const fs::path& bag_dir) {
    bag::BagWriter writer(bag_dir);
    std::map<std::string, int> topics;
    for (const Received& r : run) {
      std::vector<std::uint8_t> cdr;
      std::string type;
      if (const auto* s = std::get_if<msg::Scenario>(&r.event)) {
        cdr = dds::ToCdr(*s);
        type = "mocam/msg/Scenario";
      } else if (const auto* c = std::get_if<msg::RunControl>(&r.event)) {
        cdr = dds::ToCdr(*c);
        type = "mocam/msg/RunControl";
      } else {
        cdr = dds::ToCdr(std::get<StateArrival>(r.event).data);
        type = "mocam/msg/RobotState";
      }
      auto [it, added] = topics.emplace(r.topic, 0);
      if (added) it->second = writer.AddTopic(TopicOf(r.topic, type), {type, "ros2msg", "", ""});
      const auto ns =
          std::chrono::duration_cast<std::chrono::nanoseconds>(r.at.time_since_epoch()).count();
      writer.Write(it->second, ns, ns, cdr.data(), cdr.size());
    }
    writer.Close();
  }

  fs::path dir_;
};

TEST_F(RunFromBagTest, LockstepRunRebuiltEqualsTheLiveFiles) {
  const std::vector<Received> run = LockstepRun(ShortScenario());
  ASSERT_GT(run.size(), 400u);
  RecordLive(run, dir_ / "live");
  WriteBag(run, dir_ / "bag");
  ASSERT_EQ(RunFromBag({(dir_ / "bag").string(), (dir_ / "rebuilt").string(), false}), 0);
  for (const char* f : {io::kTraceFileName, io::kSummaryFileName, io::kScenarioFileName}) {
    const std::string live = Slurp(dir_ / "live" / f);
    EXPECT_FALSE(live.empty()) << f;
    EXPECT_EQ(live, Slurp(dir_ / "rebuilt" / f)) << f << " differs";
  }
  // The run was recorded to its end: the rows every record interval, to t_max.
  const std::string summary = Slurp(dir_ / "live" / io::kSummaryFileName);
  EXPECT_NE(summary.find("\"stop_reason\": \"t_max\""), std::string::npos) << summary;
}

// A reliable reader delivers a writer's samples in order, a repaired one late: its receive time
// is later than those of the samples delivered after it. The bag orders by receive time; the
// rebuild restores the writer's order (bag_order.h) and equals the live files still.
TEST_F(RunFromBagTest, ASampleRepairedLateKeepsItsPlace) {
  const std::vector<Received> run = LockstepRun(ShortScenario());
  RecordLive(run, dir_ / "live");
  std::vector<Received> bagged = run;
  int moved = 0;
  for (std::size_t i = 10; i + 4 < bagged.size() && moved < 5; i += 40) {
    if (bagged[i].topic.find("/state") == std::string::npos) continue;
    // Received after the next three messages (its robot's next state among them).
    bagged[i].at = bagged[i + 3].at + milliseconds(1) / 2;
    ++moved;
  }
  ASSERT_EQ(moved, 5);
  WriteBag(bagged, dir_ / "bag");
  ASSERT_EQ(RunFromBag({(dir_ / "bag").string(), (dir_ / "rebuilt").string(), false}), 0);
  for (const char* f : {io::kTraceFileName, io::kSummaryFileName}) {
    EXPECT_EQ(Slurp(dir_ / "live" / f), Slurp(dir_ / "rebuilt" / f)) << f << " differs";
  }
}

TEST_F(RunFromBagTest, ABagCutBeforeTheEndSaysSo) {
  std::vector<Received> run = LockstepRun(ShortScenario());
  run.resize(run.size() / 2);  // a killed recorder's bag: no DONE, half the steps
  WriteBag(run, dir_ / "bag");
  ASSERT_EQ(RunFromBag({(dir_ / "bag").string(), (dir_ / "rebuilt").string(), false}), 0);
  const std::string summary = Slurp(dir_ / "rebuilt" / io::kSummaryFileName);
  EXPECT_NE(summary.find("the bag ends before the run did"), std::string::npos) << summary;
}

TEST_F(RunFromBagTest, BadBagsAreRefusedWithStatus2) {
  EXPECT_EQ(RunFromBag({(dir_ / "missing").string(), (dir_ / "out").string(), false}), 2);
  // A bag with no /mocam/scenario is not a mocam run's.
  {
    bag::BagWriter writer(dir_ / "strings");
    const int t = writer.AddTopic(TopicOf("/chatter", "std_msgs/msg/String"),
                                  {"std_msgs/msg/String", "ros2msg", "string data", ""});
    const std::uint8_t hello[] = {0, 1, 0, 0, 3, 0, 0, 0, 'h', 'i', 0, 0};
    writer.Write(t, 1, 1, hello, sizeof hello);
  }
  EXPECT_EQ(RunFromBag({(dir_ / "strings").string(), (dir_ / "out").string(), false}), 2);
}

}  // namespace
}  // namespace mocam::services
