// Support-mapping customisation point of GJK. The default forwards to shape.support(d). For
// ConvexPolytope the scan is split into a branch-free maximum over 4 lanes and a search for the
// first vertex attaining it; it returns exactly the vertex ConvexPolytope::support returns
// (largest d.v, lowest index on ties; tests/gjk/test_gjk.cpp checks equality). Stack use:
// C scalars (1 KiB for double, C = kMaxPolytopeVertices); WCET: 2 passes over n vertices.
#pragma once
#include <cstddef>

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
  std::size_t i = 4;
  for (; i + 4 <= n; i += 4) {  // bound: n <= C (kMaxPolytopeVertices)
    for (std::size_t l = 0; l < 4; ++l) {  // bound: 4 lanes
      const S x = d.dot(p.v[i + l]);
      t[i + l] = x;
      m[l] = x > m[l] ? x : m[l];
    }
  }
  for (; i < n; ++i) {  // bound: 3 remaining vertices
    const S x = d.dot(p.v[i]);
    t[i] = x;
    m[0] = x > m[0] ? x : m[0];
  }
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

// Centroid of a polytope summed over 4 independent accumulators (ConvexPolytope::center's
// single chain is latency-bound); same point up to rounding.
template <class S, std::size_t C>
inline Vec3<S> center(const ConvexPolytope<S, C>& p) {
  const std::size_t n = p.n;
  if (n < 8 || n > C) return p.center();
  Vec3<S> acc[4] = {p.v[0], p.v[1], p.v[2], p.v[3]};
  std::size_t i = 4;
  for (; i + 4 <= n; i += 4)              // bound: n <= C (kMaxPolytopeVertices)
    for (std::size_t l = 0; l < 4; ++l)  // bound: 4 lanes
      acc[l] += p.v[i + l];
  for (; i < n; ++i) acc[0] += p.v[i];  // bound: 3 remaining vertices
  return Vec3<S>(((acc[0] + acc[1]) + (acc[2] + acc[3])) / static_cast<S>(n));
}

}  // namespace gjk_detail
}  // namespace dz
