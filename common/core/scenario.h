#pragma once

/// @file
/// The scenario model: robots, obstacles, gains and run settings of a motion-camouflage run.
///
/// Notation follows the paper and docs/MATH.md. A *shadowee* k sits at p_k and is attracted to
/// the centre τ_k of its target disk; a *shadower* j lives on the ray from its focal point f_j,
/// q_j = f_j + r_j e(θ_j), and is attracted to its assigned shadowee σ(j); a shadower *at
/// infinity* (docs/MATH.md G) lives on the line through σ(j) with a fixed direction d_j,
/// q_j = p_σ(j) − s_j d_j. This header holds data
/// only; `scenario_loader.h` builds and validates it from YAML, `lyapunov.h` evaluates (5).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace mocam::core {

using Vec2 = Eigen::Vector2d;

/// Unit vector e(θ) = (cos θ, sin θ).
inline Vec2 UnitVector(double theta) { return {std::cos(theta), std::sin(theta)}; }
/// Unit normal e⊥(θ) = (−sin θ, cos θ).
inline Vec2 UnitNormal(double theta) { return {-std::sin(theta), std::cos(theta)}; }

/// Gains of one robot's terms of L (docs/MATH.md B).
struct Gains {
  /// α > 0: weight of the robot's own attraction G (α2 of (5) for a shadowee, α1 for a shadower).
  double alpha = 1.0;
  /// β ≥ 0: weight of every obstacle term β G / W of this robot (β_il of (5), one value for all l).
  double beta = 1.0;
  /// γ > 0: weight of the singularity term γ V_σ(j) / S_j; read for shadowers with a focal point
  /// only.
  double gamma = 0.1;
  /// δ > 0 per velocity component (x, y): the convergence parameters of (6)
  /// (δ1, δ2 for the shadower, δ3, δ4 for the shadowee).
  Vec2 delta{10.0, 10.0};
};

/// How a robot moves (docs/MATH.md F).
enum class Kinematics {
  kHolonomic,  ///< a point that moves in any direction: the law's velocity is its velocity
  kUnicycle,   ///< a differential drive: the law drives its control point z = (x, y) + ℓ e(ψ)
};

/// The body of a differential-drive robot (docs/MATH.md F): pose (x, y, ψ), forward speed v and
/// turn rate ω, and the control point z at the look-ahead ℓ in front of its wheel axle. The
/// robot's position in L is z; ψ is internal state that does not enter L. Its forward speed
/// limit is the robot's `max_speed`.
struct UnicycleBody {
  double look_ahead = 0.1;              ///< ℓ > 0, m
  std::optional<double> max_turn_rate;  ///< ω_max > 0, rad/s; absent: none
  /// ψ(0), rad. Absent: the direction of the control point's velocity (6) at x(0) before any
  /// speed limit (InitialHeading in state.h).
  std::optional<double> heading;
};

/// A prey robot, moving freely in the plane.
struct Shadowee {
  std::string id;
  Vec2 initial_position{0.0, 0.0};  ///< p_k(0), m, world frame
  Vec2 target{0.0, 0.0};            ///< τ_k = (p1, p2), centre of the target disk, m
  double target_radius = 0.5;       ///< r_t, m; arrival is |p_k − τ_k| ≤ r_t
  Gains gains;
  double safety_radius = 0.0;  ///< d ≥ 0, m; 0 is a point mass (≥ look_ahead if unicycle)
  /// Limit of the robot's true speed, m/s: |ṗ_k| for a holonomic robot, the forward speed |v|
  /// for a unicycle (docs/MATH.md E, F); applied by per-robot uniform scaling.
  std::optional<double> max_speed;
  Kinematics kinematics = Kinematics::kHolonomic;
  UnicycleBody unicycle;  ///< read when kinematics is kUnicycle
  /// Moved by someone else (a fleet's `plant: observed`, docs/ROBOTS.md): mocam reads its pose
  /// and never commands it, so its arrival is no part of convergence and L̇ ≤ 0 is not expected
  /// (docs/MATH.md C). Not a scenario-file key: set from the fleet (runtime::ApplyFleet).
  bool observed = false;
};

/// A predator robot constrained to the ray from its focal point (its camouflage constraint line),
/// or, with a focal direction, to the line through its shadowee with that fixed direction (the
/// focal point at infinity of docs/MATH.md G).
struct Shadower {
  std::string id;
  Vec2 focal_point{0.0, 0.0};  ///< f_j = (a, b), m, world frame; unread at infinity
  int chases = -1;             ///< σ(j): index into Scenario::shadowees
  double initial_r = 0.0;      ///< r_j(0) > 0, m; unread at infinity
  double initial_theta = 0.0;  ///< θ_j(0), rad; equals the bearing of σ(j) from f_j (on the CCL)
  /// d_j, a unit vector (world frame) from the shadower towards its shadowee: present for a
  /// shadower at infinity (docs/MATH.md G), whose state is s_j alone and which has no γ term.
  std::optional<Vec2> focal_direction;
  double initial_distance = 0.0;  ///< s_j(0) > 0, m, at infinity: q_j(0) = p_σ(j)(0) − s_j(0) d_j
  Gains gains;
  double safety_radius = 0.0;  ///< d ≥ 0, m (≥ look_ahead if unicycle)
  /// Limit of the robot's true speed, m/s: |q̇_j| = |ṙ_j e + r_j θ̇_j e⊥|, tangential part
  /// included (at infinity |q̇_j| = |ṗ_σ(j) − ṡ_j d_j|), for a holonomic robot; the forward speed
  /// |v| for a unicycle (docs/MATH.md E, F).
  std::optional<double> max_speed;
  Kinematics kinematics = Kinematics::kHolonomic;
  UnicycleBody unicycle;  ///< read when kinematics is kUnicycle

  bool at_infinity() const { return focal_direction.has_value(); }
};

/// A fixed disk obstacle FO_l.
struct Obstacle {
  std::string id;
  Vec2 center{0.0, 0.0};  ///< o_l = (o1l, o2l), m
  double radius = 0.0;    ///< ro_l ≥ 0, m
};

enum class IntegratorKind {
  kRk4,     ///< classical fixed-step Runge–Kutta 4 (the LbCS literature's choice)
  kDopri5,  ///< adaptive, error-controlled Dormand–Prince 5(4) for reference runs
};

/// How the central simulator (and the lock-step distributed run) integrates (1).
struct IntegrationOptions {
  IntegratorKind method = IntegratorKind::kRk4;
  double step_s = 0.01;             ///< fixed step h (RK4), or the initial step (DOPRI5), s
  double t_max_s = 200.0;           ///< the run ends at t_max at the latest, s
  double record_interval_s = 0.1;   ///< spacing of recorded rows in trace.csv, s
  double abs_tol = 1e-10;           ///< DOPRI5 absolute tolerance
  double rel_tol = 1e-10;           ///< DOPRI5 relative tolerance
  bool stop_when_converged = true;  ///< end at the first instant every robot has arrived/captured
  /// A stall (docs/MATH.md I): not converged, every robot slower than `stall_speed` and L
  /// changing by less than `stall_L_rate` · max(1, L) per second, for `stall_time` seconds.
  double stall_time_s = 10.0;     ///< s of scenario time
  double stall_speed = 0.01;      ///< m/s
  double stall_L_rate = 1e-3;     ///< 1/s, relative to max(1, L)
  bool stop_when_stalled = true;  ///< end the run at the first stalled instant
};

/// How the robots of a distributed run step (docs/MATH.md C).
enum class RunMode {
  kLockstep,  ///< each robot computes step n + 1 from the states of step n; equals the simulator
  kRealtime,  ///< each robot at its own rate on the freshest states it has
};

/// The settings of a distributed run (`mocam run`, `mocam coordinator`); the command line may
/// override each. Not used by the central simulator.
struct RunOptions {
  RunMode mode = RunMode::kLockstep;
  double control_rate_hz = 50.0;  ///< real time: every agent's control rate, Hz (wall clock)
  double time_scale = 1.0;        ///< real time: scenario seconds per wall-clock second
  int stale_timeout_ms = 500;     ///< a peer state older than this is absent input, ms
};

/// Everything that defines a run. Indices: robot i < M is shadowee i, robot M + j is shadower j.
struct Scenario {
  int version = 1;
  std::string name;
  std::string description;
  std::string source;  ///< file the scenario was loaded from (for messages), may be empty
  std::vector<Shadowee> shadowees;
  std::vector<Shadower> shadowers;
  std::vector<Obstacle> obstacles;
  /// η ≥ 0: weight of the inter-robot avoidance terms η (G_A + G_B) / D_AB (docs/MATH.md B).
  double eta = 1.0;
  /// ε_capture > 0, m: shadower j is captured on σ(j) when |q_j − p_σ(j)| ≤ ε_capture.
  double capture_radius = 0.5;
  IntegrationOptions integration;
  RunOptions run;

  int num_shadowees() const { return static_cast<int>(shadowees.size()); }
  int num_shadowers() const { return static_cast<int>(shadowers.size()); }
  int num_robots() const { return num_shadowees() + num_shadowers(); }
};

}  // namespace mocam::core
