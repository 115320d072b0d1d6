// Closed-form delta for POINT and SPHERE obstacles: the diverse second implementation of the
// delta-search and its test oracle (derivation in docs/closed-form.md).
//
// delta enters eq. (3) only through k = delta T_b(delta) (braking.hpp). For one link and one
// obstacle the largest admissible k is the product bound
//   point  : K = inf_{s in [0,1], Q(s) > 0} P(s) / Q(s),   P = |r_os|^2, Q = r_os . v_s   (eq. 3)
//   sphere : K = inf_{s, B(s) > 0} A(s) / B(s),  A = |w_s|^2 - rho^2, B = w_s . v_s + rho |v_s|
// (K = +inf when the denominator is never positive; K = 0 on contact). For the point the infimum is
// attained at s in {0, 1, roots of P'Q - PQ' (a QUADRATIC, the cubic terms cancel)}: exact.
// For the sphere |v_s| is replaced by its chord on kSpherePieces sub-intervals (an upper bound, as
// |v_s| is convex), which gives a CONSERVATIVE K_lo <= K; the true ratio evaluated at the minimiser
// gives K_hi >= K, so every call reports its own gap [K_lo, K_hi].
// delta* = min(1, k^-1(beta* K)) with beta* of eq. 17 for thick links (clearance.hpp).
// Input domain (docs/safety-domain.md, capacities.hpp), the same as the delta-search's: obstacle
// coordinates <= kMaxCoordinate, sphere radius <= kMaxShapeRadius, clearance <= kMaxClearance,
// T_b(1) = c0 + c1 <= kMaxBrakingTime, link endpoints <= kMaxCoordinate, endpoint speeds <=
// kMaxLinkSpeed; outside -> OutOfRange, delta = 0. A non-finite intermediate -> NonFinite, delta = 0.
#pragma once
#include <cmath>
#include <cstddef>
#include <limits>

#include "safety/core/capacities.hpp"
#include "safety/danger_zone/link_state.hpp"
#include "safety/geometry/shapes.hpp"
#include "safety/kinematics/wire_model.hpp"
#include "safety/search/braking.hpp"
#include "safety/search/clearance.hpp"
#include "safety/search/closed_form_bounds.hpp"
#include "safety/search/closed_form_domain.hpp"

namespace dz {

template <class S>
struct ClosedFormResult {
  Status status{Status::InvalidArgument};
  S delta{0};          // conservative (never above the true optimum, up to rounding)
  S delta_upper{0};    // >= true optimum; == delta for point obstacles
  S per_link_delta[kMaxLinks]{};
  std::size_t n_links{0};
  int limiting_link{-1};
  int limiting_obstacle{-1};  // points first (0..n_points-1), then spheres
};

// Distance from the link segment to the obstacle set (the whole human), for eq. 17. argmin (if
// given): the nearest obstacle (points first, then spheres; the first of equals), -1 if none.
// Precondition: obs.validate() == Ok (otherwise 0 is returned: contact, the unsafe answer).
template <class S>
inline S segment_obstacle_distance(const LinkState<S>& link, const ClosedFormObstacles<S>& obs,
                                   int* argmin = nullptr) {
  if (argmin != nullptr) *argmin = -1;
  if (obs.validate() != Status::Ok) return S(0);
  S d = cf_detail::inf<S>();
  auto take = [&](S g, std::size_t index) {
    if (argmin != nullptr && g < d) *argmin = int(index);
    d = min_num(d, g);
  };
  for (std::size_t i = 0; i < obs.n_points && i < kMaxShapes; ++i) {  // bound: kMaxShapes
    S d2 = S(0);
    (void)cf_detail::segment_closest(link.r_a, link.r_b, obs.points[i], d2);
    take(std::sqrt(d2), i);
  }
  for (std::size_t i = 0; i < obs.n_spheres && i < kMaxShapes; ++i) {  // bound: kMaxShapes
    S d2 = S(0);
    (void)cf_detail::segment_closest(link.r_a, link.r_b, obs.spheres[i].c, d2);
    take(max_num(S(0), std::sqrt(d2) - obs.spheres[i].r), obs.n_points + i);
  }
  return d;
}

// Product bound above which one sphere cannot hold delta below delta_stop (eq. 18: k(delta) <=
// beta* K), with a relative slack of 1e-3 so that delta_for_product's rounding cannot land below
// delta_stop. +inf (no early stop) when delta_stop is NaN or negative or beta* is not positive.
template <class S>
inline S sphere_stop_bound(const BrakingLaw<S>& law, S beta, S delta_stop) {
  if (!(delta_stop >= S(0)) || !(beta > S(0))) return cf_detail::inf<S>();
  const S k = law.product(delta_stop) * S(1.001) / beta;
  return k >= S(0) ? k : cf_detail::inf<S>();  // NaN: no early stop
}

// delta bracket of one link. Delta = clearance (eq. 15-18), d_min = distance of the segment to the
// whole human (eq. 17; pass +inf with Delta = 0 for a thin link). limiting = obstacle index or -1.
// delta_stop: a sphere's refinement stops once it cannot hold delta below delta_stop
// (sphere_stop_bound). Whenever the full result lies below delta_stop the result is identical
// (the spheres stopped early are not the minimum); otherwise delta_lo >= delta_stop. The default 1
// changes nothing (delta saturates at 1); +inf refines every sphere fully. delta_lo is
// conservative in every case (each K_lo is a lower bound).
template <class S>
inline Status closed_form_link_delta(const LinkState<S>& link, const ClosedFormObstacles<S>& obs,
                                     const BrakingLaw<S>& law, S Delta, S d_min, S& delta_lo,
                                     S& delta_hi, int& limiting, S delta_stop = S(1)) {
  const Status os = obs.validate();
  if (os != Status::Ok) return os;
  if (!is_finite(law.c0) || !is_finite(law.c1)) return Status::NonFinite;
  if (law.c0 < S(0) || law.c1 < S(0)) return Status::OutOfRange;
  S beta = S(0);
  const Status bs = beta_star(Delta, d_min, beta);
  if (bs != Status::Ok) return bs;
  const Status ls = link.validate();
  if (ls != Status::Ok) return ls;
  // Input domain (fail safe first): NaN/Inf of the obstacles, then every limit.
  const Status ds = obstacles_in_domain(obs);
  if (ds != Status::Ok) return ds;
  const Status lds = link_in_domain(link);
  if (lds != Status::Ok) return lds;
  const Status bds = braking_law_in_domain(law);
  if (bds != Status::Ok) return bds;
  if (!(Delta <= S(kMaxClearance))) return Status::OutOfRange;
  limiting = -1;
  // A link at rest stays at rest for every delta (v = delta v_n = 0): it cannot violate eq. (1)
  // and delta cannot change anything about it, so it does not limit delta (even on contact).
  // A thick link spinning about its own segment is not at rest (link_moves, link_state.hpp).
  if (!link_moves(link, Delta)) {
    delta_lo = delta_hi = S(1);
    return Status::Ok;
  }
  // Contact (eq. 3 never holds) or inside the clearance (beta* = 0, eq. 17): delta = 0 whatever
  // the product bounds, so none is computed; the limiting obstacle is the nearest one.
  if (!(d_min > contact_tolerance<S>()) || !(beta > S(0))) {
    delta_lo = delta_hi = S(0);
    (void)segment_obstacle_distance(link, obs, &limiting);  // the nearest obstacle
    return Status::Ok;
  }
  S K_lo = cf_detail::inf<S>(), K_hi = cf_detail::inf<S>();
  const S K_stop = sphere_stop_bound(law, beta, delta_stop);
  for (std::size_t i = 0; i < obs.n_points; ++i) {  // bound: kMaxShapes
    S K = S(0);
    const Status st = point_product_bound(link, obs.points[i], K);
    if (st != Status::Ok) return st;
    if (K < K_lo) { K_lo = K; limiting = int(i); }
    K_hi = min_num(K_hi, K);
  }
  for (std::size_t i = 0; i < obs.n_spheres; ++i) {  // bound: kMaxShapes
    S lo = S(0), hi = S(0);
    const Status st = sphere_product_bound(link, obs.spheres[i], lo, hi, K_stop);
    if (st != Status::Ok) return st;
    if (lo < K_lo) { K_lo = lo; limiting = int(obs.n_points + i); }
    K_hi = min_num(K_hi, hi);
  }
  // K_lo = 0 (contact with one obstacle within contact_tolerance, or K_stop = 0) gives delta_lo = 0
  // below; a contact also has K_hi = 0, hence delta_hi = 0.
  // Eq. 18: delta T_b(delta) / beta* <= K  <=>  k(delta) <= beta* K.
  const S lo = law.delta_for_product(is_finite(K_lo) ? beta * K_lo : K_lo);
  const S hi = law.delta_for_product(is_finite(K_hi) ? beta * K_hi : K_hi);
  if (!(lo >= S(0) && lo <= S(1)) || !(hi >= S(0) && hi <= S(1))) {  // NaN: never 1
    delta_lo = delta_hi = S(0);
    limiting = -1;
    return Status::NonFinite;
  }
  delta_lo = lo;
  delta_hi = hi;
  return Status::Ok;
}

// delta = min over links; d_min of eq. 17 is taken over all obstacles given (the whole human).
// clearance may be nullptr (thin links). Any non-Ok status leaves delta = 0. delta_stop as in
// closed_form_link_delta (a checker that only confirms a given delta passes that delta).
template <class S>
inline ClosedFormResult<S> closed_form_delta(const LinkState<S>* links, std::size_t n_links,
                                             const S* clearance, const ClosedFormObstacles<S>& obs,
                                             const BrakingLaw<S>& law, S delta_stop = S(1)) {
  ClosedFormResult<S> r;
  if (links == nullptr || n_links < 1 || n_links > kMaxLinks) { r.status = Status::InvalidArgument; return r; }
  const Status os = obstacles_in_domain(obs);  // before d_min is computed from them
  if (os != Status::Ok) { r.status = os; return r; }
  r.n_links = n_links;
  S best_lo = S(1), best_hi = S(1);
  for (std::size_t i = 0; i < n_links; ++i) {  // bound: kMaxLinks
    const S Delta = clearance != nullptr ? clearance[i] : S(0);
    const S d_min = segment_obstacle_distance(links[i], obs);
    S lo = S(0), hi = S(0);
    int lim = -1;
    const Status st = closed_form_link_delta(links[i], obs, law, Delta, d_min, lo, hi, lim, delta_stop);
    if (st != Status::Ok) {
      ClosedFormResult<S> bad;
      bad.status = st;
      bad.n_links = n_links;
      return bad;
    }
    r.per_link_delta[i] = lo;
    if (lo < best_lo) { best_lo = lo; r.limiting_link = int(i); r.limiting_obstacle = lim; }
    best_hi = min_num(best_hi, hi);
  }
  r.delta = best_lo;
  r.delta_upper = max_num(best_hi, best_lo);
  r.status = Status::Ok;
  return r;
}

// Robot-level entry with the same inputs as delta_search (the diverse channel): FK + Jacobian
// velocities of the wire model, the braking law of `braking` at qd_n, the chain's clearances.
template <class S, std::size_t N>
inline ClosedFormResult<S> closed_form_delta(const DhChain<S, N>& chain,
                                             const kin_detail::JointArg<S, N>& q,
                                             const kin_detail::JointArg<S, N>& qd_n,
                                             const ClosedFormObstacles<S>& obs,
                                             const BrakingPolicy<S>& braking,
                                             S delta_stop = S(1)) {
  static_assert(N + 1 <= kMaxLinks, "chain capacity exceeds kMaxLinks");
  ClosedFormResult<S> bad;
  // As delta_search: q within the chain's limits, |qd_n| <= qd_max (the FK domain).
  Status st = check_joint_limits(chain, q, qd_n);
  if (st != Status::Ok) { bad.status = st; return bad; }
  WireModel<S, N> wire;
  st = wire_model(chain, q, qd_n, wire);
  if (st != Status::Ok) { bad.status = st; return bad; }
  LinkState<S> links[N + 1];
  std::size_t nl = 0;
  st = link_states(wire, links, nl);
  if (st != Status::Ok) { bad.status = st; return bad; }
  st = wire_in_domain(wire);  // |O_k| <= kMaxCoordinate, |v_k| <= kMaxLinkSpeed (as delta_search)
  if (st != Status::Ok) { bad.status = st; return bad; }
  BrakingLaw<S> law;
  st = make_braking_law(braking, qd_n.data(), chain.n_joints, law);
  if (st != Status::Ok) { bad.status = st; return bad; }
  // As delta_search: T_b and T_r themselves within kMaxBrakingTime (also the unused one); the
  // law's T_b(1) and the clearances are checked per link by closed_form_link_delta.
  if (!(braking.Tb <= S(kMaxBrakingTime)) || !(braking.Tr <= S(kMaxBrakingTime))) {
    bad.status = Status::OutOfRange;
    return bad;
  }
  return closed_form_delta(links, nl, chain.clearance, obs, law, delta_stop);
}

}  // namespace dz
