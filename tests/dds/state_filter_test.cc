// The admission filter, without DDS: every rejection cause, source binding across restarts,
// and staleness.

#include "common/dds/state_filter.h"

#include <gtest/gtest.h>

#include <limits>

#include "common/dds/identity.h"

namespace mocam::dds {
namespace {

using Clock = StateFilter::Clock;
using std::chrono::milliseconds;

constexpr std::uint64_t kRun = 7;
constexpr milliseconds kStale{200};

core::Scenario TwoRobots() {
  core::Scenario s;
  core::Shadowee p;
  p.id = "p1";
  core::Shadower q;
  q.id = "q1";
  q.chases = 0;
  s.shadowees.push_back(p);
  s.shadowers.push_back(q);
  return s;
}

Guid WriterGuid(std::uint8_t n) {
  Guid g{};
  g.fill(n);
  return g;
}

class StateFilterTest : public ::testing::Test {
 protected:
  StateFilterTest() : filter_(TwoRobots(), {kRun, kStale, {}}) {}

  static RobotStateSample State(const std::string& id, std::uint64_t seq,
                                std::uint64_t incarnation = 1) {
    RobotStateSample s;
    s.robot_id = id;
    s.role = id == "q1" ? RobotRole::kShadower : RobotRole::kShadowee;
    s.run_id = kRun;
    s.incarnation = incarnation;
    s.sequence_number = seq;
    return s;
  }

  // Admits `s` as arriving on `s.robot_id`'s topic from its own agent at t0 + at.
  Admission RunAdmit(const RobotStateSample& s, milliseconds at, Guid writer = WriterGuid(1),
                     std::optional<std::string> sender = std::string("default")) {
    SampleOrigin origin;
    origin.topic_robot_id = s.robot_id;
    origin.sender = sender && *sender == "default" ? AgentParticipantName(s.robot_id) : sender;
    origin.writer = writer;
    origin.received = t0_ + at;
    return filter_.Admit(s, origin);
  }

  StateFilter filter_;
  const Clock::time_point t0_ = Clock::time_point{} + std::chrono::hours(1);
};

TEST_F(StateFilterTest, AdmitsAValidSampleAndBindsItsSource) {
  Admission a = RunAdmit(State("p1", 1), milliseconds(0));
  EXPECT_TRUE(a.accepted());
  EXPECT_TRUE(a.new_source);
  a = RunAdmit(State("p1", 2), milliseconds(10));
  EXPECT_TRUE(a.accepted());
  EXPECT_FALSE(a.new_source);
  EXPECT_EQ(filter_.accepted(), 2u);
  for (std::uint64_t c : filter_.rejected()) EXPECT_EQ(c, 0u);
}

TEST_F(StateFilterTest, RejectsEveryNonFiniteNumber) {
  // Exhaustive: each of the 10 numeric fields, each non-finite value.
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  int n = 0;
  for (int field = 0; field < 10; ++field) {
    for (double v : bad) {
      RobotStateSample s = State("q1", static_cast<std::uint64_t>(100 + n));
      double* targets[] = {&s.t,
                           &s.position.x(),
                           &s.position.y(),
                           &s.velocity.x(),
                           &s.velocity.y(),
                           &s.control.x(),
                           &s.control.y(),
                           &s.r,
                           &s.theta,
                           &s.heading};
      *targets[field] = v;
      const Admission a = RunAdmit(s, milliseconds(n));
      EXPECT_EQ(a.rejected, RejectCause::kNonFinite) << "field " << field << " value " << v;
      ++n;
    }
  }
  EXPECT_EQ(filter_.rejected(RejectCause::kNonFinite), 30u);
  EXPECT_EQ(filter_.accepted(), 0u);
  // A rejected sample is absent input: the robot is still stale.
  EXPECT_TRUE(filter_.IsStale("q1", t0_));
}

TEST_F(StateFilterTest, RejectsWrongRunTopicRobotAndRole) {
  RobotStateSample s = State("p1", 1);
  s.run_id = kRun + 1;
  EXPECT_EQ(RunAdmit(s, milliseconds(0)).rejected, RejectCause::kWrongRun);

  // Robot p1's state arriving on q1's topic.
  SampleOrigin origin{"q1", AgentParticipantName("p1"), WriterGuid(1), t0_};
  EXPECT_EQ(filter_.Admit(State("p1", 1), origin).rejected, RejectCause::kWrongTopic);

  EXPECT_EQ(RunAdmit(State("zz", 1), milliseconds(0)).rejected, RejectCause::kUnknownRobot);

  s = State("p1", 1);
  s.role = RobotRole::kShadower;
  EXPECT_EQ(RunAdmit(s, milliseconds(0)).rejected, RejectCause::kWrongRole);
  s.role = static_cast<RobotRole>(9);
  EXPECT_EQ(RunAdmit(s, milliseconds(0)).rejected, RejectCause::kWrongRole);

  EXPECT_EQ(filter_.rejected(RejectCause::kWrongRun), 1u);
  EXPECT_EQ(filter_.rejected(RejectCause::kWrongTopic), 1u);
  EXPECT_EQ(filter_.rejected(RejectCause::kUnknownRobot), 1u);
  EXPECT_EQ(filter_.rejected(RejectCause::kWrongRole), 2u);
}

TEST_F(StateFilterTest, RejectsAStatePublishedByAnotherRobotsProcess) {
  EXPECT_EQ(
      RunAdmit(State("p1", 1), milliseconds(0), WriterGuid(2), AgentParticipantName("q1")).rejected,
      RejectCause::kWrongSender);
  EXPECT_EQ(RunAdmit(State("p1", 1), milliseconds(0), WriterGuid(2), "mocam/coordinator").rejected,
            RejectCause::kWrongSender);
  EXPECT_EQ(RunAdmit(State("p1", 1), milliseconds(0), WriterGuid(2), std::nullopt).rejected,
            RejectCause::kUnknownSender);
  EXPECT_EQ(filter_.rejected(RejectCause::kWrongSender), 2u);
  EXPECT_EQ(filter_.rejected(RejectCause::kUnknownSender), 1u);
  // None of them bound the robot: its own agent is admitted next.
  EXPECT_TRUE(RunAdmit(State("p1", 1), milliseconds(1)).accepted());
}

TEST_F(StateFilterTest, SequenceMustIncreaseWithinASource) {
  EXPECT_TRUE(RunAdmit(State("p1", 5), milliseconds(0)).accepted());
  EXPECT_EQ(RunAdmit(State("p1", 5), milliseconds(1)).rejected, RejectCause::kOutOfOrder);
  EXPECT_EQ(RunAdmit(State("p1", 4), milliseconds(2)).rejected, RejectCause::kOutOfOrder);
  EXPECT_TRUE(RunAdmit(State("p1", 9), milliseconds(3)).accepted());  // gaps are fine
  EXPECT_EQ(filter_.rejected(RejectCause::kOutOfOrder), 2u);
  // The rejected samples did not refresh the robot.
  EXPECT_EQ(filter_.LastFresh("p1"), t0_ + milliseconds(3));
}

TEST_F(StateFilterTest, SecondSourceIsForeignWhileTheFirstIsAliveAndFresh) {
  EXPECT_TRUE(RunAdmit(State("p1", 10, 1), milliseconds(0), WriterGuid(1)).accepted());
  // A duplicate agent process (new writer, new incarnation), even with a higher sequence.
  EXPECT_EQ(RunAdmit(State("p1", 50, 2), milliseconds(50), WriterGuid(2)).rejected,
            RejectCause::kForeignIncarnation);
  // The same writer claiming another incarnation is just as foreign.
  EXPECT_EQ(RunAdmit(State("p1", 11, 3), milliseconds(60), WriterGuid(1)).rejected,
            RejectCause::kForeignIncarnation);
  EXPECT_TRUE(RunAdmit(State("p1", 11, 1), milliseconds(70), WriterGuid(1)).accepted());
  EXPECT_EQ(filter_.rejected(RejectCause::kForeignIncarnation), 2u);
}

TEST_F(StateFilterTest, RestartedAgentTakesOverOnceTheOldWriterIsLost) {
  EXPECT_TRUE(RunAdmit(State("p1", 100, 1), milliseconds(0), WriterGuid(1)).accepted());
  filter_.OnWriterLost(WriterGuid(1));
  EXPECT_TRUE(filter_.IsStale("p1", t0_ + milliseconds(1)));
  // The restarted process counts from 1 again under a new incarnation.
  const Admission a = RunAdmit(State("p1", 1, 2), milliseconds(5), WriterGuid(2));
  EXPECT_TRUE(a.accepted());
  EXPECT_TRUE(a.new_source);
  EXPECT_FALSE(filter_.IsStale("p1", t0_ + milliseconds(6)));
  EXPECT_TRUE(RunAdmit(State("p1", 2, 2), milliseconds(6), WriterGuid(2)).accepted());
  // The old writer, if it ever speaks again, is now the foreign one.
  EXPECT_EQ(RunAdmit(State("p1", 101, 1), milliseconds(7), WriterGuid(1)).rejected,
            RejectCause::kForeignIncarnation);
}

TEST_F(StateFilterTest, LostWriterThatSpeaksAgainIsFreshAgain) {
  // A cut link that comes back: liveliness was lost, then the same writer publishes again.
  EXPECT_TRUE(RunAdmit(State("p1", 100, 1), milliseconds(0), WriterGuid(1)).accepted());
  filter_.OnWriterLost(WriterGuid(1));
  EXPECT_TRUE(filter_.IsStale("p1", t0_ + milliseconds(1)));
  const Admission back = RunAdmit(State("p1", 101, 1), milliseconds(2000), WriterGuid(1));
  EXPECT_TRUE(back.accepted());
  EXPECT_FALSE(back.new_source);
  EXPECT_FALSE(filter_.IsStale("p1", t0_ + milliseconds(2001)));
  // And it is still the bound source: another one is foreign.
  EXPECT_EQ(RunAdmit(State("p1", 1, 2), milliseconds(2002), WriterGuid(2)).rejected,
            RejectCause::kForeignIncarnation);
}

TEST_F(StateFilterTest, SilentButAliveSourceIsNotReplaced) {
  // A robot waiting in lock-step is silent but alive: an impostor (or a duplicate agent) must
  // not take its place however long the silence lasts; only a lost writer can be replaced.
  EXPECT_TRUE(RunAdmit(State("p1", 100, 1), milliseconds(0), WriterGuid(1)).accepted());
  EXPECT_TRUE(filter_.IsStale("p1", t0_ + kStale + milliseconds(1)));
  EXPECT_EQ(RunAdmit(State("p1", 1, 2), kStale + milliseconds(1), WriterGuid(2)).rejected,
            RejectCause::kForeignIncarnation);
  EXPECT_EQ(RunAdmit(State("p1", 2, 2), 10 * kStale, WriterGuid(2)).rejected,
            RejectCause::kForeignIncarnation);
  EXPECT_TRUE(RunAdmit(State("p1", 101, 1), 10 * kStale, WriterGuid(1)).accepted());
}

TEST_F(StateFilterTest, OnlyTheLossOfABoundSourceIsReported) {
  EXPECT_TRUE(RunAdmit(State("p1", 1), milliseconds(0), WriterGuid(1)).accepted());
  EXPECT_FALSE(filter_.OnWriterLost(WriterGuid(9)));  // an impostor's, never bound
  EXPECT_TRUE(filter_.OnWriterLost(WriterGuid(1)));
}

TEST_F(StateFilterTest, LosingAnUnrelatedWriterChangesNothing) {
  EXPECT_TRUE(RunAdmit(State("p1", 1), milliseconds(0), WriterGuid(1)).accepted());
  filter_.OnWriterLost(WriterGuid(9));
  EXPECT_FALSE(filter_.IsStale("p1", t0_));
}

TEST_F(StateFilterTest, StalenessFollowsTheLastAdmittedArrival) {
  EXPECT_TRUE(filter_.IsStale("p1", t0_));  // nothing admitted yet
  EXPECT_FALSE(filter_.LastFresh("p1").has_value());
  EXPECT_EQ(filter_.StaleRobots(t0_), (std::vector<std::string>{"p1", "q1"}));

  EXPECT_TRUE(RunAdmit(State("p1", 1), milliseconds(0)).accepted());
  EXPECT_FALSE(filter_.IsStale("p1", t0_ + kStale));
  EXPECT_TRUE(filter_.IsStale("p1", t0_ + kStale + milliseconds(1)));
  EXPECT_EQ(filter_.StaleRobots(t0_ + milliseconds(10)), (std::vector<std::string>{"q1"}));

  EXPECT_TRUE(RunAdmit(State("q1", 1), milliseconds(150)).accepted());
  EXPECT_EQ(filter_.StaleRobots(t0_ + milliseconds(250)), (std::vector<std::string>{"p1"}));
  EXPECT_TRUE(filter_.IsStale("nobody", t0_));
  EXPECT_TRUE(filter_.Knows("q1"));
  EXPECT_FALSE(filter_.Knows("nobody"));
}

TEST_F(StateFilterTest, CausesHaveTheWireNames) {
  EXPECT_STREQ(ToString(RejectCause::kNonFinite), "non_finite");
  EXPECT_STREQ(ToString(RejectCause::kForeignIncarnation), "foreign_incarnation");
  EXPECT_STREQ(ToString(RejectCause::kUnknownSender), "unknown_sender");
}

TEST(StateFilter, ExpectedSenderCanBeReplaced) {
  StateFilter::Options options{kRun, kStale, [](const std::string&) { return "mocam/launcher"; }};
  StateFilter filter(TwoRobots(), options);
  RobotStateSample s;
  s.robot_id = "p1";
  s.run_id = kRun;
  s.sequence_number = 1;
  SampleOrigin origin{"p1", std::string("mocam/launcher"), WriterGuid(1), Clock::now()};
  EXPECT_TRUE(filter.Admit(s, origin).accepted());
  origin.sender = AgentParticipantName("p1");
  s.sequence_number = 2;
  EXPECT_EQ(filter.Admit(s, origin).rejected, RejectCause::kWrongSender);
}

TEST(StateFilter, RefusesBadConfiguration) {
  core::Scenario s = TwoRobots();
  EXPECT_THROW(StateFilter(s, {kRun, milliseconds(0), {}}), std::invalid_argument);
  s.shadowers[0].id = "p1";
  EXPECT_THROW(StateFilter(s, {kRun, kStale, {}}), std::invalid_argument);
  s.shadowers[0].id = "bad id";
  EXPECT_THROW(StateFilter(s, {kRun, kStale, {}}), std::invalid_argument);
}

}  // namespace
}  // namespace mocam::dds
