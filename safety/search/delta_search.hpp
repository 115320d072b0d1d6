// delta-search (paper Section III.E, Algorithm 2) with bounded bisection.
// qd = delta qd_n scales every zone: o_s = r_s + k v_s^n, R_s = k |v_s^n| with
// k(delta) = 1/2 delta T_b(delta) / beta* (eqs. 10-12, 14, 18), monotone in delta, so the zones are
// nested and "collides" is monotone: bisection on delta is valid.
// Returns delta_min: the largest delta VERIFIED collision-free (never Algorithm 2's delta_c, which
// may collide); delta = 0 (stop) needs no verification. Per link i: delta_i, delta = min_i delta_i.
// Any invalid input -> status != Ok and delta = 0. WCET bound: max_support_calls(), docs/wcet.md.
// Certified steps (Analytic, SearchConfig::certified_steps): midpoints whose answer per-pair
// conservative-advancement bounds already prove skip the narrow phase; same grid, same bound.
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
// ClosedForm (swept_distance.hpp, exact O(1), default since issue 12: same deltas as GJK on the
// benchmark at a sixth of the support work, and its overlap depth feeds the certified steps) or
// Gjk (own GJK, with warm start); polytopes always use GJK, triangles too with Gjk (ClosedForm:
// closed form for well-conditioned triangles since issue 12, swept_triangle.hpp).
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
  NarrowPhase narrow{NarrowPhase::ClosedForm};
  // GJK warm start (Analytic, GJK pairs): each (link, obstacle) query starts from the axis that certified
  // the previous one (gjk.hpp). Same guarantees, NOT always the same delta: in double it matched
  // the cold start on every measured scene; in float a near-contact query inside GJK's liveness
  // band may certify on one start only, and delta then differs by a few bisection cells (10 of
  // 400 scenes, <= 4 cells; WarmStart.* in tests/search/test_review_regressions.cpp). Each delta
  // is verified collision-free either way.
  bool warm_start{true};
  // Certified steps (Analytic): a bisection midpoint whose answer per-pair certificates already
  // prove (conservative advancement in the zone scale, PairBounds below) needs no narrow phase.
  // Same bisection grid, same bound on the steps (docs/wcet.md); false = plain bisection (the
  // reference of tests/search/test_certified_steps.cpp).
  bool certified_steps{true};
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
  std::uint32_t certified_steps{0};  // of these, decided by certificates alone (no narrow phase)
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

// Certified steps (conservative advancement in the zone scale k; Mirtich 1996, Zhang, Kim and
// Manocha's C2A): the zone at k' is within G |k' - k| of the zone at k (G = Zone::growth, e.g.
// round_cone_growth), so a pair certified free at k with distance lower bound d is free for every
// k' < k + (d - s) / G, and a pair whose balls overlap by p at k collides for k' >= k - (p - s)/G
// (s: the rounding slack of both computed zones). Bounds are stored in float, rounded outwards.
// Float rounded below (above) x: one step of at least an ulp when the conversion went the wrong
// way (|f| * 2^-22 is 2 to 4 ulps of a normal float; near zero, and for NaN/Inf, nextafter).
template <class S>
inline float round_down_to_float(S x) {
  float f = static_cast<float>(x);
  if (!(static_cast<S>(f) > x)) return f;
  const float a = std::fabs(f);
  if (a >= std::numeric_limits<float>::min() && a <= std::numeric_limits<float>::max())
    return f - a * 0x1p-22f;
  return std::nextafter(f, -std::numeric_limits<float>::infinity());
}
template <class S>
inline float round_up_to_float(S x) {
  float f = static_cast<float>(x);
  if (!(static_cast<S>(f) < x)) return f;
  const float a = std::fabs(f);
  if (a >= std::numeric_limits<float>::min() && a <= std::numeric_limits<float>::max())
    return f + a * 0x1p-22f;
  return std::nextafter(f, std::numeric_limits<float>::infinity());
}
template <class S>
struct PairBounds {
  FreeBound* free;  // pair j free for k < free[j].kfree > 0 (0: no certificate)
  float* kcoll;     // pair j collides for k >= kcoll[j] > 0 (0: no certificate)
  S growth;         // G of the link (> 0 for a moving link; 0: the zone does not grow)
  S slack;          // rounding slack of the zones of this link (at its largest scale)
};
template <class S>
inline void certify_free(PairBounds<S>& pb, std::size_t j, S k, S lb) {
  const S m = lb - pb.slack;
  if (!(m > S(0))) return;
  const S kf = pb.growth > S(0) ? k + m / pb.growth : std::numeric_limits<S>::infinity();
  const float f = round_down_to_float(kf);
  if (f > pb.free[j].kfree) {  // NaN never stored
    pb.free[j].kfree = f;
    pb.free[j].kcert = round_up_to_float(k);
  }
}
// Lower bound of the distance of pair j at scale k from its free bound (0 if none): the bound
// of certify_free, G (kfree - max(k, kcert)), rounded down.
template <class S>
inline S certified_distance(const FreeBound& f, S growth, S k) {
  const S from = max_num(k, S(f.kcert));
  const S d = growth * (S(f.kfree) - from) * (S(1) - S(64) * eps<S>());
  return d > S(0) && is_finite(d) ? d : S(0);
}
// min over the candidates cand[0, n) of certified_distance(t[cand[c]], growth, k), bit-identical
// with one multiplication: G (kfree - max(k, kcert)) (1 - 64 eps) is non-decreasing in the
// difference x = kfree - max(k, kcert) (G >= 0, rounding is monotone), so the minimum is taken on
// x. An entry that certified_distance maps to 0 makes the minimum 0: x <= 0, or a product that
// is not finite (x = +inf from kfree = +inf, or an overflow), which is tested at the largest x.
template <class S>
inline S min_certified_distance(const FreeBound* t, const std::uint16_t* cand, std::size_t n,
                                S growth, S k) {
  constexpr S kInf = std::numeric_limits<S>::infinity();
  if (n == 0) return kInf;
  S x_min = kInf, x_max = S(0);
  for (std::size_t c = 0; c < n; ++c) {  // bound: kMaxShapes
    const FreeBound& f = t[cand[c]];
    const S x = S(f.kfree) - max_num(k, S(f.kcert));
    if (!(x > S(0))) return S(0);
    x_min = x < x_min ? x : x_min;
    x_max = x > x_max ? x : x_max;
  }
  const S scale = S(1) - S(64) * eps<S>();
  if (!is_finite(growth * x_max * scale)) return S(0);
  const S d = growth * x_min * scale;
  return d > S(0) && is_finite(d) ? d : S(0);
}
template <class S>
inline void certify_collision(PairBounds<S>& pb, std::size_t j, S k, S depth) {
  const S m = depth - pb.slack;
  const S kc = (m > S(0) && pb.growth > S(0)) ? k - m / pb.growth : k;
  float f = round_up_to_float(kc);
  if (!(f == f)) return;  // NaN never stored
  // Stored bounds are > 0, since 0 encodes "none": a bound <= 0 (the pair collides at every
  // scale) is stored as the smallest normal float, a weaker but still true statement.
  if (!(f >= std::numeric_limits<float>::min())) f = std::numeric_limits<float>::min();
  const float old = pb.kcoll[j];
  if (old == 0.0f || f < old) pb.kcoll[j] = f;
}

// zone_collides with the certified bounds: a pair proven free (or colliding) at k needs no test;
// a tested pair leaves its certificate. Same answer as zone_collides up to the certificates
// (which are proofs on the inflated obstacles); `narrow` counts the narrow-phase queries made.
// Candidates proven free above k_keep (the scale of the bracket's colliding end: every later
// test of this link is below it) leave the active list cand[0, n_cand) for good; they stay in
// the array behind it (swap-remove), so cand[0, n_cand0) still holds every candidate.
// `prepared()` builds the zone at k on first use (a test that its certificates decide needs no
// zone) and answers whether it is valid; an invalid zone is a collision (hit unchanged), as
// before any pair is looked at.
template <class S, class Zone, class Prepare>
bool zone_collides_certified(const Zone& zone, const ObstacleSet<S>& set, std::uint16_t* cand,
                             std::size_t& n_cand, int& hit, std::uint32_t& calls, S k, S k_keep,
                             PairBounds<S>& pb, std::uint32_t& narrow, Prepare&& prepared) {
  bool invalid = false;
  auto pair_collides = [&](std::size_t j) {
    const float kc = pb.kcoll[j];
    if (kc > 0.0f && S(kc) <= k) return true;  // proven colliding (nested zones; 0: none)
    if (k < S(pb.free[j].kfree)) return false;  // proven free; 0 = none, since k >= 0
    if (!prepared()) {
      invalid = true;
      return true;
    }
    const S m = zone.broad_margin(set.shape(j));
    if (m > S(0)) {  // the broad test proves it free, with margin m
      certify_free(pb, j, k, m);
      return false;
    }
    ++narrow;
    PairCertificate<S> c;
    const bool h = zone.collides(set, j, calls, c);
    if (h)
      certify_collision(pb, j, k, c.depth);
    else
      certify_free(pb, j, k, c.lb);
    return h;
  };
  if (hit >= 0 && pair_collides(std::size_t(hit))) return true;
  if (invalid) return true;
  for (std::size_t c = 0; c < n_cand;) {  // bound: kMaxShapes (each pass removes or advances)
    const std::size_t j = cand[c];
    if (int(j) != hit && pair_collides(j)) {
      if (!invalid) hit = int(j);
      return true;
    }
    if (S(pb.free[j].kfree) > k_keep) {  // free for every later test of this link (0: none)
      cand[c] = cand[n_cand - 1];
      cand[n_cand - 1] = static_cast<std::uint16_t>(j);
      --n_cand;
    } else {
      ++c;
    }
  }
  hit = -1;
  return false;
}

// Zero-length link (issue 12, seventh round): l is one point with one velocity (r_a == r_b,
// v_a == v_b: the link between two intersecting joint axes, e.g. a spherical wrist) and that point
// is prev's end point with the same velocity. Its zone at scale k is then exactly prev's end ball
// B(r_b + k v_b, k |v_b|) as computed (same operands, same operations), which a certified zone
// (a round cone: the convex hull of its end balls) contains: zone_l(k) is inside zone_prev(k).
template <class S>
inline bool is_end_ball_of(const LinkState<S>& l, const LinkState<S>& prev) {
  return l.r_a == l.r_b && l.v_a == l.v_b && l.r_a == prev.r_b && l.v_a == prev.v_b;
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
  S link_lb[N + 1];  // certified lower bound of link i's distance at scales <= its result (or 0)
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
  // Certified bounds (Zone::kCertified): `cur` for the link being searched, `best` of the link
  // with the smallest result so far, with its growth G.
  FreeBound* cur_kfree = ws.free[0];
  FreeBound* best_kfree = ws.free[1];
  int best_cert_link = -1;
  S best_cert_lo = S(1);
  S best_cert_growth = S(0);
  std::uint32_t best_lo_stamp = 0;  // stamp of the query that verified best_lo (0: none)
  // The previous link, when its search was certified (is_end_ball_of): the table that holds its
  // free bounds, its verified result and its beta*; nullptr when it was not searched so.
  const FreeBound* prev_kfree = nullptr;
  S prev_delta = S(0);
  S prev_beta = S(0);
  // Its candidate list, cand[0, prev_n_cand0), built at scale prev_k_hi0 (prev_has_cands: with a
  // valid zone), and the certified bound of its other shapes (noncand_b0 below).
  bool prev_has_cands = false;
  std::size_t prev_n_cand0 = 0;
  S prev_k_hi0 = S(0);
  S prev_noncand_b0 = S(0);
  zone.set_stop_gap(cfg.separation_precision);
  for (std::size_t i = 0; i < nl; ++i) {  // bound: N + 1 <= kMaxLinks
    const LinkState<S>& l = links[i];
    zone.set_warm(nullptr);
    const FreeBound* const parent_kfree = prev_kfree;  // see is_end_ball_of
    const S parent_delta = prev_delta;
    const S parent_beta = prev_beta;
    const bool parent_has_cands = prev_has_cands;
    const std::size_t parent_n_cand0 = prev_n_cand0;
    const S parent_k_hi0 = prev_k_hi0;
    const S parent_noncand_b0 = prev_noncand_b0;
    prev_kfree = nullptr;
    beta[i] = S(1);
    hit_of[i] = -1;
    link_lb[i] = S(0);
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
      zero_entries(cur_tab, set.size());  // WarmEntry::none() for every shape
      zone.set_warm(cur_tab);
    }
    // Candidates: obstacles that may touch the largest zone searched (nested methods only).
    std::size_t n_cand = 0;
    const S k_hi0 = law.zone_scale(hi0) / beta[i];
    // Every scale this link tests lies in [0, k_hi0] (zone_scale is >= 0 and increasing for a
    // validated braking law, beta > 0): the per-pair tables' "none" entries (0) then read as no
    // certificate (PairBounds). A scale outside that would be an internal mismatch.
    if (!(k_hi0 >= S(0))) return fail(Status::InternalMismatch);
    const bool ok_hi = zone.prepare(l, k_hi0) == Status::Ok;
    // Certified steps (Zone::kCertified): per-pair bounds in k, reset for this link.
    PairBounds<S> pb{cur_kfree, ws.kcoll, S(0), S(0)};
    std::uint32_t narrow = 0;
    if constexpr (Zone::kCertified) {
      pb.growth = Zone::growth(l);
      pb.slack = S(2) * zone.rounding_slack();  // zone at hi0: the largest of this link
      zero_entries(ws.kcoll, set.size());   // 0: none
    }
    // One zone test at scale k; every status but Ok is a collision (fail safe).
    const bool certified =  // NaN slack: plain tests
        Zone::kCertified && cfg.certified_steps && pb.slack == pb.slack;
    // A zero-length link inside the previous link's zone at every scale (is_end_ball_of, equal
    // beta*: the same k for the same delta) inherits its proofs: every pair free for the previous
    // link below kfree is free for this one (its free bounds, still valid distance bounds at this
    // link's growth, which is <= the previous link's), and every delta <= the previous link's
    // verified result is free (those bisection steps are certified without a test).
    bool inherit = false;
    if constexpr (Zone::kCertified) {
      inherit = certified && parent_kfree != nullptr && i > 0 && is_end_ball_of(l, links[i - 1]) &&
                beta[i] == parent_beta && pb.growth <= Zone::growth(links[i - 1]);
      if (!inherit)
        zero_entries(cur_kfree, set.size());  // FreeBound{0, 0}: none
      else if (parent_kfree != cur_kfree)
        copy_entries(cur_kfree, parent_kfree, set.size());
    }
    // The zero-length link's zones are inside the previous link's at every scale, bit for bit
    // (is_end_ball_of), so every shape that the previous link's candidate pass proved free at its
    // scale prev_k_hi0 >= k_hi0 is free for this link at every scale it tests, with the same
    // certified bound: this link takes that list (still whole in cand[0, n_cand0), swap-removal
    // only permutes it) instead of its own pass, which found the same candidates (measured:
    // 160 of 360 triangles on the Comau's wrist and forearm alike, docs/performance.md item 16).
    const bool reuse_cands =
        inherit && ok_hi && parent_has_cands && k_hi0 <= parent_k_hi0;
    // Certified lower bound of the distance of the shapes off the list (link_bound), with the
    // rounding slack of the zones that certified it.
    S noncand_b0 = S(0);
    if (reuse_cands) {
      n_cand = parent_n_cand0;
      noncand_b0 = parent_noncand_b0;
    } else {
      S noncand_lb = std::numeric_limits<S>::infinity();  // certified: min broad margin of the others
      // Four levels (obstacle_set.hpp): a zone that clears the sphere of the whole set has no
      // candidate (the link near the base, seventh round); a group or a cluster whose sphere the
      // zone clears is skipped whole; else its members are tested. Each sphere's margin bounds
      // every member's distance from below.
      const bool clustered = Zone::kNested && ok_hi && set.size() >= kObstacleClusterMinShapes;
      // Shape j: a candidate unless the broad test proves it free (nested zones).
      auto visit = [&](std::size_t j) DZ_HOT_INLINE {
        if constexpr (Zone::kCertified) {
          const S m = ok_hi ? zone.broad_margin(set.shape(j)) : S(0);
          if (m > S(0)) {  // same test as may_touch
            noncand_lb = min_num(noncand_lb, m);
            return;
          }
        } else {
          if (Zone::kNested && ok_hi && !zone.may_touch(set.shape(j).bound)) return;
        }
        cand[n_cand++] = static_cast<std::uint16_t>(j);
      };
      // A level's test: true when its sphere proves every member free (the margin then joins
      // noncand_lb).
      auto clears = [&](const BoundingSphere<S>& b) DZ_HOT_INLINE {
        if constexpr (Zone::kCertified) {
          const S m = zone.broad_margin(b);
          if (!(m > S(0))) return false;
          noncand_lb = min_num(noncand_lb, m);
          return true;
        } else {
          return !zone.may_touch(b);
        }
      };
      if (!clustered) {
        for (std::size_t j = 0; j < set.size(); ++j) visit(j);  // bound: kMaxShapes
      } else if (!clears(set.overall_bound())) {
        for (std::size_t h = 0; h < set.group_count(); ++h) {  // bound: kMaxObstacleGroups
          if (clears(set.group_bound(h))) continue;
          for (std::size_t g = set.group_begin(h); g < set.group_end(h); ++g) {  // bound: kObstacleGroupClusters
            if (clears(set.cluster_bound(g))) continue;
            for (std::size_t j = set.cluster_begin(g); j < set.cluster_end(g); ++j)  // bound: kObstacleClusterSize
              visit(j);
          }
        }
      }
      noncand_b0 = noncand_lb - pb.slack;
    }
    const std::size_t n_cand0 = n_cand;
    const S inherited_lo = inherit ? min_num(parent_delta, hi0) : S(-1);  // verified free
    // This link as the next one's parent: the table holding its bounds and its verified result.
    auto keep_as_parent = [&](const FreeBound* t, S d) {
      prev_kfree = t;
      prev_delta = d;
      prev_beta = beta[i];
      prev_has_cands = ok_hi;
      prev_n_cand0 = n_cand0;
      prev_k_hi0 = k_hi0;
      prev_noncand_b0 = noncand_b0;
    };
    // `prepared()`: the zone at k is built (on first call) and valid.
    auto zone_test = [&](auto&& prepared, S k, S k_keep, int& h) {
      if constexpr (Zone::kCertified) {
        if (certified)
          return zone_collides_certified(zone, set, cand, n_cand, h, calls, k, k_keep, pb, narrow,
                                         prepared);
      }
      (void)k;
      (void)k_keep;
      if (!prepared()) return true;
      return zone_collides(zone, set, cand, n_cand, h, calls);
    };
    // Certified lower bound of this link's distance to every obstacle at any scale <= k (the
    // separation pass skips the link when it cannot lower the separation): candidates by their
    // free bounds, the others by their broad margin at k_hi0 (nested zones), 0 if unknown.
    auto link_bound = [&](S k) {
      if (!certified) return S(0);
      const S b0 = noncand_b0;
      if (!(b0 > S(0))) return S(0);
      const S b = min_num(b0, min_certified_distance(cur_kfree, cand, n_cand0, pb.growth, k));
      return b > S(0) ? b : S(0);
    };
    int hit = -1;
    zone.set_stamp(1);  // stamps: 1 = the query at hi0, b + 2 = bisection step b
    if (ok_hi && (inherited_lo >= hi0 || !zone_test([&] { return ok_hi; }, k_hi0, k_hi0, hit))) {
      res.per_link_delta[i] = hi0;
      link_lb[i] = link_bound(k_hi0);
      if (certified) keep_as_parent(cur_kfree, hi0);
      continue;
    }
    S k_hi = k_hi0;
    int hit_hi = hit;
    S lo = S(0), hi = hi0;
    std::uint32_t lo_stamp = 0;
    for (std::uint32_t b = 0; b < steps; ++b) {  // bound: kBisectionMaxSteps
      if (hi - lo <= cfg.tolerance) break;  // shared upper bound: fewer steps needed
      const S mid = lo + S(0.5) * (hi - lo);
      if (!(mid > lo && mid < hi)) break;  // scalar resolution reached
      ++res.iterations;
      if (mid <= inherited_lo) {  // free by inheritance (is_end_ball_of): no zone, no test
        ++res.certified_steps;
        lo = mid;
        lo_stamp = 0;  // no query of this link verified it (no warm-start bound to reuse)
        hit = hit_hi;
        continue;
      }
      zone.set_stamp(b + 2);
      const S k_mid = law.zone_scale(mid) / beta[i];
      // The zone at k_mid is built only if a pair needs it: a step that the certificates decide
      // (proven free or proven colliding, nested zones) needs none, and its proofs rest on the
      // zones they were certified at, not on this one. A zone that would be invalid is still a
      // collision as soon as a pair needs it. Every other verdict is unchanged (the zone is a
      // pure function of l and k_mid). An invalid zone at k_mid inside a valid bracket cannot
      // occur up to rounding: |o(k)|_inf + R(k) is convex in k, so it stays within the domain
      // on [0, k_hi0] when it is at k = 0 (the link, in the domain) and at k_hi0 (checked).
      bool built = false, ok = false;
      auto prepared = [&] {
        if (!built) {
          built = true;
          ok = zone.prepare(l, k_mid) == Status::Ok;
        }
        return ok;
      };
      const std::uint32_t narrow_before = narrow;
      const bool collides = zone_test(prepared, k_mid, k_hi, hit);
      if ((!built || ok) && narrow == narrow_before && certified) ++res.certified_steps;
      if (collides) {  // fail safe
        hi = mid;
        k_hi = k_mid;
        hit_hi = hit;
      } else {
        lo = mid;
        lo_stamp = b + 2;
        hit = hit_hi;  // retry the limiting obstacle first
      }
    }
    res.per_link_delta[i] = lo;
    link_lb[i] = lo > S(0) ? link_bound(law.zone_scale(lo) / beta[i]) : S(0);
    hit_of[i] = hit_hi;
    if (lo < current_min) current_min = lo;
    if (certified && lo < best_cert_lo) {  // keep this link's bounds (separation pass)
      best_cert_lo = lo;
      best_cert_link = int(i);
      best_cert_growth = pb.growth;
      FreeBound* t = best_kfree;
      best_kfree = cur_kfree;
      cur_kfree = t;
      keep_as_parent(best_kfree, lo);
    } else if (certified) {
      keep_as_parent(cur_kfree, lo);
    }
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
      if (link_lb[i] >= sep) continue;  // certified: this link cannot lower sep (k <= its own)
      const bool own = warm && int(i) == best_link;
      zone.set_warm(own ? best_tab : nullptr);  // axes at its own lo
      // Zone at delta == the zone verified at stamp best_lo_stamp: its certified lower bounds hold.
      const bool reuse = own && best_lo_stamp > 0 && delta == best_lo;
      const bool cert_own = Zone::kCertified && int(i) == best_cert_link;
      if (zone.prepare(links[i], k) != Status::Ok) {
        sep = S(0);
        break;
      }
      // The limiting obstacle of the limiting link first: sep is then small and prunes the rest.
      const int h = n == 0 ? hit_of[i] : -1;
      const std::size_t j0 = h >= 0 && std::size_t(h) < set.size() ? std::size_t(h) : 0;
      // Clusters: one gap per cluster (a lower bound of each member's), tested before the member's.
      const bool clustered = set.size() >= kObstacleClusterMinShapes;
      if (clustered) {
        for (std::size_t g = 0; g < set.cluster_count(); ++g)  // bound: kMaxObstacleClusters
          ws.cluster_gap[g] = lower_bound_to_float(zone.gap_lower_bound(set.cluster_bound(g)));
      }
      // Shapes j0, j0 + 1, ..., n - 1, 0, ..., j0 - 1 (`left` of them still to visit). A cluster
      // whose gap already reaches sep is passed whole (sep only decreases, so each of its
      // remaining members would be skipped).
      std::size_t j = j0;
      std::size_t left = set.size();
      while (left > 0 && sep > S(0)) {  // bound: kMaxShapes (each pass consumes >= 1 of `left`)
        const std::size_t cur = j;
        const std::size_t g = cur / kObstacleClusterSize;
        const bool pass_cluster = clustered && S(ws.cluster_gap[g]) >= sep;
        std::size_t step = 1;
        if (pass_cluster) {
          const std::size_t end = set.cluster_end(g);           // > cur
          const std::size_t stop = j0 > cur ? j0 : set.size();  // the end of this lap
          step = (end < stop ? end : stop) - cur;               // >= 1 and <= left
        }
        left -= step;
        j = cur + step == set.size() ? 0 : cur + step;
        if (pass_cluster) continue;
        // Three certified lower bounds of the pair's distance, the cheapest first: the link's
        // free bound (certified_distance), the warm start's bound, the shape's sphere.
        if (cert_own && certified_distance(best_kfree[cur], best_cert_growth, k) >= sep) continue;
        if (reuse && best_tab[cur].stamp == best_lo_stamp && S(best_tab[cur].lb) >= sep) continue;
        if (zone.gap_lower_bound(set.shape(cur).bound) >= sep) continue;
        sep = min_num(sep, zone.distance(set, cur, calls));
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
