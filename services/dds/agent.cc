#include "services/dds/agent.h"

#include "common/core/index.h"
#include "common/dds/identity.h"
#include "common/dds/qos.h"
#include "common/dds/topics.h"
#include "common/runtime/control_periods.h"
#include "common/runtime/realtime_agent.h"
#include "services/dds/process_state.h"

namespace mocam::services {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

Agent::Agent(const std::shared_ptr<dds::Participant>& participant, dds::ScenarioAndRun run,
             int robot, StatusWriter* status, Inbox* inbox, const runtime::FleetRobot& embodiment)
    : run_(std::move(run)),
      scenario_(run_.scenario),
      robot_(robot),
      id_(core::RobotId(scenario_, robot)),
      lockstep_(run_.run.mode == dds::RunMode::kLockstep),
      L_(scenario_),
      qos_(dds::StateQosForRun(run_.run, dds::StateReaderUse::kControl)),
      status_(status),
      inbox_(inbox),
      writer_(participant, scenario_, robot, run_.run.run_id, qos_, lockstep_),
      filter_(scenario_, {run_.run.run_id, run_.run.stale_timeout, {}}),
      stage_filter_(scenario_, {run_.run.run_id, run_.run.stale_timeout, {}}),
      gate_(process_start_unix_ns_, Clock::now()),
      recorder_name_(dds::ParticipantName({dds::ProcessRole::kRecorder, "", ""})) {
  // In lock-step a shadower also reads the robots its shadowee's input needs (it evaluates
  // that input).
  peers_ = lockstep_ ? runtime::LockstepPeers(L_, robot) : runtime::RealtimePeers(L_, robot);
  if (lockstep_) {
    session_.emplace(
        L_, robot, run_.run.recorded, run_.run.stale_timeout,
        [this](const runtime::RobotSample& s) { return Publish(s); },
        [this](int i) { return core::RobotId(scenario_, i); });
  }
  // Samples are handled on the Fast DDS thread that received them (OnArrival): a lock-step
  // agent computes and publishes its next stage there, without waking its own thread.
  readers_ = std::make_unique<StateReaders>(
      participant, scenario_, peers_, qos_, [this](InboxEvent&& e) { OnArrival(e); },
      [inbox](InboxEvent e) { inbox->Push(std::move(e)); }, /*stages=*/lockstep_);
  dds::Reader<msg::RobotState>::Callbacks resume;
  resume.on_sample = [inbox](const msg::RobotState& data, const dds::SampleMeta& meta) {
    inbox->Push(ResumeArrival{data, meta});
  };
  resume_reader_ = std::make_unique<dds::Reader<msg::RobotState>>(
      participant, dds::RobotResumeTopic(id_), dds::ResumeQos().reader, std::move(resume));
  if (embodiment.plant != runtime::PlantType::kSim) {  // before READY: the pose is there at START
    const core::StateVector x0 = core::InitialState(scenario_);
    std::vector<core::Vec2> z;
    core::RobotPositions(scenario_, x0, &z);
    const core::StateLayout& layout = L_.layout();
    const double psi0 = layout.is_unicycle(robot) ? x0[layout.heading(robot)] : 0.0;
    ros2_plant_ =
        std::make_unique<Ros2Plant>(participant, id_, embodiment, core::BodyOf(scenario_, robot),
                                    z[core::Idx(robot)], psi0, run_.run.stale_timeout);
    Log(ros2_plant_->Describe());
  }
}

bool Agent::HandleAll(std::vector<InboxEvent>* events) {
  std::lock_guard<std::mutex> lock(mutex_);
  return HandleAllLocked(events);
}

int Agent::exit_status() {
  std::lock_guard<std::mutex> lock(mutex_);
  return exit_status_;
}

int Agent::Run() {
  if (!WaitUntilStarted()) return StopRequested() ? 1 : exit_status_;
  Log("started");
  const int status = lockstep_ ? RunLockstep() : RunRealtime();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    advancing_ = false;
  }
  // The recorder may still be a step behind: let it have our last samples before we leave.
  if (!writer_.WaitForAcknowledgments(std::chrono::seconds(5))) {
    LogWarn("not every reader acknowledged the last states within 5 s");
  }
  std::lock_guard<std::mutex> lock(mutex_);
  status_->Publish(status == 0 ? msg::PROCESS_DONE : msg::PROCESS_FAILED,
                   status == 0 ? "" : "run ended without success", 0, Rejected());
  ReportRejections();
  return status;
}

void Agent::OnArrival(InboxEvent& event) {
  std::lock_guard<std::mutex> lock(mutex_);
  Handle(event);
  if (advancing_) session_->Advance(Clock::now());
}

bool Agent::Handle(InboxEvent& event) {
  if (auto* a = std::get_if<StateArrival>(&event)) {
    const dds::RobotStateSample wire = dds::FromMessage(a->data);
    // Each topic of a robot (state, stage) has its own writer, hence its own source.
    dds::StateFilter& filter = a->stage_topic ? stage_filter_ : filter_;
    // The sender's name moves into the origin (not needed after admission).
    const dds::Admission verdict =
        filter.Admit(wire, dds::ToOrigin(std::move(a->meta), a->topic_robot_id));
    if (!verdict.accepted()) {
      NoteRejection(*verdict.rejected, a->topic_robot_id, a->stage_topic);
      return true;
    }
    const int robot = core::RobotIndex(scenario_, wire.robot_id);
    const runtime::RobotSample sample = dds::ToRobotSample(a->data, robot);
    if (session_) {
      session_->Receive(sample, wire.sequence_number);
    } else {
      latest_[robot] = {sample, a->meta.received};  // what the real-time control step reads
    }
    return true;
  }
  if (auto* lost = std::get_if<WriterLost>(&event)) {
    // Only the loss of the robot's bound source matters (not of a rejected impostor's); the
    // state topic's writer is lost with the stage topic's and reports it.
    if (lost->stage_topic) {
      stage_filter_.OnWriterLost(lost->writer);
      return true;
    }
    if (filter_.OnWriterLost(lost->writer)) {
      LogWarn("lost the state writer of " + lost->topic_robot_id + " (liveliness)");
      if (gate_.started()) {
        status_->Publish(msg::PROCESS_HOLDING,
                         "lost the state of " + lost->topic_robot_id + " (its writer is gone)",
                         session_ && session_->started() ? session_->agent().step() : 0,
                         Rejected());
      }
    }
    return true;
  }
  if (auto* point = std::get_if<ResumeArrival>(&event)) {
    OnResumePoint(*point);
    return true;
  }
  if (auto* status = std::get_if<msg::ProcessStatus>(&event)) {
    OnStatus(*status);
    return true;
  }
  if (auto* gone = std::get_if<ProcessLost>(&event)) {
    if (gone->process_name == recorder_name_ && session_ && session_->OnRecorderGone()) {
      LogWarn("the recorder left (its process is gone): no longer paced by it");
    }
    return true;
  }
  if (const auto control = ControlOf(event, run_.run.run_id)) {
    switch (control->command()) {
      case msg::COMMAND_START:
        gate_.OnStart(control->stamp_unix_ns());
        return true;
      case msg::COMMAND_DONE:
        Log("run done: " + control->reason().to_string());
        exit_status_ = 0;
        return false;
      case msg::COMMAND_STOP:
        Log("run stopped: " + control->reason().to_string());
        exit_status_ = 1;
        return false;
      default:
        return true;
    }
  }
  return true;
}

bool Agent::HandleAllLocked(std::vector<InboxEvent>* events) {
  bool go_on = true;
  for (InboxEvent& e : *events) go_on = Handle(e) && go_on;
  events->clear();
  return go_on;
}

bool Agent::WaitUntilStarted() {
  std::vector<InboxEvent> events;
  while (!StopRequested()) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!HandleAllLocked(&events)) return false;
    const auto d = gate_.Poll(Clock::now(), readers_->AllMatched(), resume_.has_value());
    if (d.say_rejoining) {
      Log("the run is under way: rejoining, waiting for a resume point from the coordinator");
      status_->Publish(msg::PROCESS_HOLDING, "rejoining: waiting for a resume point");
    }
    if (d.say_ready) {
      status_->Publish(msg::PROCESS_READY, "matched " + std::to_string(peers_.size()) + " peers");
      Log("ready: " + std::string(lockstep_ ? "lock-step" : "real-time") + ", " +
          std::to_string(peers_.size()) + " peers");
    }
    if (d.outcome == runtime::StartGate::Outcome::kRun) {
      if (gate_.rejoining()) {
        Log("resuming from step " + std::to_string(resume_->step) +
            ", t = " + std::to_string(resume_->t_s) + " s");
      }
      return true;
    }
    if (d.outcome == runtime::StartGate::Outcome::kFail) {
      LogError("no resume point within " + std::to_string(gate_.rejoin_timeout().count()) + " s");
      return false;
    }
    lock.unlock();
    inbox_->WaitAndDrain(Clock::now() + milliseconds(50), &events);
  }
  return false;
}

int Agent::RunLockstep() {
  std::unique_lock<std::mutex> lock(mutex_);
  session_->Start(resume_, Clock::now());
  status_->Publish(msg::PROCESS_RUNNING);
  advancing_ = true;  // from now on arrivals advance the agent (OnArrival)
  std::vector<InboxEvent> events;
  lock.unlock();
  while (!StopRequested()) {
    lock.lock();
    if (!HandleAllLocked(&events)) return exit_status_;
    // What the events handled here allow (the recorder's window moved, samples that came
    // before the run); arrivals advance the agent on their own thread.
    session_->Advance(Clock::now());
    const Clock::time_point now = Clock::now();
    const runtime::LockstepSession::Report report = session_->Poll(now);
    const runtime::LockstepAgent& agent = session_->agent();
    if (report.fail) {
      status_->Publish(msg::PROCESS_FAILED, "state outside the domain D of L");
      LogError("state outside the domain D of L");
      return 1;
    }
    if (report.resumed) {
      Log("resumed at step " + std::to_string(agent.step()));
      status_->Publish(msg::PROCESS_RUNNING, "", agent.step(), Rejected());
    }
    if (report.stalled) {
      // The running total stays in the line: tests read the largest one as the run's count.
      log::Limited(stall_log_, log::Level::kWarn,
                   "stalled at step " + std::to_string(agent.step()) + " stage " +
                       std::to_string(agent.stage()) + ": republished the last step (" +
                       std::to_string(session_->republications()) + " time(s) in this run)");
    }
    if (report.hold) {
      Log("holding: " + report.reason);
      status_->Publish(msg::PROCESS_HOLDING, report.reason, agent.step(), Rejected());
    }
    writer_.AssertAlive();
    lock.unlock();
    inbox_->WaitAndDrain(now + milliseconds(50), &events);
  }
  return 1;
}

int Agent::RunRealtime() {
  const core::StateVector x0 = core::InitialState(scenario_);
  std::vector<core::Vec2> z;
  core::RobotPositions(scenario_, x0, &z);
  const core::Vec2 z0 = resume_ ? resume_->position : z[core::Idx(robot_)];
  // The simulated body: a point mass, or a differential drive whose control point is z.
  std::unique_ptr<runtime::Plant> simulated;
  const core::StateLayout& layout = L_.layout();
  if (layout.is_unicycle(robot_)) {
    const double psi0 = resume_ ? resume_->heading : x0[layout.heading(robot_)];
    simulated = std::make_unique<runtime::SimulatedUnicycle>(
        z0, psi0, core::BodyOf(scenario_, robot_).unicycle->look_ahead);
  } else {
    simulated = std::make_unique<runtime::SimulatedPlant>(z0);
  }
  // With a ROS 2 plant, a pose that is missing or stale makes the agent hold (Plant::Fresh).
  runtime::Plant* plant =
      ros2_plant_ ? static_cast<runtime::Plant*>(ros2_plant_.get()) : simulated.get();
  const double stale_s = std::chrono::duration<double>(run_.run.stale_timeout).count();
  runtime::RealtimeAgent agent(L_, robot_, plant, stale_s, run_.run.time_scale);
  std::unique_lock<std::mutex> lock(mutex_);
  runtime::ControlPeriods clock(
      runtime::SteadyTimeOf(gate_.start_unix_ns(), Clock::now(), NowUnixNs()),
      run_.run.control_rate_hz, run_.run.time_scale, scenario_.integration.t_max_s);
  Publish(agent.Current(clock.ScenarioTime(Clock::now())));
  status_->Publish(msg::PROCESS_RUNNING);
  bool holding = false;
  std::vector<InboxEvent> events;
  while (!StopRequested()) {
    writer_.AssertAlive();
    lock.unlock();
    inbox_->WaitAndDrain(std::min(clock.next(), Clock::now() + milliseconds(100)), &events);
    lock.lock();
    if (!HandleAllLocked(&events)) break;
    const Clock::time_point now = Clock::now();
    const std::optional<double> t_s = clock.Poll(now);
    if (!t_s) continue;
    const runtime::RealtimeAgent::Tick tick = agent.Step(
        [&](int peer) -> std::optional<runtime::PeerState> {
          const auto it = latest_.find(peer);
          if (it == latest_.end()) return std::nullopt;
          return runtime::PeerState{
              it->second.sample, std::chrono::duration<double>(now - it->second.received).count(),
              filter_.SourceLost(core::RobotId(scenario_, peer))};
        },
        *t_s, clock.dt_s());
    Publish(tick.sample, tick.holding ? dds::Health::kHoldingStale : dds::Health::kOk, tick.reason);
    if (tick.holding != holding) {
      holding = tick.holding;
      Log(holding ? "holding: " + tick.reason : "resumed");
      status_->Publish(holding ? msg::PROCESS_HOLDING : msg::PROCESS_RUNNING, tick.reason,
                       tick.sample.step, Rejected());
    }
  }
  // The run is over (DONE, STOP, or a stop signal): the robot stops now, not when its own
  // command timeout notices that commands stopped (the plant sends zero again when destroyed).
  if (ros2_plant_) ros2_plant_->Stop();
  Log("control periods " + std::to_string(clock.periods()) + ", missed " +
      std::to_string(clock.missed()));
  return StopRequested() ? 1 : exit_status_;
}

bool Agent::Publish(const runtime::RobotSample& sample, dds::Health health,
                    const std::string& reason) {
  if (writer_.Publish(sample, health, reason)) return true;
  ++failed_writes_;
  log::Limited(
      write_failure_log_, log::Level::kWarn,
      "state write failed " + std::to_string(failed_writes_) + " time(s) (transport busy)");
  return false;
}

void Agent::OnResumePoint(const ResumeArrival& point) {
  const dds::RobotStateSample wire = dds::FromMessage(point.data);
  runtime::ResumeOffer offer;
  offer.from_coordinator =
      point.meta.sender == dds::ParticipantName({dds::ProcessRole::kCoordinator, "", ""});
  offer.run_id = wire.run_id;
  offer.robot_id = wire.robot_id;
  offer.wire_stage = wire.stage;
  offer.published_unix_ns = point.meta.source_unix_ns;
  offer.sample = dds::ToRobotSample(point.data, robot_);
  const runtime::ResumeVerdict verdict =
      runtime::AdmitResumePoint(offer, run_.run.run_id, id_, lockstep_, process_start_unix_ns_);
  if (verdict.kind == runtime::ResumeVerdict::kReject) {
    LogWarn("rejected a resume point: " + verdict.why);
  } else if (verdict.kind == runtime::ResumeVerdict::kAccept && !resume_) {
    resume_ = offer.sample;
  }
}

void Agent::OnStatus(const msg::ProcessStatus& status) {
  if (!session_ || status.run_id() != run_.run.run_id ||
      status.process_name().to_string() != recorder_name_) {
    return;
  }
  const std::string gone = session_->OnRecorderStatus(StateOf(status), status.step());
  if (!gone.empty()) LogWarn("the recorder left (" + gone + "): no longer paced by it");
}

void Agent::NoteRejection(dds::RejectCause cause, const std::string& topic_robot,
                          bool stage_topic) {
  const std::uint64_t n = (stage_topic ? stage_filter_ : filter_).rejected(cause);
  // One limiter per topic kind and cause, as the counts are kept.
  log::RateLimiter& limiter =
      rejection_log_.try_emplace({stage_topic, static_cast<int>(cause)}, kRepeatLogInterval)
          .first->second;
  log::Limited(limiter, log::Level::kWarn,
               std::string("rejected ") + std::to_string(n) + " sample(s) on the " +
                   (stage_topic ? "stage" : "state") + " topic of " + topic_robot + ": " +
                   dds::ToString(cause));
}

dds::RejectCounts Agent::Rejected() const {
  dds::RejectCounts sum = filter_.rejected();
  for (std::size_t c = 0; c < dds::kNumRejectCauses; ++c) sum[c] += stage_filter_.rejected()[c];
  return sum;
}

void Agent::ReportRejections() const {
  Log(AdmissionReport(filter_.accepted() + stage_filter_.accepted(), Rejected(), "peer"));
}

}  // namespace mocam::services
