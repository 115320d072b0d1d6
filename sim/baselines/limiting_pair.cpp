#include "sim/baselines/limiting_pair.hpp"

#include <algorithm>
#include <cmath>

namespace dz::sim {

PairRatio pair_ratio(const LinkState<double>& l, const V3& p, double Tb) {
  // P = p0 + p1 s + p2 s^2, Q = c0 + c1 s + c2 s^2 (c2 = -r_ba . v_ba, 0 for a rigid link).
  const V3 roa = p - l.r_a, rba = l.r_b - l.r_a, vba = l.v_b - l.v_a;
  const double p0 = roa.squaredNorm(), p1 = -2.0 * roa.dot(rba), p2 = rba.squaredNorm();
  const double c0 = roa.dot(l.v_a), c1 = roa.dot(vba) - rba.dot(l.v_a), c2 = -rba.dot(vba);
  auto P = [&](double s) { return p0 + s * (p1 + s * p2); };
  auto Q = [&](double s) { return c0 + s * (c1 + s * c2); };
  PairRatio r;
  r.s_closest = p2 > 0 ? std::clamp(-p1 / (2.0 * p2), 0.0, 1.0) : 0.0;
  r.q_end = Q(1.0) > Q(0.0) ? 1 : 0;
  r.delta_Z = zanchettin_link_delta(l, p, Tb);
  // Candidates of min P/Q: the ends and the roots of P'Q - PQ' = A s^2 + B s + C (the cubic terms
  // cancel, facts.md section 2).
  double cand[4] = {0.0, 1.0, -1.0, -1.0};
  const double A = p2 * c1 - p1 * c2, B = 2.0 * (p2 * c0 - p0 * c2), C = p1 * c0 - p0 * c1;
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
  for (double s : cand) {  // bound: 4 candidates
    if (!(s >= 0.0 && s <= 1.0) || !(Q(s) > 0)) continue;
    const double d = std::max(P(s), 0.0) / (Tb * Q(s));
    if (d < best) {
      best = d;
      r.s_star = s;
    }
  }
  r.delta_exact = std::min(best, 1.0);
  if (r.s_star >= 0) {
    const double ps = P(r.s_star), qmax = std::max(Q(0.0), Q(1.0));
    r.dist_factor = ps > 0 ? P(r.s_closest) / ps : 1.0;
    r.speed_factor = qmax > 0 ? Q(r.s_star) / qmax : 1.0;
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
  for (std::size_t i = 0; i < nl; ++i) {
    if (!link_moves(links[i], 0.0)) continue;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const PairRatio r = pair_ratio(links[i], points[k], Tb);
      out.delta_Z = std::min(out.delta_Z, r.delta_Z);
      if (r.delta_exact < out.delta_exact) {
        out.delta_exact = r.delta_exact;
        out.link = int(i);
        out.point = int(k);
        out.pair = r;
      }
    }
  }
  return out;
}

}  // namespace dz::sim
