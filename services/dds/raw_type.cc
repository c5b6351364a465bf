#include "services/dds/raw_type.h"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>

namespace mocam::services {

RawType::RawType(const std::string& dds_type_name, std::uint32_t max_size) {
  setName(dds_type_name.c_str());
  m_typeSize = max_size < 4 ? 4 : max_size;
  m_isGetKeyDefined = false;
}

bool RawType::serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) {
  const auto* sample = static_cast<const RawSample*>(data);
  const std::size_t n = sample->bytes.size();
  if (n < 4 || n > 0xFFFFFFFFu) return false;
  if (payload->max_size < n) payload->reserve(static_cast<std::uint32_t>(n));
  std::memcpy(payload->data, sample->bytes.data(), n);
  payload->length = static_cast<std::uint32_t>(n);
  // The header's second byte: 0/2 big endian, 1/3 little endian (CDR, PL_CDR).
  payload->encapsulation = (sample->bytes[1] & 1) != 0 ? CDR_LE : CDR_BE;
  return true;
}

bool RawType::deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) {
  auto* sample = static_cast<RawSample*>(data);
  sample->bytes.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<std::uint32_t()> RawType::getSerializedSizeProvider(void* data) {
  return [data] {
    const std::size_t n = static_cast<const RawSample*>(data)->bytes.size();
    return static_cast<std::uint32_t>(n > 0xFFFFFFFFu ? 0xFFFFFFFFu : n);
  };
}

void* RawType::createData() { return new RawSample(); }

void RawType::deleteData(void* data) { delete static_cast<RawSample*>(data); }

bool RawType::getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) { return false; }

}  // namespace mocam::services
