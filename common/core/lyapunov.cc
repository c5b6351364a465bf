#include "common/core/lyapunov.h"

#include <algorithm>
#include <set>

#include "common/core/index.h"

namespace mocam::core {

LyapunovFunction::LyapunovFunction(const Scenario& scenario)
    : scenario_(scenario), layout_(scenario) {
  const int M = scenario.num_shadowees();
  const int N = scenario.num_shadowers();
  robots_.resize(Idx(M + N));
  chasers_.resize(Idx(M));
  for (int k = 0; k < M; ++k) {
    const Shadowee& s = scenario.shadowees[Idx(k)];
    robots_[Idx(k)] = {-1, s.target, s.gains.alpha, s.gains.beta, s.safety_radius};
  }
  for (int j = 0; j < N; ++j) {
    const Shadower& s = scenario.shadowers[Idx(j)];
    robots_[Idx(M + j)] = {s.chases, Vec2::Zero(), s.gains.alpha, s.gains.beta, s.safety_radius};
    chasers_[Idx(s.chases)].push_back(j);
  }

  // Avoiding pairs (docs/MATH.md B): every pair except a shadower with its own shadowee and two
  // shadowers of the same shadowee, which meet at capture by design. With η = 0 the terms vanish
  // identically, so none are kept.
  if (scenario.eta > 0.0) {
    for (int a = 0; a < M + N; ++a) {
      for (int b = a + 1; b < M + N; ++b) {
        const int owner_a = robots_[Idx(a)].owner;
        const int owner_b = robots_[Idx(b)].owner;
        if (owner_b == a) continue;                        // shadowee a, its shadower b
        if (owner_a >= 0 && owner_a == owner_b) continue;  // two shadowers of one shadowee
        pairs_.push_back({a, b});
      }
    }
  }

  for (int i = 0; i < M + N; ++i) all_terms_.own.push_back(i);
  // G: a shadower at infinity has no focal point to keep its shadowee off, so no γ term.
  for (int j = 0; j < N; ++j) {
    if (!scenario.shadowers[Idx(j)].at_infinity()) all_terms_.singular.push_back(j);
  }
  for (int p = 0; p < static_cast<int>(pairs_.size()); ++p) all_terms_.pairs.push_back(p);

  // Shares (docs/MATH.md C). A shadower's input needs ∇_{q_j} L: its own terms and its pairs. A
  // shadowee's input needs ∇_{p_k} L and ∇_{q_j} L of each chaser j: its own terms and pairs,
  // and each chaser's own terms, γ term and pairs (a chaser's G_j depends on p_k).
  shares_.resize(Idx(M + N));
  required_.resize(Idx(M + N));
  for (int i = 0; i < M + N; ++i) {
    std::vector<int> slots{i};
    if (i < M) {
      for (int j : chasers_[Idx(i)]) slots.push_back(M + j);
    }
    TermSet& share = shares_[Idx(i)];
    // Every term reads, and writes the gradient of, its robots and their attraction points'
    // owners; the γ term of shadower j reads and writes p_σ(j) only.
    std::set<int> reads{i};
    for (int s : slots) {
      share.own.push_back(s);
      reads.insert(s);
      if (robots_[Idx(s)].owner >= 0) reads.insert(robots_[Idx(s)].owner);
      if (s >= M && !scenario.shadowers[Idx(s - M)].at_infinity()) {
        share.singular.push_back(s - M);
        reads.insert(robots_[Idx(s)].owner);
      }
    }
    for (int p = 0; p < static_cast<int>(pairs_.size()); ++p) {
      const Pair& pair = pairs_[Idx(p)];
      if (std::find(slots.begin(), slots.end(), pair.a) == slots.end() &&
          std::find(slots.begin(), slots.end(), pair.b) == slots.end()) {
        continue;
      }
      share.pairs.push_back(p);
      for (int r : {pair.a, pair.b}) {
        reads.insert(r);
        if (robots_[Idx(r)].owner >= 0) reads.insert(robots_[Idx(r)].owner);
      }
    }
    required_[Idx(i)].assign(reads.begin(), reads.end());
    share.touched = required_[Idx(i)];
  }
}

double LyapunovFunction::Accumulate(const TermSet& set, const std::vector<Vec2>& z,
                                    std::vector<Vec2>* grad, Terms* terms) const {
  const std::size_t num_obstacles = scenario_.obstacles.size();
  double L = 0.0;

  // Own terms of robot A: α_A G_A and Σ_l β_A G_A / W_Al, the terms α_i V_i and
  // Σ_l β_il V_il / W_il of (5) (V_il read as V_i, docs/MATH.md A), one set per robot (docs/MATH.md
  // B).
  for (int A : set.own) {
    const RobotTerms& rt = robots_[Idx(A)];
    const Vec2& zA = z[Idx(A)];
    const Vec2 e = zA - (rt.owner >= 0 ? z[Idx(rt.owner)] : rt.target);  // z_A − t_A
    // (2a) V1 = ½|q − p|² for a shadower, (2b) V2 = ½|p − τ|² for a shadowee.
    const double G = 0.5 * e.squaredNorm();
    // Attraction α_i V_i of (5): α1 V1 (shadower), α2 V2 (shadowee).
    L += rt.alpha * G;
    if (terms != nullptr) terms->attraction[Idx(A)] = rt.alpha * G;
    Vec2 dG = rt.alpha * e;  // ∂(α G)/∂z_A; the owner receives −dG
    for (std::size_t l = 0; l < num_obstacles; ++l) {
      const Obstacle& o = scenario_.obstacles[l];
      const Vec2 dz = zA - o.center;
      const double reach = o.radius + rt.safety_radius;
      // (4a) W1l = ½(|q − o_l|² − ro_l²), (4b) W2l = ½(|p − o_l|² − ro_l²), widened by d_A.
      const double W = 0.5 * (dz.squaredNorm() - reach * reach);
      if (!(W > 0.0)) return kOutsideDomain;  // outside the domain D of (5)
      // Obstacle avoidance β_il V_i / W_il of (5).
      L += rt.beta * G / W;
      if (terms != nullptr) terms->obstacle[Idx(A) * num_obstacles + l] = rt.beta * G / W;
      if (grad != nullptr) {
        // ∇_{z_A}(β G / W) = β (e / W − G ∇W / W²), ∇W = z_A − o_l; the owner gets −β e / W.
        (*grad)[Idx(A)] -= rt.beta * G / (W * W) * dz;
        dG += (rt.beta / W) * e;
      }
    }
    if (grad != nullptr) {
      (*grad)[Idx(A)] += dG;
      if (rt.owner >= 0) (*grad)[Idx(rt.owner)] -= dG;
    }
  }

  // Singularity terms γ_j V_σ(j) / S_j of (5), S_j of (3).
  for (int j : set.singular) {
    const Shadower& s = scenario_.shadowers[Idx(j)];
    const int k = s.chases;
    const Vec2& p = z[Idx(k)];
    const Vec2 ev = p - robots_[Idx(k)].target;
    const Vec2 es = p - s.focal_point;
    const double V = 0.5 * ev.squaredNorm();  // (2b)
    const double S = 0.5 * es.squaredNorm();  // (3)
    if (!(S > 0.0)) return kOutsideDomain;
    const double gamma = s.gains.gamma;
    L += gamma * V / S;
    if (terms != nullptr) terms->singularity[Idx(j)] = gamma * V / S;
    if (grad != nullptr) (*grad)[Idx(k)] += (gamma / S) * (ev - (V / S) * es);
  }

  // Inter-robot avoidance η (G_A + G_B) / D_AB (docs/MATH.md B; not in the paper's (5), which has
  // one shadower and one shadowee).
  const double eta = scenario_.eta;
  for (int p : set.pairs) {
    const Pair& pair = pairs_[Idx(p)];
    const RobotTerms& ra = robots_[Idx(pair.a)];
    const RobotTerms& rb = robots_[Idx(pair.b)];
    const Vec2& za = z[Idx(pair.a)];
    const Vec2& zb = z[Idx(pair.b)];
    const Vec2 ea = za - (ra.owner >= 0 ? z[Idx(ra.owner)] : ra.target);
    const Vec2 eb = zb - (rb.owner >= 0 ? z[Idx(rb.owner)] : rb.target);
    const double G = 0.5 * (ea.squaredNorm() + eb.squaredNorm());  // G_A + G_B
    const Vec2 dab = za - zb;
    const double reach = ra.safety_radius + rb.safety_radius;
    const double D = 0.5 * (dab.squaredNorm() - reach * reach);
    if (!(D > 0.0)) return kOutsideDomain;
    L += eta * G / D;
    if (terms != nullptr) terms->pair[Idx(p)] = eta * G / D;
    if (grad != nullptr) {
      const double c = eta / D;
      const Vec2 push = (G / D) * dab;  // ∇_{z_A} D = z_A − z_B
      (*grad)[Idx(pair.a)] += c * (ea - push);
      (*grad)[Idx(pair.b)] += c * (eb + push);
      if (ra.owner >= 0) (*grad)[Idx(ra.owner)] -= c * ea;
      if (rb.owner >= 0) (*grad)[Idx(rb.owner)] -= c * eb;
    }
  }
  return L;
}

double LyapunovFunction::Value(const std::vector<Vec2>& z) const {
  return Accumulate(all_terms_, z, nullptr, nullptr);
}

double LyapunovFunction::ValueAndGradient(const std::vector<Vec2>& z, std::vector<Vec2>* grad,
                                          Terms* terms) const {
  grad->assign(robots_.size(), Vec2::Zero());
  if (terms != nullptr) {
    terms->attraction.assign(robots_.size(), 0.0);
    terms->obstacle.assign(robots_.size() * scenario_.obstacles.size(), 0.0);
    terms->singularity.assign(scenario_.shadowers.size(), 0.0);
    terms->pair.assign(pairs_.size(), 0.0);
  }
  return Accumulate(all_terms_, z, grad, terms);
}

bool LyapunovFunction::ShareGradient(int robot, const std::vector<Vec2>& z,
                                     std::vector<Vec2>* grad) const {
  const TermSet& share = shares_[Idx(robot)];
  for (int r : share.touched) (*grad)[Idx(r)].setZero();
  return Accumulate(share, z, grad, nullptr) != kOutsideDomain;
}

const std::vector<int>& LyapunovFunction::RequiredRobots(int robot) const {
  return required_[Idx(robot)];
}

}  // namespace mocam::core
