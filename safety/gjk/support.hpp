// Support-mapping customisation point of GJK. The default forwards to shape.support(d). For
// ConvexPolytope the scan is split into a branch-free maximum over 4 lanes and a search for the
// first vertex attaining it; it returns exactly the vertex ConvexPolytope::support returns
// (largest d.v, lowest index on ties; tests/gjk/test_gjk.cpp checks equality). Stack use:
// C scalars (1 KiB for double, C = kMaxPolytopeVertices); WCET: 2 passes over n vertices.
// Fail safe: the scan also sums every d.v_i; a non-finite sum (a NaN/Inf vertex) returns a NaN
// point, which GJK answers as Degenerate (collision). This is what lets center() below skip the
// full pass over the vertices.
#pragma once
#include <cmath>
#include <cstddef>
#include <limits>

#include "safety/core/vec.hpp"
#include "safety/geometry/shapes.hpp"

namespace dz {
namespace gjk_detail {

template <class S, class Shape>
inline Vec3<S> support(const Shape& shape, const Vec3<S>& d) {
  return shape.support(d);
}

template <class S, std::size_t C>
inline Vec3<S> support(const ConvexPolytope<S, C>& p, const Vec3<S>& d) {
  const std::size_t n = p.n;
  if (n < 8 || n > C) return p.support(d);
  // Pass 1: all d.v_i into a stack array and their maximum over 4 independent branch-free
  // lanes (max instructions, no data-dependent branches).
  S t[C];
  S m[4] = {d.dot(p.v[0]), d.dot(p.v[1]), d.dot(p.v[2]), d.dot(p.v[3])};
  t[0] = m[0];
  t[1] = m[1];
  t[2] = m[2];
  t[3] = m[3];
  S sum[4] = {m[0], m[1], m[2], m[3]};  // NaN/Inf sentinel (see header comment)
  std::size_t i = 4;
  for (; i + 4 <= n; i += 4) {  // bound: n <= C (kMaxPolytopeVertices)
    for (std::size_t l = 0; l < 4; ++l) {  // bound: 4 lanes
      const S x = d.dot(p.v[i + l]);
      t[i + l] = x;
      m[l] = x > m[l] ? x : m[l];
      sum[l] += x;
    }
  }
  for (; i < n; ++i) {  // bound: 3 remaining vertices
    const S x = d.dot(p.v[i]);
    t[i] = x;
    m[0] = x > m[0] ? x : m[0];
    sum[0] += x;
  }
  if (!std::isfinite((sum[0] + sum[1]) + (sum[2] + sum[3])))
    return Vec3<S>::Constant(std::numeric_limits<S>::quiet_NaN());
  const S m01 = m[1] > m[0] ? m[1] : m[0];
  const S m23 = m[3] > m[2] ? m[3] : m[2];
  const S mx = m23 > m01 ? m23 : m01;
  // Pass 2: the first vertex attaining the maximum (= ConvexPolytope::support's choice).
  for (std::size_t k = 0; k < n; ++k)  // bound: n <= C
    if (t[k] == mx) return p.v[k];
  return p.support(d);  // NaN in d.v: the shape's own answer (center() check catches it)
}

// Interior point of the shape (GJK's start point; its NaN check covers every vertex).
template <class S, class Shape>
inline Vec3<S> center(const Shape& shape) {
  return shape.center();
}

// GJK's start needs only SOME point of the shape (v = a - b is a point of A - B), not an interior
// one: the first vertex saves a full pass over the vertices per query. A NaN/Inf in any other
// vertex is caught by the support scan above (it answers a NaN point -> Degenerate).
template <class S, std::size_t C>
inline Vec3<S> center(const ConvexPolytope<S, C>& p) {
  const std::size_t n = p.n;
  if (n < 8 || n > C) return p.center();
  return p.v[0];
}

}  // namespace gjk_detail
}  // namespace dz
