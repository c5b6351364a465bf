#include "common/runtime/row_aligner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/core/index.h"

namespace mocam::runtime {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// b − a wrapped into [−π, π): the short way round from angle a to angle b.
double AngleStep(double a, double b) {
  const double d = std::remainder(b - a, 2.0 * kPi);
  return d >= kPi ? d - 2.0 * kPi : d;
}

}  // namespace

RowAligner::RowAligner(const core::Scenario& scenario, double interval_s, double max_span_s,
                       double wait_s)
    : layout_(scenario),
      interval_s_(interval_s),
      max_span_s_(max_span_s),
      wait_s_(wait_s),
      samples_(core::Idx(layout_.num_robots())) {
  if (!(interval_s > 0.0) || !(max_span_s > 0.0) || !(wait_s >= max_span_s) ||
      !std::isfinite(interval_s) || !std::isfinite(wait_s)) {
    throw std::invalid_argument("RowAligner: need interval > 0, max_span > 0, wait >= max_span");
  }
}

bool RowAligner::Add(const RobotSample& sample) {
  if (sample.robot < 0 || sample.robot >= layout_.num_robots()) return false;
  auto& mine = samples_[core::Idx(sample.robot)];
  if (!mine.empty() && !(sample.t_s > mine.back().t_s)) return false;
  mine.push_back(sample);
  return true;
}

std::optional<double> RowAligner::frontier() const {
  std::optional<double> f;
  for (const auto& mine : samples_) {
    if (mine.empty()) return std::nullopt;
    f = f ? std::min(*f, mine.back().t_s) : mine.back().t_s;
  }
  return f;
}

std::vector<int> RowAligner::Lagging() const {
  double newest = -INFINITY;
  for (const auto& mine : samples_) {
    if (!mine.empty()) newest = std::max(newest, mine.back().t_s);
  }
  std::vector<int> lagging;
  for (int i = 0; i < layout_.num_robots(); ++i) {
    const auto& mine = samples_[core::Idx(i)];
    if (mine.empty() || mine.back().t_s < newest - max_span_s_) lagging.push_back(i);
  }
  return lagging;
}

std::optional<RowAligner::Row> RowAligner::Next(double until) {
  if (!next_k_) {
    // The first instant at which every robot has a sample at or before it.
    double first = -INFINITY;
    for (const auto& mine : samples_) {
      if (mine.empty()) return std::nullopt;
      first = std::max(first, mine.front().t_s);
    }
    long long k = static_cast<long long>(std::ceil(first / interval_s_));
    if (static_cast<double>(k) * interval_s_ < first) ++k;  // rounding of the division
    next_k_ = std::max(0LL, k);
  }
  const double t = static_cast<double>(*next_k_) * interval_s_;
  if (t > until) return std::nullopt;
  double newest = -INFINITY;
  bool all_reached = true;
  for (const auto& mine : samples_) {
    newest = std::max(newest, mine.back().t_s);
    if (mine.back().t_s < t) all_reached = false;
  }
  if (!all_reached && !(newest > t + wait_s_)) return std::nullopt;
  ++*next_k_;
  return RowAt(t);
}

std::optional<RowAligner::Row> RowAligner::Last(double t_end) {
  const std::optional<double> f = frontier();
  if (!f) return std::nullopt;
  const double t = std::min(t_end, *f);
  if (last_row_t_ && !(t > *last_row_t_)) return std::nullopt;
  return RowAt(t);
}

RowAligner::Row RowAligner::RowAt(double t) {
  const auto n = core::Idx(layout_.num_robots());
  Row row;
  row.t_s = t;
  row.x.assign(layout_.size(), 0.0);
  row.velocity.assign(n, Vec2(0, 0));
  row.input.assign(n, Vec2(0, 0));
  for (int i = 0; i < layout_.num_robots(); ++i) {
    auto& mine = samples_[core::Idx(i)];
    // Keep the latest sample at or before t, and what follows it.
    while (mine.size() > 1 && mine[1].t_s <= t) mine.pop_front();
    const RobotSample& a = mine.front();
    if (a.t_s > t || (a.t_s < t && mine.size() < 2)) {  // nothing on one side of t
      row.missing.push_back(i);
      continue;
    }
    const RobotSample& b = a.t_s == t ? a : mine[1];
    const double span = b.t_s - a.t_s;
    if (span > max_span_s_) {
      row.missing.push_back(i);
      continue;
    }
    const double w = span > 0.0 ? (t - a.t_s) / span : 0.0;
    if (layout_.is_shadower(i)) {
      const int j = i - layout_.num_shadowees();
      row.x[layout_.r(j)] = a.r + w * (b.r - a.r);
      row.x[layout_.theta(j)] = a.theta + w * AngleStep(a.theta, b.theta);
    } else {
      const Vec2 z = a.position + w * (b.position - a.position);
      row.x[layout_.p(i)] = z.x();
      row.x[layout_.p(i) + 1] = z.y();
    }
    row.velocity[core::Idx(i)] = a.velocity;
    if (layout_.is_unicycle(i)) {
      // A unicycle holds (v, ω) over a period: its heading is linear between samples, and its
      // control point's velocity, constant in its body frame, turns with it.
      const double turned = w * AngleStep(a.heading, b.heading);
      row.x[layout_.heading(i)] = a.heading + turned;
      const double c = std::cos(turned);
      const double s = std::sin(turned);
      row.velocity[core::Idx(i)] =
          Vec2(c * a.velocity.x() - s * a.velocity.y(), s * a.velocity.x() + c * a.velocity.y());
    }
    row.input[core::Idx(i)] = a.input;
  }
  last_row_t_ = t;
  return row;
}

}  // namespace mocam::runtime
