#include "sim/baselines/limiting_pair.hpp"

#include <algorithm>
#include <cmath>

namespace dz::sim {

namespace {

// P = p0 + p1 s + p2 s^2 and Q = c0 + c1 s + c2 s^2 (c2 = -r_ba . v_ba, 0 for a rigid link).
struct PairPoly {
  double p0, p1, p2, c0, c1, c2;
  PairPoly(const LinkState<double>& l, const V3& p) {
    const V3 roa = p - l.r_a, rba = l.r_b - l.r_a, vba = l.v_b - l.v_a;
    p0 = roa.squaredNorm();
    p1 = -2.0 * roa.dot(rba);
    p2 = rba.squaredNorm();
    c0 = roa.dot(l.v_a);
    c1 = roa.dot(vba) - rba.dot(l.v_a);
    c2 = -rba.dot(vba);
  }
  double P(double s) const { return p0 + s * (p1 + s * p2); }
  double Q(double s) const { return c0 + s * (c1 + s * c2); }
};

}  // namespace

double pair_exact(const LinkState<double>& l, const V3& p, double Tb, double& s_star) {
  const PairPoly f(l, p);
  // Candidates of min P/Q: the ends and the roots of P'Q - PQ' = A s^2 + B s + C (the cubic terms
  // cancel: docs/closed-form.md).
  double cand[4] = {0.0, 1.0, -1.0, -1.0};
  const double A = f.p2 * f.c1 - f.p1 * f.c2, B = 2.0 * (f.p2 * f.c0 - f.p0 * f.c2),
               C = f.p1 * f.c0 - f.p0 * f.c1;
  if (std::fabs(A) > 1e-300) {
    const double disc = B * B - 4.0 * A * C;
    if (disc >= 0) {
      const double sq = std::sqrt(disc);
      cand[2] = (-B + sq) / (2.0 * A);
      cand[3] = (-B - sq) / (2.0 * A);
    }
  } else if (std::fabs(B) > 1e-300) {
    cand[2] = -C / B;
  }
  double best = HUGE_VAL;
  s_star = -1;
  for (double s : cand) {  // bound: 4 candidates
    if (!(s >= 0.0 && s <= 1.0) || !(f.Q(s) > 0)) continue;
    const double d = std::max(f.P(s), 0.0) / (Tb * f.Q(s));
    if (d < best) {
      best = d;
      s_star = s;
    }
  }
  return std::min(best, 1.0);
}

PairRatio pair_ratio(const LinkState<double>& l, const V3& p, double Tb) {
  const PairPoly f(l, p);
  PairRatio r;
  r.s_closest = f.p2 > 0 ? std::clamp(-f.p1 / (2.0 * f.p2), 0.0, 1.0) : 0.0;
  r.q_end = f.Q(1.0) > f.Q(0.0) ? 1 : 0;
  r.delta_Z = zanchettin_link_delta(l, p, Tb);
  r.delta_exact = pair_exact(l, p, Tb, r.s_star);
  if (r.s_star >= 0) {
    const double ps = f.P(r.s_star), qmax = std::max(f.Q(0.0), f.Q(1.0));
    r.dist_factor = ps > 0 ? f.P(r.s_closest) / ps : 1.0;
    r.speed_factor = qmax > 0 ? f.Q(r.s_star) / qmax : 1.0;
  }
  return r;
}

LimitingPair limiting_pair(const Chain& chain, const JV& q, const JV& qd_n,
                           const std::vector<V3>& points, double Tb) {
  LimitingPair out;
  LinkState<double> links[kMaxJoints + 1];
  std::size_t nl = 0;
  out.status = links_of(chain, q, qd_n, links, nl);
  if (out.status != Status::Ok) return out;
  for (std::size_t i = 0; i < nl; ++i) {  // bound: kMaxJoints + 1
    if (!link_moves(links[i], 0.0)) continue;
    for (std::size_t k = 0; k < points.size(); ++k) {
      double s_star = -1;
      const double d = pair_exact(links[i], points[k], Tb, s_star);
      if (d < out.delta_exact) {
        out.delta_exact = d;
        out.link = int(i);
        out.point = int(k);
      }
    }
  }
  if (out.link >= 0) out.pair = pair_ratio(links[std::size_t(out.link)], points[std::size_t(out.point)], Tb);
  return out;
}

}  // namespace dz::sim
