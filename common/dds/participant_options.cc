#include "common/dds/participant_options.h"

#include <cstdlib>

namespace mocam::dds {

namespace {

std::string Quote(std::string_view s) { return "'" + std::string(s) + "'"; }

// Strict decimal integer in [lo, hi]; no sign, no spaces, no trailing text.
std::optional<int> ParseBoundedInt(std::string_view text, int lo, int hi) {
  if (text.empty() || text.size() > 9) return std::nullopt;
  long value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + (c - '0');
  }
  if (value < lo || value > hi) return std::nullopt;
  return static_cast<int>(value);
}

struct Setting {
  std::string value;
  std::string origin;  // "option profile", "MOCAM_DDS_PROFILE", ... for messages
};

// The first set source among: the explicit option, then the listed variables (a variable set
// to the empty string counts as unset, as shells and ROS 2 setup scripts often export them so).
std::optional<Setting> FirstSet(const std::optional<std::string>& option, const char* option_name,
                                const EnvLookup& env,
                                std::initializer_list<const char*> variables) {
  if (option) return Setting{*option, std::string("option ") + option_name};
  for (const char* var : variables) {
    if (auto v = env(var); v && !v->empty()) return Setting{*v, var};
  }
  return std::nullopt;
}

// One field of a dotted quad: 1..3 decimal digits, 0..255, no leading zero ("010" is octal to
// inet_aton and ambiguous); nullopt otherwise.
std::optional<int> ParseOctet(std::string_view field) {
  if (field.size() > 1 && field[0] == '0') return std::nullopt;
  if (field.size() > 3) return std::nullopt;
  return ParseBoundedInt(field, 0, 255);
}

// Why `entry` is not a usable unicast initial peer; empty if it is.
std::string InitialPeerProblem(std::string_view entry) {
  if (entry.find(':') != std::string_view::npos) {
    return "give the address only, without a port: the discovery ports follow from the domain "
           "id";
  }
  int octets[4] = {0, 0, 0, 0};
  std::size_t start = 0;
  for (int i = 0; i < 4; ++i) {
    const std::size_t dot = entry.find('.', start);
    const bool last = i == 3;
    if (last != (dot == std::string_view::npos)) {
      return "not a dotted-quad IPv4 address (host names are not resolved)";
    }
    const std::size_t end = last ? entry.size() : dot;
    auto octet = ParseOctet(entry.substr(start, end - start));
    if (!octet) {
      return "not a dotted-quad IPv4 address: each of the four fields must be a decimal number "
             "0..255 without leading zeros (host names are not resolved)";
    }
    octets[i] = *octet;
    start = end + 1;
  }
  if (octets[0] == 0) return "0.0.0.0/8 is not a host address";
  if (octets[0] == 127) {
    return "a loopback address is this host, not a peer; participants of this host are found "
           "through the interface's own address (or use profile local)";
  }
  if (octets[0] >= 224 && octets[0] <= 239) {
    return "a multicast address; without MOCAM_DDS_PEERS the lan profile discovers by multicast";
  }
  if (octets[0] >= 240) return "a reserved or broadcast address, not a host address";
  return "";
}

}  // namespace

std::string_view ToString(Profile profile) {
  switch (profile) {
    case Profile::kLocal:
      return "local";
    case Profile::kLan:
      return "lan";
    case Profile::kDiscoveryServer:
      return "discovery-server";
  }
  return "unknown";
}

std::optional<Profile> ParseProfile(std::string_view text) {
  for (Profile p : {Profile::kLocal, Profile::kLan, Profile::kDiscoveryServer}) {
    if (text == ToString(p)) return p;
  }
  return std::nullopt;
}

EnvLookup ProcessEnvironment() {
  return [](const char* variable) -> std::optional<std::string> {
    const char* v = std::getenv(variable);
    if (v == nullptr) return std::nullopt;
    return std::string(v);
  };
}

std::vector<DiscoveryServerAddress> ParseDiscoveryServers(std::string_view text) {
  std::vector<DiscoveryServerAddress> servers;
  int id = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(';', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view entry = text.substr(start, end - start);
    if (!entry.empty()) {
      DiscoveryServerAddress address;
      address.server_id = id;
      const std::size_t colon = entry.rfind(':');
      address.host = std::string(entry.substr(0, colon));
      if (colon != std::string_view::npos) {
        auto port = ParseBoundedInt(entry.substr(colon + 1), 1, 65535);
        if (!port) {
          throw DdsConfigError("discovery server " + Quote(entry) +
                               ": the port must be an integer in [1, 65535]");
        }
        address.port = *port;
      }
      if (address.host.empty()) {
        throw DdsConfigError("discovery server " + Quote(entry) + ": the host is empty");
      }
      servers.push_back(std::move(address));
    }
    ++id;
    start = end + 1;
  }
  if (servers.empty()) {
    throw DdsConfigError("discovery server list " + Quote(text) +
                         " names no server; expected HOST:PORT[;HOST:PORT...]");
  }
  return servers;
}

std::vector<std::string> ParseInitialPeers(std::string_view text) {
  std::vector<std::string> peers;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(';', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view entry = text.substr(start, end - start);
    if (entry.empty()) {
      throw DdsConfigError("initial peer list " + Quote(text) +
                           " has an empty entry; expected ADDR[;ADDR...] (IPv4 addresses)");
    }
    if (const std::string problem = InitialPeerProblem(entry); !problem.empty()) {
      throw DdsConfigError("initial peer " + Quote(entry) + ": " + problem);
    }
    for (const std::string& seen : peers) {
      if (seen == entry) throw DdsConfigError("initial peer " + Quote(entry) + " is listed twice");
    }
    peers.emplace_back(entry);
    if (peers.size() > kMaxInitialPeers) {
      throw DdsConfigError("initial peer list " + Quote(text) + " has more than " +
                           std::to_string(kMaxInitialPeers) +
                           " entries; use profile discovery-server for large teams");
    }
    start = end + 1;
  }
  return peers;
}

ResolvedParticipantOptions ResolveParticipantOptions(const ParticipantOptions& options,
                                                     const EnvLookup& env) {
  ResolvedParticipantOptions r;

  // Profile.
  std::optional<std::string> profile_option;
  if (options.profile) profile_option = std::string(ToString(*options.profile));
  if (auto s = FirstSet(profile_option, "profile", env, {"MOCAM_DDS_PROFILE"})) {
    auto p = ParseProfile(s->value);
    if (!p) {
      throw DdsConfigError(s->origin + "=" + Quote(s->value) +
                           ": unknown DDS profile; expected local, lan or discovery-server");
    }
    r.profile = *p;
  }

  // Domain id.
  std::optional<std::string> domain_option;
  if (options.domain_id) domain_option = std::to_string(*options.domain_id);
  if (auto s = FirstSet(domain_option, "domain_id", env, {"MOCAM_DOMAIN_ID", "ROS_DOMAIN_ID"})) {
    auto d = ParseBoundedInt(s->value, 0, kMaxDomainId);
    if (!d) {
      throw DdsConfigError(s->origin + "=" + Quote(s->value) +
                           ": the DDS domain id must be an integer in [0, " +
                           std::to_string(kMaxDomainId) + "]");
    }
    r.domain_id = *d;
  }

  // Interface and discovery servers.
  std::optional<std::string> iface_option;
  if (!options.interface.empty()) iface_option = options.interface;
  if (auto s = FirstSet(iface_option, "interface", env, {"MOCAM_DDS_INTERFACE"})) {
    r.interface = s->value;
  }
  std::optional<std::string> ros_server = env("ROS_DISCOVERY_SERVER");
  if (ros_server && ros_server->empty()) ros_server.reset();
  std::optional<std::string> server_option;
  if (!options.discovery_server.empty()) server_option = options.discovery_server;
  if (auto s = FirstSet(server_option, "discovery_server", env,
                        {"MOCAM_DISCOVERY_SERVER", "ROS_DISCOVERY_SERVER"})) {
    r.discovery_server = s->value;
  }
  std::optional<std::string> peers_option;
  if (!options.peers.empty()) peers_option = options.peers;
  const std::optional<Setting> peers = FirstSet(peers_option, "peers", env, {"MOCAM_DDS_PEERS"});

  switch (r.profile) {
    case Profile::kLocal:
    case Profile::kLan:
      // Fast DDS 2.9 turns every SIMPLE participant into a client of the servers in
      // ROS_DISCOVERY_SERVER: a local or lan participant would then be neither.
      if (ros_server) {
        throw DdsConfigError("ROS_DISCOVERY_SERVER=" + Quote(*ros_server) +
                             " is set, and Fast DDS "
                             "would make this " +
                             std::string(ToString(r.profile)) +
                             " participant a client of that server; unset it, or select "
                             "MOCAM_DDS_PROFILE=discovery-server");
      }
      if (auto file = env("FASTDDS_ENVIRONMENT_FILE"); file && !file->empty()) {
        throw DdsConfigError(
            "FASTDDS_ENVIRONMENT_FILE is set; it can set ROS_DISCOVERY_SERVER "
            "behind mocam's back; unset it for the local and lan profiles");
      }
      break;
    case Profile::kDiscoveryServer:
      if (r.discovery_server.empty()) {
        throw DdsConfigError(
            "profile discovery-server needs a server: set option "
            "discovery_server or MOCAM_DISCOVERY_SERVER to HOST:PORT");
      }
      ParseDiscoveryServers(r.discovery_server);  // throws on a bad list
      break;
  }
  if (peers) {
    // Only lan discovers by announcements a peer list can redirect; local is loopback by
    // construction and a discovery-server client knows only its servers. Refusing (rather than
    // ignoring) keeps a stale export from silently meaning something else.
    if (r.profile != Profile::kLan) {
      throw DdsConfigError(peers->origin + "=" + Quote(peers->value) +
                           " is only used by profile lan (unicast discovery across hosts), "
                           "not by " +
                           std::string(ToString(r.profile)) + "; unset it");
    }
    try {
      r.peers = ParseInitialPeers(peers->value);
    } catch (const DdsConfigError& e) {
      throw DdsConfigError(peers->origin + ": " + e.what());
    }
  }
  // Message loss (fault injection). Refused outside `local`: the test transport is confined to
  // 127.0.0.1 here, and loss on a real network is the network's business.
  std::optional<std::string> drop_option;
  if (options.drop_percent) drop_option = std::to_string(*options.drop_percent);
  if (auto s = FirstSet(drop_option, "drop_percent", env, {"MOCAM_DDS_DROP_PERCENT"})) {
    if (r.profile != Profile::kLocal) {
      throw DdsConfigError(s->origin + "=" + Quote(s->value) +
                           ": message loss is injected with profile local only (a test "
                           "transport on 127.0.0.1), not with " +
                           std::string(ToString(r.profile)) + "; unset it");
    }
    auto p = ParseBoundedInt(s->value, 0, kMaxDropPercent);
    if (!p) {
      throw DdsConfigError(s->origin + "=" + Quote(s->value) +
                           ": the message loss must be an integer percentage in [0, " +
                           std::to_string(kMaxDropPercent) + "]");
    }
    r.drop_percent = *p;
  }
  // Data-sharing of the state topics. Off under message loss: data-sharing delivers past every
  // transport, the lossy one included, so the loss would not reach the samples.
  std::optional<std::string> sharing_option;
  if (options.data_sharing) sharing_option = *options.data_sharing ? "auto" : "off";
  if (auto s = FirstSet(sharing_option, "data_sharing", env, {"MOCAM_DDS_DATA_SHARING"})) {
    if (s->value != "auto" && s->value != "off") {
      throw DdsConfigError(s->origin + "=" + Quote(s->value) +
                           ": data-sharing must be auto (same-host state endpoints share the "
                           "writer's history) or off");
    }
    r.data_sharing = s->value == "auto";
    if (r.data_sharing && r.drop_percent) {
      throw DdsConfigError(s->origin +
                           "=auto: data-sharing bypasses the message loss of "
                           "MOCAM_DDS_DROP_PERCENT; unset one of them");
    }
  }

  if (r.profile == Profile::kLan && r.interface.empty()) {
    throw DdsConfigError(
        "profile lan needs a network interface: set option interface or "
        "MOCAM_DDS_INTERFACE (e.g. eth1); it is never chosen implicitly");
  }

  std::optional<std::string> team_option;
  if (!options.team.empty()) team_option = options.team;
  if (auto s = FirstSet(team_option, "team", env, {"MOCAM_TEAM"})) {
    if (const std::string problem = core::TeamNameProblem(s->value); !problem.empty()) {
      throw DdsConfigError(s->origin + "=" + Quote(s->value) + ": " + problem);
    }
    r.team = s->value;
  }

  if (options.name.empty()) {
    throw DdsConfigError("a mocam participant needs a name (e.g. mocam/agent/<robot_id>)");
  }
  if (options.name.size() > 255) {
    throw DdsConfigError("participant name longer than 255 characters");
  }
  r.name = options.name;

  if (auto dir = env("MOCAM_DDS_PROFILES_DIR"); dir && !dir->empty()) r.profiles_dir = *dir;
  return r;
}

}  // namespace mocam::dds
