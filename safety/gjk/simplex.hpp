// Signed-volume distance sub-algorithm of GJK (Montanari, Petrinic, Barbieri, "Improving the
// GJK algorithm for faster and more reliable distance queries between convex objects",
// ACM TOG 2017), the robust replacement of Johnson's sub-algorithm [47].
// Given a simplex W = {w_0..w_{n-1}} (n <= 4) of Minkowski-difference points it returns the
// barycentric weights lambda (>= 0, sum 1) of the point v of conv(W) closest to the origin and
// the smallest sub-simplex that carries v. Signs of (projected) signed volumes decide the
// Voronoi region, so no Gram determinant is inverted; a zero area/volume falls back to the
// faces of the simplex. All loops are over at most 4 vertices.
#pragma once
#include <cstdint>

#include <Eigen/Geometry>  // cross()

#include "safety/core/vec.hpp"

namespace dz {
namespace gjk_detail {

// Result of the sub-algorithm: used vertex indices into the input simplex, their weights,
// v = sum lambda_i w_i and |v|^2.
template <class S>
struct SubResult {
  std::uint8_t idx[4]{0, 0, 0, 0};
  S lambda[4]{S(0), S(0), S(0), S(0)};
  std::uint32_t n{0};
  Vec3<S> v{Vec3<S>::Zero()};
  S vv{std::numeric_limits<S>::infinity()};
};

template <class S>
inline bool same_sign(S a, S b) {
  return (a > S(0) && b > S(0)) || (a < S(0) && b < S(0));
}

// Keep the candidate closer to the origin (NaN never wins: comparison is false).
template <class S>
inline void keep_best(const SubResult<S>& cand, SubResult<S>& best) {
  if (cand.vv < best.vv) best = cand;
}

template <class S>
inline SubResult<S> s0d(const Vec3<S>* w, std::uint8_t i) {
  SubResult<S> r;
  r.n = 1;
  r.idx[0] = i;
  r.lambda[0] = S(1);
  r.v = w[i];
  r.vv = w[i].squaredNorm();
  return r;
}

// Segment [w_i, w_j]: closest point w_i + mu (w_j - w_i), mu clamped to [0, 1].
template <class S>
inline SubResult<S> s1d(const Vec3<S>* w, std::uint8_t i, std::uint8_t j) {
  const Vec3<S> t = w[j] - w[i];
  const S tt = t.squaredNorm();
  const S num = -w[i].dot(t);
  if (!(tt > S(0)) || !(num > S(0))) return s0d(w, i);  // coincident points, or region of w_i
  if (!(num < tt)) return s0d(w, j);                    // region of w_j
  const S mu = num / tt;
  SubResult<S> r;
  r.n = 2;
  r.idx[0] = i;
  r.idx[1] = j;
  r.lambda[0] = S(1) - mu;
  r.lambda[1] = mu;
  r.v = r.lambda[0] * w[i] + r.lambda[1] * w[j];
  r.vv = r.v.squaredNorm();
  return r;
}

// Twice the signed area of the projected triangle (p, q, r) on axes (x, y).
template <class S>
inline S area2(const Vec3<S>& p, const Vec3<S>& q, const Vec3<S>& r, int x, int y) {
  return (q[x] * r[y] - q[y] * r[x]) + (r[x] * p[y] - r[y] * p[x]) + (p[x] * q[y] - p[y] * q[x]);
}

// Relative flatness below which a triangle is treated as a segment (sin of its smallest
// angle ~ 16 eps): its projected areas would be dominated by rounding.
template <class S>
constexpr S flat_ratio() {
  return S(16) * eps<S>();
}

// Triangle (w_i, w_j, w_k): S2D of Montanari et al.
template <class S>
inline SubResult<S> s2d(const Vec3<S>* w, std::uint8_t i, std::uint8_t j, std::uint8_t k) {
  const Vec3<S> e1 = w[j] - w[i];
  const Vec3<S> e2 = w[k] - w[i];
  const Vec3<S> n = e1.cross(e2);
  const S nn = n.squaredNorm();
  const S fr = flat_ratio<S>();
  SubResult<S> best;
  if (!(nn > fr * fr * e1.squaredNorm() * e2.squaredNorm())) {  // degenerate: its edges
    keep_best(s1d(w, i, j), best);
    keep_best(s1d(w, j, k), best);
    keep_best(s1d(w, i, k), best);
    return best;
  }
  const Vec3<S> p0 = (w[i].dot(n) / nn) * n;  // projection of the origin on the plane
  int ax = 0;                                 // drop the axis of the largest |n|
  if (std::fabs(n[1]) > std::fabs(n[ax])) ax = 1;
  if (std::fabs(n[2]) > std::fabs(n[ax])) ax = 2;
  const int x = (ax + 1) % 3;
  const int y = (ax + 2) % 3;
  const S mu = n[ax];  // = area2(w_i, w_j, w_k) on (x, y)
  const S ci = area2(p0, w[j], w[k], x, y);
  const S cj = area2(w[i], p0, w[k], x, y);
  const S ck = area2(w[i], w[j], p0, x, y);
  const bool si = same_sign(mu, ci), sj = same_sign(mu, cj), sk = same_sign(mu, ck);
  if (si && sj && sk) {  // projection inside: barycentric weights C/mu
    SubResult<S> r;
    r.n = 3;
    r.idx[0] = i;
    r.idx[1] = j;
    r.idx[2] = k;
    const S sum = ci + cj + ck;  // == mu up to rounding; dividing by it keeps sum(lambda) = 1
    r.lambda[0] = ci / sum;
    r.lambda[1] = cj / sum;
    r.lambda[2] = ck / sum;
    r.v = r.lambda[0] * w[i] + r.lambda[1] * w[j] + r.lambda[2] * w[k];
    r.vv = r.v.squaredNorm();
    return r;
  }
  if (!si) keep_best(s1d(w, j, k), best);
  if (!sj) keep_best(s1d(w, i, k), best);
  if (!sk) keep_best(s1d(w, i, j), best);
  return best;
}

template <class S>
inline S det3(const Vec3<S>& a, const Vec3<S>& b, const Vec3<S>& c) {
  return a.dot(b.cross(c));
}

// Tetrahedron (w_0..w_3): S3D. C_j is the signed volume with the origin replacing w_j.
template <class S>
inline SubResult<S> s3d(const Vec3<S>* w) {
  const S c0 = det3(w[1], w[2], w[3]);
  const S c1 = -det3(w[0], w[2], w[3]);
  const S c2 = det3(w[0], w[1], w[3]);
  const S c3 = -det3(w[0], w[1], w[2]);
  const S det_m = c0 + c1 + c2 + c3;
  const bool flat = !(det_m != S(0)) || !std::isfinite(det_m);
  const bool s0 = same_sign(det_m, c0), s1 = same_sign(det_m, c1);
  const bool s2 = same_sign(det_m, c2), s3 = same_sign(det_m, c3);
  SubResult<S> best;
  if (!flat && s0 && s1 && s2 && s3) {  // origin inside the tetrahedron: v = 0
    best.n = 4;
    for (std::uint8_t m = 0; m < 4; ++m) best.idx[m] = m;  // bound: 4 vertices
    best.lambda[0] = c0 / det_m;
    best.lambda[1] = c1 / det_m;
    best.lambda[2] = c2 / det_m;
    best.lambda[3] = c3 / det_m;
    best.v = Vec3<S>::Zero();
    best.vv = S(0);
    return best;
  }
  if (flat || !s0) keep_best(s2d(w, 1, 2, 3), best);
  if (flat || !s1) keep_best(s2d(w, 0, 2, 3), best);
  if (flat || !s2) keep_best(s2d(w, 0, 1, 3), best);
  if (flat || !s3) keep_best(s2d(w, 0, 1, 2), best);
  return best;
}

// Dispatch on the simplex size n (1..4).
template <class S>
inline SubResult<S> signed_volumes(const Vec3<S>* w, std::uint32_t n) {
  switch (n) {
    case 1: return s0d(w, 0);
    case 2: return s1d(w, 0, 1);
    case 3: return s2d(w, 0, 1, 2);
    case 4: return s3d(w);
    default: return SubResult<S>{};  // vv = inf: caller answers Degenerate
  }
}

}  // namespace gjk_detail
}  // namespace dz
