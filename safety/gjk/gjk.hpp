// Gilbert-Johnson-Keerthi distance / intersection between two convex sets A and B [47],
// with the signed-volume sub-algorithm (simplex.hpp). Allocation-free, bounded by the
// compile-time iteration cap, fail-safe: every outcome other than a certified separation
// (CapReached, Degenerate, NaN/Inf anywhere) answers "collision". See docs/gjk.md.
//
// A and B are any types with  Vec3<S> support(const Vec3<S>& d) const  (d need not be unit)
// and  Vec3<S> center() const  (an interior point).
//
// Tolerance contract (T = gjk_touch_tolerance<S>(), metres, coordinates within 10 m per component):
//  * Separated  =>  signed distance(A, B) >= -T  (the shapes overlap by at most T);
//                   true distance d* in [lower_bound, distance] (gjk_distance: distance is
//                   the witness length; distance - lower_bound <= T/2 + rel * distance, with
//                   rel = gjk_rel_tolerance<S>(), unless a rounding stall ended the iteration;
//                   with a stop_gap > T/2: <= stop_gap + rel * distance, and lower_bound > 0).
//  Warm start (overloads taking a guess): same contract, the guess only changes the start. Not
//    always the same answer: inside float's liveness band (below) one start may certify
//    Separated where the other reads Degenerate; both answers obey the contract.
//  * overlap > T  =>  collides().
//  * distance > T  =>  Separated in double; in float only beyond ~sqrt(eps) x feature length
//    (~1e-3 m for 1 m features), nearer pairs may read Degenerate (measured, docs/gjk.md).
//  Callers inflate obstacles by T so that Separated implies "not penetrating".
#pragma once
#include <cstdint>
#include <limits>

#include "safety/core/capacities.hpp"
#include "safety/core/vec.hpp"
#include "safety/gjk/simplex.hpp"
#include "safety/gjk/support.hpp"

namespace dz {

enum class GjkStatus : std::uint8_t { Separated, Intersecting, CapReached, Degenerate };

template <class S>
struct GjkResult {
  GjkStatus status{GjkStatus::Degenerate};
  S distance{0};     // valid when Separated (>= 0), else 0: |witness_a - witness_b| (an upper
                     // bound of the true distance); gjk_intersect: equals lower_bound
  S lower_bound{0};  // certified lower bound of the true distance (>= 0) when Separated
  Vec3<S> witness_a{Vec3<S>::Zero()};  // closest points when Separated (gjk_distance only;
                                       // gjk_intersect leaves them zero)
  Vec3<S> witness_b{Vec3<S>::Zero()};
  // When Separated: the certifying axis n (unnormalised, from A towards B):
  // -h_A(n/|n|) - h_B(-n/|n|) >= lower_bound, i.e. a separating plane (up to rounding when
  // lower_bound > 0; when lower_bound was clamped to 0, up to T/2: tests/gjk/test_gjk_warm.cpp).
  Vec3<S> axis{Vec3<S>::Zero()};
  std::uint32_t iterations{0};
  std::uint32_t support_calls{0};  // calls of A.support plus calls of B.support (work counter)
  bool collides() const { return status != GjkStatus::Separated; }  // CapReached/Degenerate too
};

// Absolute touch tolerance in metres. It must exceed the rounding error of the separation
// certificate for operands inside the input domain: every coordinate <= 10 m, so Minkowski points
// w <= 20 m per component, |w| <= 34.6 m. Per unit |v|, with unit roundoff u: the dot product v.w
// errs by <= gamma_3 |w| = 104u m, each of the two support points by <= sqrt(3) 16u m, the
// difference w by <= sqrt(3) 20u m: 194u m in all (docs/gjk.md, "Why these values").
// Float (u = 6.0e-8): 1.16e-5 m, so T = 3e-5 m (2.6x; measured worst overlap behind a Separated
// answer at the domain corners 3.7e-7 m, tests/gjk/test_gjk_domain_corners.cpp).
// Double (u = 1.1e-16): 2.2e-14 m, T = 1e-9 m (1 nm). Both are far below any physical margin.
template <class S>
constexpr S gjk_touch_tolerance();
template <>
constexpr float gjk_touch_tolerance<float>() {
  return 3e-5f;
}
template <>
constexpr double gjk_touch_tolerance<double>() {
  return 1e-9;
}

// Relative part of the convergence test: the gap |v| - v.w/|v| may also be rel |v|.
// GJK converges only linearly on curved contacts (round cone vs capsule): a purely absolute
// test would reach the cap there. 1e-7 (double) / 1e-5 (float, ~84 eps) relative error of a
// distance is far below any margin; lower_bound stays certified regardless.
template <class S>
constexpr S gjk_rel_tolerance();
template <>
constexpr float gjk_rel_tolerance<float>() {
  return 1e-5f;
}
template <>
constexpr double gjk_rel_tolerance<double>() {
  return 1e-7;
}

namespace gjk_detail {

// Alias kept for existing callers; use gjk_rel_tolerance<S>().
template <class S>
constexpr S rel_gap() {
  return gjk_rel_tolerance<S>();
}

template <class S>
struct SimplexStore {
  Vec3<S> w[4], a[4], b[4];  // Minkowski points w = a - b and their support points
  S lambda[4]{S(0), S(0), S(0), S(0)};
  std::uint32_t n{0};
};

template <class S>
inline void witnesses(const SimplexStore<S>& s, GjkResult<S>& r) {
  Vec3<S> wa = Vec3<S>::Zero(), wb = Vec3<S>::Zero();
  for (std::uint32_t i = 0; i < s.n && i < 4; ++i) {  // bound: 4 simplex vertices
    wa += s.lambda[i] * s.a[i];
    wb += s.lambda[i] * s.b[i];
  }
  r.witness_a = wa;
  r.witness_b = wb;
}

// Keep only the vertices the sub-algorithm used, compacting in place (sub.idx is increasing,
// so idx[m] >= m). Intersect mode does not track the support points of A and B.
template <bool Track, class S>
inline void reduce(const SubResult<S>& sub, SimplexStore<S>& s) {
  for (std::uint32_t m = 0; m < sub.n && m < 4; ++m) {  // bound: 4 simplex vertices
    const std::uint8_t k = sub.idx[m];
    if (k != m) {
      s.w[m] = s.w[k];
      if (Track) {
        s.a[m] = s.a[k];
        s.b[m] = s.b[k];
      }
    }
    s.lambda[m] = sub.lambda[m];
  }
  s.n = sub.n;
}

// A guess is usable when finite and not (almost) zero; otherwise the cold start is used.
template <class S>
inline bool usable_guess(const Vec3<S>* g) {
  if (g == nullptr) return false;
  const S nn = g->squaredNorm();  // NaN / overflow / underflow -> cold start
  return std::isfinite(nn) && nn >= std::numeric_limits<S>::min();
}

// The GJK loop. Intersect = true exits as soon as a separating axis is found.
// Warm start (guess != nullptr, usable): the first iteration evaluates the support of A - B in
// direction guess (a previous certifying axis n, from A towards B): if it separates, that alone
// certifies the answer (lower bound from the actual support points); otherwise the support
// point w (a point of A - B) is the starting simplex {w}, v = w, exactly as GJK from any start.
// The probe counts as iteration 1 (2 support calls), so the cap and the work bound are unchanged.
// stop_gap (distance mode): the loop may also stop once |v| - v.w/|v| <= stop_gap (coarser
// than the default), i.e. lower_bound within stop_gap of the upper bound |v| >= d*.
template <class S, std::uint32_t Cap, bool Intersect, class A, class B>
GjkResult<S> run(const A& a, const B& b, const Vec3<S>* guess = nullptr, S stop_gap = S(0)) {
  const Prepared<S, A> shape_a(a);  // support.hpp: forwarding, or a packed polytope copy
  const Prepared<S, B> shape_b(b);
  GjkResult<S> res;  // status Degenerate until proven otherwise
  const S tol = gjk_touch_tolerance<S>();
  const S zero_tol = S(0.5) * tol;
  const S abs_gap = stop_gap > S(0.5) * tol ? stop_gap : S(0.5) * tol;  // NaN -> T/2
  SimplexStore<S> s;
  Vec3<S> v;
  std::uint32_t it0 = 0;
  if (Cap > 0 && usable_guess(guess)) {
    const Vec3<S> n = *guess;
    const Vec3<S> pa = shape_a.support(n);
    const Vec3<S> pb = shape_b.support(Vec3<S>(-n));
    res.iterations = 1;
    res.support_calls = 2;
    const Vec3<S> w = pa - pb;  // support of A - B in direction n = -v
    if (!is_finite(w)) return res;  // Degenerate (collision)
    const S vw = -n.dot(w);
    if (Intersect && vw > S(0)) {  // n separates: h_{A-B}(n) < 0; lower bound vw/|n|
      res.status = GjkStatus::Separated;
      res.distance = vw / n.norm();
      res.lower_bound = res.distance;
      res.axis = n;
      return res;
    }
    s.w[0] = w;
    s.a[0] = pa;
    s.b[0] = pb;
    s.lambda[0] = S(1);
    s.n = 1;
    v = w;
    it0 = 1;
  } else {
    v = shape_a.center() - shape_b.center();  // a point of A - B
    if (!is_finite(v)) return res;                // NaN/Inf input: Degenerate (collision)
  }
  S vv = v.squaredNorm();
  if (!(vv > zero_tol * zero_tol)) {  // interior points (almost) coincide / w near the origin
    res.status = GjkStatus::Intersecting;
    return res;
  }
  for (std::uint32_t it = it0; it < Cap; ++it) {  // bound: Cap (= kGjkMaxIterations)
    res.iterations = it + 1;
    const Vec3<S> d = -v;
    const Vec3<S> pa = shape_a.support(d);
    const Vec3<S> pb = shape_b.support(v);
    res.support_calls += 2;
    const Vec3<S> w = pa - pb;  // support of A - B in direction -v
    if (!is_finite(w)) {
      res.status = GjkStatus::Degenerate;
      return res;
    }
    const S vw = v.dot(w);
    if (Intersect && vw > S(0)) {  // -v separates: h_{A-B}(-v) < 0; lower bound vw/|v|
      res.status = GjkStatus::Separated;
      res.distance = vw / std::sqrt(vv);
      res.lower_bound = res.distance;
      res.axis = -v;
      return res;
    }
    const S vn = std::sqrt(vv);
    // Convergence: |v| - vw/|v| <= T/2 + rel |v|; then d* in [vw/|v|, |v|] (v in conv(W)).
    // Coarse stop (stop_gap > T/2) only with a certified positive lower bound (vw > 0).
    const S rel = gjk_rel_tolerance<S>() * vn;
    if (s.n > 0 && ((vv - vw) <= (S(0.5) * tol + rel) * vn ||
                    (vw > S(0) && (vv - vw) <= (abs_gap + rel) * vn))) {
      res.status = GjkStatus::Separated;
      res.lower_bound = vw > S(0) ? vw / vn : S(0);
      res.distance = Intersect ? res.lower_bound : vn;
      res.axis = -v;
      if (!Intersect) witnesses(s, res);
      return res;
    }
    if (s.n >= 4) return res;  // cannot happen (4 vertices means v = 0); Degenerate
    s.w[s.n] = w;
    if (!Intersect) {
      s.a[s.n] = pa;
      s.b[s.n] = pb;
    }
    s.n += 1;
    const SubResult<S> sub = signed_volumes(s.w, s.n);
    if (sub.n == 0 || !is_finite(sub.v) || !std::isfinite(sub.vv)) {
      res.status = GjkStatus::Degenerate;
      return res;
    }
    reduce<!Intersect>(sub, s);
    if (sub.n == 4 || !(sub.vv > zero_tol * zero_tol)) {  // origin in (or at) the simplex
      res.status = GjkStatus::Intersecting;
      return res;
    }
    // No progress (rounding stall, typical of curved contacts near touching): the plane of
    // the last support certifies d* >= vw/|v|. Overlap of at most T/2 reads Separated.
    if (it > 0 && !(sub.vv < vv)) {  // (warm start: v = w is in the simplex at it = 1)
      const S lb = vw / vn;
      if (lb > -S(0.5) * tol) {
        res.status = GjkStatus::Separated;
        res.lower_bound = lb > S(0) ? lb : S(0);
        res.distance = Intersect ? res.lower_bound : std::sqrt(sub.vv);
        res.axis = -v;
        if (!Intersect) witnesses(s, res);
        return res;
      }
      res.status = GjkStatus::Degenerate;
      return res;
    }
    v = sub.v;
    vv = sub.vv;
  }
  res.status = GjkStatus::CapReached;
  return res;
}

}  // namespace gjk_detail

// Distance with witness points. Cap is the iteration cap (tests instantiate a tiny one).
template <class S, std::uint32_t Cap, class A, class B>
GjkResult<S> gjk_distance_capped(const A& a, const B& b) {
  return gjk_detail::run<S, Cap, false>(a, b);
}

// Boolean intersection: exits at the first separating axis (distance = its lower bound).
template <class S, std::uint32_t Cap, class A, class B>
GjkResult<S> gjk_intersect_capped(const A& a, const B& b) {
  return gjk_detail::run<S, Cap, true>(a, b);
}

template <class S, class A, class B>
GjkResult<S> gjk_distance(const A& a, const B& b) {
  return gjk_distance_capped<S, kGjkMaxIterations>(a, b);
}

template <class S, class A, class B>
GjkResult<S> gjk_intersect(const A& a, const B& b) {
  return gjk_intersect_capped<S, kGjkMaxIterations>(a, b);
}

// Warm-started variants: guess = a previous certifying axis (GjkResult::axis, from A towards B)
// or any direction; zero / NaN / Inf guesses fall back to the cold start. The answer never
// depends on the guess for correctness (only the starting simplex changes).
template <class S, std::uint32_t Cap, class A, class B>
GjkResult<S> gjk_intersect_capped(const A& a, const B& b, const Vec3<S>& guess) {
  return gjk_detail::run<S, Cap, true>(a, b, &guess);
}
template <class S, std::uint32_t Cap, class A, class B>
GjkResult<S> gjk_distance_capped(const A& a, const B& b, const Vec3<S>& guess, S stop_gap) {
  return gjk_detail::run<S, Cap, false>(a, b, &guess, stop_gap);
}
template <class S, class A, class B>
GjkResult<S> gjk_intersect(const A& a, const B& b, const Vec3<S>& guess) {
  return gjk_intersect_capped<S, kGjkMaxIterations>(a, b, guess);
}
// stop_gap >= 0 (metres): also stop once distance - lower_bound <= stop_gap (0: default test).
template <class S, class A, class B>
GjkResult<S> gjk_distance(const A& a, const B& b, const Vec3<S>& guess, S stop_gap = S(0)) {
  return gjk_distance_capped<S, kGjkMaxIterations>(a, b, guess, stop_gap);
}

}  // namespace dz
