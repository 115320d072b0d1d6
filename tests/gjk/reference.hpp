// Independent reference geometry for the GJK tests (double precision, no GJK code):
// closed-form segment-segment distance (Ericson, Real-Time Collision Detection, 5.1.9),
// signed distances of point/sphere/capsule pairs, and the round cone written as the union
// of the interpolated balls B((1-s) o_a + s o_b, (1-s) R_a + s R_b), s in [0, 1].
#pragma once
#include <algorithm>
#include <cmath>

#include "safety/danger_zone/danger_zone.hpp"
#include "safety/geometry/shapes.hpp"

namespace ref {

using V = dz::Vec3<double>;

// Squared distance between segments [p1,q1] and [p2,q2]; handles zero-length segments.
inline double seg_seg_dist(const V& p1, const V& q1, const V& p2, const V& q2) {
  const V d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.dot(d1), e = d2.dot(d2), f = d2.dot(r);
  const double tiny = 1e-300;
  double s = 0.0, t = 0.0;
  if (a <= tiny && e <= tiny) return (p1 - p2).norm();
  if (a <= tiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= tiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

// Every point/sphere/capsule is a "swept sphere" (segment + radius).
struct Ssv {
  V a, b;
  double r;
};
inline Ssv ssv(const dz::Point<double>& p) { return {p.p, p.p, 0.0}; }
inline Ssv ssv(const dz::Sphere<double>& s) { return {s.c, s.c, s.r}; }
inline Ssv ssv(const dz::Capsule<double>& c) { return {c.a, c.b, c.r}; }

// Exact signed distance (negative = overlap depth along the segment-distance direction;
// for swept spheres this is the true penetration depth).
inline double signed_dist(const Ssv& x, const Ssv& y) {
  return seg_seg_dist(x.a, x.b, y.a, y.b) - x.r - y.r;
}

// Golden-section minimum of a convex function on [0, 1].
template <class F>
double golden_min(F f, int iters = 90) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = 0.0, hi = 1.0;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < iters; ++i) {
    if (f1 < f2) {
      hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = f(x1);
    } else {
      lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = f(x2);
    }
  }
  return std::min({f(0.0), f(1.0), f1, f2});
}

// Round cone vs swept sphere: min_s of sd(B_s, y). Exact when > 0 (distance to a union is the
// minimum over its members); when < 0 it is an upper bound of the signed distance (the
// union penetrates at least as deep as its deepest member). Convex in s.
inline double signed_dist(const dz::DangerZone<double>& z, const Ssv& y) {
  return golden_min([&](double s) {
    const V c = (1.0 - s) * z.o_a + s * z.o_b;
    const double R = (1.0 - s) * z.R_a + s * z.R_b;
    return seg_seg_dist(c, c, y.a, y.b) - R - y.r;
  });
}

// Round cone vs round cone: nested golden section (jointly convex in (s, t)).
inline double signed_dist(const dz::DangerZone<double>& z, const dz::DangerZone<double>& y) {
  return golden_min([&](double s) {
    const V c = (1.0 - s) * z.o_a + s * z.o_b;
    const double R = (1.0 - s) * z.R_a + s * z.R_b;
    return golden_min(
        [&](double t) {
          const V e = (1.0 - t) * y.o_a + t * y.o_b;
          const double Q = (1.0 - t) * y.R_a + t * y.R_b;
          return (c - e).norm() - R - Q;
        },
        60);
  }, 60);
}

}  // namespace ref
