// Convex primitives of the human/obstacle geometry. Each exposes the support mapping
// support(d) = argmax_{x in shape} d.x (d need not be unit; d = 0 returns an interior point),
// an interior point center(), a bounding sphere, and validate().
// All storage is static. Polytopes hold at most kMaxPolytopeVertices vertices.
#pragma once
#include <cstddef>
#include <cstdint>

#include "safety/core/capacities.hpp"
#include "safety/core/status.hpp"
#include "safety/core/vec.hpp"

namespace dz {

template <class S>
struct BoundingSphere {
  Vec3<S> c{Vec3<S>::Zero()};
  S r{0};
};

// Unit direction of d, or zero if |d| is zero (callers then get the centre point).
template <class S>
inline Vec3<S> unit_or_zero(const Vec3<S>& d) {
  const S n = d.norm();
  return n > S(0) ? Vec3<S>(d / n) : Vec3<S>(Vec3<S>::Zero());
}

// d.v evaluated in one fixed order, (d_x v_x + d_y v_y) + d_z v_z, independent of Eigen's
// reduction order (which differs between float and double and between SIMD settings): every
// vertex scan and GJK's packed scan (safety/gjk/packed_polytope.hpp) round identically.
template <class S>
inline S dot3(const Vec3<S>& d, const Vec3<S>& v) {
  return (d.x() * v.x() + d.y() * v.y()) + d.z() * v.z();
}

// Index of the vertex maximising d.v (lowest index on ties): the support mapping of the convex
// hull of v[0..n). Precondition n >= 1; the caller's capacity bounds n.
template <class S>
inline std::size_t argmax_dot(const Vec3<S>* v, std::size_t n, const Vec3<S>& d) {
  std::size_t best = 0;
  S best_dot = dot3(d, v[0]);
  for (std::size_t i = 1; i < n; ++i) {  // bound: n <= the caller's vertex capacity
    const S t = dot3(d, v[i]);
    if (t > best_dot) { best_dot = t; best = i; }
  }
  return best;
}

// Centroid of v[0..n) (an interior point of their hull), summed over 4 independent
// accumulators for n >= 8 (a single chain is latency-bound). Precondition n >= 1; the caller's
// capacity bounds n.
template <class S>
inline Vec3<S> centroid(const Vec3<S>* v, std::size_t n) {
  if (n < 8) {
    Vec3<S> c = Vec3<S>::Zero();
    for (std::size_t i = 0; i < n; ++i) c += v[i];  // bound: 7
    return n > 0 ? Vec3<S>(c / static_cast<S>(n)) : c;
  }
  Vec3<S> acc[4] = {v[0], v[1], v[2], v[3]};
  std::size_t i = 4;
  for (; i + 4 <= n; i += 4)              // bound: n <= the caller's vertex capacity
    for (std::size_t l = 0; l < 4; ++l)  // bound: 4 lanes
      acc[l] += v[i + l];
  for (; i < n; ++i) acc[0] += v[i];  // bound: 3 remaining vertices
  return Vec3<S>(((acc[0] + acc[1]) + (acc[2] + acc[3])) / static_cast<S>(n));
}

template <class S>
struct Point {
  Vec3<S> p{Vec3<S>::Zero()};
  Vec3<S> support(const Vec3<S>&) const { return p; }
  Vec3<S> center() const { return p; }
  BoundingSphere<S> bounding_sphere() const { return {p, S(0)}; }
  Status validate() const { return is_finite(p) ? Status::Ok : Status::NonFinite; }
};

template <class S>
struct Sphere {
  Vec3<S> c{Vec3<S>::Zero()};
  S r{0};
  Vec3<S> support(const Vec3<S>& d) const { return c + r * unit_or_zero(d); }
  Vec3<S> center() const { return c; }
  BoundingSphere<S> bounding_sphere() const { return {c, r}; }
  Status validate() const {
    if (!is_finite(c) || !is_finite(r)) return Status::NonFinite;
    return r >= S(0) ? Status::Ok : Status::OutOfRange;
  }
};

// Minkowski sum of segment [a, b] and a ball of radius r.
template <class S>
struct Capsule {
  Vec3<S> a{Vec3<S>::Zero()};
  Vec3<S> b{Vec3<S>::Zero()};
  S r{0};
  Vec3<S> support(const Vec3<S>& d) const {
    const Vec3<S>& e = (d.dot(b - a) > S(0)) ? b : a;
    return e + r * unit_or_zero(d);
  }
  Vec3<S> center() const { return S(0.5) * (a + b); }
  BoundingSphere<S> bounding_sphere() const { return {center(), S(0.5) * (b - a).norm() + r}; }
  Status validate() const {
    if (!is_finite(a) || !is_finite(b) || !is_finite(r)) return Status::NonFinite;
    return r >= S(0) ? Status::Ok : Status::OutOfRange;
  }
};

template <class S>
struct Triangle {
  Vec3<S> v[3]{Vec3<S>::Zero(), Vec3<S>::Zero(), Vec3<S>::Zero()};
  Vec3<S> support(const Vec3<S>& d) const {
    std::size_t best = 0;
    S best_dot = d.dot(v[0]);
    for (std::size_t i = 1; i < 3; ++i) {  // bound: 3 vertices
      const S t = d.dot(v[i]);
      if (t > best_dot) { best_dot = t; best = i; }
    }
    return v[best];
  }
  Vec3<S> center() const { return (v[0] + v[1] + v[2]) / S(3); }
  BoundingSphere<S> bounding_sphere() const {
    const Vec3<S> c = center();
    S r = S(0);
    for (std::size_t i = 0; i < 3; ++i) r = max_num(r, (v[i] - c).norm());
    return {c, r};
  }
  Status validate() const {
    for (std::size_t i = 0; i < 3; ++i)
      if (!is_finite(v[i])) return Status::NonFinite;
    return Status::Ok;
  }
};

// Convex hull of up to kMaxPolytopeVertices points (vertices need not all be extreme).
template <class S, std::size_t Capacity = kMaxPolytopeVertices>
struct ConvexPolytope {
  static constexpr std::size_t kCapacity = Capacity;
  Vec3<S> v[Capacity];
  std::size_t n{0};

  Status push(const Vec3<S>& p) {
    if (n >= Capacity) return Status::CapacityExceeded;
    v[n++] = p;
    return Status::Ok;
  }
  Vec3<S> support(const Vec3<S>& d) const { return v[argmax_dot(v, n, d)]; }  // n <= Capacity
  Vec3<S> center() const { return centroid(v, n < Capacity ? n : Capacity); }
  // Vertex-list interface of GJK's packed support (safety/gjk/support.hpp).
  static constexpr std::size_t kHullCapacity = Capacity;
  const Vec3<S>* hull_vertices() const { return v; }
  std::size_t hull_vertex_count() const { return n <= Capacity ? n : 0; }
  BoundingSphere<S> bounding_sphere() const {
    const Vec3<S> c = center();
    S r = S(0);
    for (std::size_t i = 0; i < n; ++i) r = max_num(r, (v[i] - c).norm());
    return {c, r};
  }
  Status validate() const {
    if (n == 0 || n > Capacity) return Status::InvalidArgument;
    for (std::size_t i = 0; i < n; ++i)
      if (!is_finite(v[i])) return Status::NonFinite;
    return Status::Ok;
  }
};

}  // namespace dz
