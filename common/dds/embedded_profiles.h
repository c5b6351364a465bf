#pragma once

/// @file
/// Internal: the XML of deploy/profiles/*.xml, built into the library by CMake.

namespace mocam::dds::internal {

extern const char* const k_local_xml;             ///< deploy/profiles/local.xml
extern const char* const k_lan_xml;               ///< deploy/profiles/lan.xml
extern const char* const k_discovery_server_xml;  ///< deploy/profiles/discovery-server.xml

}  // namespace mocam::dds::internal
