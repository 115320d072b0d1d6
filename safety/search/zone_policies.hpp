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
#include "safety/search/swept_triangle.hpp"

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
// Default construction leaves the entry uninitialised (a workspace on the stack costs no
// initialisation); the search resets every entry to none() before it reads it. none() is all
// zero bytes (IEEE +0.0f, stamp 0), so a table is reset with one memset (zero_entries).
struct WarmEntry {
  float axis[3];             // zero = none (cold start)
  float lb;                  // certified lower bound of the distance at query `stamp`
  std::uint32_t stamp;       // 0 = none
  static WarmEntry none() { return WarmEntry{{0.0f, 0.0f, 0.0f}, 0.0f, 0}; }
  template <class S>
  Vec3<S> axis_as() const {
    return Vec3<S>(static_cast<S>(axis[0]), static_cast<S>(axis[1]), static_cast<S>(axis[2]));
  }
  template <class S>
  void set_axis(const Vec3<S>& a) {
    axis[0] = static_cast<float>(a.x());
    axis[1] = static_cast<float>(a.y());
    axis[2] = static_cast<float>(a.z());
  }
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

// Distance from p to the segment a + t ab, t in [0, 1], with l2 = |ab|^2 given (a zone tests one
// segment against many spheres: ab and l2 are computed once per zone, AnalyticZone::prepare).
template <class S>
inline S point_segment_distance(const Vec3<S>& p, const Vec3<S>& a, const Vec3<S>& ab, S l2) {
  S t = l2 > S(0) ? (p - a).dot(ab) / l2 : S(0);
  t = t < S(0) ? S(0) : (t > S(1) ? S(1) : t);
  return (p - (a + t * ab)).norm();
}
// Distance from p to segment [a, b] (the same operations).
template <class S>
inline S point_segment_distance(const Vec3<S>& p, const Vec3<S>& a, const Vec3<S>& b) {
  const Vec3<S> ab = b - a;
  return point_segment_distance(p, a, ab, S(ab.squaredNorm()));
}

// Conservative "capsule [a,b] of radius rho may touch sphere (c, r)": rejects only when the
// distance exceeds the radii by a rounding slack (rounding can never hide a contact).
// broad_margin: the gap beyond the rounding slack, d - (rho + r + 64 eps scale); > 0 proves
// "no contact" (capsule_may_touch_sphere is !(margin > 0)); NaN/overflow -> -inf.
// capsule_margin_finite: one test of m stands for the tests of d, scale and m. A non-finite d
// (NaN or +inf: a norm is never -inf) or scale (NaN, or +-inf, which carries its sign into the
// slack through rho + r) makes m NaN or infinite, and with both finite m can only overflow to
// -inf: every case that answered -inf before answers -inf, and no other.
template <class S>
inline S capsule_sphere_margin(const Vec3<S>& a, const Vec3<S>& b, S rho,
                               const BoundingSphere<S>& s) {
  const S d = point_segment_distance(s.c, a, b);
  const S scale = S(1) + inf_norm(a) + inf_norm(b) + inf_norm(s.c) + rho + s.r;
  const S m = d - (rho + s.r + S(64) * eps<S>() * scale);
  return is_finite(m) ? m : -std::numeric_limits<S>::infinity();  // see capsule_margin_finite
}
// Same margin with the zone's part of the rounding scale precomputed,
// zone_scale = 1 + |a|_inf + |b|_inf + rho (the slack is then rounded differently, still 64 eps),
// the sphere's |c|_inf given (c_inf) and the segment prepared (a, ab = b - a, l2 = |ab|^2:
// point_segment_distance above).
template <class S>
inline S capsule_sphere_margin(const Vec3<S>& a, const Vec3<S>& ab, S l2, S rho, S zone_scale,
                               const BoundingSphere<S>& s, S c_inf) {
  const S d = point_segment_distance(s.c, a, ab, l2);
  const S scale = zone_scale + c_inf + s.r;
  const S m = d - (rho + s.r + S(64) * eps<S>() * scale);
  return is_finite(m) ? m : -std::numeric_limits<S>::infinity();  // see capsule_margin_finite
}
template <class S>
inline bool capsule_may_touch_sphere(const Vec3<S>& a, const Vec3<S>& b, S rho,
                                     const BoundingSphere<S>& s) {
  return !(capsule_sphere_margin(a, b, rho, s) > S(0));  // overflow / NaN -> may touch
}

// Lower bound of the distance between capsule [a,b] radius rho and sphere (c, r) (>= 0).
template <class S>
inline S capsule_sphere_gap(const Vec3<S>& a, const Vec3<S>& b, S rho, const BoundingSphere<S>& s) {
  const S g = point_segment_distance(s.c, a, b) - rho - s.r;
  return (g > S(0) && is_finite(g)) ? g : S(0);  // overflow -> 0 (never prunes)
}
// Same with the segment prepared (a, ab = b - a, l2 = |ab|^2).
template <class S>
inline S capsule_sphere_gap(const Vec3<S>& a, const Vec3<S>& ab, S l2, S rho,
                            const BoundingSphere<S>& s) {
  const S g = point_segment_distance(s.c, a, ab, l2) - rho - s.r;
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
// (counted as 2 support-call units so the WCET formula still bounds it), and for well-conditioned
// triangles (swept_triangle.hpp: three round cone - segment gaps and the face, counted as
// kTriangleClosedFormUnits = 4 x 2 <= G units), else GJK.
inline constexpr std::uint32_t kTriangleClosedFormUnits = 8;
template <class S>
inline bool is_swept(const ObstacleShape<S>& s) {
  return s.kind == ObstacleKind::Point || s.kind == ObstacleKind::Sphere ||
         s.kind == ObstacleKind::Capsule;
}
// warm (optional, in/out): GJK starting direction; replaced by the certifying axis when Separated.
// cert (optional, out): when free, cert->lb = a certified lower bound of the distance (>= 0);
// when colliding, cert->depth = a lower bound of the overlap of the balls (closed form only, else
// 0). Both refer to the zone and obstacle as computed (the caller adds its rounding slack).
template <class S>
struct PairCertificate {
  S lb{0};
  S depth{0};
};
// Closed form of a well-conditioned triangle (swept_triangle.hpp); false: not conditioned (GJK).
// Certificates as for the swept kinds: every candidate is the value at a feasible point.
template <class S>
bool triangle_closed_form_collides(const DangerZone<S>& z, const ObstacleShape<S>& s,
                                   std::uint32_t& calls, PairCertificate<S>* cert, bool& hit) {
  S gap = S(0), slack = S(0);
  if (!round_cone_triangle_closed_form(z, s.a, s.b, s.c, s.inflate, gap, slack)) return false;
  calls += kTriangleClosedFormUnits;
  hit = !(gap > slack);  // NaN -> collision
  if (cert != nullptr) {
    cert->lb = hit ? S(0) : gap - slack;
    cert->depth = (hit && gap + slack < S(0)) ? -(gap + slack) : S(0);
  }
  return true;
}
template <class S>
inline bool cone_collides(const DangerZone<S>& z, const ObstacleSet<S>& set, std::size_t j,
                          bool closed_form, std::uint32_t& calls, WarmEntry* warm = nullptr,
                          std::uint32_t stamp = 0, PairCertificate<S>* cert = nullptr) {
  const ObstacleShape<S>& s = set.shape(j);
  if (closed_form && is_swept(s)) {
    calls += 2;
    const S gap = round_cone_capsule_gap(z, s.a, s.b, s.radius);
    const S slack = round_cone_capsule_slack(z, s.a, s.b, s.radius);
    const bool hit = !(gap > slack);  // NaN -> collision
    if (cert != nullptr) {
      // Every candidate of the closed form is the value at a feasible point: the true gap is at
      // most gap + slack, so gap + slack < 0 proves an overlap of -(gap + slack).
      cert->lb = hit ? S(0) : gap - slack;
      cert->depth = (hit && gap + slack < S(0)) ? -(gap + slack) : S(0);
    }
    return hit;
  }
  if (closed_form && s.kind == ObstacleKind::Triangle) {  // well-conditioned: closed form
    bool hit = false;
    if (triangle_closed_form_collides(z, s, calls, cert, hit)) return hit;
  }
  GjkResult<S> g;
  if (warm == nullptr) {
    g = gjk_intersect<S>(z, ObstacleView<S>{&set, j});
  } else {
    const Vec3<S> guess = warm->axis_as<S>();
    g = gjk_intersect<S>(z, ObstacleView<S>{&set, j}, guess);
  }
  calls += g.support_calls;
  if (warm != nullptr && !gjk_collides(g)) {
    warm->set_axis(g.axis);
    warm->lb = lower_bound_to_float(gjk_separation(g));
    warm->stamp = stamp;
  }
  if (cert != nullptr) {
    cert->lb = gjk_separation(g);
    cert->depth = S(0);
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
  if (closed_form && s.kind == ObstacleKind::Triangle) {
    S gap = S(0), slack = S(0);
    if (round_cone_triangle_closed_form(z, s.a, s.b, s.c, s.inflate, gap, slack)) {
      calls += kTriangleClosedFormUnits;
      const S g = gap - slack;
      return g > S(0) ? g : S(0);
    }
  }
  const Vec3<S> guess = warm != nullptr ? warm->axis_as<S>() : Vec3<S>(Vec3<S>::Zero());
  const GjkResult<S> g = gjk_distance<S>(z, ObstacleView<S>{&set, j}, guess, stop_gap);
  calls += g.support_calls;
  return gjk_separation(g);
}

// Domain of a zone (docs/safety-domain.md): every support point within kMaxZoneExtent per
// component, i.e. |o_i| + R <= kMaxZoneExtent at both ends (pieces of ExactZone lie between).
// oa_inf, ob_inf: |o_a|_inf and |o_b|_inf (the caller computed them once).
template <class S>
inline bool zone_in_domain(const DangerZone<S>& z, S oa_inf, S ob_inf) {
  const S lim = S(kMaxZoneExtent);
  return oa_inf + z.R_a <= lim && ob_inf + z.R_b <= lim;  // NaN -> false
}

// Zone of one (sub-)link at scale k; NonFinite if it overflows, OutOfRange if k < 0 or it leaves
// the zone domain (callers treat every status but Ok as collision).
// Same with |v_a|, |v_b| given (the caller's cached norms: bit-identical zone).
template <class S>
inline Status scaled_zone(const LinkState<S>& l, S k, S va_norm, S vb_norm, DangerZone<S>& z,
                          S& oa_inf, S& ob_inf) {
  z.o_a = l.r_a + k * l.v_a;
  z.o_b = l.r_b + k * l.v_b;
  z.R_a = k * va_norm;
  z.R_b = k * vb_norm;
  oa_inf = z.o_a.template lpNorm<Eigen::Infinity>();
  ob_inf = z.o_b.template lpNorm<Eigen::Infinity>();
  const Status st = z.validate();
  if (st != Status::Ok) return st;
  return (k >= S(0) && zone_in_domain(z, oa_inf, ob_inf)) ? Status::Ok : Status::OutOfRange;
}
template <class S>
inline Status scaled_zone(const LinkState<S>& l, S k, S va_norm, S vb_norm, DangerZone<S>& z) {
  S oa_inf = S(0), ob_inf = S(0);
  return scaled_zone(l, k, va_norm, vb_norm, z, oa_inf, ob_inf);
}
template <class S>
inline Status scaled_zone(const LinkState<S>& l, S k, DangerZone<S>& z) {
  return scaled_zone(l, k, l.v_a.norm(), l.v_b.norm(), z);
}

// Growth of the round cone per unit zone scale k (conservative advancement, Mirtich 1996): the
// cone is U_t B(c(t), rr(t)) with c(t) = (1-t) o_a + t o_b, rr(t) = (1-t) R_a + t R_b, and
// d/dk c(t) = (1-t) v_a + t v_b, d/dk rr(t) = (1-t)|v_a| + t|v_b|, so every ball moves and grows
// by at most 2 max(|v_a|, |v_b|) per unit k: zone(k') is within 2 max|v| |k' - k| of zone(k)
// (Hausdorff), and the distance to any obstacle changes at most that fast. Rounded up.
template <class S>
inline S round_cone_growth(const LinkState<S>& l) {
  const S g = S(2) * max_num(l.v_a.norm(), l.v_b.norm());
  return g * (S(1) + S(16) * eps<S>());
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

  S broad_scale{1};  // 1 + |o_a|_inf + |o_b|_inf + rho (rounding scale of the broad test)
  // |v_a|, |v_b| of the last prepared link (the search prepares one link many times).
  const LinkState<S>* norms_of{nullptr};
  Vec3<S> v_ab_cached[2]{Vec3<S>::Zero(), Vec3<S>::Zero()};
  S v_norm[2]{S(0), S(0)};
  Status prepare(const LinkState<S>& l, S k) {
    if (norms_of != &l || !(v_ab_cached[0] == l.v_a) || !(v_ab_cached[1] == l.v_b)) {
      norms_of = &l;
      v_ab_cached[0] = l.v_a;
      v_ab_cached[1] = l.v_b;
      v_norm[0] = l.v_a.norm();
      v_norm[1] = l.v_b.norm();
    }
    S oa_inf = S(0), ob_inf = S(0);
    const Status st = search_detail::scaled_zone(l, k, v_norm[0], v_norm[1], z, oa_inf, ob_inf);
    rho = max_num(z.R_a, z.R_b);
    broad_scale = S(1) + oa_inf + ob_inf + rho;
    axis = z.o_b - z.o_a;
    axis_l2 = axis.squaredNorm();
    return st;
  }
  Vec3<S> axis{Vec3<S>::Zero()};  // o_b - o_a and its squared length (the broad tests' segment)
  S axis_l2{0};
  bool may_touch(const BoundingSphere<S>& b) const { return !(broad_margin(b) > S(0)); }
  S gap_lower_bound(const BoundingSphere<S>& b) const {
    return search_detail::capsule_sphere_gap(z.o_a, axis, axis_l2, rho, b);
  }
  bool collides(const ObstacleSet<S>& set, std::size_t j, std::uint32_t& calls) const {
    return search_detail::cone_collides(z, set, j, closed_form, calls,
                                        warm != nullptr ? warm + j : nullptr, stamp);
  }
  // Certified steps (delta_search.hpp, pair_bounds.hpp): the zone at k' contains no point
  // farther than growth(l) (k' - k) from the zone at k (and vice versa for k' < k).
  static constexpr bool kCertified = true;
  static S growth(const LinkState<S>& l) { return search_detail::round_cone_growth(l); }
  // Broad test with its certified margin (> 0: no contact, the distance exceeds it).
  S broad_margin(const BoundingSphere<S>& b) const {
    return search_detail::capsule_sphere_margin(z.o_a, axis, axis_l2, rho, broad_scale, b,
                                                inf_norm(b.c));
  }
  S broad_margin(const ObstacleShape<S>& s) const {
    return search_detail::capsule_sphere_margin(z.o_a, axis, axis_l2, rho, broad_scale, s.bound,
                                                s.bound_scale);
  }
  bool collides(const ObstacleSet<S>& set, std::size_t j, std::uint32_t& calls,
                search_detail::PairCertificate<S>& cert) const {
    return search_detail::cone_collides(z, set, j, closed_form, calls,
                                        warm != nullptr ? warm + j : nullptr, stamp, &cert);
  }
  // Rounding of the computed zone (and of a later one at another scale): the certified margins
  // are reduced by this before they are extrapolated in k.
  S rounding_slack() const { return S(64) * eps<S>() * (broad_scale + z.R_a + z.R_b); }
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
  static constexpr bool kCertified = false;  // no certified steps (plain bisection)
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
    rho = max_num(z.R_a, z.R_b) + hull.outward_bound();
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
  static constexpr bool kCertified = false;  // no certified steps (plain bisection)
  void set_warm(WarmEntry*) {}
  void set_stamp(std::uint32_t) {}
  void set_stop_gap(S g) { stop_gap = g; }

  Status prepare(const LinkState<S>& l, S k) {
    Status st = search_detail::scaled_zone(l, k, whole);
    rho = max_num(whole.R_a, whole.R_b);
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
      piece_rho[i] = max_num(R_prev, R1);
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
      best = min_num(best, search_detail::cone_distance(piece[i], set, j, closed_form, calls,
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
  static constexpr bool kCertified = false;  // no certified steps (plain bisection)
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
