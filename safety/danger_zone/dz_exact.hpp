// The exact danger zone of one link, DZ = U_{s in [0,1]} B(o_s, R_s) (eq. 11), with
// o_s = r_s + k v_s, R_s = k |v_s|, k = delta Tb / 2 (eqs. 10, 12). Because o_s is affine in s
// and R_s^2 = A + 2 B s + C s^2 is quadratic, membership of a point and the squared radius of
// the zone's cross-section are maxima of a quadratic in s over [0, 1]: closed form, O(1).
// The envelope of eq. (13) is exposed for the exact mesh (c). docs/geometry.md has the proofs.
#pragma once
#include <cmath>

#include "safety/danger_zone/dz_limits.hpp"
#include "safety/danger_zone/link_state.hpp"

namespace dz {

// max over s in [0, 1] of q(s) = a s^2 + 2 b s + c; s_star receives the maximiser.
template <class S>
inline S max_quadratic_01(S a, S b, S c, S& s_star) {
  const S q0 = c, q1 = a + S(2) * b + c;
  S best = q0;
  s_star = S(0);
  if (q1 > best) { best = q1; s_star = S(1); }
  if (a < S(0)) {  // concave: interior stationary point -b/a
    const S s = -b / a;
    if (s > S(0) && s < S(1)) {
      const S qs = (a * s + S(2) * b) * s + c;
      if (qs > best) { best = qs; s_star = s; }
    }
  }
  return best;
}

template <class S>
struct ExactDz {
  Vec3<S> o_a{Vec3<S>::Zero()};  // o_0
  Vec3<S> o_b{Vec3<S>::Zero()};  // o_1
  S A{0}, B{0}, C{0};            // R_s^2 = A + 2 B s + C s^2: A = k^2|v_a|^2, B = k^2 v_a.v_ba, C = k^2|v_ba|^2
  S L{0};                        // |o_b - o_a|

  Vec3<S> o(S s) const { return o_a + s * (o_b - o_a); }                        // eq. 11
  S R(S s) const { return std::sqrt(max_num(S(0), A + (S(2) * B + C * s) * s)); }  // eq. 12
  S R_a() const { return std::sqrt(max_num(S(0), A)); }
  S R_b() const { return std::sqrt(max_num(S(0), A + S(2) * B + C)); }
  // Lipschitz constant of s -> |x - o_s| - R_s (|d/ds|x - o_s|| <= L, |dR/ds| <= sqrt(C)).
  S lipschitz() const { return L + std::sqrt(max_num(S(0), C)); }

  // Eq. (13) is valid for all s iff max |dR/ds| = sqrt(C) < L; otherwise f below is convex in s
  // and DZ = B(o_a,R_a) U B(o_b,R_b).
  bool envelope_valid() const { return C < L * L; }
  // Eq. (13) in the local frame (x along n from o_a, y radial), using R R' = B + C s.
  void envelope(S s, S& x, S& y) const {
    const S rr = B + C * s;  // R_s dR_s/ds
    x = s * L - rr / L;
    y = std::sqrt(max_num(S(0), A + (S(2) * B + C * s) * s - rr * rr / (L * L)));
  }
  // F(x) = max_s R_s^2 - (x - sL)^2: squared radius of the cross-section at axial x (< 0: empty).
  // For every fixed s the term is -x^2 + affine(x), so F(x) + x^2 is convex (docs, section c).
  S profile_sq(S x, S& s_star) const {
    return max_quadratic_01(C - L * L, B + x * L, A - x * x, s_star);
  }
  // max_s R_s^2 - |p - o_s|^2: >= 0 iff p is in DZ (exact up to rounding).
  S membership(const Vec3<S>& p) const {
    const Vec3<S> w = p - o_a, d = o_b - o_a;
    S s_star;
    return max_quadratic_01(C - d.squaredNorm(), B + w.dot(d), A - w.squaredNorm(), s_star);
  }
  Status validate() const {
    if (!is_finite(o_a) || !is_finite(o_b) || !is_finite(A) || !is_finite(B) || !is_finite(C) ||
        !is_finite(L))
      return Status::NonFinite;
    return (A >= S(0) && C >= S(0)) ? Status::Ok : Status::OutOfRange;
  }
};

template <class S>
inline Status make_exact_dz(const LinkState<S>& link, S Tb, S delta, ExactDz<S>& out) {
  const Status st = link.validate();
  if (st != Status::Ok) return st;
  if (!is_finite(Tb) || !is_finite(delta)) return Status::NonFinite;
  if (Tb < S(0) || delta < S(0) || delta > S(1)) return Status::OutOfRange;
  const S k = S(0.5) * Tb * delta;
  const Vec3<S> ka = k * link.v_a, kba = k * (link.v_b - link.v_a);
  ExactDz<S> e;
  e.o_a = link.r_a + ka;  // eq. 10
  e.o_b = link.r_b + k * link.v_b;
  e.A = ka.squaredNorm();
  e.B = ka.dot(kba);
  e.C = kba.squaredNorm();
  e.L = (e.o_b - e.o_a).norm();
  const Status es = e.validate();  // overflow of huge inputs lands here
  if (es != Status::Ok) return es;
  out = e;
  return Status::Ok;
}

// Bracket [lower, upper] of min_s (|x - o_s| - R_s): the distance from x to DZ when positive,
// minus the depth inside the deepest ball when negative. lower is the conservative value for
// safety use (never above the truth); upper is attained at some s (never below the truth).
template <class S>
struct DzDistance {
  S lower{0};
  S upper{0};
};

template <class S>
inline Status exact_dz_distance(const ExactDz<S>& z, const Vec3<S>& x, DzDistance<S>& out) {
  if (!is_finite(x)) return Status::NonFinite;
  const Status zs = z.validate();
  if (zs != Status::Ok) return zs;
  auto g = [&](S s) { return (x - z.o(s)).norm() - z.R(s); };
  const S lip = z.lipschitz();
  const S h = S(1) / S(kDzDistanceCells);
  S node[kDzDistanceCells + 1];
  S upper = g(S(0)), best_s = S(0);
  for (std::size_t i = 0; i <= kDzDistanceCells; ++i) {  // bound: kDzDistanceCells + 1
    const S s = S(i) * h;
    node[i] = g(s);
    if (node[i] < upper) { upper = node[i]; best_s = s; }
  }
  // Piyavskii bound on a cell of width w: min >= (g_left + g_right - lip w) / 2.
  S lower = upper;
  const S hs = h / S(kDzDistanceRefine);
  for (std::size_t i = 0; i < kDzDistanceCells; ++i) {  // bound: kDzDistanceCells
    const S lb = S(0.5) * (node[i] + node[i + 1] - lip * h);
    if (!(lb < upper)) { lower = min_num(lower, lb); continue; }
    S left = node[i];
    for (std::size_t j = 1; j <= kDzDistanceRefine; ++j) {  // bound: kDzDistanceRefine
      const S s = S(i) * h + S(j) * hs;
      const S right = j == kDzDistanceRefine ? node[i + 1] : g(s);
      if (right < upper) { upper = right; best_s = s; }
      lower = min_num(lower, S(0.5) * (left + right - lip * hs));
      left = right;
    }
  }
  // Golden-section polish around the best node (only tightens upper).
  S lo = max_num(S(0), best_s - hs), hi = min_num(S(1), best_s + hs);
  const S gr = S(0.6180339887498949);
  for (std::size_t k = 0; k < kDzGoldenSteps; ++k) {  // bound: kDzGoldenSteps
    const S m1 = hi - gr * (hi - lo), m2 = lo + gr * (hi - lo);
    const S g1 = g(m1), g2 = g(m2);
    upper = min_num(upper, min_num(g1, g2));
    if (g1 < g2) hi = m2; else lo = m1;
  }
  if (!is_finite(upper) || !is_finite(lower)) return Status::NonFinite;
  out.lower = min_num(lower, upper);
  out.upper = upper;
  return Status::Ok;
}

template <class S>
inline Status exact_dz_distance(const LinkState<S>& link, S Tb, S delta, const Vec3<S>& x,
                                DzDistance<S>& out) {
  ExactDz<S> z;
  const Status st = make_exact_dz(link, Tb, delta, z);
  if (st != Status::Ok) return st;
  return exact_dz_distance(z, x, out);
}

}  // namespace dz
