#pragma once

/// @file
/// Real time: joins the robots' samples, each robot publishing at instants of its own, into
/// rows of the state of (1) at common instants t_k = k · interval (the record instants of
/// `mocam simulate`), each robot's state interpolated between its two samples that bracket t_k.
///
/// A row at t_k waits until every robot has a sample at or after t_k, so samples that arrive
/// late (held back by a reliable repair, a starved process) still make their row; nothing is
/// extrapolated. A robot whose bracketing samples are more than `max_span` apart (it was lost,
/// killed, starved, or its link cut) is missing from that row: the row is a gap, not a guess.
///
/// Interpolation is linear in the state variables of (1): p_k for a shadowee, (r_j, θ_j) for a
/// shadower (θ unwrapped across ±π), so a shadower stays on its constraint line (θ_j is a
/// bearing of its shadowee) to first order; a unicycle's heading ψ likewise (unwrapped), which is
/// exact, as it turns at a constant rate over a period (SimulatedPlant). Between samples one
/// control period apart the error is O(Δt²) in the robot's acceleration; a holonomic shadowee's
/// position is exact, as it moves with the velocity of its earlier sample over the period
/// (RealtimeAgent::Step), while a unicycle's control point follows an arc over the period.

#include <cmath>
#include <deque>
#include <optional>
#include <vector>

#include "common/core/state.h"
#include "common/runtime/robot_sample.h"

namespace mocam::runtime {

class RowAligner {
 public:
  /// Rows at t_k = k · interval_s for k ≥ 0; `max_span_s` is the longest interval between two
  /// samples of a robot across which it is interpolated; a row waits for a robot's sample at or
  /// after t_k only while some robot has one later than t_k + wait_s, so that a robot gone for
  /// good holds nothing up for longer (it is then missing from the row). All > 0 and
  /// wait_s ≥ max_span_s, or std::invalid_argument. Times are scenario seconds.
  RowAligner(const core::Scenario& scenario, double interval_s, double max_span_s, double wait_s);

  /// Adds an admitted sample of robot `sample.robot`. Returns false, and ignores it, if it is not
  /// later than the robot's newest sample (a replay, a restarted source starting earlier) or if
  /// the robot is not in the scenario.
  bool Add(const RobotSample& sample);

  struct Row {
    double t_s = 0.0;
    core::StateVector x;  ///< the state of (1) at t_s (missing robots' entries are 0)
    /// Per robot: the velocity it published for the period holding t_s (a unicycle's turned
    /// with its heading since the period start, as its (v, ω) are held).
    std::vector<Vec2> velocity;
    std::vector<Vec2> input;   ///< per robot: the input u of (6) of that period
    std::vector<int> missing;  ///< robots with no bracketing samples ≤ max_span apart
    bool complete() const { return missing.empty(); }
  };

  /// The row at the next grid instant t ≤ `until`, once every robot has a sample at or after t or
  /// a robot has one after t + wait_s. The first grid instant is the first at which every robot
  /// has a sample at or before it. Call until nullopt.
  std::optional<Row> Next(double until = INFINITY);

  /// End of a run at `t_end`, once Next(t_end) has returned nullopt: the row at
  /// min(t_end, frontier()) if that is later than the last row handed out.
  std::optional<Row> Last(double t_end = INFINITY);

  /// The latest instant every robot has reached: the minimum over robots of their newest sample
  /// time; nullopt while a robot has none.
  std::optional<double> frontier() const;

  /// Robots whose newest sample is more than max_span older than the newest of any robot.
  std::vector<int> Lagging() const;

  /// Time of the last row handed out (Next or Last), if any.
  std::optional<double> last_row_t() const { return last_row_t_; }

 private:
  Row RowAt(double t);

  core::StateLayout layout_;
  double interval_s_;
  double max_span_s_;
  double wait_s_;
  /// Per robot, its samples in increasing time, from the latest at or before the next grid
  /// instant on.
  std::vector<std::deque<RobotSample>> samples_;
  std::optional<long long> next_k_;
  std::optional<double> last_row_t_;
};

}  // namespace mocam::runtime
