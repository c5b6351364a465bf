#pragma once

/// @file
/// DDS GUIDs as plain bytes, so that the pure parts of common/dds (the admission filter, the
/// sender registry) can name a writer or a participant without a Fast DDS header.

#include <array>
#include <cstdint>
#include <string>

namespace mocam::dds {

/// The 12-byte GUID prefix that identifies one DomainParticipant (all its readers and writers
/// share it).
using GuidPrefix = std::array<std::uint8_t, 12>;

/// A full 16-byte GUID: the participant's prefix followed by the 4-byte entity id.
using Guid = std::array<std::uint8_t, 16>;

/// The participant prefix of `guid`.
GuidPrefix PrefixOf(const Guid& guid);

/// Hexadecimal "0f.1e.…" form (as Fast DDS prints GUIDs), for logs and messages.
std::string ToString(const GuidPrefix& prefix);
std::string ToString(const Guid& guid);

}  // namespace mocam::dds
