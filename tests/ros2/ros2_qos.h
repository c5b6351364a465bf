#pragma once

/// @file
/// ROS 2's QoS profiles as a stock ROS 2 node's endpoints carry them on the wire, and the DDS
/// request/offered rules by which a writer and a reader match (docs/DDS.md, "ROS 2
/// compatibility, checked"). Pure: Fast DDS QoS values only, no participant.

#include <cstdint>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <string>
#include <vector>

namespace mocam::ros2wire {

/// The two profiles a stock ROS 2 endpoint uses (ros2/rmw, include/rmw/qos_profiles.h):
/// rmw_qos_profile_default (reliable, volatile, keep last 10; rclcpp::QoS(10)) and
/// rmw_qos_profile_sensor_data (best effort, volatile, keep last 5; rclcpp::SensorDataQoS()).
/// Deadline, lifespan and liveliness are "default" in both: the middleware's own.
enum class Ros2Profile { kDefault, kSensorData };

/// rmw_fastrtps of Humble sets no data representation; from Jazzy on it offers and accepts
/// XCDR1 only (rmw_fastrtps_shared_cpp/src/qos.cpp, get_datawriter_qos/get_datareader_qos).
enum class Ros2Distro { kHumble, kJazzy };

const char* Name(Ros2Profile profile);
const char* Name(Ros2Distro distro);

/// The DataWriterQos rmw_fastrtps gives a publisher of `profile` (rmw_fastrtps_cpp/src/
/// publisher.cpp and rmw_fastrtps_shared_cpp/src/qos.cpp at the jazzy and humble branches):
/// Fast DDS's defaults, synchronous publication (rmw_fastrtps's default publishing mode),
/// PREALLOCATED_WITH_REALLOC history memory, data-sharing off, then the profile's history,
/// durability, reliability and depth; the "default" durations leave Fast DDS's (infinite
/// deadline and lifespan, automatic liveliness with an infinite lease). Jazzy also puts
/// "typehash=RIHS01_…" in USER_DATA, which takes no part in matching and is left out.
eprosima::fastdds::dds::DataWriterQos Ros2PublisherQos(Ros2Profile profile, Ros2Distro distro);

/// The DataReaderQos rmw_fastrtps gives a subscription of `profile` (subscription.cpp, qos.cpp).
eprosima::fastdds::dds::DataReaderQos Ros2SubscriptionQos(Ros2Profile profile, Ros2Distro distro);

/// The request/offered policies (DDS 1.4, 2.2.3) by which the writer's `offered` QoS fails the
/// reader's `requested` QoS, as Fast DDS policy ids (DDS_QosPolicyId, e.g.
/// RELIABILITY_QOS_POLICY_ID); empty: they match. Reliability and durability: offered kind ≥
/// requested; deadline: offered period ≤ requested; liveliness: offered kind ≥ requested and
/// offered lease ≤ requested; ownership: equal kinds; destination order: offered kind ≥
/// requested; data representation: the writer's (first) representation is one the reader
/// accepts, an empty list meaning XCDR1.
std::vector<std::uint32_t> IncompatiblePolicies(
    const eprosima::fastdds::dds::DataWriterQos& offered,
    const eprosima::fastdds::dds::DataReaderQos& requested);

/// "RELIABILITY, DEADLINE" (mocam::dds::QosPolicyName of each), or "none".
std::string PolicyNames(const std::vector<std::uint32_t>& ids);

}  // namespace mocam::ros2wire
