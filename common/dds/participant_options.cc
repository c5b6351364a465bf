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
  if (r.profile == Profile::kLan && r.interface.empty()) {
    throw DdsConfigError(
        "profile lan needs a network interface: set option interface or "
        "MOCAM_DDS_INTERFACE (e.g. eth1); it is never chosen implicitly");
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
