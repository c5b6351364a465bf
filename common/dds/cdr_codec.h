#pragma once

/// @file
/// A message to and from its serialized form, as DDS sends it and rosbag2 stores it: the 4-byte
/// encapsulation header followed by XCDR1 (docs/OUTPUTS.md, "The bag"). No participant.

#include <fastrtps/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "common/dds/message_types.h"

namespace mocam::dds {

/// The serialized bytes of `value`, encapsulation header included.
template <typename Msg>
std::vector<std::uint8_t> ToCdr(const Msg& value) {
  typename MessageTraits<Msg>::PubSubType type;
  Msg copy = value;  // serialize takes a non-const pointer
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&copy)());
  if (!type.serialize(&copy, &payload)) return {};
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

/// Decodes `size` bytes (encapsulation header included) into `*out`; false if they are not a
/// `Msg` (too short, bad header, a bound exceeded). Never throws.
template <typename Msg>
bool FromCdr(const std::uint8_t* data, std::size_t size, Msg* out) {
  if (size < 4 || size > 0xFFFFFFFFu) return false;
  typename MessageTraits<Msg>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  try {
    return type.deserialize(&payload, out);
  } catch (...) {
    return false;
  }
}

}  // namespace mocam::dds
