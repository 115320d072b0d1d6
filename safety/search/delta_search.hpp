// delta-search (paper Section III.E, Algorithm 2) with bounded bisection.
// qd = delta qd_n scales every zone: o_s = r_s + k v_s^n, R_s = k |v_s^n| with
// k(delta) = 1/2 delta T_b(delta) / beta* (eqs. 10-12, 14, 18), monotone in delta, so the zones are
// nested and "collides" is monotone: bisection on delta is valid.
// Returns delta_min: the largest delta VERIFIED collision-free (never Algorithm 2's delta_c, which
// may collide); delta = 0 (stop) needs no verification. Per link i: delta_i, delta = min_i delta_i.
// Any invalid input -> status != Ok and delta = 0. WCET bound: max_support_calls(), docs/wcet.md.
// Input domain (docs/safety-domain.md, capacities.hpp): obstacles (ObstacleSet, with its sticky
// status), q within the chain's limits and |qd_n| <= qd_max (check_joint_limits), frame origins
// and speeds (wire_in_domain), T_b, T_r, adaptive T_b(1) <= kMaxBrakingTime, clearance <=
// kMaxClearance; outside -> OutOfRange. A zone outside kMaxZoneExtent counts as a collision.
#pragma once
#include <cstdint>
#include <limits>

#include "safety/kinematics/dh_chain.hpp"
#include "safety/kinematics/wire_model.hpp"
#include "safety/search/braking.hpp"
#include "safety/search/clearance.hpp"
#include "safety/search/obstacle_set.hpp"
#include "safety/search/search_workspace.hpp"
#include "safety/search/zone_policies.hpp"

namespace dz {

enum class ZoneMethod : std::uint8_t { Analytic, Sampled, Exact };
// Narrow phase of the round-cone methods (Analytic, Exact) against points/spheres/capsules:
// Gjk (own GJK, default) or ClosedForm (swept_distance.hpp, exact O(1)); other shapes use GJK.
enum class NarrowPhase : std::uint8_t { Gjk, ClosedForm };

template <class S>
struct SearchConfig {
  ZoneMethod method{ZoneMethod::Analytic};
  S tolerance{S(1e-3)};             // in (0, 1); bisection steps = ceil(log2(1/tolerance))
  BrakingPolicy<S> braking{};
  bool compute_separation{true};    // DeltaResult::separation (costs one distance pass)
  // true: every per_link_delta is its own bisection result. false: link i starts its search at
  // the current min (fewer GJK calls; per_link_delta[i] is then a verified lower bound >= delta).
  bool exact_per_link{true};
  NarrowPhase narrow{NarrowPhase::Gjk};
  // GJK warm start (Analytic): each (link, obstacle) query starts from the axis that certified
  // the previous one (gjk.hpp). Same guarantees, NOT always the same delta: in double it matched
  // the cold start on every measured scene; in float a near-contact query inside GJK's liveness
  // band may certify on one start only, and delta then differs by a few bisection cells (10 of
  // 400 scenes, <= 4 cells; WarmStart.* in tests/search/test_review_regressions.cpp). Each delta
  // is verified collision-free either way.
  bool warm_start{true};
  // DeltaResult::separation is a certified lower bound of the true distance within
  // separation_precision + 1e-7 (double; float 1e-5) relative of it. Metres, in [0, 1];
  // 0 = GJK's own precision (T/2 absolute).
  S separation_precision{S(5e-6)};
};

template <class S>
struct DeltaResult {
  Status status{Status::InvalidArgument};
  S delta{0};
  S per_link_delta[kMaxLinks]{};
  std::size_t n_links{0};
  int limiting_link{-1};       // link with the smallest delta_i (< 1), -1 if delta = 1
  int limiting_obstacle{-1};   // its obstacle's input index, -1 if none
  std::uint32_t iterations{0};     // bisection steps, all links
  std::uint32_t support_calls{0};  // GJK support calls (deterministic work counter)
  S separation{0};  // certified lower bound of the min distance zones(delta) <-> inflated
                    // obstacles (within cfg.separation_precision), 0 when touching/unknown
};

// Bisection steps for a tolerance: smallest n with 2^-n <= tol, capped by kBisectionMaxSteps.
template <class S>
inline std::uint32_t bisection_steps(S tol) {
  std::uint32_t n = 0;
  S w = S(1);
  for (; n < kBisectionMaxSteps && w > tol; ++n) w *= S(0.5);  // bound: kBisectionMaxSteps
  return n;
}

// WCET formula (docs/wcet.md): GJK support calls of one query are at most
//   L * M * G * (T + (1 + B) * P + E * P),   G = 2 kGjkMaxIterations,
// L links, M shapes, B bisection steps, P pieces per zone (kExactPieces for Exact, else 1),
// T = 1 if some link is thick (d_min pass), E = 1 if the separation is computed.
inline constexpr std::uint64_t kGjkMaxSupportCallsPerQuery = 2u * std::uint64_t(kGjkMaxIterations);
constexpr std::uint64_t max_support_calls(std::size_t n_links, std::size_t n_shapes,
                                          std::uint32_t steps, ZoneMethod method, bool thick,
                                          bool separation) {
  const std::uint64_t P = method == ZoneMethod::Exact ? std::uint64_t(kExactPieces) : 1u;
  return std::uint64_t(n_links) * std::uint64_t(n_shapes) * kGjkMaxSupportCallsPerQuery *
         ((thick ? 1u : 0u) + (1u + std::uint64_t(steps)) * P + (separation ? P : 0u));
}
// Absolute worst case over every admissible input.
inline constexpr std::uint64_t kMaxSupportCallsAnalytic =
    max_support_calls(kMaxLinks, kMaxShapes, kBisectionMaxSteps, ZoneMethod::Analytic, true, true);
inline constexpr std::uint64_t kMaxSupportCallsExact =
    max_support_calls(kMaxLinks, kMaxShapes, kBisectionMaxSteps, ZoneMethod::Exact, true, true);
static_assert(kMaxSupportCallsExact < std::uint64_t(std::numeric_limits<std::uint32_t>::max()),
              "support_calls counter must not overflow");

namespace search_detail {

// Collision of the prepared zone with any candidate obstacle; `hit` = storage index or -1.
// The obstacle that collided last is tried first (early exit).
template <class S, class Zone>
bool zone_collides(const Zone& zone, const ObstacleSet<S>& set, const std::uint16_t* cand,
                   std::size_t n_cand, int& hit, std::uint32_t& calls) {
  if (hit >= 0) {
    const std::size_t j = std::size_t(hit);
    if (zone.may_touch(set.shape(j).bound) && zone.collides(set, j, calls)) return true;
  }
  for (std::size_t c = 0; c < n_cand; ++c) {  // bound: kMaxShapes
    const std::size_t j = cand[c];
    if (int(j) == hit || !zone.may_touch(set.shape(j).bound)) continue;
    if (zone.collides(set, j, calls)) {
      hit = int(j);
      return true;
    }
  }
  hit = -1;
  return false;
}

// d_min of eq. 17: distance from the link segment to the whole inflated human, 0 on contact or on
// any GJK status but Separated. Uses GJK's certified lower bound, so it never overestimates.
template <class S>
S segment_obstacle_distance(const LinkState<S>& l, const ObstacleSet<S>& set, int& argmin,
                            std::uint32_t& calls) {
  S best = std::numeric_limits<S>::infinity();
  argmin = -1;
  const Capsule<S> seg{l.r_a, l.r_b, S(0)};
  for (std::size_t j = 0; j < set.size(); ++j) {  // bound: kMaxShapes
    if (capsule_sphere_gap(l.r_a, l.r_b, S(0), set.shape(j).bound) >= best) continue;
    const GjkResult<S> g = gjk_distance<S>(seg, ObstacleView<S>{&set, j});
    calls += g.support_calls;
    const S d = gjk_separation(g);
    if (d < best) {
      best = d;
      argmin = int(j);
    }
    if (!(best > S(0))) return S(0);
  }
  return best;
}

template <class S, std::size_t N, class Zone>
DeltaResult<S> run_search(const DhChain<S, N>& chain, const JointVector<S, N>& q,
                          const JointVector<S, N>& qd_n, const ObstacleSet<S>& set,
                          const SearchConfig<S>& cfg, Zone& zone, SearchWorkspace& ws) {
  static_assert(N + 1 <= kMaxLinks, "chain capacity exceeds kMaxLinks");
  static_assert(kMaxShapes <= 65536, "candidate indices are 16-bit");
  DeltaResult<S> res;  // status InvalidArgument, delta 0
  auto fail = [](Status st) {
    DeltaResult<S> r;
    r.status = st == Status::Ok ? Status::InternalMismatch : st;
    return r;
  };
  if (!is_finite(cfg.tolerance)) return fail(Status::NonFinite);
  if (!(cfg.tolerance > S(0) && cfg.tolerance < S(1))) return fail(Status::OutOfRange);
  if (cfg.method != ZoneMethod::Analytic && cfg.method != ZoneMethod::Sampled &&
      cfg.method != ZoneMethod::Exact)
    return fail(Status::InvalidArgument);
  if (cfg.narrow != NarrowPhase::Gjk && cfg.narrow != NarrowPhase::ClosedForm)
    return fail(Status::InvalidArgument);
  if (!is_finite(cfg.separation_precision)) return fail(Status::NonFinite);
  if (!(cfg.separation_precision >= S(0) && cfg.separation_precision <= S(1)))
    return fail(Status::OutOfRange);
  Status st = set.validate();  // includes the set's sticky status (a refused add, obstacle_set.hpp)
  if (st != Status::Ok) return fail(st);
  // q within the chain's limits (and +-kMaxJointAngle), |qd_n| <= qd_max: the FK domain.
  st = check_joint_limits(chain, q, qd_n);
  if (st != Status::Ok) return fail(st);
  WireModel<S, N> wire;
  st = wire_model(chain, q, qd_n, wire);
  if (st != Status::Ok) return fail(st);
  LinkState<S> links[N + 1];
  std::size_t nl = 0;
  st = link_states(wire, links, nl);
  if (st != Status::Ok) return fail(st);
  if (nl < 1 || nl > N + 1) return fail(Status::InvalidArgument);
  st = wire_in_domain(wire);  // |O_k| <= kMaxCoordinate, |v_k| <= kMaxLinkSpeed
  if (st != Status::Ok) return fail(st);
  for (std::size_t i = 0; i < nl; ++i)  // bound: N + 1
    if (!(chain.clearance[i] <= S(kMaxClearance))) return fail(Status::OutOfRange);
  BrakingLaw<S> law;
  st = make_braking_law(cfg.braking, qd_n, chain.n_joints, law);
  if (st != Status::Ok) return fail(st);
  // T_b, T_r and the largest braking time T_b(1) = c0 + c1 (eq. 14) within kMaxBrakingTime.
  const S tb_max = S(kMaxBrakingTime);
  if (!(cfg.braking.Tb <= tb_max) || !(cfg.braking.Tr <= tb_max) || !(law.c0 <= tb_max) ||
      !(law.c1 <= tb_max) || !(law.Tb(S(1)) <= tb_max))
    return fail(Status::OutOfRange);
  const std::uint32_t steps = bisection_steps(cfg.tolerance);

  S beta[N + 1];
  int hit_of[N + 1];
  S current_min = S(1);
  std::uint16_t* const cand = ws.cand;
  std::uint32_t calls = 0;
  // Warm-start tables (zone_policies.hpp, in the caller's workspace): `cur` for the link being
  // searched, `best` keeps the table of the link with the smallest bisection result so far (the
  // separation pass uses it).
  const bool warm = Zone::kWarm && cfg.warm_start;
  WarmEntry* cur_tab = ws.warm[0];
  WarmEntry* best_tab = ws.warm[1];
  int best_link = -1;
  S best_lo = S(1);
  std::uint32_t best_lo_stamp = 0;  // stamp of the query that verified best_lo (0: none)
  zone.set_stop_gap(cfg.separation_precision);
  for (std::size_t i = 0; i < nl; ++i) {  // bound: N + 1 <= kMaxLinks
    const LinkState<S>& l = links[i];
    zone.set_warm(nullptr);
    beta[i] = S(1);
    hit_of[i] = -1;
    res.per_link_delta[i] = S(1);
    // A link at rest cannot violate eq. (1); a thick link spinning about its segment moves.
    if (!link_moves(l, chain.clearance[i]) || set.empty()) continue;
    if (chain.clearance[i] > S(0)) {       // thick link: T_b* = T_b / beta* (eqs. 17-18)
      int argmin = -1;
      const S d_min = segment_obstacle_distance(l, set, argmin, calls);
      st = beta_star(chain.clearance[i], d_min, beta[i]);
      if (st != Status::Ok) return fail(st);
      if (!(beta[i] > S(0))) {  // inside the clearance: the link must rest
        res.per_link_delta[i] = S(0);
        hit_of[i] = argmin;
        current_min = S(0);
        continue;
      }
    }
    const S hi0 = cfg.exact_per_link ? S(1) : current_min;
    if (!(hi0 > S(0))) {
      res.per_link_delta[i] = S(0);
      continue;
    }
    if (warm) {
      for (std::size_t j = 0; j < set.size(); ++j) cur_tab[j] = WarmEntry{};  // bound: kMaxShapes
      zone.set_warm(cur_tab);
    }
    // Candidates: obstacles that may touch the largest zone searched (nested methods only).
    std::size_t n_cand = 0;
    const bool ok_hi = zone.prepare(l, law.zone_scale(hi0) / beta[i]) == Status::Ok;
    for (std::size_t j = 0; j < set.size(); ++j)  // bound: kMaxShapes
      if (!Zone::kNested || !ok_hi || zone.may_touch(set.shape(j).bound))
        cand[n_cand++] = static_cast<std::uint16_t>(j);
    int hit = -1;
    zone.set_stamp(1);  // stamps: 1 = the query at hi0, b + 2 = bisection step b
    if (ok_hi && !zone_collides(zone, set, cand, n_cand, hit, calls)) {
      res.per_link_delta[i] = hi0;
      continue;
    }
    int hit_hi = hit;
    S lo = S(0), hi = hi0;
    std::uint32_t lo_stamp = 0;
    for (std::uint32_t b = 0; b < steps; ++b) {  // bound: kBisectionMaxSteps
      if (hi - lo <= cfg.tolerance) break;  // shared upper bound: fewer steps needed
      const S mid = lo + S(0.5) * (hi - lo);
      if (!(mid > lo && mid < hi)) break;  // scalar resolution reached
      ++res.iterations;
      zone.set_stamp(b + 2);
      const bool ok = zone.prepare(l, law.zone_scale(mid) / beta[i]) == Status::Ok;
      if (!ok || zone_collides(zone, set, cand, n_cand, hit, calls)) {  // fail safe
        hi = mid;
        hit_hi = hit;
      } else {
        lo = mid;
        lo_stamp = b + 2;
        hit = hit_hi;  // retry the limiting obstacle first
      }
    }
    res.per_link_delta[i] = lo;
    hit_of[i] = hit_hi;
    if (lo < current_min) current_min = lo;
    if (warm && lo < best_lo) {  // keep this link's axes for the separation pass
      best_lo = lo;
      best_link = int(i);
      best_lo_stamp = lo_stamp;
      WarmEntry* t = best_tab;
      best_tab = cur_tab;
      cur_tab = t;
    }
  }
  zone.set_warm(nullptr);
  // delta = min_i delta_i; the first link attaining it (if < 1) is the limiting one.
  S delta = S(1);
  for (std::size_t i = 0; i < nl; ++i) {  // bound: N + 1
    if (res.per_link_delta[i] < delta) {
      delta = res.per_link_delta[i];
      res.limiting_link = int(i);
    }
  }
  if (res.limiting_link >= 0) {
    const int h = hit_of[std::size_t(res.limiting_link)];
    res.limiting_obstacle = h >= 0 ? set.shape(std::size_t(h)).input_index : -1;
  }
  // Separation of the zones at delta (Figs. 19-21); limiting link first, pruned by bounds.
  S sep = std::numeric_limits<S>::infinity();
  if (cfg.compute_separation && !set.empty()) {
    const std::size_t first = res.limiting_link >= 0 ? std::size_t(res.limiting_link) : 0;
    for (std::size_t n = 0; n < nl && sep > S(0); ++n) {  // bound: N + 1
      const std::size_t i = (first + n) % nl;
      const S k = beta[i] > S(0) ? law.zone_scale(delta) / beta[i] : S(0);
      const bool own = warm && int(i) == best_link;
      zone.set_warm(own ? best_tab : nullptr);  // axes at its own lo
      // Zone at delta == the zone verified at stamp best_lo_stamp: its certified lower bounds hold.
      const bool reuse = own && best_lo_stamp > 0 && delta == best_lo;
      if (zone.prepare(links[i], k) != Status::Ok) {
        sep = S(0);
        break;
      }
      // The limiting obstacle of the limiting link first: sep is then small and prunes the rest.
      const int h = n == 0 ? hit_of[i] : -1;
      const std::size_t j0 = h >= 0 && std::size_t(h) < set.size() ? std::size_t(h) : 0;
      for (std::size_t m = 0; m < set.size() && sep > S(0); ++m) {  // bound: kMaxShapes
        const std::size_t j = (j0 + m) % set.size();
        if (zone.gap_lower_bound(set.shape(j).bound) >= sep) continue;
        if (reuse && best_tab[j].stamp == best_lo_stamp && S(best_tab[j].lb) >= sep) continue;
        sep = std::fmin(sep, zone.distance(set, j, calls));
      }
    }
  }
  zone.set_warm(nullptr);
  // No obstacle: +inf. Not computed: 0 (unknown reads as touching, the pessimistic value).
  if (set.empty())
    res.separation = std::numeric_limits<S>::infinity();
  else
    res.separation = (cfg.compute_separation && is_finite(sep)) ? sep : S(0);
  res.n_links = nl;
  res.delta = delta;
  res.support_calls = calls;
  res.status = Status::Ok;
  return res;
}

}  // namespace search_detail

// The delta-search with the configured zone representation (Analytic is the default). `ws` is
// the caller's scratch state (search_workspace.hpp; on the target a static object), so the
// search's own stack holds no per-shape table.
template <class S, std::size_t N>
DeltaResult<S> delta_search(const DhChain<S, N>& chain, const JointVector<S, N>& q,
                            const JointVector<S, N>& qd_n, const ObstacleSet<S>& obstacles,
                            const SearchConfig<S>& cfg, SearchWorkspace& ws) {
  switch (cfg.method) {
    case ZoneMethod::Analytic: {
      AnalyticZone<S> z;
      z.closed_form = cfg.narrow == NarrowPhase::ClosedForm;
      return search_detail::run_search(chain, q, qd_n, obstacles, cfg, z, ws);
    }
    case ZoneMethod::Sampled: {
      SampledZone<S> z;
      return search_detail::run_search(chain, q, qd_n, obstacles, cfg, z, ws);
    }
    case ZoneMethod::Exact: {
      ExactZone<S> z;
      z.closed_form = cfg.narrow == NarrowPhase::ClosedForm;
      return search_detail::run_search(chain, q, qd_n, obstacles, cfg, z, ws);
    }
  }
  DeltaResult<S> r;
  r.status = Status::InvalidArgument;
  return r;
}

// Same, with the workspace on this call's stack (about 21 KiB): host tools and tests. Firmware
// passes a statically allocated SearchWorkspace (overload above).
template <class S, std::size_t N>
DeltaResult<S> delta_search(const DhChain<S, N>& chain, const JointVector<S, N>& q,
                            const JointVector<S, N>& qd_n, const ObstacleSet<S>& obstacles,
                            const SearchConfig<S>& cfg) {
  SearchWorkspace ws;
  return delta_search(chain, q, qd_n, obstacles, cfg, ws);
}

// Same bisection with a caller-supplied predicate (see CustomZone): cfg.method is ignored.
template <class S, std::size_t N, class Collider>
DeltaResult<S> delta_search_with(const DhChain<S, N>& chain, const JointVector<S, N>& q,
                                 const JointVector<S, N>& qd_n, const ObstacleSet<S>& obstacles,
                                 const SearchConfig<S>& cfg, Collider& collider) {
  CustomZone<S, Collider> z;
  z.collider = &collider;
  SearchConfig<S> c = cfg;
  c.method = ZoneMethod::Analytic;
  SearchWorkspace ws;  // the custom zone has no warm start: only the candidate list is used
  return search_detail::run_search(chain, q, qd_n, obstacles, c, z, ws);
}

}  // namespace dz
