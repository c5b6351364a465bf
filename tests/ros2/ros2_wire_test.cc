// Byte-level ROS 2 compatibility, both ways (docs/DDS.md, "ROS 2 compatibility, checked"): for
// every fixture an independent ROS 2 serialiser wrote from the real .msg files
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

}  // namespace
}  // namespace mocam::ros2wire
