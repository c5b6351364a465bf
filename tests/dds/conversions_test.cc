// Scenario and robot-state conversions to the wire types and back: exact, also through CDR.
// No participant is created.

#include "common/dds/conversions.h"

#include <fastrtps/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "common/dds/message_types.h"
#include "tests/dds/dds_test_support.h"
#include "tests/support/paper_scenarios.h"

namespace mocam::dds {
namespace {

// Bitwise equality: distinguishes -0.0 from 0.0 and would catch any recomputation.
bool Same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

#define EXPECT_SAME(a, b) EXPECT_TRUE(Same((a), (b))) << #a " = " << (a) << ", " #b " = " << (b)

void ExpectSameVec(const core::Vec2& a, const core::Vec2& b) {
  EXPECT_SAME(a.x(), b.x());
  EXPECT_SAME(a.y(), b.y());
}

void ExpectSameGains(const core::Gains& a, const core::Gains& b) {
  EXPECT_SAME(a.alpha, b.alpha);
  EXPECT_SAME(a.beta, b.beta);
  EXPECT_SAME(a.gamma, b.gamma);
  ExpectSameVec(a.delta, b.delta);
}

void ExpectSameMaxSpeed(const std::optional<double>& a, const std::optional<double>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (a) {
    EXPECT_SAME(*a, *b);
  }
}

template <typename Robot>
void ExpectSameBody(const Robot& a, const Robot& b) {
  EXPECT_EQ(a.kinematics, b.kinematics);
  EXPECT_SAME(a.unicycle.look_ahead, b.unicycle.look_ahead);
  ExpectSameMaxSpeed(a.unicycle.max_turn_rate, b.unicycle.max_turn_rate);
  ExpectSameMaxSpeed(a.unicycle.heading, b.unicycle.heading);
}

void ExpectSameScenario(const core::Scenario& a, const core::Scenario& b) {
  EXPECT_EQ(a.version, b.version);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.source, b.source);
  ASSERT_EQ(a.shadowees.size(), b.shadowees.size());
  for (std::size_t k = 0; k < a.shadowees.size(); ++k) {
    SCOPED_TRACE("shadowee " + std::to_string(k));
    const auto& x = a.shadowees[k];
    const auto& y = b.shadowees[k];
    EXPECT_EQ(x.id, y.id);
    ExpectSameVec(x.initial_position, y.initial_position);
    ExpectSameVec(x.target, y.target);
    EXPECT_SAME(x.target_radius, y.target_radius);
    ExpectSameGains(x.gains, y.gains);
    EXPECT_SAME(x.safety_radius, y.safety_radius);
    ExpectSameMaxSpeed(x.max_speed, y.max_speed);
    ExpectSameBody(x, y);
    EXPECT_EQ(x.observed, y.observed);
  }
  ASSERT_EQ(a.shadowers.size(), b.shadowers.size());
  for (std::size_t j = 0; j < a.shadowers.size(); ++j) {
    SCOPED_TRACE("shadower " + std::to_string(j));
    const auto& x = a.shadowers[j];
    const auto& y = b.shadowers[j];
    EXPECT_EQ(x.id, y.id);
    ExpectSameVec(x.focal_point, y.focal_point);
    EXPECT_EQ(x.chases, y.chases);
    EXPECT_SAME(x.initial_r, y.initial_r);
    EXPECT_SAME(x.initial_theta, y.initial_theta);
    ExpectSameGains(x.gains, y.gains);
    EXPECT_SAME(x.safety_radius, y.safety_radius);
    ExpectSameMaxSpeed(x.max_speed, y.max_speed);
    ExpectSameBody(x, y);
  }
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t l = 0; l < a.obstacles.size(); ++l) {
    EXPECT_EQ(a.obstacles[l].id, b.obstacles[l].id);
    ExpectSameVec(a.obstacles[l].center, b.obstacles[l].center);
    EXPECT_SAME(a.obstacles[l].radius, b.obstacles[l].radius);
  }
  EXPECT_SAME(a.eta, b.eta);
  EXPECT_SAME(a.capture_radius, b.capture_radius);
  EXPECT_EQ(a.integration.method, b.integration.method);
  EXPECT_SAME(a.integration.step_s, b.integration.step_s);
  EXPECT_SAME(a.integration.t_max_s, b.integration.t_max_s);
  EXPECT_SAME(a.integration.record_interval_s, b.integration.record_interval_s);
  EXPECT_SAME(a.integration.abs_tol, b.integration.abs_tol);
  EXPECT_SAME(a.integration.rel_tol, b.integration.rel_tol);
  EXPECT_EQ(a.integration.stop_when_converged, b.integration.stop_when_converged);
  EXPECT_SAME(a.integration.stall_time_s, b.integration.stall_time_s);
  EXPECT_SAME(a.integration.stall_speed, b.integration.stall_speed);
  EXPECT_SAME(a.integration.stall_L_rate, b.integration.stall_L_rate);
  EXPECT_EQ(a.integration.stop_when_stalled, b.integration.stop_when_stalled);
}

// Serialises `m` to CDR and back, as a DataWriter and a DataReader would.
template <typename Msg, typename PubSubType = typename MessageTraits<Msg>::PubSubType>
Msg ThroughCdr(const Msg& m) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      static_cast<std::uint32_t>(type.getSerializedSizeProvider(const_cast<Msg*>(&m))()));
  EXPECT_TRUE(type.serialize(const_cast<Msg*>(&m), &payload));
  Msg out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  return out;
}

RunSettings SomeRun() {
  RunSettings run;
  run.run_id = 0xfedcba9876543210ULL;
  run.mode = RunMode::kRealtime;
  run.control_rate_hz = 33.3;
  run.time_scale = 2.5;
  run.stale_timeout = std::chrono::milliseconds(750);
  run.start_unix_ns = 1796000000123456789LL;
  run.recorded = true;
  return run;
}

TEST(ScenarioConversion, RoundTripIsExact) {
  const core::Scenario s = test::RichScenario();
  const RunSettings run = SomeRun();
  const ScenarioAndRun back = FromMessage(ToMessage(s, run));
  ExpectSameScenario(s, back.scenario);
  EXPECT_EQ(back.run, run);
}

TEST(ScenarioConversion, RoundTripThroughCdrIsExact) {
  const core::Scenario s = test::RichScenario();
  const RunSettings run = SomeRun();
  const ScenarioAndRun back = FromMessage(ThroughCdr(ToMessage(s, run)));
  ExpectSameScenario(s, back.scenario);
  EXPECT_EQ(back.run, run);
}

// A fleet's observed shadowee reaches every process through the published scenario.
TEST(ScenarioConversion, ObservedShadoweeTravels) {
  core::Scenario s = test::RichScenario();
  s.shadowees[1].observed = true;
  const core::Scenario back = FromMessage(ThroughCdr(ToMessage(s, RunSettings{}))).scenario;
  EXPECT_FALSE(back.shadowees[0].observed);
  EXPECT_TRUE(back.shadowees[1].observed);
}

// The rich scenario's differential drives: every key, absent optional keys stay absent.
TEST(ScenarioConversion, UnicycleBodiesTravel) {
  const core::Scenario s = test::RichScenario();
  ASSERT_EQ(s.shadowees[2].kinematics, core::Kinematics::kUnicycle);
  ASSERT_EQ(s.shadowers[1].kinematics, core::Kinematics::kUnicycle);
  const msg::Scenario m = ThroughCdr(ToMessage(s, RunSettings{}));
  EXPECT_EQ(m.shadowees()[0].kinematics(), msg::KINEMATICS_HOLONOMIC);
  EXPECT_EQ(m.shadowees()[2].kinematics(), msg::KINEMATICS_UNICYCLE);
  EXPECT_TRUE(m.shadowees()[2].unicycle().has_max_turn_rate());
  EXPECT_TRUE(m.shadowees()[2].unicycle().has_heading());
  EXPECT_FALSE(m.shadowers()[1].unicycle().has_max_turn_rate());
  EXPECT_FALSE(m.shadowers()[1].unicycle().has_heading());
  const core::Scenario back = FromMessage(m).scenario;
  EXPECT_SAME(*back.shadowees[2].unicycle.heading, -0.0);
  EXPECT_FALSE(back.shadowers[1].unicycle.max_turn_rate.has_value());
  EXPECT_FALSE(back.shadowers[1].unicycle.heading.has_value());
  EXPECT_SAME(*back.shadowers[3].unicycle.heading, std::nextafter(M_PI, 0.0));
}

TEST(ScenarioConversion, PaperScenariosRoundTrip) {
  for (const core::Scenario& s : {testing::PaperScenario1(), testing::PaperScenario2()}) {
    SCOPED_TRACE(s.name);
    const ScenarioAndRun back = FromMessage(ThroughCdr(ToMessage(s, RunSettings{})));
    ExpectSameScenario(s, back.scenario);
    EXPECT_EQ(back.run, RunSettings{});
  }
}

TEST(ScenarioConversion, ChasesTravelsAsTheShadoweeId) {
  const core::Scenario s = test::RichScenario();
  const msg::Scenario m = ToMessage(s, RunSettings{});
  EXPECT_EQ(m.shadowers()[2].chases().to_string(), "prey_2");
  EXPECT_EQ(m.shadowers()[3].chases().to_string(), "prey_0");
}

TEST(ScenarioConversion, RefusesWhatTheWireCannotCarry) {
  core::Scenario s = testing::PaperScenario1();
  s.shadowers[0].chases = 1;  // out of range
  EXPECT_THROW(ToMessage(s, RunSettings{}), ConversionError);
  s.shadowers[0].chases = -1;
  EXPECT_THROW(ToMessage(s, RunSettings{}), ConversionError);

  s = testing::PaperScenario1();
  s.shadowees[0].id = std::string(64, 'a');  // exactly the bound: fine
  EXPECT_NO_THROW(ToMessage(s, RunSettings{}));
  s.shadowees[0].id = std::string(65, 'a');  // fixed_string would truncate silently
  try {
    ToMessage(s, RunSettings{});
    FAIL() << "expected ConversionError";
  } catch (const ConversionError& e) {
    EXPECT_NE(std::string(e.what()).find("shadowees[0].id"), std::string::npos) << e.what();
  }

  RunSettings run;
  run.stale_timeout = std::chrono::milliseconds(std::int64_t{1} << 33);
  EXPECT_THROW(ToMessage(testing::PaperScenario1(), run), ConversionError);
}

TEST(ScenarioConversion, RefusesMessagesThatDescribeNoModel) {
  msg::Scenario m = ToMessage(testing::PaperScenario1(), RunSettings{});
  msg::Scenario bad = m;
  bad.shadowers()[0].chases("nobody");
  EXPECT_THROW(FromMessage(bad), ConversionError);
  bad = m;
  bad.mode(7);
  EXPECT_THROW(FromMessage(bad), ConversionError);
  bad = m;
  bad.integration().method(9);
  EXPECT_THROW(FromMessage(bad), ConversionError);
  bad = m;
  bad.shadowers()[0].kinematics(2);
  try {
    FromMessage(bad);
    FAIL() << "expected ConversionError";
  } catch (const ConversionError& e) {
    EXPECT_NE(std::string(e.what()).find("shadowers[0].kinematics = 2"), std::string::npos)
        << e.what();
  }
  bad = m;
  bad.shadowees()[0].kinematics(255);
  EXPECT_THROW(FromMessage(bad), ConversionError);
}

RobotStateSample SomeState() {
  RobotStateSample s;
  s.robot_id = "hunter3";
  s.role = RobotRole::kShadower;
  s.run_id = 42;
  s.incarnation = 0x0123456789abcdefULL;
  s.sequence_number = 77;
  s.step = 1234;
  s.stage = 2;
  s.t = 12.34;
  s.position = {1.0 / 3.0, -0.0};
  s.velocity = {std::numeric_limits<double>::denorm_min(), -7.5};
  s.control = {1e300, -1e-300};
  s.r = 9.875;
  s.theta = -M_PI;
  s.heading = std::nextafter(M_PI, 4.0);
  s.stamp_unix_ns = -5;
  s.health = Health::kHoldingStale;
  s.reason = "peer prey_1 stale (612 ms)";
  return s;
}

TEST(RobotStateConversion, RoundTripIsExact) {
  const RobotStateSample s = SomeState();
  const RobotStateSample back = FromMessage(ThroughCdr(ToMessage(s)));
  EXPECT_EQ(back, s);
  EXPECT_SAME(back.position.y(), -0.0);
}

TEST(RobotStateConversion, NonFiniteValuesSurviveTheWireForTheFilterToReject) {
  RobotStateSample s = SomeState();
  s.t = std::numeric_limits<double>::quiet_NaN();
  s.r = std::numeric_limits<double>::infinity();
  s.heading = -std::numeric_limits<double>::infinity();
  const RobotStateSample back = FromMessage(ThroughCdr(ToMessage(s)));
  EXPECT_TRUE(std::isnan(back.t));
  EXPECT_TRUE(std::isinf(back.r));
  EXPECT_TRUE(std::isinf(back.heading));
}

TEST(RobotStateConversion, OutOfRangeEnumsAreKept) {
  msg::RobotState m = ToMessage(SomeState());
  m.role(9);
  m.health(200);
  const RobotStateSample back = FromMessage(m);
  EXPECT_EQ(static_cast<int>(back.role), 9);
  EXPECT_EQ(static_cast<int>(back.health), 200);
}

TEST(RobotStateConversion, RefusesOverlongStrings) {
  RobotStateSample s = SomeState();
  s.reason = std::string(129, 'x');
  EXPECT_THROW(ToMessage(s), ConversionError);
  s.reason = std::string(128, 'x');
  EXPECT_NO_THROW(ToMessage(s));
  s.robot_id = std::string(65, 'r');
  EXPECT_THROW(ToMessage(s), ConversionError);
}

// The runtime form of a state: ToMessage(scenario, sample, lockstep) and ToRobotSample are the
// one mapping between the wire and runtime::RobotSample.
runtime::RobotSample SomeRuntimeSample(int robot, int stage) {
  runtime::RobotSample s;
  s.robot = robot;
  s.step = 4321;
  s.stage = stage;
  s.t_s = 43.21;
  s.position = {1.0 / 7.0, -0.0};
  s.velocity = {std::numeric_limits<double>::denorm_min(), 2.5};
  s.input = {-1e300, 1e-300};
  s.r = 3.25;
  s.theta = 0.5;
  s.heading = -2.0 / 3.0;
  return s;
}

void ExpectSameSample(const runtime::RobotSample& a, const runtime::RobotSample& b) {
  EXPECT_EQ(a.robot, b.robot);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.stage, b.stage);
  EXPECT_SAME(a.t_s, b.t_s);
  ExpectSameVec(a.position, b.position);
  ExpectSameVec(a.velocity, b.velocity);
  ExpectSameVec(a.input, b.input);
  EXPECT_SAME(a.r, b.r);
  EXPECT_SAME(a.theta, b.theta);
  EXPECT_SAME(a.heading, b.heading);
}

TEST(RobotSampleConversion, NamesTheRobotAndItsRoleFromTheScenario) {
  const core::Scenario scenario = testing::PaperScenario1();
  ASSERT_EQ(scenario.num_robots(), 2);
  for (int robot = 0; robot < scenario.num_robots(); ++robot) {
    const msg::RobotState m = ToMessage(scenario, SomeRuntimeSample(robot, 0), false);
    EXPECT_EQ(m.robot_id().to_string(),
              robot == 0 ? scenario.shadowees[0].id : scenario.shadowers[0].id);
    EXPECT_EQ(m.role(), robot == 0 ? msg::ROLE_SHADOWEE : msg::ROLE_SHADOWER);
    // The header is the writer's to fill.
    EXPECT_EQ(m.run_id(), 0u);
    EXPECT_EQ(m.sequence_number(), 0u);
    EXPECT_EQ(m.reason().size(), 0u);
  }
}

TEST(RobotSampleConversion, RoundTripIsExactInBothModes) {
  const core::Scenario scenario = testing::PaperScenario1();
  for (int stage = 0; stage < 4; ++stage) {
    const runtime::RobotSample s = SomeRuntimeSample(1, stage);
    const msg::RobotState m = ThroughCdr(ToMessage(scenario, s, /*lockstep=*/true));
    EXPECT_EQ(m.stage(), stage);
    ExpectSameSample(ToRobotSample(m, 1), s);
    // The admission filter's view of the same message carries the same numbers.
    const RobotStateSample wire = FromMessage(m);
    EXPECT_SAME(wire.t, s.t_s);
    ExpectSameVec(wire.control, s.input);
    EXPECT_SAME(wire.heading, s.heading);
  }
  // Real time: every sample is a committed state on the wire, stage 0 in the runtime.
  const runtime::RobotSample s = SomeRuntimeSample(0, 0);
  const msg::RobotState m = ThroughCdr(ToMessage(scenario, s, /*lockstep=*/false));
  EXPECT_EQ(m.stage(), kStageCommitted);
  ExpectSameSample(ToRobotSample(m, 0), s);
}

TEST(RejectCountsConversion, RoundTrip) {
  RejectCounts c{};
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = 100 + i;
  EXPECT_EQ(
      FromMessage(ThroughCdr<msg::RejectCounters, msg::RejectCountersPubSubType>(ToMessage(c))), c);
}

}  // namespace
}  // namespace mocam::dds
