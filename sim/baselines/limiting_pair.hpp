// Where Zanchettin's eq. 8 loses against the exact constraint (Part III analysis,
// docs/reproduction.md "Why p and Z nearly coincide in Part III").
// For one link and one point, with P(s) = |r_os|^2 and Q(s) = r_os . v_s (eq. 3):
//   exact (p's referee):  delta*_pair = min over s in [0,1] with Q(s) > 0 of P(s) / (T_b Q(s))
//   Zanchettin (eq. 8):   delta_Z_pair = min_s P / (T_b max_s Q)  (max_s Q at s = 0 or 1)
// so delta_Z_pair / delta*_pair = [min_s P / P(s*)] * [Q(s*) / max_s Q] (s* the argmin of the
// exact ratio): the "distance factor" times the "speed factor". Both are 1, and eq. 8 is exact,
// iff the point's closest link point and the link's fastest approach are the same link end s*.
#pragma once
#include <vector>

#include "sim/baselines/baselines.hpp"

namespace dz::sim {

// One (link, point) pair, delta at qd = qd_n and constant T_b.
struct PairRatio {
  double delta_exact{1};  // delta*_pair (1 when the point is never approached)
  double delta_Z{1};      // eq. 8 for the pair (zanchettin_link_delta)
  double s_star{-1};      // argmin of P / Q over Q > 0 (-1: never approached)
  double s_closest{0};    // argmin of P on [0, 1]
  int q_end{0};           // the end (0 or 1) where Q is largest
  double dist_factor{1};  // min_s P / P(s*)
  double speed_factor{1}; // Q(s*) / max_s Q
};
PairRatio pair_ratio(const LinkState<double>& l, const V3& p, double Tb);
// delta*_pair alone (the cheap part of pair_ratio), and its argmin s* (-1: never approached).
double pair_exact(const LinkState<double>& l, const V3& p, double Tb, double& s_star);

// The pair that limits the exact delta* over all moving links and points (link = -1: none below
// 1), with its PairRatio. Method Z's own delta (method_delta) is the min over all pairs, which may
// be another pair, so it is <= pair.delta_Z.
struct LimitingPair {
  Status status{Status::InvalidArgument};
  int link{-1}, point{-1};
  PairRatio pair{};
  double delta_exact{1};
};
LimitingPair limiting_pair(const Chain& chain, const JV& q, const JV& qd_n,
                           const std::vector<V3>& points, double Tb);

}  // namespace dz::sim
