// mocam_rogue: a hostile process for the multi-process tests. It joins a run's domain, learns
// the run from the published scenario, and floods the state topic of one robot with bad
// samples, cycling through: a non-finite number, the wrong run, the wrong role, a valid-looking
// state published by another robot's process, a second source claiming the robot while its own
// agent is alive, a sample of an unknown robot id (`ghost`) on the target's topic, and a sample
// under the target's own participant name and incarnation whose sequence number goes backwards.
// Every one must be rejected and counted by the receivers and never reach a controller. Stops at
// the run's end or after --seconds; prints what it sent and how many readers matched each topic.
//
// Two causes of the admission filter (common/dds/state_filter.h) cannot be reached from another
// process, and the rogue shows why:
//  - unknown_robot: it also publishes `ghost` on ghost's own topic (rt/mocam/robot/ghost/state),
//    but no process reads that topic (agents read their peers' topics, the coordinator and the
//    recorder the scenario's robots'), so the sample reaches no filter ("readers matched" 0). On
//    the target's topic the same sample is counted wrong_topic (the check before unknown_robot):
//    the state type has no key, so it shares the readers' cache with the target's samples.
//  - out_of_order: order is checked within the bound source only, a writer GUID and an
//    incarnation. The backwards sample carries the genuine agent's participant name and
//    incarnation, but comes from the rogue's own DataWriter (a separate process cannot publish
//    from the genuine one's GUID without forging it, which would corrupt that writer's reliable
//    stream), so it is counted foreign_incarnation. tests/dds/state_filter_test.cc covers
//    out_of_order.
//
//   mocam_rogue --target ROBOT --impersonate OTHER [--seconds S] [--rate HZ] [--domain N]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <thread>

#include "common/core/robot_ids.h"
#include "common/dds/conversions.h"
#include "common/dds/qos.h"
#include "common/dds/topics.h"
#include "common/dds/writer.h"
#include "services/dds/control_readers.h"
#include "services/dds/inbox.h"
#include "services/dds/participant_factory.h"
#include "services/dds/signals_and_log.h"
#include "services/dds/state_readers.h"
#include "services/dds/wait_for_scenario.h"

namespace mocam {
namespace {

using Clock = std::chrono::steady_clock;

int RogueMain(int argc, char** argv) {
  std::string target;
  std::string other;
  double seconds = 60.0;
  double rate_hz = 500.0;
  services::DdsCliOptions dds_options;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const std::string value = argv[i + 1];
    if (key == "--target")
      target = value;
    else if (key == "--impersonate")
      other = value;
    else if (key == "--seconds")
      seconds = std::atof(value.c_str());
    else if (key == "--rate")
      rate_hz = std::atof(value.c_str());
    else if (key == "--domain")
      dds_options.domain = std::atoi(value.c_str());
  }
  if (target.empty() || other.empty() || target == other) {
    std::fprintf(stderr, "usage: mocam_rogue --target ROBOT --impersonate OTHER [--seconds S]\n");
    return 2;
  }
  services::InstallStopSignals();
  // One participant poses as the other robot's agent, one as the target's own.
  auto as_other = services::MakeParticipant(dds_options, dds::AgentParticipantName(other));
  auto as_twin = services::MakeParticipant(dds_options, dds::AgentParticipantName(target));
  services::Inbox inbox;
  services::ControlReaders control(as_other, &inbox, true, true, false);
  std::vector<services::InboxEvent> pending;
  const auto run =
      services::WaitForScenario(&inbox, Clock::now() + std::chrono::seconds(60), &pending);
  if (!run) {
    std::fprintf(stderr, "rogue: no scenario\n");
    return 1;
  }
  const int robot = core::RobotIndex(run->scenario, target);
  if (robot < 0) {
    std::fprintf(stderr, "rogue: %s is not in the scenario\n", target.c_str());
    return 2;
  }
  const dds::TopicQos qos = dds::StateQosForRun(run->run);
  const std::string topic = dds::RobotStateTopic(target);

  // Attack a running team: wait for START and for the target's own agent to have published
  // (so every receiver has bound the robot to its genuine source), then flood. Without DDS
  // Security an impostor that speaks before the genuine agent ever has could take its place;
  // that is outside what this test claims.
  services::StateReaders genuine(as_other, run->scenario, {robot}, qos, &inbox);
  bool started = false;
  bool seen = false;
  for (auto& e : pending) {
    if (const auto c = services::ControlOf(e, run->run.run_id)) {
      started = started || c->command() == msg::COMMAND_START;
    }
  }
  const Clock::time_point give_up = Clock::now() + std::chrono::seconds(120);
  while (!(started && seen) && !services::StopRequested() && Clock::now() < give_up) {
    std::vector<services::InboxEvent> events;
    inbox.WaitAndDrain(Clock::now() + std::chrono::milliseconds(50), &events);
    for (const auto& e : events) {
      if (const auto c = services::ControlOf(e, run->run.run_id)) {
        started = started || c->command() == msg::COMMAND_START;
      }
      if (const auto* a = std::get_if<services::StateArrival>(&e)) {
        seen = seen || a->meta.sender == dds::AgentParticipantName(target);
      }
    }
  }
  std::printf("rogue: the run is under way (START seen: %d, %s seen: %d); flooding\n", started,
              target.c_str(), seen);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  dds::Writer<msg::RobotState> from_other(as_other, topic, qos.writer);
  dds::Writer<msg::RobotState> from_twin(as_twin, topic, qos.writer);
  const std::string ghost_topic = dds::RobotStateTopic("ghost");
  dds::Writer<msg::RobotState> to_ghost(as_other, ghost_topic, qos.writer);
  // The ghost sample on the target's topic has a writer of its own, so that the writers of the
  // other kinds keep their histories to themselves.
  dds::Writer<msg::RobotState> ghost_on_target(as_other, topic, qos.writer);

  dds::RobotStateSample base;
  base.robot_id = target;
  base.role =
      robot < run->scenario.num_shadowees() ? dds::RobotRole::kShadowee : dds::RobotRole::kShadower;
  base.run_id = run->run.run_id;
  base.incarnation = dds::RandomIncarnation();
  base.stage = 0;
  base.position = {1.0, 2.0};
  base.r = 1.0;
  const char* kinds[] = {"non_finite",          "wrong_run",   "wrong_role", "wrong_sender",
                         "foreign_incarnation", "wrong_topic", "backwards",  "ghost_own_topic"};
  constexpr int kKinds = 8;
  std::uint64_t sent[kKinds] = {};
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  const Clock::time_point end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(seconds));
  std::uint64_t sequence = 1000000;  // far ahead of any real agent
  // The genuine agent's newest sample (its incarnation and highest sequence number so far).
  std::uint64_t genuine_incarnation = 0;
  std::uint64_t genuine_sequence = 0;
  const std::string target_name = dds::AgentParticipantName(target);
  auto note_genuine = [&](const services::InboxEvent& e) {
    const auto* a = std::get_if<services::StateArrival>(&e);
    if (a == nullptr || a->meta.sender != target_name) return;
    const std::uint64_t inc = a->data.incarnation();
    if (inc == base.incarnation || a->data.sequence_number() >= 1000000) return;  // ours
    if (inc != genuine_incarnation) genuine_sequence = 0;  // a restarted agent
    genuine_incarnation = inc;
    genuine_sequence = std::max(genuine_sequence, a->data.sequence_number());
  };
  bool over = false;
  for (std::uint64_t n = 0; !over && !services::StopRequested() && Clock::now() < end; ++n) {
    dds::RobotStateSample s = base;
    s.sequence_number = ++sequence;
    s.step = n;
    const int kind = static_cast<int>(n % kKinds);
    switch (kind) {
      case 0:
        s.position.x() = std::numeric_limits<double>::quiet_NaN();
        break;
      case 1:
        s.run_id = base.run_id ^ 0x5a5a;
        break;
      case 2:
        s.role = s.role == dds::RobotRole::kShadowee ? dds::RobotRole::kShadower
                                                     : dds::RobotRole::kShadowee;
        break;
      case 5:
      case 7:
        s.robot_id = "ghost";
        break;
      case 6:
        // Behind the genuine agent's newest sample, in its incarnation.
        s.incarnation = genuine_incarnation;
        s.sequence_number = genuine_sequence > 1 ? genuine_sequence - 1 : 0;
        break;
      default:
        break;
    }
    bool ok = false;
    if (kind == 7) {
      ok = to_ghost.Write(dds::ToMessage(s));
    } else if (kind == 5) {
      ok = ghost_on_target.Write(dds::ToMessage(s));
    } else if (kind == 6) {
      ok = genuine_incarnation != 0 && from_twin.Write(dds::ToMessage(s));
    } else {
      ok = (kind == 4 ? from_twin : from_other).Write(dds::ToMessage(s));
    }
    if (ok) ++sent[kind];
    std::vector<services::InboxEvent> events;
    inbox.WaitAndDrain(Clock::now() + std::chrono::duration_cast<Clock::duration>(period), &events);
    for (const auto& e : events) {
      note_genuine(e);
      if (const auto c = services::ControlOf(e, run->run.run_id)) {
        over = over || c->command() == msg::COMMAND_DONE || c->command() == msg::COMMAND_STOP;
      }
    }
  }
  std::printf("rogue: %s\n", over ? "the run is over" : "stopped flooding (time or signal)");
  std::printf("rogue sent:");
  for (int k = 0; k < kKinds; ++k)
    std::printf(" %s=%llu", kinds[k], static_cast<unsigned long long>(sent[k]));
  std::printf("\n");
  // The rogue's own reader of the target's topic is among the target topic's readers.
  std::printf("readers matched: %s %zu, %s %zu\n", topic.c_str(), from_other.matched(),
              ghost_topic.c_str(), to_ghost.matched());
  return 0;
}

}  // namespace
}  // namespace mocam

int main(int argc, char** argv) {
  // Line by line into the test's log, so a rogue that has to be killed leaves what it got to.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  return mocam::RogueMain(argc, argv);
}
