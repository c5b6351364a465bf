#pragma once

/// @file
/// A DDS type whose samples are serialized messages carried verbatim: what `mocam replay`
/// publishes a bag's stored CDR with, registered under the DDS name of the bag's ROS type
/// (ros2::DdsTypeOfRosType), so that it replays types mocam does not know too. Unkeyed only
/// (ROS 2 topics are): a reader of a keyed type does not match it.

#include <cstdint>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <string>
#include <vector>

namespace mocam::services {

/// One sample: the bytes DDS sends, the 4-byte encapsulation header included.
struct RawSample {
  std::vector<std::uint8_t> bytes;
};

class RawType : public eprosima::fastdds::dds::TopicDataType {
 public:
  /// `dds_type_name` e.g. "std_msgs::msg::dds_::String_"; `max_size` the largest sample's
  /// bytes (the writer's preallocated payloads; larger ones are reallocated).
  RawType(const std::string& dds_type_name, std::uint32_t max_size);

  /// False if the sample is shorter than its header or its header is not CDR/PL_CDR (its
  /// second byte names the encoding and byte order).
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5 = false) override;
};

}  // namespace mocam::services
