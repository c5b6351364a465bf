#pragma once

/// @file
/// How a mocam process joins DDS: which profile (local | lan | discovery-server), which domain,
/// and its name. Pure configuration; `participant.h` turns resolved options into a participant.
///
/// Precedence for every setting: the explicit field (a command-line flag) > the environment
/// variable > the default. Environment variables:
///
/// | variable                | meaning                                              | default |
/// |-------------------------|------------------------------------------------------|---------|
/// | MOCAM_DDS_PROFILE       | `local`, `lan` or `discovery-server`                 | local   |
/// | MOCAM_DOMAIN_ID         | DDS domain id 0..232                                 | (below) |
/// | ROS_DOMAIN_ID           | used when MOCAM_DOMAIN_ID is unset                   | 0       |
/// | MOCAM_DDS_INTERFACE     | network interface for `lan` (and `discovery-server`) |         |
/// | MOCAM_DISCOVERY_SERVER  | `HOST:PORT[;HOST:PORT...]` for `discovery-server`    |         |
/// | MOCAM_DDS_PEERS         | `lan` only: `ADDR[;ADDR...]`, IPv4 addresses of the  | (none:  |
/// |                         | other hosts; discovery by unicast to them instead of | multi-  |
/// |                         | multicast (networks that do not pass multicast)      | cast)   |
/// | ROS_DISCOVERY_SERVER    | used when MOCAM_DISCOVERY_SERVER is unset; refused   |         |
/// |                         | with `local`/`lan` (Fast DDS would silently turn the |         |
/// |                         | participant into a client of that server)            |         |
/// | MOCAM_DDS_PROFILES_DIR  | load `<profile>.xml` from this directory instead of  | built in|
/// |                         | the copy of deploy/profiles built into the library   |         |
/// | MOCAM_DDS_DROP_PERCENT  | `local` only, fault injection: 0..90; the participant| (unset: |
/// |                         | uses only Fast DDS's test UDPv4 transport on         | normal  |
/// |                         | 127.0.0.1 (no shared memory), which drops this       | local)  |
/// |                         | percentage of the RTPS messages it sends             |         |
/// | MOCAM_DDS_DATA_SHARING  | `auto` or `off`: data-sharing delivery of the state  | off     |
/// |                         | topics between endpoints of one host (qos.h); `auto` |         |
/// |                         | is refused with MOCAM_DDS_DROP_PERCENT               |         |
/// | MOCAM_TEAM              | the team: the DDS partition of the mocam topics      | mocam   |
/// |                         | (core::TeamNameProblem; ROS 2 robot topics are in no |         |
/// |                         | partition, participant.h)                            |         |
///
/// A bad value is a DdsConfigError naming the variable (or option), the value and the rule.

#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/core/team.h"

namespace mocam::dds {

/// A configuration error: bad option or environment value, unusable profile, refused setup.
/// Services report it and exit with status 2: configuration errors never crash.
class DdsConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The DDS deployment profiles of deploy/profiles/.
enum class Profile {
  /// All participants on this host: UDP on 127.0.0.1 + shared memory, unicast discovery, no
  /// multicast; verified confined before creation. The default.
  kLocal,
  /// Several hosts on one LAN segment: multicast discovery on one named interface.
  kLan,
  /// Clients of a Fast DDS discovery server (`fastdds discovery`), for routed networks.
  kDiscoveryServer,
};

/// "local", "lan", "discovery-server".
std::string_view ToString(Profile profile);
/// Inverse of ToString; nullopt for anything else.
std::optional<Profile> ParseProfile(std::string_view text);

/// Largest domain id the RTPS port formula allows (7400 + 250 d + offsets ≤ 65535).
inline constexpr int kMaxDomainId = 232;
/// Domain used when neither an option nor MOCAM_DOMAIN_ID / ROS_DOMAIN_ID sets one (the ROS 2
/// default). Tests always pass their own domain id.
inline constexpr int kDefaultDomainId = 0;

/// What the caller asks for; unset fields are taken from the environment, then defaults.
struct ParticipantOptions {
  std::optional<Profile> profile;
  std::optional<int> domain_id;
  /// `lan`: the network interface (e.g. "eth1") whose IPv4 address the UDP transport is
  /// restricted to. `discovery-server`: optional, the same restriction.
  std::string interface;
  /// `discovery-server`: "HOST:PORT[;HOST:PORT...]"; entry i is the server started with `-i i`.
  std::string discovery_server;
  /// `lan` only: "ADDR[;ADDR...]", the IPv4 addresses of the other hosts (ParseInitialPeers).
  /// Set, the participant discovers by unicast to these hosts (and its own address, for the
  /// participants of its own host) instead of by multicast. Empty: multicast.
  std::string peers;
  /// The participant name, normally ParticipantName(identity) ("mocam/agent/r1"). Required.
  std::string name;
  /// Fault injection (`local` only): the percentage 0..kMaxDropPercent of outgoing RTPS messages
  /// to drop. Set (0 included), the participant's only transport is Fast DDS's test UDPv4
  /// transport on 127.0.0.1 (no shared memory, which would bypass the loss). Unset: taken from
  /// MOCAM_DDS_DROP_PERCENT; unset there too, the normal transports of the profile.
  std::optional<int> drop_percent;
  /// Data-sharing delivery of the state topics (RobotStateQos) between endpoints of one host:
  /// true = Fast DDS AUTO, false = off. Unset: MOCAM_DDS_DATA_SHARING (`auto`, `off`), else
  /// kDefaultDataSharing.
  std::optional<bool> data_sharing;
  /// The team: the DDS partition of every mocam endpoint of this participant (the ROS 2 robot
  /// topics excepted). Empty: MOCAM_TEAM, else core::kDefaultTeam.
  std::string team;
};

/// Data-sharing of the state topics when neither the option nor MOCAM_DDS_DATA_SHARING sets it
/// (docs/PERFORMANCE.md, "The cost of one delivery", has the measurement behind it).
inline constexpr bool kDefaultDataSharing = false;

/// Options after applying the environment and defaults; every field is set and checked.
struct ResolvedParticipantOptions {
  Profile profile = Profile::kLocal;
  int domain_id = kDefaultDomainId;
  std::string interface;
  std::string discovery_server;
  /// `lan`: the validated unicast initial peers (empty: multicast discovery).
  std::vector<std::string> peers;
  std::string name;
  /// Directory with `<profile>.xml` overriding the built-in profiles; empty = built in.
  std::string profiles_dir;
  /// `local` only: the message loss to inject (ParticipantOptions::drop_percent), validated to
  /// 0..kMaxDropPercent; nullopt = no fault injection, the profile's transports as they are.
  std::optional<int> drop_percent;
  /// Whether state endpoints of this participant may use data-sharing (ParticipantOptions).
  bool data_sharing = kDefaultDataSharing;
  /// The team, checked by core::TeamNameProblem.
  std::string team = std::string(core::kDefaultTeam);
};

/// Largest message loss MOCAM_DDS_DROP_PERCENT accepts: at 100 % nothing would arrive, and
/// above ~90 % discovery alone takes minutes.
inline constexpr int kMaxDropPercent = 90;

/// Reads one environment variable; nullopt if unset. Injected so tests need no real environment.
using EnvLookup = std::function<std::optional<std::string>(const char* variable)>;

/// The process environment (std::getenv).
EnvLookup ProcessEnvironment();

/// Applies `env` and the defaults to `options` and checks the result. Throws DdsConfigError.
ResolvedParticipantOptions ResolveParticipantOptions(const ParticipantOptions& options,
                                                     const EnvLookup& env = ProcessEnvironment());

/// One discovery server address of a `discovery-server` profile.
struct DiscoveryServerAddress {
  std::string host;   ///< IPv4 address or host name
  int port = 11811;   ///< UDP port
  int server_id = 0;  ///< position in the list: the `-i` the server was started with
};

/// Parses "HOST:PORT[;HOST:PORT...]" (an empty entry keeps its position, as in
/// ROS_DISCOVERY_SERVER: ";127.0.0.1:11812" is server 1). Throws DdsConfigError.
std::vector<DiscoveryServerAddress> ParseDiscoveryServers(std::string_view text);

/// Most unicast initial peers a `lan` participant accepts. Each peer costs one announcement per
/// participant id of maxInitialPeersRange (lan.xml) per announcement period.
inline constexpr std::size_t kMaxInitialPeers = 64;

/// Parses the unicast initial peers "ADDR[;ADDR...]" of the `lan` profile. Each entry must be a
/// dotted-quad IPv4 unicast address written canonically (four decimal fields 0..255 without
/// leading zeros, which inet_aton would read as octal), not 0.0.0.0/8, not loopback (peers are
/// other hosts; use profile local on one host), not multicast or reserved (224.0.0.0 and up).
/// No ports: the discovery ports follow from the domain id (RTPS port formula), and Fast DDS
/// tries the participant ids 0 .. maxInitialPeersRange-1 of each peer. No host names (no DNS at
/// start-up), no empty entries, no duplicates, at most kMaxInitialPeers. Throws DdsConfigError
/// naming the entry and the rule.
std::vector<std::string> ParseInitialPeers(std::string_view text);

}  // namespace mocam::dds
