// Closed-form distance between an analytic danger zone (round cone) and a swept-sphere obstacle
// (point, sphere, capsule): an exact, O(1) alternative narrow phase to GJK for those shapes.
// The round cone conv(B(o_a,R_a) U B(o_b,R_b)) equals U_l B(o_a + l a, R_a + l c), a = o_b - o_a,
// c = R_b - R_a (the convex hull of two convex sets is U_l (l A + (1-l) B)), and the capsule is
// U_t B(c_a + t b, r). So dist = min_{l,t in [0,1]} f(l,t) - r with the CONVEX function
//   f(l, t) = |p + l a - t b| - R_a - l c,   p = o_a - c_a.
// The t-reduced problem (min over l in [0,1] and t in R, by projection orthogonal to b) gives the
// minimum when its t is in [0,1], else the edge t = 0 or t = 1 on its side holds one (convexity;
// issue 12: one or two 1-D problems instead of three plus two point-segment distances). Every 1-D problem
// min_l |p + l a| - c l is solved exactly at its convex minimiser clamped to [0, 1].
// Every candidate value is f at a feasible point. Rounding can lift the result by the rounding
// of one evaluation and by the misplacement of the computed minimiser, which is small exactly
// where it can be large: a badly placed l (k2 cancelling, perp tiny, aa k2 underflowing) means
// g is flat there (tests/search/test_swept_triangle.cpp, OneEvaluationSolver*, checks it against
// the previous three-candidate solver and brute force on adversarial cases); callers add the
// 64 eps scale slack (collision when <= slack).
// Status: an optional narrow phase (SearchConfig::narrow = NarrowPhase::ClosedForm); cross-checked
// against GJK and brute force in tests/search/test_delta_search_swept.cpp.
// Candidates (issue 12): each 1-D problem evaluates its minimiser clamped to [0,1] (one norm);
// the square evaluates the t-reduced problem, or the one vertex problem that holds its minimum.
#pragma once
#include <cmath>
#include <limits>

#include "safety/core/vec.hpp"
#include "safety/danger_zone/danger_zone.hpp"

namespace dz {
namespace swept_detail {

template <class S>
struct Min1 {
  S value;
  S arg;
};

// Scalar 3-vector of the closed forms' inner loops (issue 12, sixth round): plain components, so
// each operation is its three scalar operations in a fixed order (x, then y, then z), on the
// host as on the target's scalar FPU, without the packet shuffles of Eigen's 3-vectors.
template <class S>
struct P3 {
  S x, y, z;
};
template <class S>
inline P3<S> p3(const Vec3<S>& v) {
  return P3<S>{v.x(), v.y(), v.z()};
}
template <class S>
inline P3<S> operator+(const P3<S>& a, const P3<S>& b) {
  return P3<S>{a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class S>
inline P3<S> operator-(const P3<S>& a, const P3<S>& b) {
  return P3<S>{a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class S>
inline P3<S> operator*(S s, const P3<S>& a) {
  return P3<S>{s * a.x, s * a.y, s * a.z};
}
template <class S>
inline S dot(const P3<S>& a, const P3<S>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class S>
inline P3<S> cross(const P3<S>& a, const P3<S>& b) {
  return P3<S>{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class S>
inline S norm(const P3<S>& a) {
  return std::sqrt(dot(a, a));
}

// min over l in [0,1] of g(l) = |p + l a| - c l  (exact up to rounding; g is convex).
// g is convex, so its minimum on [0,1] is at its minimiser over R clamped to [0,1], and g is
// evaluated there only (issue 12, sixth round: one norm instead of three): for |c| < |a| the one
// stationary point below; for |c| >= |a| g is monotone (|q.a|/|q| <= |a| <= |c|), nonincreasing
// for c > 0 (l = 1), nondecreasing for c <= 0 (l = 0). The value is g at a feasible point.
template <class S>
inline Min1<S> min_norm_minus_linear(const P3<S>& p, const P3<S>& a, S c) {
  S l = c > S(0) ? S(1) : S(0);  // monotone case (and a = 0)
  const S aa = dot(a, a);
  const S k2 = aa - c * c;  // g'(l) = q.a/|q| - c has a root only if |c| < |a|
  if (aa > S(0) && k2 > S(0)) {
    const S l0 = -dot(p, a) / aa;  // closest axis point to the origin (the kink when q = 0)
    // q = perp + (l - l0) a, so g'(l) = (l - l0)|a|^2/|q| - c vanishes only on c's side of l0:
    // the one root l0 + sign(c) h, the minimiser of the convex g over R. (aa k2 >= eps aa^2 can
    // underflow for |a| below ~1e-77 (float: ~3e-10 m); g then varies by at most |a| + |c| <=
    // 2|a| over [0, 1], far below the slack, so any l is within it.)
    const P3<S> perp = p + l0 * a;  // component of p orthogonal to a
    const S h = std::fabs(c) * norm(perp) / std::sqrt(aa * k2);
    const S r = c < S(0) ? l0 - h : l0 + h;
    l = r > S(0) ? (r < S(1) ? r : S(1)) : S(0);  // NaN -> 0 (the value then stays NaN-free)
  }
  return Min1<S>{norm(p + l * a) - c * l, l};
}
template <class S>
inline Min1<S> min_norm_minus_linear(const Vec3<S>& p, const Vec3<S>& a, S c) {
  return min_norm_minus_linear(p3(p), p3(a), c);
}

}  // namespace swept_detail

// Signed gap (>= -something when overlapping) between round cone z and capsule [ca, cb] radius r:
// min over the zone and the capsule of (distance between the balls' surfaces). Non-finite -> -inf.
template <class S>
inline S round_cone_capsule_gap(const DangerZone<S>& z, const Vec3<S>& ca, const Vec3<S>& cb, S r) {
  using swept_detail::min_norm_minus_linear;
  if (!all_finite<S>(z.o_a, z.o_b, z.R_a, z.R_b, ca, cb, r))
    return -std::numeric_limits<S>::infinity();  // fail safe: collision (fmin would drop NaN)
  const Vec3<S> p = z.o_a - ca;
  const Vec3<S> a = z.o_b - z.o_a;
  const Vec3<S> b = cb - ca;
  const S c = z.R_b - z.R_a;
  // f is convex on the square, so the minimum over l in [0,1], t in R (the t-reduced problem)
  // solves the square when its t lies in [0,1]; when it lies below 0 (above 1) the segment from
  // it to the square's minimiser crosses the edge t = 0 (t = 1), where f is no larger: that
  // edge's 1-D problem holds a minimiser (and the edges l = 0, 1 are inside those problems).
  const S bb = b.squaredNorm();
  S f = std::numeric_limits<S>::quiet_NaN();
  if (!(bb > S(0))) {  // sphere or point: f does not depend on t
    f = min_norm_minus_linear(p, a, c).value;
  } else {
    const Vec3<S> pp = p - (p.dot(b) / bb) * b;  // interior: t eliminated by projecting
    const Vec3<S> ap = a - (a.dot(b) / bb) * b;
    const swept_detail::Min1<S> m = min_norm_minus_linear(pp, ap, c);
    const S t_free = (p + m.arg * a).dot(b) / bb;
    const S t = t_free < S(0) ? S(0) : (t_free > S(1) ? S(1) : t_free);
    f = (p + m.arg * a - t * b).norm() - c * m.arg;  // feasible point: an upper bound
    if (t_free < S(0))
      f = min_num(f, min_norm_minus_linear(p, a, c).value);  // edge t = 0
    else if (t_free > S(1))
      f = min_num(f, min_norm_minus_linear(Vec3<S>(p - b), a, c).value);  // edge t = 1
    else if (!(t_free == t_free))
      f = std::numeric_limits<S>::quiet_NaN();  // -> collision below
  }
  const S gap = f - z.R_a - r;
  return (std::isnan(f) || std::isnan(gap)) ? -std::numeric_limits<S>::infinity() : gap;
}

// Rounding slack of the evaluation: collision is declared when gap <= slack (conservative).
template <class S>
inline S round_cone_capsule_slack(const DangerZone<S>& z, const Vec3<S>& ca, const Vec3<S>& cb, S r) {
  const S scale =
      S(1) + inf_norm(z.o_a) + inf_norm(z.o_b) + inf_norm(ca) + inf_norm(cb) + z.R_a + z.R_b + r;
  return S(64) * eps<S>() * scale;
}

}  // namespace dz
