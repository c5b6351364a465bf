#pragma once

/// @file
/// Who a participant is: the name every mocam process gives its DomainParticipant, and how a
/// receiver reads it back.
///
/// Names: `mocam/coordinator`, `mocam/agent/<robot_id>`, `mocam/recorder[/<instance>]`,
/// `mocam/launcher[/<instance>]`. A receiver learns the names of remote participants through
/// discovery (Participant keeps the map) and so knows which process published a sample; the
/// admission filter rejects a state of robot X unless it came from `mocam/agent/X`.
///
/// Without DDS Security the name is a claim, not a proof: it stops mistakes (a misconfigured
/// agent publishing under another robot's id), not an attacker. With DDS Security the
/// permissions document binds each robot's certificate to its own state topic.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace mocam::dds {

/// The kind of process behind a participant (matches ProcessStatus.role of the IDL).
enum class ProcessRole : std::uint8_t {
  kCoordinator = 0,
  kAgent = 1,
  kRecorder = 2,
  kLauncher = 3,
};

/// Text form: "coordinator", "agent", "recorder", "launcher".
std::string_view ToString(ProcessRole role);

/// A parsed participant name.
struct ProcessIdentity {
  ProcessRole role = ProcessRole::kAgent;
  /// The robot of an agent (a valid robot id); empty for the other roles.
  std::string robot_id;
  /// Optional instance suffix of a recorder or launcher (e.g. "1"); empty otherwise.
  std::string instance;

  bool operator==(const ProcessIdentity& o) const {
    return role == o.role && robot_id == o.robot_id && instance == o.instance;
  }
};

/// The participant name of `identity`. Throws std::invalid_argument for an agent without a
/// valid robot id, or an instance with characters other than [A-Za-z0-9_-].
std::string ParticipantName(const ProcessIdentity& identity);

/// `mocam/agent/<robot_id>`: the only participant allowed to publish robot_id's state.
std::string AgentParticipantName(std::string_view robot_id);

/// The identity encoded in a participant name, or nullopt if `name` is not a mocam name.
std::optional<ProcessIdentity> ParseParticipantName(std::string_view name);

}  // namespace mocam::dds
