// Byte-level ROS 2 compatibility, both ways (docs/DDS.md, "ROS 2 compatibility, checked"): for
// every fixture an independent ROS 2 serialiser wrote from the .msg files (ros2/upstream, the
// real ones; ros2/mocam, mocam's package)
// (tests/ros2/generate_fixtures.js, run first by ctest), mocam's generated types serialise the
// fixture's values to exactly its bytes, and decode its bytes to exactly its values (doubles
// bit for bit). No participant: the generated PubSubTypes are called directly.

#include <gtest/gtest.h>

#include <array>
#include <cerrno>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "common/ros2/definitions.h"
#include "idl/mocamPubSubTypes.h"

namespace mocam::ros2wire {
namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;
using nlohmann::json;

// One primitive of a message: its path (e.g. "twist.linear.x") and its value as text, doubles
// by their bits so that -0, NaN and subnormals compare exactly.
using Leaves = std::vector<std::pair<std::string, std::string>>;

std::string Bits(double d) {
  std::uint64_t u = 0;
  std::memcpy(&u, &d, sizeof u);
  char text[64];
  std::snprintf(text, sizeof text, "%.17g (0x%016" PRIx64 ")", d, u);
  return text;
}

// A fixture's float64: text that strtod reads to the bits the serialiser wrote ("-0", "NaN",
// "Infinity", "5e-324").
double Double(const json& j, const std::string& where) {
  const std::string text = j.get<std::string>();
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(text.c_str(), &end);
  // ERANGE is set for subnormals, whose value strtod still returns exactly.
  if (end == text.c_str() || *end != '\0') {
    ADD_FAILURE() << where << ": '" << text << "' is not a double";
  }
  return d;
}

// --- fixture values into the generated types, and the generated types into leaves ------------

builtin_interfaces::msg::Time ToTime(const json& j) {
  builtin_interfaces::msg::Time t;
  t.sec(j.at("sec").get<std::int32_t>());
  t.nanosec(j.at("nanosec").get<std::uint32_t>());
  return t;
}

std_msgs::msg::Header ToHeader(const json& j) {
  std_msgs::msg::Header h;
  h.stamp(ToTime(j.at("stamp")));
  h.frame_id(j.at("frame_id").get<std::string>());
  return h;
}

geometry_msgs::msg::Vector3 ToVector3(const json& j) {
  geometry_msgs::msg::Vector3 v;
  v.x(Double(j.at("x"), "x"));
  v.y(Double(j.at("y"), "y"));
  v.z(Double(j.at("z"), "z"));
  return v;
}

geometry_msgs::msg::Point ToPoint(const json& j) {
  geometry_msgs::msg::Point p;
  p.x(Double(j.at("x"), "x"));
  p.y(Double(j.at("y"), "y"));
  p.z(Double(j.at("z"), "z"));
  return p;
}

geometry_msgs::msg::Quaternion ToQuaternion(const json& j) {
  geometry_msgs::msg::Quaternion q;
  q.x(Double(j.at("x"), "x"));
  q.y(Double(j.at("y"), "y"));
  q.z(Double(j.at("z"), "z"));
  q.w(Double(j.at("w"), "w"));
  return q;
}

geometry_msgs::msg::Twist ToTwist(const json& j) {
  geometry_msgs::msg::Twist t;
  t.linear(ToVector3(j.at("linear")));
  t.angular(ToVector3(j.at("angular")));
  return t;
}

geometry_msgs::msg::Pose ToPose(const json& j) {
  geometry_msgs::msg::Pose p;
  p.position(ToPoint(j.at("position")));
  p.orientation(ToQuaternion(j.at("orientation")));
  return p;
}

std::array<double, 36> ToCovariance(const json& j) {
  std::array<double, 36> c{};
  EXPECT_EQ(j.size(), c.size()) << "covariance";
  for (std::size_t i = 0; i < c.size() && i < j.size(); ++i) {
    c[i] = Double(j.at(i), "covariance[" + std::to_string(i) + "]");
  }
  return c;
}

void Add(Leaves* out, const std::string& at, const builtin_interfaces::msg::Time& t) {
  out->emplace_back(at + ".sec", std::to_string(t.sec()));
  out->emplace_back(at + ".nanosec", std::to_string(t.nanosec()));
}

void Add(Leaves* out, const std::string& at, const std_msgs::msg::Header& h) {
  Add(out, at + ".stamp", h.stamp());
  out->emplace_back(at + ".frame_id", "'" + h.frame_id() + "'");
}

void Add(Leaves* out, const std::string& at, double d) { out->emplace_back(at, Bits(d)); }

template <typename XYZ>
void AddXyz(Leaves* out, const std::string& at, const XYZ& v) {
  Add(out, at + ".x", v.x());
  Add(out, at + ".y", v.y());
  Add(out, at + ".z", v.z());
}

void Add(Leaves* out, const std::string& at, const geometry_msgs::msg::Twist& t) {
  AddXyz(out, at + ".linear", t.linear());
  AddXyz(out, at + ".angular", t.angular());
}

void Add(Leaves* out, const std::string& at, const geometry_msgs::msg::Pose& p) {
  AddXyz(out, at + ".position", p.position());
  AddXyz(out, at + ".orientation", p.orientation());
  Add(out, at + ".orientation.w", p.orientation().w());
}

void Add(Leaves* out, const std::string& at, const std::array<double, 36>& c) {
  for (std::size_t i = 0; i < c.size(); ++i) Add(out, at + "[" + std::to_string(i) + "]", c[i]);
}

// --- one codec per robot-facing message --------------------------------------------------------

struct TwistCodec {
  using Msg = geometry_msgs::msg::Twist;
  using PubSubType = geometry_msgs::msg::TwistPubSubType;
  static constexpr const char* kType = "geometry_msgs/msg/Twist";
  static Msg From(const json& j) { return ToTwist(j); }
  static void Collect(const Msg& m, Leaves* out) {
    AddXyz(out, "linear", m.linear());
    AddXyz(out, "angular", m.angular());
  }
};

struct TwistStampedCodec {
  using Msg = geometry_msgs::msg::TwistStamped;
  using PubSubType = geometry_msgs::msg::TwistStampedPubSubType;
  static constexpr const char* kType = "geometry_msgs/msg/TwistStamped";
  static Msg From(const json& j) {
    Msg m;
    m.header(ToHeader(j.at("header")));
    m.twist(ToTwist(j.at("twist")));
    return m;
  }
  static void Collect(const Msg& m, Leaves* out) {
    Add(out, "header", m.header());
    Add(out, "twist", m.twist());
  }
};

struct PoseStampedCodec {
  using Msg = geometry_msgs::msg::PoseStamped;
  using PubSubType = geometry_msgs::msg::PoseStampedPubSubType;
  static constexpr const char* kType = "geometry_msgs/msg/PoseStamped";
  static Msg From(const json& j) {
    Msg m;
    m.header(ToHeader(j.at("header")));
    m.pose(ToPose(j.at("pose")));
    return m;
  }
  static void Collect(const Msg& m, Leaves* out) {
    Add(out, "header", m.header());
    Add(out, "pose", m.pose());
  }
};

struct OdometryCodec {
  using Msg = nav_msgs::msg::Odometry;
  using PubSubType = nav_msgs::msg::OdometryPubSubType;
  static constexpr const char* kType = "nav_msgs/msg/Odometry";
  static Msg From(const json& j) {
    Msg m;
    m.header(ToHeader(j.at("header")));
    m.child_frame_id(j.at("child_frame_id").get<std::string>());
    m.pose().pose(ToPose(j.at("pose").at("pose")));
    m.pose().covariance(ToCovariance(j.at("pose").at("covariance")));
    m.twist().twist(ToTwist(j.at("twist").at("twist")));
    m.twist().covariance(ToCovariance(j.at("twist").at("covariance")));
    return m;
  }
  static void Collect(const Msg& m, Leaves* out) {
    Add(out, "header", m.header());
    out->emplace_back("child_frame_id", "'" + m.child_frame_id() + "'");
    Add(out, "pose.pose", m.pose().pose());
    Add(out, "pose.covariance", m.pose().covariance());
    Add(out, "twist.twist", m.twist().twist());
    Add(out, "twist.covariance", m.twist().covariance());
  }
};

// --- mocam's own messages (ros2/mocam/msg) ------------------------------------------------------

// A fixture's int64/uint64: decimal text (beyond a JSON number's exact range).
std::uint64_t U64(const json& j) { return std::stoull(j.get<std::string>()); }
std::int64_t I64(const json& j) { return std::stoll(j.get<std::string>()); }
std::uint8_t U8(const json& j) { return j.get<std::uint8_t>(); }
// A bounded string: the fixture checks its bound, so fixed_string's silent cut never applies.
template <std::size_t N>
eprosima::fastrtps::fixed_string<N> Bounded(const json& j) {
  const std::string s = j.get<std::string>();
  EXPECT_LE(s.size(), N) << "'" << s << "'";
  return eprosima::fastrtps::fixed_string<N>(s);
}

void Add(Leaves* out, const std::string& at, const std::string& s) {
  out->emplace_back(at, "'" + s + "'");
}
template <std::size_t N>
void Add(Leaves* out, const std::string& at, const eprosima::fastrtps::fixed_string<N>& s) {
  Add(out, at, s.to_string());
}
void AddInt(Leaves* out, const std::string& at, std::uint64_t v) {
  out->emplace_back(at, std::to_string(v));
}
void AddSigned(Leaves* out, const std::string& at, std::int64_t v) {
  out->emplace_back(at, std::to_string(v));
}

msg::Vec2 ToVec2(const json& j) {
  msg::Vec2 v;
  v.x(Double(j.at("x"), "x"));
  v.y(Double(j.at("y"), "y"));
  return v;
}
void Add(Leaves* out, const std::string& at, const msg::Vec2& v) {
  Add(out, at + ".x", v.x());
  Add(out, at + ".y", v.y());
}

msg::RobotGains ToGains(const json& j) {
  msg::RobotGains g;
  g.alpha(Double(j.at("alpha"), "alpha"));
  g.beta(Double(j.at("beta"), "beta"));
  g.gamma(Double(j.at("gamma"), "gamma"));
  g.delta_x(Double(j.at("delta_x"), "delta_x"));
  g.delta_y(Double(j.at("delta_y"), "delta_y"));
  return g;
}
void Add(Leaves* out, const std::string& at, const msg::RobotGains& g) {
  Add(out, at + ".alpha", g.alpha());
  Add(out, at + ".beta", g.beta());
  Add(out, at + ".gamma", g.gamma());
  Add(out, at + ".delta_x", g.delta_x());
  Add(out, at + ".delta_y", g.delta_y());
}

msg::UnicycleBody ToUnicycle(const json& j) {
  msg::UnicycleBody u;
  u.look_ahead(Double(j.at("look_ahead"), "look_ahead"));
  u.has_max_turn_rate(j.at("has_max_turn_rate").get<bool>());
  u.max_turn_rate(Double(j.at("max_turn_rate"), "max_turn_rate"));
  u.has_heading(j.at("has_heading").get<bool>());
  u.heading(Double(j.at("heading"), "heading"));
  return u;
}
void Add(Leaves* out, const std::string& at, const msg::UnicycleBody& u) {
  Add(out, at + ".look_ahead", u.look_ahead());
  AddInt(out, at + ".has_max_turn_rate", u.has_max_turn_rate());
  Add(out, at + ".max_turn_rate", u.max_turn_rate());
  AddInt(out, at + ".has_heading", u.has_heading());
  Add(out, at + ".heading", u.heading());
}

msg::Shadowee ToShadowee(const json& j) {
  msg::Shadowee e;
  e.id(Bounded<64>(j.at("id")));
  e.initial_position(ToVec2(j.at("initial_position")));
  e.target(ToVec2(j.at("target")));
  e.target_radius(Double(j.at("target_radius"), "target_radius"));
  e.gains(ToGains(j.at("gains")));
  e.safety_radius(Double(j.at("safety_radius"), "safety_radius"));
  e.has_max_speed(j.at("has_max_speed").get<bool>());
  e.max_speed(Double(j.at("max_speed"), "max_speed"));
  e.kinematics(U8(j.at("kinematics")));
  e.unicycle(ToUnicycle(j.at("unicycle")));
  e.observed(j.at("observed").get<bool>());
  return e;
}
void Add(Leaves* out, const std::string& at, const msg::Shadowee& e) {
  Add(out, at + ".id", e.id());
  Add(out, at + ".initial_position", e.initial_position());
  Add(out, at + ".target", e.target());
  Add(out, at + ".target_radius", e.target_radius());
  Add(out, at + ".gains", e.gains());
  Add(out, at + ".safety_radius", e.safety_radius());
  AddInt(out, at + ".has_max_speed", e.has_max_speed());
  Add(out, at + ".max_speed", e.max_speed());
  AddInt(out, at + ".kinematics", e.kinematics());
  Add(out, at + ".unicycle", e.unicycle());
  AddInt(out, at + ".observed", e.observed());
}

msg::Shadower ToShadower(const json& j) {
  msg::Shadower r;
  r.id(Bounded<64>(j.at("id")));
  r.focal_point(ToVec2(j.at("focal_point")));
  r.chases(Bounded<64>(j.at("chases")));
  r.initial_r(Double(j.at("initial_r"), "initial_r"));
  r.initial_theta(Double(j.at("initial_theta"), "initial_theta"));
  r.gains(ToGains(j.at("gains")));
  r.safety_radius(Double(j.at("safety_radius"), "safety_radius"));
  r.has_max_speed(j.at("has_max_speed").get<bool>());
  r.max_speed(Double(j.at("max_speed"), "max_speed"));
  r.kinematics(U8(j.at("kinematics")));
  r.unicycle(ToUnicycle(j.at("unicycle")));
  return r;
}
void Add(Leaves* out, const std::string& at, const msg::Shadower& r) {
  Add(out, at + ".id", r.id());
  Add(out, at + ".focal_point", r.focal_point());
  Add(out, at + ".chases", r.chases());
  Add(out, at + ".initial_r", r.initial_r());
  Add(out, at + ".initial_theta", r.initial_theta());
  Add(out, at + ".gains", r.gains());
  Add(out, at + ".safety_radius", r.safety_radius());
  AddInt(out, at + ".has_max_speed", r.has_max_speed());
  Add(out, at + ".max_speed", r.max_speed());
  AddInt(out, at + ".kinematics", r.kinematics());
  Add(out, at + ".unicycle", r.unicycle());
}

msg::Obstacle ToObstacle(const json& j) {
  msg::Obstacle o;
  o.id(Bounded<64>(j.at("id")));
  o.center(ToVec2(j.at("center")));
  o.radius(Double(j.at("radius"), "radius"));
  return o;
}
void Add(Leaves* out, const std::string& at, const msg::Obstacle& o) {
  Add(out, at + ".id", o.id());
  Add(out, at + ".center", o.center());
  Add(out, at + ".radius", o.radius());
}

msg::IntegrationSettings ToIntegration(const json& j) {
  msg::IntegrationSettings i;
  i.method(U8(j.at("method")));
  i.step_s(Double(j.at("step_s"), "step_s"));
  i.t_max_s(Double(j.at("t_max_s"), "t_max_s"));
  i.record_interval_s(Double(j.at("record_interval_s"), "record_interval_s"));
  i.abs_tol(Double(j.at("abs_tol"), "abs_tol"));
  i.rel_tol(Double(j.at("rel_tol"), "rel_tol"));
  i.stop_when_converged(j.at("stop_when_converged").get<bool>());
  i.stall_time_s(Double(j.at("stall_time_s"), "stall_time_s"));
  i.stall_speed(Double(j.at("stall_speed"), "stall_speed"));
  i.stall_l_rate(Double(j.at("stall_l_rate"), "stall_l_rate"));
  i.stop_when_stalled(j.at("stop_when_stalled").get<bool>());
  return i;
}
void Add(Leaves* out, const std::string& at, const msg::IntegrationSettings& i) {
  AddInt(out, at + ".method", i.method());
  Add(out, at + ".step_s", i.step_s());
  Add(out, at + ".t_max_s", i.t_max_s());
  Add(out, at + ".record_interval_s", i.record_interval_s());
  Add(out, at + ".abs_tol", i.abs_tol());
  Add(out, at + ".rel_tol", i.rel_tol());
  AddInt(out, at + ".stop_when_converged", i.stop_when_converged());
  Add(out, at + ".stall_time_s", i.stall_time_s());
  Add(out, at + ".stall_speed", i.stall_speed());
  Add(out, at + ".stall_l_rate", i.stall_l_rate());
  AddInt(out, at + ".stop_when_stalled", i.stop_when_stalled());
}

template <typename T, typename From>
std::vector<T> ToSequence(const json& j, From from) {
  std::vector<T> out;
  for (const json& e : j) out.push_back(from(e));
  return out;
}
template <typename T>
void AddSequence(Leaves* out, const std::string& at, const std::vector<T>& v) {
  AddInt(out, at + ".size", v.size());
  for (std::size_t i = 0; i < v.size(); ++i) Add(out, at + "[" + std::to_string(i) + "]", v[i]);
}

struct ScenarioCodec {
  using Msg = msg::Scenario;
  using PubSubType = msg::ScenarioPubSubType;
  static constexpr const char* kType = "mocam/msg/Scenario";
  static Msg From(const json& j) {
    Msg m;
    m.run_id(U64(j.at("run_id")));
    m.mode(U8(j.at("mode")));
    m.control_rate_hz(Double(j.at("control_rate_hz"), "control_rate_hz"));
    m.time_scale(Double(j.at("time_scale"), "time_scale"));
    m.stale_timeout_ms(j.at("stale_timeout_ms").get<std::uint32_t>());
    m.start_unix_ns(I64(j.at("start_unix_ns")));
    m.recorded(j.at("recorded").get<bool>());
    m.version(j.at("version").get<std::int32_t>());
    m.name(j.at("name").get<std::string>());
    m.description(j.at("description").get<std::string>());
    m.source(j.at("source").get<std::string>());
    m.shadowees(ToSequence<msg::Shadowee>(j.at("shadowees"), ToShadowee));
    m.shadowers(ToSequence<msg::Shadower>(j.at("shadowers"), ToShadower));
    m.obstacles(ToSequence<msg::Obstacle>(j.at("obstacles"), ToObstacle));
    m.eta(Double(j.at("eta"), "eta"));
    m.capture_radius(Double(j.at("capture_radius"), "capture_radius"));
    m.integration(ToIntegration(j.at("integration")));
    return m;
  }
  static void Collect(const Msg& m, Leaves* out) {
    AddInt(out, "run_id", m.run_id());
    AddInt(out, "mode", m.mode());
    Add(out, "control_rate_hz", m.control_rate_hz());
    Add(out, "time_scale", m.time_scale());
    AddInt(out, "stale_timeout_ms", m.stale_timeout_ms());
    AddSigned(out, "start_unix_ns", m.start_unix_ns());
    AddInt(out, "recorded", m.recorded());
    AddSigned(out, "version", m.version());
    Add(out, "name", m.name());
    Add(out, "description", m.description());
    Add(out, "source", m.source());
    AddSequence(out, "shadowees", m.shadowees());
    AddSequence(out, "shadowers", m.shadowers());
    AddSequence(out, "obstacles", m.obstacles());
    Add(out, "eta", m.eta());
    Add(out, "capture_radius", m.capture_radius());
    Add(out, "integration", m.integration());
  }
};

struct RobotStateCodec {
  using Msg = msg::RobotState;
  using PubSubType = msg::RobotStatePubSubType;
  static constexpr const char* kType = "mocam/msg/RobotState";
  static Msg From(const json& j) {
    Msg m;
    m.robot_id(Bounded<64>(j.at("robot_id")));
    m.role(U8(j.at("role")));
    m.run_id(U64(j.at("run_id")));
    m.incarnation(U64(j.at("incarnation")));
    m.sequence_number(U64(j.at("sequence_number")));
    m.step(U64(j.at("step")));
    m.stage(U8(j.at("stage")));
    m.t(Double(j.at("t"), "t"));
    m.x(Double(j.at("x"), "x"));
    m.y(Double(j.at("y"), "y"));
    m.vx(Double(j.at("vx"), "vx"));
    m.vy(Double(j.at("vy"), "vy"));
    m.ux(Double(j.at("ux"), "ux"));
    m.uy(Double(j.at("uy"), "uy"));
    m.r(Double(j.at("r"), "r"));
    m.theta(Double(j.at("theta"), "theta"));
    m.heading(Double(j.at("heading"), "heading"));
    m.stamp_unix_ns(I64(j.at("stamp_unix_ns")));
    m.health(U8(j.at("health")));
    m.reason(Bounded<128>(j.at("reason")));
    return m;
  }
  static void Collect(const Msg& m, Leaves* out) {
    Add(out, "robot_id", m.robot_id());
    AddInt(out, "role", m.role());
    AddInt(out, "run_id", m.run_id());
    AddInt(out, "incarnation", m.incarnation());
    AddInt(out, "sequence_number", m.sequence_number());
    AddInt(out, "step", m.step());
    AddInt(out, "stage", m.stage());
    Add(out, "t", m.t());
    Add(out, "x", m.x());
    Add(out, "y", m.y());
    Add(out, "vx", m.vx());
    Add(out, "vy", m.vy());
    Add(out, "ux", m.ux());
    Add(out, "uy", m.uy());
    Add(out, "r", m.r());
    Add(out, "theta", m.theta());
    Add(out, "heading", m.heading());
    AddSigned(out, "stamp_unix_ns", m.stamp_unix_ns());
    AddInt(out, "health", m.health());
    Add(out, "reason", m.reason());
  }
};

struct RunControlCodec {
  using Msg = msg::RunControl;
  using PubSubType = msg::RunControlPubSubType;
  static constexpr const char* kType = "mocam/msg/RunControl";
  static Msg From(const json& j) {
    Msg m;
    m.run_id(U64(j.at("run_id")));
    m.sequence_number(U64(j.at("sequence_number")));
    m.command(U8(j.at("command")));
    m.t(Double(j.at("t"), "t"));
    m.step(U64(j.at("step")));
    m.stamp_unix_ns(I64(j.at("stamp_unix_ns")));
    m.reason(Bounded<256>(j.at("reason")));
    return m;
  }
  static void Collect(const Msg& m, Leaves* out) {
    AddInt(out, "run_id", m.run_id());
    AddInt(out, "sequence_number", m.sequence_number());
    AddInt(out, "command", m.command());
    Add(out, "t", m.t());
    AddInt(out, "step", m.step());
    AddSigned(out, "stamp_unix_ns", m.stamp_unix_ns());
    Add(out, "reason", m.reason());
  }
};

struct ProcessStatusCodec {
  using Msg = msg::ProcessStatus;
  using PubSubType = msg::ProcessStatusPubSubType;
  static constexpr const char* kType = "mocam/msg/ProcessStatus";
  static Msg From(const json& j) {
    Msg m;
    m.process_name(Bounded<96>(j.at("process_name")));
    m.role(U8(j.at("role")));
    m.robot_id(Bounded<64>(j.at("robot_id")));
    m.run_id(U64(j.at("run_id")));
    m.state(U8(j.at("state")));
    m.reason(Bounded<256>(j.at("reason")));
    m.step(U64(j.at("step")));
    const json& r = j.at("rejected");
    m.rejected().non_finite(U64(r.at("non_finite")));
    m.rejected().unknown_robot(U64(r.at("unknown_robot")));
    m.rejected().wrong_role(U64(r.at("wrong_role")));
    m.rejected().wrong_topic(U64(r.at("wrong_topic")));
    m.rejected().wrong_sender(U64(r.at("wrong_sender")));
    m.rejected().unknown_sender(U64(r.at("unknown_sender")));
    m.rejected().wrong_run(U64(r.at("wrong_run")));
    m.rejected().out_of_order(U64(r.at("out_of_order")));
    m.rejected().foreign_incarnation(U64(r.at("foreign_incarnation")));
    m.stamp_unix_ns(I64(j.at("stamp_unix_ns")));
    return m;
  }
  static void Collect(const Msg& m, Leaves* out) {
    Add(out, "process_name", m.process_name());
    AddInt(out, "role", m.role());
    Add(out, "robot_id", m.robot_id());
    AddInt(out, "run_id", m.run_id());
    AddInt(out, "state", m.state());
    Add(out, "reason", m.reason());
    AddInt(out, "step", m.step());
    const msg::RejectCounters& r = m.rejected();
    AddInt(out, "rejected.non_finite", r.non_finite());
    AddInt(out, "rejected.unknown_robot", r.unknown_robot());
    AddInt(out, "rejected.wrong_role", r.wrong_role());
    AddInt(out, "rejected.wrong_topic", r.wrong_topic());
    AddInt(out, "rejected.wrong_sender", r.wrong_sender());
    AddInt(out, "rejected.unknown_sender", r.unknown_sender());
    AddInt(out, "rejected.wrong_run", r.wrong_run());
    AddInt(out, "rejected.out_of_order", r.out_of_order());
    AddInt(out, "rejected.foreign_incarnation", r.foreign_incarnation());
    AddSigned(out, "stamp_unix_ns", m.stamp_unix_ns());
  }
};

// --- the fixtures ------------------------------------------------------------------------------

const json& Fixtures() {
  static const json fixtures = [] {
    std::ifstream in(MOCAM_ROS2_FIXTURES);
    if (!in) {
      ADD_FAILURE() << MOCAM_ROS2_FIXTURES
                    << " is missing: ctest writes it in test ros2.fixtures.generate "
                       "(tests/ros2/generate_fixtures.js; needs node and `npm ci` in tests/ros2)";
      return json::object();
    }
    try {
      return json::parse(in);
    } catch (const json::exception& e) {
      ADD_FAILURE() << MOCAM_ROS2_FIXTURES << ": " << e.what();
      return json::object();
    }
  }();
  return fixtures;
}

std::vector<std::uint8_t> HexBytes(const json& lines) {
  std::string hex;
  for (const json& line : lines) hex += line.get<std::string>();
  std::vector<std::uint8_t> bytes;
  EXPECT_EQ(hex.size() % 2, 0u);
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) {
    bytes.push_back(static_cast<std::uint8_t>(std::stoul(hex.substr(i, 2), nullptr, 16)));
  }
  return bytes;
}

std::string Hex(const std::vector<std::uint8_t>& bytes) {
  std::string out;
  char b[3];
  for (std::uint8_t v : bytes) {
    std::snprintf(b, sizeof b, "%02x", v);
    out += b;
  }
  return out;
}

// The first byte where `a` and `b` differ, with some context, or "" if equal.
std::string FirstDifference(const std::vector<std::uint8_t>& mocam,
                            const std::vector<std::uint8_t>& ros2) {
  if (mocam == ros2) return "";
  std::size_t i = 0;
  while (i < mocam.size() && i < ros2.size() && mocam[i] == ros2[i]) ++i;
  auto window = [i](const std::vector<std::uint8_t>& v) {
    const std::size_t from = i >= 8 ? i - 8 : 0;
    const std::size_t to = std::min(v.size(), i + 8);
    return Hex(std::vector<std::uint8_t>(v.begin() + static_cast<std::ptrdiff_t>(from),
                                         v.begin() + static_cast<std::ptrdiff_t>(to)));
  };
  return "sizes " + std::to_string(mocam.size()) + " (mocam) and " + std::to_string(ros2.size()) +
         " (ROS 2); first difference at byte " + std::to_string(i) + ": mocam ..." + window(mocam) +
         "..., ROS 2 ..." + window(ros2) + "...";
}

template <typename Codec>
std::vector<std::uint8_t> MocamBytes(typename Codec::Msg value) {
  typename Codec::PubSubType type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(&value)());
  EXPECT_TRUE(type.serialize(&value, &payload));
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

template <typename Codec>
bool MocamDecode(const std::vector<std::uint8_t>& bytes, typename Codec::Msg* out) {
  typename Codec::PubSubType type;
  SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return type.deserialize(&payload, out);
}

template <typename Codec>
Leaves LeavesOf(const typename Codec::Msg& m) {
  Leaves out;
  Codec::Collect(m, &out);
  return out;
}

void ExpectSameLeaves(const Leaves& expected, const Leaves& actual) {
  ASSERT_EQ(expected.size(), actual.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(expected[i], actual[i]) << "member " << expected[i].first;
  }
}

// Every fixture of Codec's type: returns how many there were.
template <typename Codec>
int CheckBothWays() {
  int checked = 0;
  for (const json& f : Fixtures().value("fixtures", json::array())) {
    if (f.at("type") != Codec::kType) continue;
    SCOPED_TRACE(std::string(Codec::kType) + " fixture '" + f.at("name").get<std::string>() + "'");
    const typename Codec::Msg value = Codec::From(f.at("value"));
    const std::vector<std::uint8_t> ros2 = HexBytes(f.at("cdr"));

    // mocam → ROS 2: the same bytes, encapsulation header included.
    EXPECT_EQ(FirstDifference(MocamBytes<Codec>(value), ros2), "");

    // ROS 2 → mocam: the same values.
    typename Codec::Msg decoded;
    EXPECT_TRUE(MocamDecode<Codec>(ros2, &decoded));
    ExpectSameLeaves(LeavesOf<Codec>(value), LeavesOf<Codec>(decoded));
    ++checked;
  }
  return checked;
}

// The value sets every type must have, so that an emptied or shortened fixture file fails.
std::set<std::string> NamesOf(const std::string& type) {
  std::set<std::string> names;
  for (const json& f : Fixtures().value("fixtures", json::array())) {
    if (f.at("type") == type) names.insert(f.at("name").get<std::string>());
  }
  return names;
}

TEST(Ros2WireTest, FixturesCoverEveryTypeAndValueSet) {
  const std::map<std::string, std::set<std::string>> required = {
      {TwistCodec::kType, {"zeros", "typical", "extreme"}},
      {TwistStampedCodec::kType, {"zeros", "typical", "extreme", "non-ascii", "long", "padding-7"}},
      {PoseStampedCodec::kType, {"zeros", "typical", "extreme", "non-ascii", "long", "padding-7"}},
      {OdometryCodec::kType, {"zeros", "typical", "extreme", "non-ascii", "long", "padding-3"}},
      {ScenarioCodec::kType, {"zeros", "typical", "many", "extreme", "non-ascii", "long"}},
      {RobotStateCodec::kType, {"zeros", "typical", "extreme", "non-ascii", "padding-7"}},
      {RunControlCodec::kType, {"zeros", "start", "stop", "done", "extreme"}},
      {ProcessStatusCodec::kType, {"zeros", "typical", "extreme", "non-ascii", "padding-7"}},
  };
  for (const auto& [type, names] : required) {
    const std::set<std::string> present = NamesOf(type);
    for (const std::string& name : names) EXPECT_EQ(present.count(name), 1u) << type << " " << name;
  }
}

TEST(Ros2WireTest, TwistBothWays) { EXPECT_GE(CheckBothWays<TwistCodec>(), 3); }
TEST(Ros2WireTest, TwistStampedBothWays) { EXPECT_GE(CheckBothWays<TwistStampedCodec>(), 6); }
TEST(Ros2WireTest, PoseStampedBothWays) { EXPECT_GE(CheckBothWays<PoseStampedCodec>(), 6); }
TEST(Ros2WireTest, OdometryBothWays) { EXPECT_GE(CheckBothWays<OdometryCodec>(), 6); }
TEST(Ros2WireTest, ScenarioBothWays) { EXPECT_GE(CheckBothWays<ScenarioCodec>(), 6); }
TEST(Ros2WireTest, RobotStateBothWays) { EXPECT_GE(CheckBothWays<RobotStateCodec>(), 5); }
TEST(Ros2WireTest, RunControlBothWays) { EXPECT_GE(CheckBothWays<RunControlCodec>(), 5); }
TEST(Ros2WireTest, ProcessStatusBothWays) { EXPECT_GE(CheckBothWays<ProcessStatusCodec>(), 5); }

// Every top-level type's registered DDS name is the ROS 2 name of an embedded definition
// (common/ros2), and maps back: what the bag recorder stores next to its messages.
TEST(Ros2WireTest, RegisteredTypeNamesHaveEmbeddedDefinitions) {
  const std::vector<std::pair<std::string, std::string>> types = {
      {msg::ScenarioPubSubType().getName(), ScenarioCodec::kType},
      {msg::RobotStatePubSubType().getName(), RobotStateCodec::kType},
      {msg::RunControlPubSubType().getName(), RunControlCodec::kType},
      {msg::ProcessStatusPubSubType().getName(), ProcessStatusCodec::kType},
      {geometry_msgs::msg::TwistPubSubType().getName(), TwistCodec::kType},
      {geometry_msgs::msg::TwistStampedPubSubType().getName(), TwistStampedCodec::kType},
      {geometry_msgs::msg::PoseStampedPubSubType().getName(), PoseStampedCodec::kType},
      {nav_msgs::msg::OdometryPubSubType().getName(), OdometryCodec::kType},
  };
  for (const auto& [dds, ros] : types) {
    EXPECT_EQ(ros2::RosTypeOfDdsType(dds), ros) << dds;
    EXPECT_EQ(ros2::DdsTypeOfRosType(ros), dds) << ros;
    EXPECT_TRUE(ros2::ConcatenatedDefinition(ros).has_value()) << ros;
  }
}

}  // namespace
}  // namespace mocam::ros2wire
