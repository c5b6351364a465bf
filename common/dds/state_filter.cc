#include "common/dds/state_filter.h"

#include <cmath>
#include <stdexcept>

#include "common/core/staleness.h"
#include "common/dds/identity.h"
#include "common/dds/topics.h"

namespace mocam::dds {

namespace {

bool AllFinite(const RobotStateSample& s) {
  const double values[] = {s.t,
                           s.position.x(),
                           s.position.y(),
                           s.velocity.x(),
                           s.velocity.y(),
                           s.control.x(),
                           s.control.y(),
                           s.r,
                           s.theta,
                           s.heading};
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

const char* ToString(RejectCause cause) {
  switch (cause) {
    case RejectCause::kNonFinite:
      return "non_finite";
    case RejectCause::kUnknownRobot:
      return "unknown_robot";
    case RejectCause::kWrongRole:
      return "wrong_role";
    case RejectCause::kWrongTopic:
      return "wrong_topic";
    case RejectCause::kWrongSender:
      return "wrong_sender";
    case RejectCause::kUnknownSender:
      return "unknown_sender";
    case RejectCause::kWrongRun:
      return "wrong_run";
    case RejectCause::kOutOfOrder:
      return "out_of_order";
    case RejectCause::kForeignIncarnation:
      return "foreign_incarnation";
  }
  return "unknown";
}

StateFilter::StateFilter(const core::Scenario& scenario, Options options)
    : options_(std::move(options)) {
  if (options_.stale_after.count() <= 0) {
    throw std::invalid_argument("StateFilter: stale_after must be > 0 ms, got " +
                                std::to_string(options_.stale_after.count()));
  }
  auto add = [&](const std::string& id, RobotRole role) {
    if (!IsValidRobotId(id)) {
      throw std::invalid_argument("StateFilter: robot id '" + id + "' is not a valid robot id");
    }
    RobotTrack track;
    track.role = role;
    track.expected_sender =
        options_.expected_sender ? options_.expected_sender(id) : AgentParticipantName(id);
    if (!robots_.emplace(id, std::move(track)).second) {
      throw std::invalid_argument("StateFilter: robot id '" + id + "' appears twice");
    }
    order_.push_back(id);
  };
  for (const auto& s : scenario.shadowees) add(s.id, RobotRole::kShadowee);
  for (const auto& s : scenario.shadowers) add(s.id, RobotRole::kShadower);
}

Admission StateFilter::Reject(RejectCause cause) {
  ++rejected_[static_cast<std::size_t>(cause)];
  return Admission{cause, false};
}

Admission StateFilter::Admit(const RobotStateSample& sample, const SampleOrigin& origin) {
  if (!AllFinite(sample)) return Reject(RejectCause::kNonFinite);
  if (sample.run_id != options_.run_id) return Reject(RejectCause::kWrongRun);
  if (sample.robot_id != origin.topic_robot_id) return Reject(RejectCause::kWrongTopic);
  auto it = robots_.find(sample.robot_id);
  if (it == robots_.end()) return Reject(RejectCause::kUnknownRobot);
  RobotTrack& track = it->second;
  if (sample.role != track.role) return Reject(RejectCause::kWrongRole);
  if (!origin.sender) return Reject(RejectCause::kUnknownSender);
  if (*origin.sender != track.expected_sender) return Reject(RejectCause::kWrongSender);

  bool new_source = false;
  const bool same_source = track.source && track.source->writer == origin.writer &&
                           track.source->incarnation == sample.incarnation;
  if (same_source) {
    if (sample.sequence_number <= track.last_sequence) return Reject(RejectCause::kOutOfOrder);
    // The writer speaks again after its loss was reported (a cut link that came back, a
    // starved process): it is alive, and still this robot's source.
    track.lost = false;
  } else {
    // Only a lost writer can be replaced: a silent but alive one (a robot waiting in
    // lock-step) keeps its robot, so no impostor or duplicate process takes over by waiting.
    if (track.source && !track.lost) {
      return Reject(RejectCause::kForeignIncarnation);
    }
    track.source = Source{origin.writer, sample.incarnation};
    track.lost = false;
    new_source = true;
  }
  track.last_sequence = sample.sequence_number;
  track.last_fresh = origin.received;
  ++accepted_;
  return Admission{std::nullopt, new_source};
}

bool StateFilter::OnWriterLost(const Guid& writer) {
  bool bound = false;
  for (auto& [id, track] : robots_) {
    if (track.source && track.source->writer == writer) {
      track.lost = true;
      bound = true;
    }
  }
  return bound;
}

bool StateFilter::IsTrackStale(const RobotTrack& track, Clock::time_point now) const {
  return core::IsAbsentInput(track.source.has_value(), track.lost, now - track.last_fresh,
                             options_.stale_after);
}

bool StateFilter::IsStale(std::string_view robot_id, Clock::time_point now) const {
  auto it = robots_.find(robot_id);
  return it == robots_.end() || IsTrackStale(it->second, now);
}

bool StateFilter::SourceLost(std::string_view robot_id) const {
  auto it = robots_.find(robot_id);
  return it != robots_.end() && it->second.source && it->second.lost;
}

std::optional<StateFilter::Clock::time_point> StateFilter::LastFresh(
    std::string_view robot_id) const {
  auto it = robots_.find(robot_id);
  if (it == robots_.end() || !it->second.source) return std::nullopt;
  return it->second.last_fresh;
}

std::vector<std::string> StateFilter::StaleRobots(Clock::time_point now) const {
  std::vector<std::string> stale;
  for (const auto& id : order_) {
    if (IsTrackStale(robots_.find(id)->second, now)) stale.push_back(id);
  }
  return stale;
}

bool StateFilter::Knows(std::string_view robot_id) const {
  return robots_.find(robot_id) != robots_.end();
}

}  // namespace mocam::dds
