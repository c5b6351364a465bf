#pragma once

/// @file
/// metadata.yaml of a rosbag2 bag (rosbag2_storage/yaml.hpp): the version mocam writes and the
/// versions 4 to 9 it reads, and the offered-QoS text rosbag2 keeps in metadata.yaml and in the
/// `topics` table.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/bag/bag.h"

namespace mocam::bag::internal {

/// The metadata version mocam writes. Version 8 is the newest whose offered_qos_profiles is a
/// YAML string with integer policies: Humble (writes 5) parses it, ignoring the keys it does not
/// know (type_description_hash, custom_data, ros_distro), and Jazzy (writes 9) reads 8 as well.
/// Version 9 turned offered_qos_profiles into a YAML list with policy names, which Humble's
/// `as<std::string>()` rejects.
constexpr int kWrittenMetadataVersion = 8;
/// The `schema` table's version rosbag2 ≥ Iron writes: it adds `message_definitions` and
/// topics.type_description_hash. Humble (schema 3) selects its columns by name and reads it.
constexpr int kWrittenSchemaVersion = 4;
constexpr int kOldestReadVersion = 4;
constexpr int kNewestReadVersion = 9;

/// A file of the bag, as metadata.yaml's `files` lists it.
struct FileInfo {
  std::string path;
  std::int64_t starting_time_ns = 0;
  std::int64_t duration_ns = 0;
  std::uint64_t message_count = 0;
};

/// The offered QoS profiles as the version-8 string rosbag2 stores ("- history: 1\n  depth: …",
/// "[]" for none).
std::string QosText(const std::vector<QosProfile>& profiles);
/// Parses QoS profiles from the string form (integer or, version 9, named policies).
/// Throws BagError "<where>: …".
std::vector<QosProfile> ParseQosText(const std::string& text, const std::string& where);

/// The metadata node, version 8, as rosbag2 stores it in the `metadata` table (no top key).
/// `qos_texts`: QosText of each topic, precomputed (the writer keeps them); empty: computed.
std::string MetadataText(const BagInfo& info, const std::vector<FileInfo>& files,
                         const std::vector<std::string>& qos_texts = {});
/// metadata.yaml's text for a MetadataText: under the key "rosbag2_bagfile_information".
std::string WrapMetadata(const std::string& metadata_text);

/// Reads metadata.yaml. Throws BagError naming the file, the key and what is wrong.
BagInfo ReadMetadataFile(const std::filesystem::path& file);

}  // namespace mocam::bag::internal
