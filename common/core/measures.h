#pragma once

/// @file
/// The measures of a run (docs/MATH.md D): camouflage-constraint-line deviation, capture and
/// arrival times, clearances, and the monotonicity of L. RunMonitor is fed the run one instant at a
/// time, so the central simulator (every integration step) and the distributed recorder (every
/// recorded instant) measure with the same code.

#include <optional>
#include <string>
#include <vector>

#include "common/core/lyapunov.h"
#include "common/core/state.h"

namespace mocam::core {

/// Distance of q from the line through f and p (the camouflage constraint line of a shadower
/// with focal point f chasing a shadowee at p). If p = f the line is undefined and |q − f| is
/// returned.
double CclDeviation(const Vec2& f, const Vec2& p, const Vec2& q);

/// Distance of q from the line through p with the unit direction d: the camouflage measure of a
/// shadower at infinity (docs/MATH.md G) at q chasing a shadowee at p, 0 while the direction from
/// q to p is ±d.
double DirectionDeviation(const Vec2& d, const Vec2& p, const Vec2& q);

/// The instantaneous measures of one state.
struct InstantMeasures {
  /// Per shadower, m: CclDeviation, or DirectionDeviation at infinity.
  std::vector<double> ccl_deviation;
  std::vector<double> capture_distance;  ///< per shadower: |q_j − p_σ(j)|, m
  std::vector<double> target_distance;   ///< per shadowee: |p_k − τ_k|, m
  std::vector<double>
      obstacle_clearance;  ///< per robot: min_l |z − o_l| − ro_l − d, m (+∞ if none)
  double robot_clearance =
      0.0;  ///< min over avoiding pairs |z_A − z_B| − d_A − d_B, m (+∞ if none)
  bool all_arrived = false;   ///< every shadowee not observed inside its target disk
  bool all_captured = false;  ///< every shadower within the capture radius of its shadowee
  bool converged() const { return all_arrived && all_captured; }
  /// The run is stuck at this instant (docs/MATH.md I; RunMonitor, which sees the history).
  bool stalled = false;
};

/// Measures of the state with robot positions z.
InstantMeasures Measure(const LyapunovFunction& L, const std::vector<Vec2>& z);

/// The largest commanded motion of one robot over a run: for a holonomic robot its true speed
/// |ż|, for a unicycle its forward speed |v| and turn rate |ω|.
struct CommandedPeak {
  double speed = 0.0;               ///< m/s
  std::optional<double> turn_rate;  ///< rad/s; unicycle only
};

/// Accumulates every robot's CommandedPeak over what it is fed: the closed-loop evaluations of
/// the central simulator (every stage of every step), or the recorded instants of a distributed
/// run (TraceRow's velocity and heading). One instance per run.
class CommandedPeakMonitor {
 public:
  explicit CommandedPeakMonitor(const Scenario& scenario);

  /// Robot `robot` commanded to move its control point at z_dot (m/s, world) with heading ψ
  /// (rad; read for a unicycle only).
  void Add(int robot, const Vec2& z_dot, double heading);
  /// Every robot at once: z_dot[i] and heading[i] as in TraceRow's velocity and heading.
  void Add(const std::vector<Vec2>& z_dot, const std::vector<double>& heading);
  /// The closed loop at state x with derivative dxdt of (1) (kinematics.h): a shadower's
  /// commanded velocity is q̇ = ṙ e + r θ̇ e⊥, tangential part included. Without unicycles this
  /// needs no trigonometry, so that it can run at every evaluation.
  void AddClosedLoop(const StateVector& x, const StateVector& dxdt);

  /// Per robot, shadowees first.
  std::vector<CommandedPeak> peaks() const;

 private:
  StateLayout layout_;
  std::vector<double> look_ahead_;  ///< ℓ per robot; 0 for a holonomic robot
  std::vector<double> speed_sq_;    ///< holonomic: max |ż|²; unicycle: max v²
  std::vector<double> turn_rate_;   ///< unicycle: max |ω|
  /// Per shadower, filled only if one is at infinity: σ(j) and d_j (zero for a focal point).
  std::vector<int> chases_;
  std::vector<Vec2> direction_;

  /// q̇_j = ṗ_σ(j) − ṡ_j d_j of shadower j at infinity.
  Vec2 InfinityVelocity(int j, const StateVector& dxdt) const;
};

/// Where a run got stuck (docs/MATH.md I).
struct Stall {
  double t_from = 0.0;      ///< s: the stall conditions held from here on
  double t = 0.0;           ///< s: the first instant they had held for stall_time
  double L = 0.0;           ///< L at t
  std::vector<int> robots;  ///< the robots not done at t (not arrived / not captured), ascending
  std::vector<Vec2> positions;  ///< their positions at t, m
};

/// "stalled at t = 55.2 s (since t = 45.2 s), L = 297.4; not done: a at (0, 3.05), …".
std::string DescribeStall(const Scenario& scenario, const Stall& stall);

/// Everything summary.json reports of a run.
struct RunSummary {
  bool converged = false;  ///< converged at t_end
  double t_end = 0.0;      ///< s
  double final_L = 0.0;
  bool L_monotone = true;  ///< L never rose by more than the tolerance between instants
  /// False when a shadowee is observed: it moves on its own, so L̇ ≤ 0 is not a property of the
  /// run and L_monotone is no verdict (reported as null).
  bool L_expected_monotone = true;
  double L_monotone_tolerance = 0.0;  ///< the tolerance used, absolute
  /// The largest change L(t_{n+1}) − L(t_n) between consecutive instants: negative when L
  /// decreased everywhere (then it is the smallest decrease).
  double max_L_increase = 0.0;
  double max_ccl_deviation = 0.0;                   ///< m, over all shadowers and instants
  std::vector<double> shadower_max_ccl_deviation;   ///< m, per shadower over all instants
  std::optional<double> min_obstacle_clearance;     ///< m; absent without obstacles
  std::optional<double> min_robot_clearance;        ///< m; absent without avoiding pairs
  std::vector<std::optional<double>> arrival_time;  ///< per shadowee, s; absent if never
  std::vector<std::optional<double>> capture_time;  ///< per shadower, s; absent if never
  std::size_t instants = 0;                         ///< how many instants were measured
  /// Per robot: the largest commanded motion seen, against its limits (docs/MATH.md E, F).
  std::vector<CommandedPeak> commanded_peak;
  /// The first stall of the run, if it had one.
  std::optional<Stall> stall;
};

/// Accumulates RunSummary over the instants of a run, in time order.
class RunMonitor {
 public:
  /// `L_tolerance`: allowed rise of L between instants, relative to max(1, L) (rounding).
  explicit RunMonitor(const LyapunovFunction& L, double L_tolerance = 1e-12);

  /// Adds the instant t with robot positions z and Lyapunov value L_value.
  /// Returns the instant's measures. Speeds and the rate of L are those between this instant
  /// and the one before (the integration step, or the recorded row spacing).
  const InstantMeasures& Add(double t, const std::vector<Vec2>& z, double L_value);

  const RunSummary& summary() const { return summary_; }

 private:
  /// docs/MATH.md I, between the previous instant and t; sets last_.stalled and summary_.stall.
  void UpdateStall(double t, const std::vector<Vec2>& z, double L_value);

  const LyapunovFunction& L_;
  double tolerance_;
  RunSummary summary_;
  InstantMeasures last_;
  std::optional<double> last_L_;
  double last_t_ = 0.0;
  std::vector<Vec2> last_z_;
  std::optional<double> stall_from_;  ///< since when the stall conditions have held
};

}  // namespace mocam::core
