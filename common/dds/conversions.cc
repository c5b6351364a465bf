#include "common/dds/conversions.h"

#include <limits>
#include <map>
#include <string>

#include "common/core/robot_ids.h"

namespace mocam::dds {

// The plain enums must carry the IDL constants' values.
static_assert(static_cast<std::uint8_t>(RobotRole::kShadowee) == msg::ROLE_SHADOWEE);
static_assert(static_cast<std::uint8_t>(RobotRole::kShadower) == msg::ROLE_SHADOWER);
static_assert(kStageCommitted == msg::STAGE_COMMITTED);
static_assert(static_cast<std::uint8_t>(Health::kOk) == msg::HEALTH_OK);
static_assert(static_cast<std::uint8_t>(Health::kHoldingStale) == msg::HEALTH_HOLDING_STALE);
static_assert(static_cast<std::uint8_t>(RunMode::kLockstep) == msg::MODE_LOCKSTEP);
static_assert(static_cast<std::uint8_t>(RunMode::kRealtime) == msg::MODE_REALTIME);
static_assert(kNumRejectCauses == 9, "update RejectCounters in idl/mocam.idl and below");

namespace {

template <std::size_t N>
eprosima::fastrtps::fixed_string<N> Bounded(const std::string& value, const std::string& field) {
  // fixed_string silently truncates; refuse instead.
  if (value.size() > N) {
    throw ConversionError(field + " '" + value + "' is " + std::to_string(value.size()) +
                          " characters long; the wire type allows " + std::to_string(N));
  }
  return eprosima::fastrtps::fixed_string<N>(value);
}

template <std::size_t N>
std::string Unbounded(const eprosima::fastrtps::fixed_string<N>& value) {
  return std::string(value.c_str(), value.size());
}

msg::Vec2 ToVec(const core::Vec2& v) {
  msg::Vec2 m;
  m.x(v.x());
  m.y(v.y());
  return m;
}

core::Vec2 FromVec(const msg::Vec2& m) { return {m.x(), m.y()}; }

msg::RobotGains ToGains(const core::Gains& g) {
  msg::RobotGains m;
  m.alpha(g.alpha);
  m.beta(g.beta);
  m.gamma(g.gamma);
  m.delta_x(g.delta.x());
  m.delta_y(g.delta.y());
  return m;
}

/// Writes a robot's kinematics and (for a unicycle) its body into the message robot `m`.
template <typename WireRobot, typename Robot>
void ToBody(const Robot& r, WireRobot* m) {
  m->kinematics(r.kinematics == core::Kinematics::kUnicycle ? msg::KINEMATICS_UNICYCLE
                                                            : msg::KINEMATICS_HOLONOMIC);
  msg::UnicycleBody b;
  b.look_ahead(r.unicycle.look_ahead);
  b.has_max_turn_rate(r.unicycle.max_turn_rate.has_value());
  b.max_turn_rate(r.unicycle.max_turn_rate.value_or(0.0));
  b.has_heading(r.unicycle.heading.has_value());
  b.heading(r.unicycle.heading.value_or(0.0));
  m->unicycle(b);
}

/// Inverse of ToBody. Throws ConversionError naming `field` for an unknown kinematics value.
template <typename WireRobot, typename Robot>
void FromBody(const WireRobot& m, const std::string& field, Robot* r) {
  switch (m.kinematics()) {
    case msg::KINEMATICS_HOLONOMIC:
      r->kinematics = core::Kinematics::kHolonomic;
      break;
    case msg::KINEMATICS_UNICYCLE:
      r->kinematics = core::Kinematics::kUnicycle;
      break;
    default:
      throw ConversionError(field + "kinematics = " + std::to_string(m.kinematics()) +
                            ": expected KINEMATICS_HOLONOMIC (0) or KINEMATICS_UNICYCLE (1)");
  }
  const msg::UnicycleBody& b = m.unicycle();
  r->unicycle.look_ahead = b.look_ahead();
  r->unicycle.max_turn_rate.reset();
  if (b.has_max_turn_rate()) r->unicycle.max_turn_rate = b.max_turn_rate();
  r->unicycle.heading.reset();
  if (b.has_heading()) r->unicycle.heading = b.heading();
}

core::Gains FromGains(const msg::RobotGains& m) {
  core::Gains g;
  g.alpha = m.alpha();
  g.beta = m.beta();
  g.gamma = m.gamma();
  g.delta = {m.delta_x(), m.delta_y()};
  return g;
}

}  // namespace

msg::Scenario ToMessage(const core::Scenario& scenario, const RunSettings& run) {
  msg::Scenario m;
  m.run_id(run.run_id);
  m.mode(static_cast<std::uint8_t>(run.mode));
  m.control_rate_hz(run.control_rate_hz);
  m.time_scale(run.time_scale);
  if (run.stale_timeout.count() < 0 ||
      run.stale_timeout.count() > std::numeric_limits<std::uint32_t>::max()) {
    throw ConversionError("stale_timeout_ms " + std::to_string(run.stale_timeout.count()) +
                          " does not fit the wire type uint32");
  }
  m.stale_timeout_ms(static_cast<std::uint32_t>(run.stale_timeout.count()));
  m.start_unix_ns(run.start_unix_ns);
  m.recorded(run.recorded);

  m.version(scenario.version);
  m.name(scenario.name);
  m.description(scenario.description);
  m.source(scenario.source);
  for (std::size_t k = 0; k < scenario.shadowees.size(); ++k) {
    const core::Shadowee& s = scenario.shadowees[k];
    const std::string field = "shadowees[" + std::to_string(k) + "].";
    msg::Shadowee e;
    e.id(Bounded<64>(s.id, field + "id"));
    e.initial_position(ToVec(s.initial_position));
    e.target(ToVec(s.target));
    e.target_radius(s.target_radius);
    e.gains(ToGains(s.gains));
    e.safety_radius(s.safety_radius);
    e.has_max_speed(s.max_speed.has_value());
    e.max_speed(s.max_speed.value_or(0.0));
    ToBody(s, &e);
    e.observed(s.observed);
    m.shadowees().push_back(std::move(e));
  }
  for (std::size_t j = 0; j < scenario.shadowers.size(); ++j) {
    const core::Shadower& s = scenario.shadowers[j];
    const std::string field = "shadowers[" + std::to_string(j) + "].";
    if (s.chases < 0 || s.chases >= scenario.num_shadowees()) {
      throw ConversionError(field + "chases = " + std::to_string(s.chases) +
                            ": not the index of a shadowee (0.." +
                            std::to_string(scenario.num_shadowees() - 1) + ")");
    }
    msg::Shadower e;
    e.id(Bounded<64>(s.id, field + "id"));
    e.focal_point(ToVec(s.focal_point));
    e.chases(
        Bounded<64>(scenario.shadowees[static_cast<std::size_t>(s.chases)].id, field + "chases"));
    e.initial_r(s.initial_r);
    e.initial_theta(s.initial_theta);
    e.gains(ToGains(s.gains));
    e.safety_radius(s.safety_radius);
    e.has_max_speed(s.max_speed.has_value());
    e.max_speed(s.max_speed.value_or(0.0));
    ToBody(s, &e);
    m.shadowers().push_back(std::move(e));
  }
  for (std::size_t l = 0; l < scenario.obstacles.size(); ++l) {
    const core::Obstacle& o = scenario.obstacles[l];
    msg::Obstacle e;
    e.id(Bounded<64>(o.id, "obstacles[" + std::to_string(l) + "].id"));
    e.center(ToVec(o.center));
    e.radius(o.radius);
    m.obstacles().push_back(std::move(e));
  }
  m.eta(scenario.eta);
  m.capture_radius(scenario.capture_radius);

  const core::IntegrationOptions& in = scenario.integration;
  msg::IntegrationSettings i;
  switch (in.method) {
    case core::IntegratorKind::kRk4:
      i.method(msg::METHOD_RK4);
      break;
    case core::IntegratorKind::kDopri5:
      i.method(msg::METHOD_DOPRI5);
      break;
  }
  i.step_s(in.step_s);
  i.t_max_s(in.t_max_s);
  i.record_interval_s(in.record_interval_s);
  i.abs_tol(in.abs_tol);
  i.rel_tol(in.rel_tol);
  i.stop_when_converged(in.stop_when_converged);
  i.stall_time_s(in.stall_time_s);
  i.stall_speed(in.stall_speed);
  i.stall_l_rate(in.stall_L_rate);
  i.stop_when_stalled(in.stop_when_stalled);
  m.integration(i);
  return m;
}

ScenarioAndRun FromMessage(const msg::Scenario& m) {
  ScenarioAndRun out;
  RunSettings& run = out.run;
  run.run_id = m.run_id();
  switch (m.mode()) {
    case msg::MODE_LOCKSTEP:
      run.mode = RunMode::kLockstep;
      break;
    case msg::MODE_REALTIME:
      run.mode = RunMode::kRealtime;
      break;
    default:
      throw ConversionError("scenario mode = " + std::to_string(m.mode()) +
                            ": expected MODE_LOCKSTEP (0) or MODE_REALTIME (1)");
  }
  run.control_rate_hz = m.control_rate_hz();
  run.time_scale = m.time_scale();
  run.stale_timeout = std::chrono::milliseconds(m.stale_timeout_ms());
  run.start_unix_ns = m.start_unix_ns();
  run.recorded = m.recorded();

  core::Scenario& s = out.scenario;
  s.version = m.version();
  s.name = m.name();
  s.description = m.description();
  s.source = m.source();
  std::map<std::string, int> shadowee_index;
  for (std::size_t i = 0; i < m.shadowees().size(); ++i) {
    const msg::Shadowee& e = m.shadowees()[i];
    core::Shadowee k;
    k.id = Unbounded(e.id());
    k.initial_position = FromVec(e.initial_position());
    k.target = FromVec(e.target());
    k.target_radius = e.target_radius();
    k.gains = FromGains(e.gains());
    k.safety_radius = e.safety_radius();
    if (e.has_max_speed()) k.max_speed = e.max_speed();
    FromBody(e, "shadowees[" + std::to_string(i) + "].", &k);
    k.observed = e.observed();
    shadowee_index.emplace(k.id, static_cast<int>(s.shadowees.size()));
    s.shadowees.push_back(std::move(k));
  }
  for (std::size_t j = 0; j < m.shadowers().size(); ++j) {
    const msg::Shadower& e = m.shadowers()[j];
    core::Shadower q;
    q.id = Unbounded(e.id());
    q.focal_point = FromVec(e.focal_point());
    const std::string chases = Unbounded(e.chases());
    auto it = shadowee_index.find(chases);
    if (it == shadowee_index.end()) {
      throw ConversionError("shadowers[" + std::to_string(j) + "].chases = '" + chases +
                            "': no shadowee has this id");
    }
    q.chases = it->second;
    q.initial_r = e.initial_r();
    q.initial_theta = e.initial_theta();
    q.gains = FromGains(e.gains());
    q.safety_radius = e.safety_radius();
    if (e.has_max_speed()) q.max_speed = e.max_speed();
    FromBody(e, "shadowers[" + std::to_string(j) + "].", &q);
    s.shadowers.push_back(std::move(q));
  }
  for (const msg::Obstacle& e : m.obstacles()) {
    core::Obstacle o;
    o.id = Unbounded(e.id());
    o.center = FromVec(e.center());
    o.radius = e.radius();
    s.obstacles.push_back(std::move(o));
  }
  s.eta = m.eta();
  s.capture_radius = m.capture_radius();

  const msg::IntegrationSettings& i = m.integration();
  core::IntegrationOptions& in = s.integration;
  switch (i.method()) {
    case msg::METHOD_RK4:
      in.method = core::IntegratorKind::kRk4;
      break;
    case msg::METHOD_DOPRI5:
      in.method = core::IntegratorKind::kDopri5;
      break;
    default:
      throw ConversionError("integration.method = " + std::to_string(i.method()) +
                            ": expected METHOD_RK4 (0) or METHOD_DOPRI5 (1)");
  }
  in.step_s = i.step_s();
  in.t_max_s = i.t_max_s();
  in.record_interval_s = i.record_interval_s();
  in.abs_tol = i.abs_tol();
  in.rel_tol = i.rel_tol();
  in.stop_when_converged = i.stop_when_converged();
  in.stall_time_s = i.stall_time_s();
  in.stall_speed = i.stall_speed();
  in.stall_L_rate = i.stall_l_rate();
  in.stop_when_stalled = i.stop_when_stalled();
  return out;
}

core::Scenario ScenarioAsRun(const ScenarioAndRun& run) {
  core::Scenario as_run = run.scenario;
  as_run.run.mode =
      run.run.mode == RunMode::kRealtime ? core::RunMode::kRealtime : core::RunMode::kLockstep;
  as_run.run.time_scale = run.run.time_scale;
  return as_run;
}

msg::RobotState ToMessage(const RobotStateSample& s) {
  msg::RobotState m;
  m.robot_id(Bounded<64>(s.robot_id, "robot_id"));
  m.role(static_cast<std::uint8_t>(s.role));
  m.run_id(s.run_id);
  m.incarnation(s.incarnation);
  m.sequence_number(s.sequence_number);
  m.step(s.step);
  m.stage(s.stage);
  m.t(s.t);
  m.x(s.position.x());
  m.y(s.position.y());
  m.vx(s.velocity.x());
  m.vy(s.velocity.y());
  m.ux(s.control.x());
  m.uy(s.control.y());
  m.r(s.r);
  m.theta(s.theta);
  m.heading(s.heading);
  m.stamp_unix_ns(s.stamp_unix_ns);
  m.health(static_cast<std::uint8_t>(s.health));
  m.reason(Bounded<128>(s.reason, "reason"));
  return m;
}

RobotStateSample FromMessage(const msg::RobotState& m) {
  RobotStateSample s;
  s.robot_id = Unbounded(m.robot_id());
  s.role = static_cast<RobotRole>(m.role());
  s.run_id = m.run_id();
  s.incarnation = m.incarnation();
  s.sequence_number = m.sequence_number();
  s.step = m.step();
  s.stage = m.stage();
  s.t = m.t();
  s.position = {m.x(), m.y()};
  s.velocity = {m.vx(), m.vy()};
  s.control = {m.ux(), m.uy()};
  s.r = m.r();
  s.theta = m.theta();
  s.heading = m.heading();
  s.stamp_unix_ns = m.stamp_unix_ns();
  s.health = static_cast<Health>(m.health());
  s.reason = Unbounded(m.reason());
  return s;
}

msg::RobotState ToMessage(const core::Scenario& scenario, const runtime::RobotSample& sample,
                          bool lockstep) {
  msg::RobotState m;
  const bool shadower = sample.robot >= scenario.num_shadowees();
  m.robot_id(Bounded<64>(core::RobotId(scenario, sample.robot), "robot_id"));
  m.role(static_cast<std::uint8_t>(shadower ? RobotRole::kShadower : RobotRole::kShadowee));
  m.step(sample.step);
  m.stage(lockstep ? static_cast<std::uint8_t>(sample.stage) : kStageCommitted);
  m.t(sample.t_s);
  m.x(sample.position.x());
  m.y(sample.position.y());
  m.vx(sample.velocity.x());
  m.vy(sample.velocity.y());
  m.ux(sample.input.x());
  m.uy(sample.input.y());
  m.r(sample.r);
  m.theta(sample.theta);
  m.heading(sample.heading);
  return m;
}

runtime::RobotSample ToRobotSample(const msg::RobotState& m, int robot) {
  runtime::RobotSample s;
  s.robot = robot;
  s.step = m.step();
  s.stage = m.stage() == kStageCommitted ? 0 : m.stage();
  s.t_s = m.t();
  s.position = {m.x(), m.y()};
  s.velocity = {m.vx(), m.vy()};
  s.input = {m.ux(), m.uy()};
  s.r = m.r();
  s.theta = m.theta();
  s.heading = m.heading();
  return s;
}

msg::RejectCounters ToMessage(const RejectCounts& c) {
  auto at = [&](RejectCause cause) { return c[static_cast<std::size_t>(cause)]; };
  msg::RejectCounters m;
  m.non_finite(at(RejectCause::kNonFinite));
  m.unknown_robot(at(RejectCause::kUnknownRobot));
  m.wrong_role(at(RejectCause::kWrongRole));
  m.wrong_topic(at(RejectCause::kWrongTopic));
  m.wrong_sender(at(RejectCause::kWrongSender));
  m.unknown_sender(at(RejectCause::kUnknownSender));
  m.wrong_run(at(RejectCause::kWrongRun));
  m.out_of_order(at(RejectCause::kOutOfOrder));
  m.foreign_incarnation(at(RejectCause::kForeignIncarnation));
  return m;
}

RejectCounts FromMessage(const msg::RejectCounters& m) {
  RejectCounts c{};
  auto set = [&](RejectCause cause, std::uint64_t v) { c[static_cast<std::size_t>(cause)] = v; };
  set(RejectCause::kNonFinite, m.non_finite());
  set(RejectCause::kUnknownRobot, m.unknown_robot());
  set(RejectCause::kWrongRole, m.wrong_role());
  set(RejectCause::kWrongTopic, m.wrong_topic());
  set(RejectCause::kWrongSender, m.wrong_sender());
  set(RejectCause::kUnknownSender, m.unknown_sender());
  set(RejectCause::kWrongRun, m.wrong_run());
  set(RejectCause::kOutOfOrder, m.out_of_order());
  set(RejectCause::kForeignIncarnation, m.foreign_incarnation());
  return c;
}

}  // namespace mocam::dds
