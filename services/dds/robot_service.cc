#include "services/dds/robot_service.h"

#include <cmath>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "common/core/index.h"
#include "common/core/robot_ids.h"
#include "common/core/scenario_validation.h"
#include "common/core/state.h"
#include "common/dds/qos.h"
#include "common/dds/reader.h"
#include "common/dds/topics.h"
#include "common/dds/writer.h"
#include "common/log/log.h"
#include "common/runtime/fleet_summary.h"
#include "common/runtime/robot_frames.h"
#include "common/runtime/robot_models.h"
#include "services/dds/control_readers.h"
#include "services/dds/inbox.h"
#include "services/dds/participant_factory.h"
#include "services/dds/signals_and_log.h"
#include "services/dds/state_readers.h"
#include "services/dds/wait_for_scenario.h"
#include "services/dds/wall_clock.h"

namespace mocam::services {
namespace {

using Clock = std::chrono::steady_clock;
using runtime::CommandFrame;
using runtime::CommandType;
using runtime::PlantType;
using runtime::Pose2;
using runtime::PoseType;
using std::chrono::milliseconds;

/// What the robot is: a differential drive (body commands), a holonomic robot (world
/// commands), or an observed robot on its prescribed path.
enum class Model { kDifferentialDrive, kHolonomic, kPath };

/// The robot's latest committed state published by its agent in the run under way, if any
/// (transient local: the agent's recent states arrive on matching).
std::optional<msg::RobotState> LatestAgentState(
    const std::shared_ptr<dds::Participant>& participant, const dds::ScenarioAndRun& run,
    const std::string& id) {
  dds::Reader<msg::RobotState> reader(
      participant, dds::RobotStateTopic(id),
      dds::StateQosForRun(run.run, dds::StateReaderUse::kWatch).reader);
  if (!reader.WaitForMatched(1, milliseconds(1500))) return std::nullopt;
  std::optional<msg::RobotState> latest;
  const Clock::time_point until = Clock::now() + milliseconds(1000);
  std::vector<dds::Reader<msg::RobotState>::Sample> samples;
  while (Clock::now() < until && !StopRequested()) {
    reader.WaitForData(milliseconds(100));
    samples.clear();
    reader.Take(&samples);
    for (auto& s : samples) {
      if (s.meta.sender != dds::AgentParticipantName(id) || s.data.run_id() != run.run.run_id ||
          !std::isfinite(s.data.x()) || !std::isfinite(s.data.y()) ||
          !std::isfinite(s.data.heading())) {
        continue;
      }
      if (!latest || s.data.stamp_unix_ns() > latest->stamp_unix_ns()) latest = s.data;
    }
    if (latest && samples.empty()) break;  // history delivered
  }
  return latest;
}

/// The start pose (world) from the run: the latest state of the robot's agent, else the
/// scenario's initial position. A unicycle's state is its control point: its axle lies ℓ
/// behind.
Pose2 StartFromRun(const std::shared_ptr<dds::Participant>& participant,
                   const dds::ScenarioAndRun& run, int robot, const std::string& id) {
  const core::RobotBody body = core::BodyOf(run.scenario, robot);
  std::vector<core::Vec2> z;
  core::RobotPositions(run.scenario, core::InitialState(run.scenario), &z);
  core::Vec2 point = z[core::Idx(robot)];
  double heading = body.unicycle != nullptr ? core::InitialHeading(run.scenario, robot) : 0.0;
  const std::optional<msg::RobotState> latest = LatestAgentState(participant, run, id);
  if (latest) {
    std::ostringstream where;
    where << "starting at the robot's latest state, published by its agent at t = " << latest->t()
          << " s";
    Log(where.str());
    point = core::Vec2(latest->x(), latest->y());
    if (body.unicycle != nullptr) heading = latest->heading();
  } else {
    Log("no state of " + id + " from its agent: starting at the scenario's initial position");
  }
  // The published pose is the axle's, whose control point the agent computes (an observed
  // unicycle's path, too, is its axle's).
  if (body.unicycle != nullptr) return runtime::AxleOf(point, heading, body.unicycle->look_ahead);
  return Pose2{point.x(), point.y(), heading};
}

std::string Position(const Pose2& p) {
  std::ostringstream out;
  out << "(" << p.x << ", " << p.y << ") m, heading " << p.yaw << " rad";
  return out.str();
}

/// -0 printed as 0: the last-command line is read by tests and people alike.
double Printable(double v) { return v + 0.0; }

/// The documented line of the last command received (docs/ROBOTS.md).
std::string LastCommandLine(Model model, const runtime::CommandWatchdog& watchdog, double t_s,
                            double received_at_s) {
  std::ostringstream out;
  out << "last command: ";
  if (model == Model::kPath) {
    out << "none (an observed robot reads no command)";
  } else if (!watchdog.received()) {
    out << "none received";
  } else {
    const runtime::PlanarTwist& c = watchdog.last();
    if (model == Model::kDifferentialDrive) {
      out << "v=" << Printable(c.linear.x()) << " omega=" << Printable(c.angular);
    } else {
      out << "linear=(" << Printable(c.linear.x()) << "," << Printable(c.linear.y()) << ")";
    }
    out << ", " << std::lround((t_s - received_at_s) * 1e3) << " ms before exit";
  }
  return out.str();
}

void Stamp(std_msgs::msg::Header* header, const std::string& frame_id) {
  const std::int64_t stamp = NowUnixNs();
  header->stamp().sec(static_cast<std::int32_t>(stamp / 1000000000));
  header->stamp().nanosec(static_cast<std::uint32_t>(stamp % 1000000000));
  header->frame_id(frame_id);
}

void Fill(geometry_msgs::msg::Pose* out, const Pose2& pose) {
  out->position().x(pose.x);
  out->position().y(pose.y);
  out->position().z(0.0);
  const runtime::Quaternion q = runtime::QuaternionOfYaw(pose.yaw);
  out->orientation().x(q.x);
  out->orientation().y(q.y);
  out->orientation().z(q.z);
  out->orientation().w(q.w);
}

/// Publishes the measured pose as the configured type.
class PoseWriter {
 public:
  /// Offers `deadline` and logs (at most once a second) when it misses it: a robot that falls
  /// behind its rate.
  PoseWriter(const std::shared_ptr<dds::Participant>& participant,
             const runtime::PoseSource& source, milliseconds deadline)
      : source_(source) {
    const auto qos = dds::MeasuredPoseQos(deadline).writer;
    const std::string topic = runtime::DdsTopicOf(source.topic);
    auto missed = [this](const eprosima::fastdds::dds::OfferedDeadlineMissedStatus& s) {
      log::Limited(deadline_log_, log::Level::kWarn,
                   "pose deadline missed " + std::to_string(s.total_count) + " time(s)");
    };
    if (source.type == PoseType::kPoseStamped) {
      dds::Writer<geometry_msgs::msg::PoseStamped>::Callbacks callbacks;
      callbacks.on_deadline_missed = missed;
      pose_stamped_ = std::make_unique<dds::Writer<geometry_msgs::msg::PoseStamped>>(
          participant, topic, qos, std::move(callbacks));
    } else {
      dds::Writer<nav_msgs::msg::Odometry>::Callbacks callbacks;
      callbacks.on_deadline_missed = missed;
      odometry_ = std::make_unique<dds::Writer<nav_msgs::msg::Odometry>>(participant, topic, qos,
                                                                         std::move(callbacks));
    }
  }

  /// `pose` in the pose frame; `v`, `omega`: the body-frame twist (Odometry only), `lateral`
  /// the body-frame y velocity of a holonomic robot.
  bool Write(const Pose2& pose, double v, double lateral, double omega) {
    if (pose_stamped_) {
      geometry_msgs::msg::PoseStamped m;
      Stamp(&m.header(), source_.frame_id);
      Fill(&m.pose(), pose);
      return pose_stamped_->Write(m);
    }
    nav_msgs::msg::Odometry m;
    Stamp(&m.header(), source_.frame_id);
    m.child_frame_id("base_link");
    Fill(&m.pose().pose(), pose);
    m.twist().twist().linear().x(v);
    m.twist().twist().linear().y(lateral);
    m.twist().twist().angular().z(omega);
    return odometry_->Write(m);
  }

 private:
  runtime::PoseSource source_;
  log::RateLimiter deadline_log_{std::chrono::seconds(1)};  // before the writers that use it
  std::unique_ptr<dds::Writer<geometry_msgs::msg::PoseStamped>> pose_stamped_;
  std::unique_ptr<dds::Writer<nav_msgs::msg::Odometry>> odometry_;
};

}  // namespace

int RunRobot(const RobotOptions& options) {
  if (options.fleet_file.empty()) {
    return RunRobot(options, runtime::DefaultRos2Robot(options.robot_id), nullptr);
  }
  runtime::Fleet fleet;
  try {
    fleet = runtime::LoadFleetFile(options.fleet_file);
  } catch (const core::ScenarioError& e) {
    LogError(e.what());
    return 2;
  }
  const auto it = fleet.robots.find(options.robot_id);
  if (it == fleet.robots.end()) {
    LogError("robot " + options.robot_id + " is not in fleet file " + options.fleet_file +
             " (a robot it does not list is plant: sim, simulated inside its agent)");
    return 2;
  }
  if (it->second.plant == PlantType::kSim) {
    LogError("robot " + options.robot_id + " is plant: sim in " + options.fleet_file +
             ": its agent simulates it; mocam robot stands in for ros2 and observed robots only");
    return 2;
  }
  return RunRobot(options, it->second, &fleet);
}

int RunRobot(const RobotOptions& options, const runtime::FleetRobot& robot,
             const runtime::Fleet* fleet) {
  if (options.x.has_value() != options.y.has_value()) {
    LogError("--x and --y go together (the start position, m, world); give both or neither");
    return 2;
  }
  if (options.heading && !options.x) {
    LogError("--heading goes with --x and --y (the start pose, world)");
    return 2;
  }
  for (const auto& v : {options.x, options.y, options.heading}) {
    if (v && !std::isfinite(*v)) {
      LogError("--x/--y/--heading must be finite numbers");
      return 2;
    }
  }
  const runtime::SimulatedRobot& sim = robot.simulated;
  const double rate_hz = options.rate_hz.value_or(sim.rate_hz);
  if (!(rate_hz > 0) || rate_hz > 1000 || !std::isfinite(rate_hz)) {
    LogError("--rate (or simulated.rate_hz) must be in (0, 1000] Hz");
    return 2;
  }
  if (!robot.pose || (robot.plant == PlantType::kRos2 && !robot.command) ||
      (robot.plant == PlantType::kObserved && !sim.path)) {
    LogError("robot " + options.robot_id +
             ": a ros2 robot needs a command and a pose, an observed one a pose and "
             "simulated.path");
    return 2;
  }
  const Model model = robot.plant == PlantType::kObserved           ? Model::kPath
                      : robot.command->frame == CommandFrame::kBody ? Model::kDifferentialDrive
                                                                    : Model::kHolonomic;
  const runtime::PoseSource& source = *robot.pose;
  // The models check their own parameters; built once here so that bad ones exit 2 at once.
  try {
    runtime::CommandWatchdog check_timeout(sim.cmd_timeout_s);
    runtime::MeasurementNoise check_noise(sim.position_noise, sim.heading_noise, sim.seed);
    if (model == Model::kDifferentialDrive) {
      runtime::DifferentialDrive(Pose2{}, sim.max_acceleration, sim.max_angular_acceleration);
    } else if (model == Model::kHolonomic) {
      runtime::HolonomicRobot(core::Vec2::Zero(), sim.max_acceleration);
    } else {
      runtime::PathFollower(*sim.path, core::Vec2::Zero());
    }
  } catch (const std::invalid_argument& e) {
    LogError("robot " + options.robot_id + ": simulated: " + e.what());
    return 2;
  }

  InstallStopSignals();
  auto participant = MakeParticipant(options.dds, "mocam/robot/" + options.robot_id);
  Log("joined domain " + std::to_string(participant->domain_id()) + " (" +
      std::string(dds::ToString(participant->profile())) + " profile), team " +
      participant->team());

  Pose2 start;
  if (options.x) {
    start = Pose2{*options.x, *options.y, options.heading.value_or(0.0)};
  } else {
    Inbox inbox;
    std::vector<InboxEvent> pending;
    std::optional<dds::ScenarioAndRun> run;
    {
      ControlReaders control(participant, &inbox, /*scenario=*/true, /*control=*/false,
                             /*status=*/false);
      Log("waiting for the scenario (no --x/--y)");
      run = WaitForScenario(&inbox, Clock::now() + options.scenario_timeout, &pending);
    }
    if (!run) {
      if (StopRequested()) return 0;
      LogError("no valid scenario within " + std::to_string(options.scenario_timeout.count()) +
               " s (give --x and --y to start without one)");
      return 1;
    }
    const int index = core::RobotIndex(run->scenario, options.robot_id);
    if (index < 0) {
      LogError("robot " + options.robot_id + " is not in scenario " + run->scenario.name);
      return 2;
    }
    if (fleet != nullptr) {
      try {
        runtime::ValidateFleetAgainst(*fleet, run->scenario);
      } catch (const core::ScenarioError& e) {
        LogError(e.what());
        return 2;
      }
    }
    start = StartFromRun(participant, *run, index, options.robot_id);
  }

  std::mutex mutex;  // watchdog, counters: the command callback and the loop
  runtime::CommandWatchdog watchdog(sim.cmd_timeout_s);
  double received_at_s = 0.0;
  std::uint64_t commands = 0;
  std::uint64_t rejected = 0;
  std::uint64_t other_frame = 0;
  const Clock::time_point t0 = Clock::now();
  auto since_start = [t0](Clock::time_point t) {
    return std::chrono::duration<double>(t - t0).count();
  };
  std::optional<runtime::DifferentialDrive> drive;
  std::optional<runtime::HolonomicRobot> holonomic;
  std::optional<runtime::PathFollower> path;
  if (model == Model::kDifferentialDrive) {
    drive.emplace(start, sim.max_acceleration, sim.max_angular_acceleration);
  } else if (model == Model::kHolonomic) {
    holonomic.emplace(core::Vec2(start.x, start.y), sim.max_acceleration);
  } else {
    path.emplace(*sim.path, core::Vec2(start.x, start.y));
  }
  runtime::MeasurementNoise noise(sim.position_noise, sim.heading_noise, sim.seed);

  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
  // Repeated events, logged at most once a second; declared before the endpoints that use them.
  log::RateLimiter rejection_log{std::chrono::seconds(1)};
  log::RateLimiter frame_log{std::chrono::seconds(1)};
  log::RateLimiter write_failure_log{std::chrono::seconds(1)};
  PoseWriter pose_writer(participant, source,
                         std::chrono::duration_cast<milliseconds>(3 * period) + milliseconds(1));

  std::string expected_frame_id;
  if (robot.command) {
    expected_frame_id = !robot.command->frame_id.empty()     ? robot.command->frame_id
                        : model == Model::kDifferentialDrive ? "base_link"
                                                             : source.frame_id;
  }
  auto on_command = [&](const geometry_msgs::msg::Twist& twist, const std::string* frame_id) {
    std::lock_guard<std::mutex> lock(mutex);
    const runtime::PlanarTwist command{core::Vec2(twist.linear().x(), twist.linear().y()),
                                       twist.angular().z()};
    const double now = since_start(Clock::now());
    if (!watchdog.Receive(command, now)) {
      log::Limited(rejection_log, log::Level::kWarn,
                   "rejected " + std::to_string(++rejected) + " command(s): not finite");
      return;
    }
    received_at_s = now;
    // A base controller obeys a stamped twist whatever its frame_id; the mismatch is reported.
    if (frame_id != nullptr && *frame_id != expected_frame_id) {
      log::Limited(frame_log, log::Level::kWarn,
                   std::to_string(++other_frame) + " command(s) in frame '" + *frame_id +
                       "', expected '" + expected_frame_id + "'");
    }
    if (++commands == 1) Log("first command received");
  };
  std::unique_ptr<dds::Reader<geometry_msgs::msg::Twist>> twist_reader;
  std::unique_ptr<dds::Reader<geometry_msgs::msg::TwistStamped>> stamped_reader;
  if (model != Model::kPath) {
    const std::string topic = runtime::DdsTopicOf(robot.command->topic);
    if (robot.command->type == CommandType::kTwist) {
      dds::Reader<geometry_msgs::msg::Twist>::Callbacks callbacks;
      callbacks.on_sample = [&on_command](const geometry_msgs::msg::Twist& twist,
                                          const dds::SampleMeta&) { on_command(twist, nullptr); };
      twist_reader = std::make_unique<dds::Reader<geometry_msgs::msg::Twist>>(
          participant, topic, dds::CmdVelQos().reader, std::move(callbacks));
    } else {
      dds::Reader<geometry_msgs::msg::TwistStamped>::Callbacks callbacks;
      callbacks.on_sample = [&on_command](const geometry_msgs::msg::TwistStamped& stamped,
                                          const dds::SampleMeta&) {
        on_command(stamped.twist(), &stamped.header().frame_id());
      };
      stamped_reader = std::make_unique<dds::Reader<geometry_msgs::msg::TwistStamped>>(
          participant, topic, dds::CmdVelQos().reader, std::move(callbacks));
    }
  }

  std::ostringstream settings;
  settings << "driving " << options.robot_id << " from " << Position(start) << " (world): ";
  if (model == Model::kPath) {
    settings << "observed, on its "
             << (sim.path->shape == runtime::PrescribedPath::Shape::kCircle ? "circle"
                                                                            : "lawn-mower path")
             << " at " << sim.path->speed << " m/s, no command";
  } else {
    settings << (model == Model::kDifferentialDrive ? "differential drive" : "holonomic")
             << ", commands " << runtime::RosTypeName(robot.command->type) << " on "
             << robot.command->topic << " ("
             << (model == Model::kDifferentialDrive ? "body" : "world") << " frame), timeout "
             << std::lround(sim.cmd_timeout_s * 1e3) << " ms, max acceleration "
             << sim.max_acceleration << " m/s²";
    if (model == Model::kDifferentialDrive) {
      settings << ", " << sim.max_angular_acceleration << " rad/s²";
    }
  }
  settings << "; pose " << runtime::RosTypeName(source.type) << " on " << source.topic << " in '"
           << source.frame_id << "' at " << rate_hz << " Hz, noise " << sim.position_noise << " m, "
           << sim.heading_noise << " rad";
  Log(settings.str());

  Clock::time_point last = Clock::now();
  Clock::time_point next = last;
  bool timed_out_logged = false;
  std::uint64_t published = 0;
  std::uint64_t failed = 0;
  Pose2 world = start;
  while (!StopRequested()) {
    std::this_thread::sleep_until(next);
    const Clock::time_point now = Clock::now();
    const double t = since_start(now);
    const double dt = std::chrono::duration<double>(now - last).count();
    runtime::PlanarTwist command;
    bool timed_out = false;
    {
      std::lock_guard<std::mutex> lock(mutex);
      command = watchdog.At(t);
      timed_out = watchdog.TimedOut(t);
    }
    if (timed_out && !timed_out_logged) {
      Log("no command for " + std::to_string(std::lround(sim.cmd_timeout_s * 1e3)) +
          " ms: commanded velocity zero, decelerating from " + Position(world));
    }
    timed_out_logged = timed_out;
    double v = 0.0, lateral = 0.0, omega = 0.0;  // body-frame twist
    if (drive) {
      drive->Advance(command.linear.x(), command.angular, dt);
      world = drive->pose();
      v = drive->v();
      omega = drive->omega();
    } else if (holonomic) {
      // A world command is a velocity in the pose frame; the robot's own heading is the world's.
      holonomic->Advance(runtime::VectorToWorld(source.origin, command.linear), dt);
      world = Pose2{holonomic->position().x(), holonomic->position().y(), 0.0};
      v = holonomic->velocity().x();
      lateral = holonomic->velocity().y();
    } else {
      world = path->At(t);
      v = std::abs(sim.path->speed);
      omega = path->TurnRate();
    }
    last = now;
    if (pose_writer.Write(noise.Apply(runtime::ToPoseFrame(source.origin, world)), v, lateral,
                          omega)) {
      ++published;
    } else {
      log::Limited(write_failure_log, log::Level::kWarn,
                   "pose write failed " + std::to_string(++failed) + " time(s)");
    }
    next += period;
    if (next < now) next = now + period;  // fell behind: no burst to catch up
  }
  twist_reader.reset();  // their callbacks use the locals above
  stamped_reader.reset();
  std::lock_guard<std::mutex> lock(mutex);
  Log(LastCommandLine(model, watchdog, since_start(Clock::now()), received_at_s));
  Log("stopped at " + Position(world) + " (world): " + std::to_string(commands) +
      " command(s) received, " + std::to_string(rejected) + " rejected, " +
      std::to_string(published) + " pose(s) published");
  return 0;
}

}  // namespace mocam::services
