// Zone representations used by the delta-search (Algorithm 2), one policy type per ZoneMethod.
// Each policy is prepared for one link at one zone scale k = 1/2 delta T_b(delta) / beta*
// (o_s = r_s + k v_s, R_s = k |v_s|, eqs. 10-12 with qd = delta qd_n) and then answers, per
// inflated obstacle j: a conservative broad test may_touch(), the narrow collides() through
// gjk_intersect (any status but Separated = collision, fail safe), and distance() through
// gjk_distance (0 unless Separated). support_calls accumulates GJK's deterministic work counter.
//   AnalyticZone : the round cone conv(B(o_a,R_a) U B(o_b,R_b)) (contains the exact DZ).
//   SampledZone  : SampledHull200 built from the round cone (paper's ~200-vertex hull).
//   ExactZone    : union of kExactPieces round cones between consecutive s-samples (see below).
#pragma once
#include <cstdint>
#include <limits>

#include "safety/danger_zone/danger_zone.hpp"
#include "safety/danger_zone/sampled_hull.hpp"
#include "safety/gjk/gjk.hpp"
#include "safety/search/obstacle_set.hpp"
#include "safety/search/swept_distance.hpp"

namespace dz {

// Pieces of the Exact method. Piece k = conv(B(o_{s_k},R_{s_k}) U B(o_{s_k+1},R_{s_k+1})),
// s_k = k / K. R_s = k|v_s| is convex in s, so each piece contains the sub-zone s in [s_k,s_k+1]
// and the union contains the exact DZ (eq. 11). |v_s| is |v_b - v_a|-Lipschitz, so a piece lies
// at most k |v_b - v_a| / (2K) outside the exact DZ (chord error of a convex Lipschitz function),
// i.e. residual <= T_b* delta |v_b - v_a| / (4K), K = kExactPieces (capacities.hpp).
// WCET: every exact zone query is K GJK calls.

// GJK warm start (gjk.hpp): per obstacle of one link, the last certifying axis, stored in float
// (only a starting direction: its rounding cannot change any answer; zero = none, cold start),
// its certified lower bound (rounded down to float) and the stamp of the query that produced it.
// run_search keeps two tables of kMaxShapes entries (2 x 512 x 20 B = 20 KiB) in the caller's
// SearchWorkspace (search_workspace.hpp), not on its stack.
using WarmAxis = Eigen::Matrix<float, 3, 1>;
struct WarmEntry {
  WarmAxis axis{WarmAxis::Zero()};
  float lb{0.0f};            // certified lower bound of the distance at query `stamp`
  std::uint32_t stamp{0};    // 0 = none
};
// Round a non-negative lower bound down to float (stays a lower bound).
template <class S>
inline float lower_bound_to_float(S lb) {
  if (!(lb > S(0))) return 0.0f;
  float f = static_cast<float>(lb);
  if (!(static_cast<S>(f) <= lb)) f = std::nextafter(f, 0.0f);
  return std::isfinite(f) ? f : std::numeric_limits<float>::max();
}

namespace search_detail {

// Distance from p to segment [a, b].
template <class S>
inline S point_segment_distance(const Vec3<S>& p, const Vec3<S>& a, const Vec3<S>& b) {
  const Vec3<S> ab = b - a;
  const S l2 = ab.squaredNorm();
  S t = l2 > S(0) ? (p - a).dot(ab) / l2 : S(0);
  t = t < S(0) ? S(0) : (t > S(1) ? S(1) : t);
  return (p - (a + t * ab)).norm();
}

// Conservative "capsule [a,b] of radius rho may touch sphere (c, r)": rejects only when the
// distance exceeds the radii by a rounding slack (rounding can never hide a contact).
template <class S>
inline bool capsule_may_touch_sphere(const Vec3<S>& a, const Vec3<S>& b, S rho,
                                     const BoundingSphere<S>& s) {
  const S d = point_segment_distance(s.c, a, b);
  const S scale = S(1) + a.template lpNorm<Eigen::Infinity>() +
                  b.template lpNorm<Eigen::Infinity>() + s.c.template lpNorm<Eigen::Infinity>() +
                  rho + s.r;
  if (!is_finite(d) || !is_finite(scale)) return true;  // overflow never means "no candidate"
  return !(d > rho + s.r + S(64) * eps<S>() * scale);  // NaN -> may touch
}

// Lower bound of the distance between capsule [a,b] radius rho and sphere (c, r) (>= 0).
template <class S>
inline S capsule_sphere_gap(const Vec3<S>& a, const Vec3<S>& b, S rho, const BoundingSphere<S>& s) {
  const S g = point_segment_distance(s.c, a, b) - rho - s.r;
  return (g > S(0) && is_finite(g)) ? g : S(0);  // overflow -> 0 (never prunes)
}

template <class S>
inline bool gjk_collides(const GjkResult<S>& g) {
  return g.status != GjkStatus::Separated;  // CapReached / Degenerate / Intersecting: collision
}
template <class S>
inline S gjk_separation(const GjkResult<S>& g) {
  // Certified lower bound of the distance (never overestimates), 0 unless Separated.
  return (g.status == GjkStatus::Separated && g.lower_bound > S(0)) ? g.lower_bound : S(0);
}

// Narrow phase of one round cone vs obstacle j: closed form for swept kinds when enabled
// (counted as 2 support-call units so the WCET formula still bounds it), else GJK.
template <class S>
inline bool is_swept(const ObstacleShape<S>& s) {
  return s.kind == ObstacleKind::Point || s.kind == ObstacleKind::Sphere ||
         s.kind == ObstacleKind::Capsule;
}
// warm (optional, in/out): GJK starting direction; replaced by the certifying axis when Separated.
template <class S>
inline bool cone_collides(const DangerZone<S>& z, const ObstacleSet<S>& set, std::size_t j,
                          bool closed_form, std::uint32_t& calls, WarmEntry* warm = nullptr,
                          std::uint32_t stamp = 0) {
  const ObstacleShape<S>& s = set.shape(j);
  if (closed_form && is_swept(s)) {
    calls += 2;
    return !(round_cone_capsule_gap(z, s.a, s.b, s.radius) > round_cone_capsule_slack(z, s.a, s.b, s.radius));
  }
  if (warm == nullptr) {
    const GjkResult<S> g = gjk_intersect<S>(z, ObstacleView<S>{&set, j});
    calls += g.support_calls;
    return gjk_collides(g);
  }
  const Vec3<S> guess = warm->axis.template cast<S>();
  const GjkResult<S> g = gjk_intersect<S>(z, ObstacleView<S>{&set, j}, guess);
  calls += g.support_calls;
  if (!gjk_collides(g)) {
    warm->axis = g.axis.template cast<float>();
    warm->lb = lower_bound_to_float(gjk_separation(g));
    warm->stamp = stamp;
  }
  return gjk_collides(g);
}
// Certified lower bound of the distance. stop_gap: GJK may stop once its upper and lower bounds
// are within stop_gap (the result is then within stop_gap + rel of the true distance).
template <class S>
inline S cone_distance(const DangerZone<S>& z, const ObstacleSet<S>& set, std::size_t j,
                       bool closed_form, std::uint32_t& calls, const WarmEntry* warm = nullptr,
                       S stop_gap = S(0)) {
  const ObstacleShape<S>& s = set.shape(j);
  if (closed_form && is_swept(s)) {
    calls += 2;
    const S g = round_cone_capsule_gap(z, s.a, s.b, s.radius) - round_cone_capsule_slack(z, s.a, s.b, s.radius);
    return g > S(0) ? g : S(0);
  }
  const Vec3<S> guess = warm != nullptr ? Vec3<S>(warm->axis.template cast<S>()) : Vec3<S>::Zero();
  const GjkResult<S> g = gjk_distance<S>(z, ObstacleView<S>{&set, j}, guess, stop_gap);
  calls += g.support_calls;
  return gjk_separation(g);
}

// Domain of a zone (docs/safety-domain.md): every support point within kMaxZoneExtent per
// component, i.e. |o_i| + R <= kMaxZoneExtent at both ends (pieces of ExactZone lie between).
template <class S>
inline bool zone_in_domain(const DangerZone<S>& z) {
  const S lim = S(kMaxZoneExtent);
  return z.o_a.template lpNorm<Eigen::Infinity>() + z.R_a <= lim &&
         z.o_b.template lpNorm<Eigen::Infinity>() + z.R_b <= lim;  // NaN -> false
}

// Zone of one (sub-)link at scale k; NonFinite if it overflows, OutOfRange if k < 0 or it leaves
// the zone domain (callers treat every status but Ok as collision).
template <class S>
inline Status scaled_zone(const LinkState<S>& l, S k, DangerZone<S>& z) {
  z.o_a = l.r_a + k * l.v_a;
  z.o_b = l.r_b + k * l.v_b;
  z.R_a = k * l.v_a.norm();
  z.R_b = k * l.v_b.norm();
  const Status st = z.validate();
  if (st != Status::Ok) return st;
  return (k >= S(0) && zone_in_domain(z)) ? Status::Ok : Status::OutOfRange;
}

}  // namespace search_detail

template <class S>
struct AnalyticZone {
  static constexpr bool kNested = true;   // zone at k1 <= k2 is inside zone at k2
  static constexpr std::uint32_t kPieces = 1;
  DangerZone<S> z{};
  S rho{0};  // broad capsule [o_a, o_b] radius
  bool closed_form{false};  // NarrowPhase::ClosedForm for swept obstacles
  WarmEntry* warm{nullptr};  // warm-start table (kMaxShapes entries) or nullptr (cold GJK)
  std::uint32_t stamp{0};    // stamp written to the table by collides()
  S stop_gap{0};             // distance(): GJK stop gap (SearchConfig::separation_precision)
  static constexpr bool kWarm = true;
  void set_warm(WarmEntry* w) { warm = w; }
  void set_stamp(std::uint32_t s) { stamp = s; }
  void set_stop_gap(S g) { stop_gap = g; }

  Status prepare(const LinkState<S>& l, S k) {
    const Status st = search_detail::scaled_zone(l, k, z);
    rho = std::fmax(z.R_a, z.R_b);
    return st;
  }
  bool may_touch(const BoundingSphere<S>& b) const {
    return search_detail::capsule_may_touch_sphere(z.o_a, z.o_b, rho, b);
  }
  S gap_lower_bound(const BoundingSphere<S>& b) const {
    return search_detail::capsule_sphere_gap(z.o_a, z.o_b, rho, b);
  }
  bool collides(const ObstacleSet<S>& set, std::size_t j, std::uint32_t& calls) const {
    return search_detail::cone_collides(z, set, j, closed_form, calls,
                                        warm != nullptr ? warm + j : nullptr, stamp);
  }
  S distance(const ObstacleSet<S>& set, std::size_t j, std::uint32_t& calls) const {
    return search_detail::cone_distance(z, set, j, closed_form, calls,
                                        warm != nullptr ? warm + j : nullptr, stop_gap);
  }
};

// The paper's convex hull of ~200 circumscribed samples (Section V.A), rebuilt at every scale.
// Not exactly nested in k (the sampling frame follows o_b - o_a), so the search does no
// candidate pre-filtering for it; the broad capsule radius adds the hull's outward bound.
template <class S>
struct SampledZone {
  static constexpr bool kNested = false;
  static constexpr std::uint32_t kPieces = 1;
  using Hull = SampledHull200<S>;
  Hull hull{};
  Vec3<S> a{Vec3<S>::Zero()}, b{Vec3<S>::Zero()};
  S rho{0};
  S stop_gap{0};
  static constexpr bool kWarm = false;
  void set_warm(WarmEntry*) {}
  void set_stamp(std::uint32_t) {}
  void set_stop_gap(S g) { stop_gap = g; }

  Status prepare(const LinkState<S>& l, S k) {
    DangerZone<S> z;
    const Status zs = search_detail::scaled_zone(l, k, z);
    if (zs != Status::Ok) return zs;
    const Status hs = hull.build(z);
    if (hs != Status::Ok) return hs;
    a = z.o_a;
    b = z.o_b;
    // Every hull point is within outward_bound() of the round cone, itself inside the capsule
    // [o_a, o_b] of radius max(R_a, R_b).
    rho = std::fmax(z.R_a, z.R_b) + hull.outward_bound();
    return is_finite(rho) ? Status::Ok : Status::NonFinite;
  }
  bool may_touch(const BoundingSphere<S>& bs) const {
    return search_detail::capsule_may_touch_sphere(a, b, rho, bs);
  }
  S gap_lower_bound(const BoundingSphere<S>& bs) const {
    return search_detail::capsule_sphere_gap(a, b, rho, bs);
  }
  bool collides(const ObstacleSet<S>& set, std::size_t j, std::uint32_t& calls) const {
    const GjkResult<S> g = gjk_intersect<S>(hull, ObstacleView<S>{&set, j});
    calls += g.support_calls;
    return search_detail::gjk_collides(g);
  }
  S distance(const ObstacleSet<S>& set, std::size_t j, std::uint32_t& calls) const {
    const GjkResult<S> g =
        gjk_distance<S>(hull, ObstacleView<S>{&set, j}, Vec3<S>(Vec3<S>::Zero()), stop_gap);
    calls += g.support_calls;
    return search_detail::gjk_separation(g);
  }
};

// Union of kExactPieces round cones over the sub-links [s_k, s_k+1] (header comment).
template <class S>
struct ExactZone {
  static constexpr bool kNested = true;  // every piece is nested in k and inside the round cone
  static constexpr std::uint32_t kPieces = static_cast<std::uint32_t>(kExactPieces);
  DangerZone<S> piece[kExactPieces]{};
  S piece_rho[kExactPieces]{};
  DangerZone<S> whole{};
  S rho{0};
  bool closed_form{false};
  S stop_gap{0};
  static constexpr bool kWarm = false;
  void set_warm(WarmEntry*) {}
  void set_stamp(std::uint32_t) {}
  void set_stop_gap(S g) { stop_gap = g; }

  Status prepare(const LinkState<S>& l, S k) {
    Status st = search_detail::scaled_zone(l, k, whole);
    rho = std::fmax(whole.R_a, whole.R_b);
    Vec3<S> o_prev = whole.o_a;
    S R_prev = whole.R_a;
    for (std::size_t i = 0; i < kExactPieces; ++i) {  // bound: kExactPieces
      const S s1 = static_cast<S>(i + 1) / static_cast<S>(kExactPieces);
      const Vec3<S> v1 = l.v(s1);
      const Vec3<S> o1 = (i + 1 == kExactPieces) ? whole.o_b : Vec3<S>(l.r(s1) + k * v1);
      const S R1 = (i + 1 == kExactPieces) ? whole.R_b : k * v1.norm();
      piece[i].o_a = o_prev;
      piece[i].R_a = R_prev;
      piece[i].o_b = o1;
      piece[i].R_b = R1;
      piece_rho[i] = std::fmax(R_prev, R1);
      if (st == Status::Ok) st = piece[i].validate();
      o_prev = o1;
      R_prev = R1;
    }
    return st;
  }
  bool may_touch(const BoundingSphere<S>& b) const {
    return search_detail::capsule_may_touch_sphere(whole.o_a, whole.o_b, rho, b);
  }
  S gap_lower_bound(const BoundingSphere<S>& b) const {
    return search_detail::capsule_sphere_gap(whole.o_a, whole.o_b, rho, b);
  }
  bool collides(const ObstacleSet<S>& set, std::size_t j, std::uint32_t& calls) const {
    const BoundingSphere<S>& bs = set.shape(j).bound;
    for (std::size_t i = 0; i < kExactPieces; ++i) {  // bound: kExactPieces
      if (!search_detail::capsule_may_touch_sphere(piece[i].o_a, piece[i].o_b, piece_rho[i], bs))
        continue;
      if (search_detail::cone_collides(piece[i], set, j, closed_form, calls)) return true;
    }
    return false;
  }
  S distance(const ObstacleSet<S>& set, std::size_t j, std::uint32_t& calls) const {
    const BoundingSphere<S>& bs = set.shape(j).bound;
    S best = std::numeric_limits<S>::infinity();
    for (std::size_t i = 0; i < kExactPieces; ++i) {  // bound: kExactPieces
      if (search_detail::capsule_sphere_gap(piece[i].o_a, piece[i].o_b, piece_rho[i], bs) >= best)
        continue;
      best = std::fmin(best, search_detail::cone_distance(piece[i], set, j, closed_form, calls,
                                                          nullptr, stop_gap));
      if (!(best > S(0))) return S(0);
    }
    return best;
  }
};

// Hook for a caller-supplied collision predicate (e.g. the paper's sampled hull + libccd in the
// CLI): Collider must provide `bool collides(const DangerZone<S>& zone, std::size_t j)` (true =
// collision, and it must be fail safe itself). No broad phase is applied: every obstacle reaches
// the collider. Its work is not in support_calls; the separation uses the analytic round cone.
template <class S, class Collider>
struct CustomZone {
  static constexpr bool kNested = false;
  static constexpr std::uint32_t kPieces = 1;
  Collider* collider{nullptr};
  AnalyticZone<S> analytic{};
  static constexpr bool kWarm = false;
  void set_warm(WarmEntry*) {}
  void set_stamp(std::uint32_t) {}
  void set_stop_gap(S g) { analytic.set_stop_gap(g); }

  Status prepare(const LinkState<S>& l, S k) { return analytic.prepare(l, k); }
  bool may_touch(const BoundingSphere<S>&) const { return true; }
  S gap_lower_bound(const BoundingSphere<S>& b) const { return analytic.gap_lower_bound(b); }
  bool collides(const ObstacleSet<S>&, std::size_t j, std::uint32_t&) const {
    return collider == nullptr || collider->collides(analytic.z, j);
  }
  S distance(const ObstacleSet<S>& set, std::size_t j, std::uint32_t& calls) const {
    return analytic.distance(set, j, calls);
  }
};

}  // namespace dz
