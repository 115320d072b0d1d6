// Product bounds K of the closed-form delta (see closed_form.hpp for the method): exact for a
// point obstacle, a conservative bracket [K_lo, K_hi] for a sphere (chord bound of |v_s|).
// Derivation in docs/closed-form.md.
#pragma once
#include <cmath>
#include <cstddef>
#include <limits>

#include "safety/core/capacities.hpp"
#include "safety/core/status.hpp"
#include "safety/danger_zone/link_state.hpp"
#include "safety/geometry/shapes.hpp"

namespace dz {

// Sub-intervals of the chord bound of |v_s| for sphere obstacles, then at most kSphereRefineSteps
// bisections of the minimising piece. WCET: one sphere costs kSpherePieces + 2 kSphereRefineSteps
// piece solves (each ~5 ratio evaluations). Gap: see docs/closed-form.md.
inline constexpr std::size_t kSpherePieces = 16;
inline constexpr std::size_t kSphereRefineSteps = 48;
inline constexpr std::size_t kMaxSpherePieces = kSpherePieces + kSphereRefineSteps;
// Refinement stops when (K_hi - K_lo) <= this * K_hi.
template <class S>
constexpr S kSphereRelGap() { return S(1e-7) > S(64) * eps<S>() ? S(1e-7) : S(64) * eps<S>(); }
// Candidates per interval: 2 endpoints + 2 roots + 1 vertex of the quadratic.
inline constexpr std::size_t kMaxCandidates = 5;

// a0 + a1 s + a2 s^2
template <class S>
struct Quadratic {
  S a0{0}, a1{0}, a2{0};
  S operator()(S s) const { return a0 + s * (a1 + s * a2); }
};

// Contact tolerance (m): an obstacle within this distance of the link segment is in contact
// (delta = 0 for a moving link). Equal to the GJK touch tolerance the search inflates by, so the
// two implementations classify near-contact alike; rounding can otherwise place a point lying on
// the link at 1e-17 m and, for a link moving perpendicular to itself, eq. (3) would hold there.
template <class S>
constexpr S contact_tolerance() { return sizeof(S) >= sizeof(double) ? S(1e-9) : S(3e-5); }

namespace cf_detail {

template <class S>
inline S inf() { return std::numeric_limits<S>::infinity(); }

// Candidate points of a s^2 + b s + c = 0 (cancellation-free roots) plus its vertex, inside [lo, hi].
template <class S>
inline std::size_t quadratic_candidates(S a, S b, S c, S lo, S hi, S (&out)[kMaxCandidates]) {
  std::size_t n = 0;
  S r[3];
  std::size_t nr = 0;
  if (a == S(0)) {
    if (b != S(0)) r[nr++] = -c / b;
  } else {
    r[nr++] = -b / (S(2) * a);  // vertex: harmless extra candidate, catches double roots
    const S disc = b * b - S(4) * a * c;
    if (disc >= S(0)) {
      const S sq = std::sqrt(disc);
      const S q = S(-0.5) * (b + std::copysign(sq, b));
      r[nr++] = q / a;
      if (q != S(0)) r[nr++] = c / q;
    }
  }
  for (std::size_t i = 0; i < nr; ++i) {  // bound: 3
    if (is_finite(r[i]) && r[i] > lo && r[i] < hi && n < kMaxCandidates) out[n++] = r[i];
  }
  return n;
}

// Numerator N = P'Q - PQ' of (P/Q)': degree 2 because the s^3 terms cancel (docs/closed-form.md).
template <class S>
inline Quadratic<S> ratio_critical(const Quadratic<S>& P, const Quadratic<S>& Q) {
  Quadratic<S> N;
  N.a2 = P.a2 * Q.a1 - P.a1 * Q.a2;
  N.a1 = S(2) * (P.a2 * Q.a0 - P.a0 * Q.a2);
  N.a0 = P.a1 * Q.a0 - P.a0 * Q.a1;
  return N;
}

// min over candidate s in [lo, hi] of num(s)/den(s) where den(s) > 0 (+inf if none). num and den
// are functors; the candidates are lo, hi and the roots of Ncrit. Exact when num, den are the
// quadratics whose critical numerator is Ncrit and num > 0 on [lo, hi].
template <class S, class Num, class Den>
inline S ratio_min(const Num& num, const Den& den, const Quadratic<S>& Ncrit, S lo, S hi, S& s_arg) {
  S cand[kMaxCandidates];
  std::size_t n = quadratic_candidates(Ncrit.a2, Ncrit.a1, Ncrit.a0, lo, hi, cand);
  S best = inf<S>();
  const S ends[2] = {lo, hi};
  for (std::size_t i = 0; i < n + 2; ++i) {  // bound: kMaxCandidates + 2
    const S s = i < 2 ? ends[i] : cand[i - 2];
    const S d = den(s);
    const S p = num(s);
    // Overflow / NaN in an evaluation is never "unconstrained": report NaN (caller -> NonFinite).
    // (p / d may still round to +inf for a finite p and a denormal d > 0: a true ratio that large
    // does not constrain any admissible T_b.)
    if (!is_finite(d) || !is_finite(p)) return std::numeric_limits<S>::quiet_NaN();
    if (d > S(0)) {
      const S f = p / d;
      if (f < best) { best = f; s_arg = s; }
    }
  }
  return best;
}

// Parameter of the point of segment [a, b] closest to p, and its squared distance.
template <class S>
inline S segment_closest(const Vec3<S>& a, const Vec3<S>& b, const Vec3<S>& p, S& dist2) {
  const Vec3<S> ab = b - a;
  const S L2 = ab.squaredNorm();
  S t = S(0);
  if (L2 > S(0)) {
    t = (p - a).dot(ab) / L2;
    t = t < S(0) ? S(0) : (t > S(1) ? S(1) : t);
  }
  dist2 = (p - (a + t * ab)).squaredNorm();
  return t;
}

}  // namespace cf_detail

// Product bound of one point obstacle against one thin link (exact, eq. 3).
// K = 0 if r_o lies on the link segment (contact is never safe, whatever the velocity).
template <class S>
inline Status point_product_bound(const LinkState<S>& link, const Vec3<S>& r_o, S& K_out) {
  const Status ls = link.validate();
  if (ls != Status::Ok) return ls;
  if (!is_finite(r_o)) return Status::NonFinite;
  S d2 = S(0);
  (void)cf_detail::segment_closest(link.r_a, link.r_b, r_o, d2);
  if (!(std::sqrt(d2) > contact_tolerance<S>())) { K_out = S(0); return Status::Ok; }
  const Vec3<S> r_oa = r_o - link.r_a, r_ba = link.r_b - link.r_a, v_ba = link.v_b - link.v_a;
  Quadratic<S> P, Q;
  P.a0 = r_oa.squaredNorm(); P.a1 = S(-2) * r_oa.dot(r_ba); P.a2 = r_ba.squaredNorm();
  Q.a0 = r_oa.dot(link.v_a); Q.a1 = r_oa.dot(v_ba) - r_ba.dot(link.v_a); Q.a2 = -r_ba.dot(v_ba);
  // Evaluate P, Q from the vectors (no cancellation in the coefficients).
  auto num = [&](S s) { return (r_oa - s * r_ba).squaredNorm(); };
  auto den = [&](S s) { return (r_oa - s * r_ba).dot(link.v_a + s * v_ba); };
  S s_arg = S(0);
  const S K = cf_detail::ratio_min(num, den, cf_detail::ratio_critical(P, Q), S(0), S(1), s_arg);
  if (std::isnan(K)) return Status::NonFinite;
  K_out = K;
  return Status::Ok;
}

// Bracket [K_lo, K_hi] of the product bound of one sphere obstacle (centre c, radius rho >= 0)
// against one thin link: K_lo <= K <= K_hi (K_lo is the conservative answer). K = 0 on contact
// (the segment meets the closed ball).
// K_stop: the caller only needs to know whether K is at least K_stop (closed_form_link_delta
// passes the bound above which delta saturates or stops mattering). The refinement then stops
// once K_lo >= K_stop, and a sphere whose gap g to the segment exceeds K_stop max(|v_a|, |v_b|)
// (with a relative slack of 1e-3 and 0.1 mm) is answered without any piece: K >= g / max|v_s|
// > K_stop (A = (|w|-rho)(|w|+rho), B <= (|w|+rho)|v_s|, |v_s| convex in s), reported as
// [K_lo, K_hi] = [K_stop, +inf]. The bracket stays valid either way; +inf (the default) refines
// to the gap kSphereRelGap or the step bound.
template <class S>
inline Status sphere_product_bound(const LinkState<S>& link, const Sphere<S>& sph, S& K_lo, S& K_hi,
                                   S K_stop = std::numeric_limits<S>::infinity()) {
  const Status ls = link.validate();
  if (ls != Status::Ok) return ls;
  const Status ss = sph.validate();
  if (ss != Status::Ok) return ss;
  S d2 = S(0);
  (void)cf_detail::segment_closest(link.r_a, link.r_b, sph.c, d2);
  if (!(std::sqrt(d2) > sph.r + contact_tolerance<S>())) { K_lo = S(0); K_hi = S(0); return Status::Ok; }
  if (K_stop >= S(0) && is_finite(K_stop)) {  // far sphere: K > K_stop without the pieces
    const S gap = std::sqrt(d2) - sph.r;
    const S vmax = max_num(link.v_a.norm(), link.v_b.norm());
    if (gap > K_stop * vmax * S(1.001) + S(1e-4)) {
      K_lo = K_stop;
      K_hi = cf_detail::inf<S>();
      return Status::Ok;
    }
  }
  const Vec3<S> w_a = sph.c - link.r_a, r_ba = link.r_b - link.r_a, v_ba = link.v_b - link.v_a;
  const S rho = sph.r;
  Quadratic<S> A, Q;
  A.a0 = w_a.squaredNorm() - rho * rho; A.a1 = S(-2) * w_a.dot(r_ba); A.a2 = r_ba.squaredNorm();
  Q.a0 = w_a.dot(link.v_a); Q.a1 = w_a.dot(v_ba) - r_ba.dot(link.v_a); Q.a2 = -r_ba.dot(v_ba);
  auto num = [&](S s) { return (w_a - s * r_ba).squaredNorm() - rho * rho; };
  auto q_of = [&](S s) { return (w_a - s * r_ba).dot(link.v_a + s * v_ba); };
  auto vnorm = [&](S s) { return (link.v_a + s * v_ba).norm(); };
  // Conservative minimum of A / Bbar on [s0, s1], Bbar = Q + rho * chord(|v_s|) >= B (convexity).
  auto piece = [&](S s0, S s1, S& s_arg) {
    const S n0 = vnorm(s0), n1 = vnorm(s1);
    const S pad = S(8) * eps<S>() * max_num(n0, n1);  // absorbs rounding of the chord ends
    const S m0 = n0 + pad;
    const S l1 = (n1 + pad - m0) / (s1 - s0);
    Quadratic<S> Bbar = Q;
    Bbar.a0 += rho * (m0 - l1 * s0);
    Bbar.a1 += rho * l1;
    auto den = [&](S s) { return q_of(s) + rho * (m0 + l1 * (s - s0)); };
    s_arg = s0;
    return cf_detail::ratio_min(num, den, cf_detail::ratio_critical(A, Bbar), s0, s1, s_arg);
  };
  S p_lo[kMaxSpherePieces], p_hi[kMaxSpherePieces], p_val[kMaxSpherePieces];
  S hi_best = cf_detail::inf<S>();
  auto true_ratio = [&](S s) {  // any s gives an upper bound of K; NaN on overflow
    const S b = q_of(s) + rho * vnorm(s);
    const S a = num(s);
    if (!is_finite(b) || !is_finite(a)) return std::numeric_limits<S>::quiet_NaN();
    return b > S(0) ? a / b : cf_detail::inf<S>();
  };
  const S h = S(1) / S(kSpherePieces);
  std::size_t n = 0;
  for (std::size_t j = 0; j < kSpherePieces; ++j) {  // bound: kSpherePieces
    p_lo[n] = S(j) * h;
    p_hi[n] = (j + 1 == kSpherePieces) ? S(1) : S(j + 1) * h;
    S s_arg = p_lo[n];
    p_val[n] = piece(p_lo[n], p_hi[n], s_arg);
    if (std::isnan(p_val[n])) return Status::NonFinite;  // fmin below would drop a NaN
    if (is_finite(p_val[n])) {
      const S t = true_ratio(s_arg);
      if (std::isnan(t)) return Status::NonFinite;
      hi_best = min_num(hi_best, t);
    }
    ++n;
  }
  // Refinement: split the piece holding the minimum (its chord bound is the loosest that
  // matters). Splitting never lowers a piece's bound (sub-chords lie below the chord).
  for (std::size_t step = 0; step < kSphereRefineSteps; ++step) {  // bound: kSphereRefineSteps
    std::size_t w = 0;
    for (std::size_t j = 1; j < n; ++j) {  // bound: kMaxSpherePieces
      if (p_val[j] < p_val[w]) w = j;
    }
    if (!is_finite(p_val[w])) break;                                  // unconstrained
    if (p_val[w] >= K_stop) break;                                    // K >= K_stop: enough
    if (hi_best - p_val[w] <= kSphereRelGap<S>() * hi_best) break;     // gap small enough
    const S mid = S(0.5) * (p_lo[w] + p_hi[w]);
    if (!(mid > p_lo[w] && mid < p_hi[w])) break;                      // cannot split further
    S sa = mid, sb = mid;
    const S va = piece(p_lo[w], mid, sa);
    const S vb = piece(mid, p_hi[w], sb);
    if (std::isnan(va) || std::isnan(vb)) return Status::NonFinite;
    p_lo[n] = mid; p_hi[n] = p_hi[w]; p_val[n] = max_num(vb, p_val[w]);
    p_hi[w] = mid; p_val[w] = max_num(va, p_val[w]);
    ++n;
    const S ta = is_finite(va) ? true_ratio(sa) : cf_detail::inf<S>();
    const S tb = is_finite(vb) ? true_ratio(sb) : cf_detail::inf<S>();
    if (std::isnan(ta) || std::isnan(tb)) return Status::NonFinite;
    hi_best = min_num(hi_best, min_num(ta, tb));
  }
  S lo_best = cf_detail::inf<S>();
  for (std::size_t j = 0; j < n; ++j) lo_best = min_num(lo_best, p_val[j]);  // bound: kMaxSpherePieces
  if (std::isnan(lo_best) || std::isnan(hi_best)) return Status::NonFinite;
  K_lo = lo_best;
  K_hi = max_num(hi_best, lo_best);
  return Status::Ok;
}

}  // namespace dz
