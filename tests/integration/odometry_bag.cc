// mocam_odometry_bag DIR TOPIC FRAME CX CY R SPEED SECONDS RATE_HZ: writes a rosbag2 bag DIR of
// nav_msgs/msg/Odometry on TOPIC (header.frame_id FRAME) of a robot driving the circle of centre
// (CX, CY) and radius R at SPEED m/s counter-clockwise from its westmost point (CX − R, CY), for
// SECONDS at RATE_HZ: a robot's recorded odometry for `mocam replay` (bag_observed_run.sh).

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

#include "common/bag/bag.h"
#include "common/dds/cdr_codec.h"
#include "common/ros2/definitions.h"

int main(int argc, char** argv) {
  if (argc != 10) {
    std::cerr << "usage: mocam_odometry_bag DIR TOPIC FRAME CX CY R SPEED SECONDS RATE_HZ\n";
    return 2;
  }
  const std::string dir = argv[1], topic = argv[2], frame = argv[3];
  const double cx = std::atof(argv[4]), cy = std::atof(argv[5]), r = std::atof(argv[6]);
  const double speed = std::atof(argv[7]), seconds = std::atof(argv[8]);
  const double rate_hz = std::atof(argv[9]);
  if (!(r > 0) || !(rate_hz > 0) || !(seconds > 0)) {
    std::cerr << "mocam_odometry_bag: R, SECONDS and RATE_HZ must be > 0\n";
    return 2;
  }
  try {
    mocam::bag::BagWriter writer(dir);
    mocam::bag::Topic t;
    t.name = topic;
    t.type = "nav_msgs/msg/Odometry";
    mocam::bag::QosProfile qos;  // a stock odometry publisher: reliable, volatile, keep last 10
    qos.depth = 10;
    t.offered_qos.push_back(qos);
    const int index = writer.AddTopic(
        t, {t.type, "ros2msg", mocam::ros2::ConcatenatedDefinition(t.type).value_or(""), ""});
    const std::int64_t t0_ns = 1'700'000'000'000'000'000;
    const double omega = speed / r;  // rad/s
    const long n = std::lround(seconds * rate_hz);
    for (long k = 0; k <= n; ++k) {
      const double t_s = static_cast<double>(k) / rate_hz;
      const double a = M_PI + omega * t_s;  // from (cx − r, cy), counter-clockwise
      const double yaw = a + M_PI / 2;      // heading along the path
      nav_msgs::msg::Odometry o;
      const std::int64_t stamp_ns = t0_ns + std::llround(t_s * 1e9);
      o.header().stamp().sec(static_cast<std::int32_t>(stamp_ns / 1'000'000'000));
      o.header().stamp().nanosec(static_cast<std::uint32_t>(stamp_ns % 1'000'000'000));
      o.header().frame_id(frame);
      o.child_frame_id("base_link");
      o.pose().pose().position().x(cx + r * std::cos(a));
      o.pose().pose().position().y(cy + r * std::sin(a));
      o.pose().pose().orientation().z(std::sin(yaw / 2));
      o.pose().pose().orientation().w(std::cos(yaw / 2));
      o.twist().twist().linear().x(speed);
      o.twist().twist().angular().z(omega);
      const std::vector<std::uint8_t> cdr = mocam::dds::ToCdr(o);
      writer.Write(index, stamp_ns, stamp_ns, cdr.data(), cdr.size());
    }
    writer.Close();
  } catch (const mocam::bag::BagError& e) {
    std::cerr << "mocam_odometry_bag: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
