// Publish/subscribe between participants of one process, confined to loopback: the scenario
// reaches a late joiner, states flow with their sender's identity, a state published by the
// wrong process is rejected, and a deleted agent is noticed so a duplicate can take over.

#include <gtest/gtest.h>

#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/dds/conversions.h"
#include "common/dds/identity.h"
#include "common/dds/qos.h"
#include "common/dds/reader.h"
#include "common/dds/state_filter.h"
#include "common/dds/topics.h"
#include "common/dds/writer.h"
#include "tests/dds/dds_test_support.h"
#include "tests/support/paper_scenarios.h"

namespace mocam::dds {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;
using test::Ms;

constexpr milliseconds kTimeout{10000};
constexpr std::uint64_t kRun = 11;

class PubSubTest : public test::ConfinedDdsTest {};

RobotStateSample StateOf(const std::string& id, std::uint64_t seq, std::uint64_t incarnation) {
  RobotStateSample s;
  s.robot_id = id;
  s.role = RobotRole::kShadowee;
  s.run_id = kRun;
  s.incarnation = incarnation;
  s.sequence_number = seq;
  s.step = seq;
  s.t = 0.01 * static_cast<double>(seq);
  s.position = {25.0 - s.t, s.t};
  return s;
}

// Collects admitted and rejected samples of one state topic through a StateFilter.
class FilteredStates {
 public:
  FilteredStates(const core::Scenario& scenario, std::string robot_id)
      : robot_id_(std::move(robot_id)), filter_(scenario, {kRun, milliseconds(500), {}}) {}

  Reader<msg::RobotState>::Callbacks Callbacks() {
    Reader<msg::RobotState>::Callbacks c;
    c.on_sample = [this](const msg::RobotState& m, const SampleMeta& meta) {
      std::lock_guard<std::mutex> lock(mutex_);
      const Admission a = filter_.Admit(FromMessage(m), ToOrigin(meta, robot_id_));
      if (a.accepted()) {
        ++accepted_;
        if (a.new_source) ++new_sources_;
        last_sender_ = meta.sender.value_or("?");
        last_ = FromMessage(m);
      }
      changed_.notify_all();
    };
    c.on_liveliness_changed = [this](const eprosima::fastdds::dds::LivelinessChangedStatus& s,
                                     const Guid&) {
      if (s.not_alive_count_change <= 0) return;
      std::lock_guard<std::mutex> lock(mutex_);
      lost_at_ = Clock::now();
      changed_.notify_all();
    };
    c.on_matched = [this](const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) {
      if (s.current_count_change >= 0) return;
      std::lock_guard<std::mutex> lock(mutex_);
      unmatched_at_ = Clock::now();
      changed_.notify_all();
    };
    c.on_writer_lost = [this](const Guid& writer) {
      std::lock_guard<std::mutex> lock(mutex_);
      filter_.OnWriterLost(writer);
      changed_.notify_all();
    };
    return c;
  }

  // Waits until `pred()` holds (called under the lock); false on timeout.
  template <typename Pred>
  bool WaitUntil(Pred pred, milliseconds timeout = kTimeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return pred(); });
  }

  std::mutex mutex_;
  std::condition_variable changed_;
  std::string robot_id_;
  StateFilter filter_;
  std::size_t accepted_ = 0;
  std::size_t new_sources_ = 0;
  std::string last_sender_;
  RobotStateSample last_;
  std::optional<Clock::time_point> lost_at_;
  std::optional<Clock::time_point> unmatched_at_;
};

core::Scenario OneRobot(const std::string& id) {
  core::Scenario s = testing::PaperScenario1();
  s.shadowees[0].id = id;
  s.shadowers.clear();
  return s;
}

TEST_F(PubSubTest, LateJoiningReaderReceivesTheScenario) {
  auto coordinator = Make("mocam/coordinator", test::kDomainLateJoiner);
  const core::Scenario scenario = test::RichScenario();
  RunSettings run;
  run.run_id = kRun;
  Writer<msg::Scenario> writer(coordinator, std::string(kScenarioTopic), ScenarioQos().writer);
  ASSERT_TRUE(writer.Write(ToMessage(scenario, run)));

  // The agent starts after the scenario was published.
  auto agent = Make(AgentParticipantName("prey_0"), test::kDomainLateJoiner);
  const auto t0 = Clock::now();
  Reader<msg::Scenario> reader(agent, std::string(kScenarioTopic), ScenarioQos().reader);
  std::vector<Reader<msg::Scenario>::Sample> got;
  while (got.empty() && Clock::now() - t0 < kTimeout) {
    reader.WaitForData(milliseconds(100));
    reader.Take(&got);
  }
  ASSERT_EQ(got.size(), 1u);
  std::printf("late joiner received the scenario %.1f ms after creating its reader\n",
              Ms(Clock::now() - t0));
  EXPECT_EQ(got[0].meta.sender, "mocam/coordinator");
  const ScenarioAndRun back = FromMessage(got[0].data);
  EXPECT_EQ(back.run, run);
  EXPECT_EQ(back.scenario.num_robots(), scenario.num_robots());
  EXPECT_EQ(back.scenario.shadowers[3].chases, scenario.shadowers[3].chases);

  // A newer scenario replaces it (keep last 1): a second late joiner sees only the latest.
  run.run_id = kRun + 1;
  ASSERT_TRUE(writer.Write(ToMessage(scenario, run)));
  ASSERT_TRUE(writer.WaitForAcknowledgments(kTimeout));
  auto recorder = Make("mocam/recorder", test::kDomainLateJoiner);
  Reader<msg::Scenario> late(recorder, std::string(kScenarioTopic), ScenarioQos().reader);
  got.clear();
  const auto t1 = Clock::now();
  while (got.empty() && Clock::now() - t1 < kTimeout) {
    late.WaitForData(milliseconds(100));
    late.Take(&got);
  }
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].data.run_id(), kRun + 1);
}

// ProcessStatus has no key: each process's own writer keeps its latest status (keep last 1,
// transient local), and a late reader's one history must hold them all at once. The reader
// takes only after they have arrived, so a history shorter than the number of writers would
// lose statuses.
TEST_F(PubSubTest, LateStatusReaderGetsTheLatestStatusOfEveryProcess) {
  constexpr int kProcesses = 40;
  auto launcher = Make("mocam/launcher", test::kDomainStatusLateJoiner);
  std::vector<std::unique_ptr<Writer<msg::ProcessStatus>>> writers;
  for (int i = 0; i < kProcesses; ++i) {
    writers.push_back(std::make_unique<Writer<msg::ProcessStatus>>(
        launcher, std::string(kProcessStatusTopic), StatusQos(ProcessRole::kAgent).writer));
    msg::ProcessStatus s;
    s.process_name("mocam/agent/p" + std::to_string(i));
    s.run_id(kRun);
    s.state(0);  // PROCESS_JOINED, superseded below
    ASSERT_TRUE(writers.back()->Write(s));
    s.state(2);  // PROCESS_RUNNING
    s.step(static_cast<std::uint64_t>(i));
    ASSERT_TRUE(writers.back()->Write(s));
  }

  auto coordinator = Make("mocam/coordinator", test::kDomainStatusLateJoiner);
  Reader<msg::ProcessStatus> reader(coordinator, std::string(kProcessStatusTopic),
                                    StatusQos(std::nullopt).reader);
  ASSERT_TRUE(reader.WaitForMatched(kProcesses, kTimeout));
  // Held, untaken, in the reader's history: a history of fewer samples never gets there.
  const auto t0 = Clock::now();
  while (reader.get()->get_unread_count() < static_cast<std::uint64_t>(kProcesses) &&
         Clock::now() - t0 < kTimeout) {
    std::this_thread::sleep_for(milliseconds(10));  // polls the condition, no fixed wait
  }
  EXPECT_EQ(reader.get()->get_unread_count(), static_cast<std::uint64_t>(kProcesses));
  std::vector<Reader<msg::ProcessStatus>::Sample> got;
  reader.Take(&got);
  std::map<std::string, std::vector<std::uint64_t>> steps;
  for (const auto& g : got) {
    EXPECT_EQ(g.data.state(), 2) << g.data.process_name().to_string();
    steps[g.data.process_name().to_string()].push_back(g.data.step());
  }
  EXPECT_EQ(got.size(), static_cast<std::size_t>(kProcesses));
  ASSERT_EQ(steps.size(), static_cast<std::size_t>(kProcesses));
  for (int i = 0; i < kProcesses; ++i) {
    EXPECT_EQ(steps["mocam/agent/p" + std::to_string(i)],
              std::vector<std::uint64_t>{static_cast<std::uint64_t>(i)});
  }
}

TEST_F(PubSubTest, StateSamplesFlowWithTheirSenderIdentity) {
  auto coordinator = Make("mocam/coordinator", test::kDomainStateFlow);
  auto agent = Make(AgentParticipantName("r1"), test::kDomainStateFlow);
  FilteredStates states(OneRobot("r1"), "r1");
  Reader<msg::RobotState> reader(coordinator, RobotStateTopic("r1"), RobotStateQos().reader,
                                 states.Callbacks());
  Writer<msg::RobotState> writer(agent, RobotStateTopic("r1"), RobotStateQos().writer);
  ASSERT_TRUE(writer.WaitForMatched(1, kTimeout));
  ASSERT_TRUE(reader.WaitForMatched(1, kTimeout));

  constexpr std::uint64_t kCount = 500;
  const std::uint64_t incarnation = RandomIncarnation();
  const auto t0 = Clock::now();
  for (std::uint64_t seq = 1; seq <= kCount; ++seq) {
    ASSERT_TRUE(writer.Write(ToMessage(StateOf("r1", seq, incarnation))));
    // Paced so that keep-last 32 never overwrites an unacknowledged sample.
    if (seq % 16 == 0) {
      ASSERT_TRUE(writer.WaitForAcknowledgments(kTimeout));
    }
  }
  ASSERT_TRUE(states.WaitUntil([&] { return states.accepted_ == kCount; }))
      << "admitted " << states.accepted_;
  std::printf("%llu states admitted in %.1f ms\n", static_cast<unsigned long long>(kCount),
              Ms(Clock::now() - t0));
  std::lock_guard<std::mutex> lock(states.mutex_);
  EXPECT_EQ(states.last_sender_, "mocam/agent/r1");
  EXPECT_EQ(states.last_, StateOf("r1", kCount, incarnation));
  EXPECT_EQ(states.new_sources_, 1u);
  for (std::uint64_t c : states.filter_.rejected()) EXPECT_EQ(c, 0u);
}

TEST_F(PubSubTest, StateOfOneRobotPublishedByAnotherRobotsProcessIsRejected) {
  auto coordinator = Make("mocam/coordinator", test::kDomainWrongSender);
  auto impostor = Make(AgentParticipantName("r2"), test::kDomainWrongSender);
  FilteredStates states(OneRobot("r1"), "r1");
  Reader<msg::RobotState> reader(coordinator, RobotStateTopic("r1"), RobotStateQos().reader,
                                 states.Callbacks());
  Writer<msg::RobotState> writer(impostor, RobotStateTopic("r1"), RobotStateQos().writer);
  ASSERT_TRUE(writer.WaitForMatched(1, kTimeout));
  ASSERT_TRUE(writer.Write(ToMessage(StateOf("r1", 1, 1))));  // claims to be r1
  ASSERT_TRUE(writer.Write(ToMessage(StateOf("r2", 2, 1))));  // its own id, wrong topic
  ASSERT_TRUE(states.WaitUntil([&] {
    return states.filter_.rejected(RejectCause::kWrongSender) == 1 &&
           states.filter_.rejected(RejectCause::kWrongTopic) == 1;
  }));
  std::lock_guard<std::mutex> lock(states.mutex_);
  EXPECT_EQ(states.accepted_, 0u);
}

TEST_F(PubSubTest, DeletedAgentIsNoticedAndADuplicateTakesOver) {
  auto coordinator = Make("mocam/coordinator", test::kDomainDuplicateAgent);
  FilteredStates states(OneRobot("r1"), "r1");
  Reader<msg::RobotState> reader(coordinator, RobotStateTopic("r1"), RobotStateQos().reader,
                                 states.Callbacks());

  // Two processes claim robot r1 (a restart while the first still runs, or a double launch).
  auto first = LocalParticipant(AgentParticipantName("r1"), test::kDomainDuplicateAgent);
  auto second = Make(AgentParticipantName("r1"), test::kDomainDuplicateAgent);
  auto first_writer = std::make_unique<Writer<msg::RobotState>>(first, RobotStateTopic("r1"),
                                                                RobotStateQos().writer);
  Writer<msg::RobotState> second_writer(second, RobotStateTopic("r1"), RobotStateQos().writer);
  ASSERT_TRUE(reader.WaitForMatched(2, kTimeout));

  ASSERT_TRUE(first_writer->Write(ToMessage(StateOf("r1", 1, 100))));
  ASSERT_TRUE(states.WaitUntil([&] { return states.accepted_ == 1; }));
  ASSERT_TRUE(second_writer.Write(ToMessage(StateOf("r1", 1, 200))));
  ASSERT_TRUE(states.WaitUntil(
      [&] { return states.filter_.rejected(RejectCause::kForeignIncarnation) == 1; }));

  // Delete the first agent's participant; the reader must notice within about the lease.
  const auto t_delete = Clock::now();
  first_writer.reset();
  first.reset();
  ASSERT_TRUE(states.WaitUntil([&] { return states.unmatched_at_ || states.lost_at_; },
                               milliseconds(3000)));
  {
    std::lock_guard<std::mutex> lock(states.mutex_);
    std::printf(
        "deleted agent noticed: unmatched after %s ms, liveliness lost after %s ms\n",
        states.unmatched_at_ ? std::to_string(Ms(*states.unmatched_at_ - t_delete)).c_str() : "-",
        states.lost_at_ ? std::to_string(Ms(*states.lost_at_ - t_delete)).c_str() : "-");
    const auto noticed = states.unmatched_at_ ? *states.unmatched_at_ : *states.lost_at_;
    EXPECT_LT(Ms(noticed - t_delete), 600.0);
  }

  // The duplicate now takes over, as a new source.
  ASSERT_TRUE(second_writer.Write(ToMessage(StateOf("r1", 2, 200))));
  ASSERT_TRUE(states.WaitUntil([&] { return states.accepted_ == 2; }));
  std::lock_guard<std::mutex> lock(states.mutex_);
  EXPECT_EQ(states.new_sources_, 2u);
  EXPECT_EQ(states.last_.incarnation, 200u);
}

// Teams (docs/DDS.md, "Teams"): on one domain, a mocam topic matches only within a team, while
// a ROS 2 robot topic (default partition) matches across teams, as a ROS 2 node would.
TEST_F(PubSubTest, TeamsHearOnlyThemselvesButShareTheRos2Topics) {
  auto team_participant = [&](const std::string& name, const std::string& team) {
    ParticipantOptions options;
    options.profile = Profile::kLocal;
    options.domain_id = test::kDomainTeams;
    options.name = name;
    options.team = team;
    participants_.push_back(Participant::Create(options));
    EXPECT_EQ(participants_.back()->team(), team);
    return participants_.back();
  };
  auto agent = team_participant(AgentParticipantName("r1"), "lab-a");
  auto own_recorder = team_participant("mocam/recorder", "lab-a");
  auto other_recorder = team_participant("mocam/recorder/other", "lab-b");
  Writer<msg::RobotState> state(agent, RobotStateTopic("r1"), RobotStateQos().writer);
  Reader<msg::RobotState> own(own_recorder, RobotStateTopic("r1"), RobotStateQos().reader);
  Reader<msg::RobotState> other(other_recorder, RobotStateTopic("r1"), RobotStateQos().reader);
  Writer<geometry_msgs::msg::Twist> cmd_vel(agent, RobotCmdVelTopic("r1"), CmdVelQos().writer);
  Reader<geometry_msgs::msg::Twist> robot(other_recorder, RobotCmdVelTopic("r1"),
                                          CmdVelQos().reader);
  // The ROS 2 pair matching across the teams shows that the other team's endpoints are
  // discovered; its state reader still matches nothing.
  ASSERT_TRUE(cmd_vel.WaitForMatched(1, kTimeout));
  ASSERT_TRUE(robot.WaitForMatched(1, kTimeout));
  ASSERT_TRUE(state.WaitForMatched(1, kTimeout));
  ASSERT_TRUE(own.WaitForMatched(1, kTimeout));
  ASSERT_TRUE(state.WaitForAcknowledgments(kTimeout));
  ASSERT_TRUE(state.Write(ToMessage(StateOf("r1", 1, RandomIncarnation()))));
  ASSERT_TRUE(state.WaitForAcknowledgments(kTimeout));
  std::vector<Reader<msg::RobotState>::Sample> samples;
  ASSERT_TRUE(own.WaitForData(kTimeout));
  EXPECT_EQ(own.Take(&samples), 1u);
  samples.clear();
  EXPECT_EQ(other.Take(&samples), 0u);
  EXPECT_EQ(other.matched(), 0u);
  EXPECT_EQ(state.matched(), 1u);
}

}  // namespace
}  // namespace mocam::dds
