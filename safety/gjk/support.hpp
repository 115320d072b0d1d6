// Support-mapping customisation point of GJK. GJK wraps each operand in Prepared<S, Shape> once
// per run: a shape with a hull topology (HullPolytope) climbs from the previous support vertex;
// otherwise by default it forwards to shape.support(d) / shape.center(); a vertex-list shape
// (ConvexPolytope, SampledHull) is copied once into a PackedVertices (structure-of-arrays, vector
// scan; packed_polytope.hpp), which returns exactly the vertex the shape's support returns. An
// empty, unbuilt or over-full one (hull_vertex_count() = 0 or > capacity) yields NaN points,
// i.e. GJK answers Degenerate = collision.
#pragma once
#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>

#include "safety/core/vec.hpp"
#include "safety/geometry/shapes.hpp"
#include "safety/gjk/packed_polytope.hpp"

namespace dz {
namespace gjk_detail {

// Vertex-list shapes expose  hull_vertices()  (pointer) and  hull_vertex_count()  (0 when
// empty/unbuilt/invalid) and a compile-time kHullCapacity; their support(d) must be
// argmax_dot over that list (ConvexPolytope, SampledHull).
template <class S, class Shape, class = void>
struct is_vertex_list : std::false_type {};
template <class S, class Shape>
struct is_vertex_list<S, Shape,
                      std::void_t<decltype(std::declval<const Shape&>().hull_vertices()),
                                  decltype(std::declval<const Shape&>().hull_vertex_count()),
                                  decltype(Shape::kHullCapacity)>>
    : std::is_same<decltype(std::declval<const Shape&>().hull_vertices()), const Vec3<S>*> {};

// Shapes with a hull topology (HullPolytope): support_from(d, hint) climbs from the previous
// answer, so consecutive GJK directions cost a few vertex degrees (hull_polytope.hpp).
template <class S, class Shape, class = void>
struct has_climb : std::false_type {};
template <class S, class Shape>
struct has_climb<S, Shape, std::void_t<decltype(std::declval<const Shape&>().support_from(
                               std::declval<const Vec3<S>&>(), std::declval<std::size_t&>()))>>
    : std::true_type {};

template <class S, class Shape>
class Climbing {
 public:
  explicit Climbing(const Shape& shape) : s_(shape), hint_(shape.start_vertex()) {}
  Vec3<S> support(const Vec3<S>& d) const { return s_.support_from(d, hint_); }
  Vec3<S> center() const { return s_.center(); }

 private:
  const Shape& s_;
  mutable std::size_t hint_;
};

template <class S, class Shape, bool = is_vertex_list<S, Shape>::value>
class PreparedScan {
 public:
  explicit PreparedScan(const Shape& shape) : s_(shape) {}
  Vec3<S> support(const Vec3<S>& d) const { return s_.support(d); }
  Vec3<S> center() const { return s_.center(); }

 private:
  const Shape& s_;
};

template <class S, class Shape>
class PreparedScan<S, Shape, true> {
 public:
  explicit PreparedScan(const Shape& shape)
      : ok_(shape.hull_vertex_count() >= 1 && shape.hull_vertex_count() <= Shape::kHullCapacity),
        p_(shape.hull_vertices(), ok_ ? shape.hull_vertex_count() : 0, shape.center()) {}
  Vec3<S> support(const Vec3<S>& d) const { return ok_ ? p_.support(d) : nan_point(); }
  Vec3<S> center() const { return ok_ ? p_.center() : nan_point(); }

 private:
  static Vec3<S> nan_point() {
    const S q = std::numeric_limits<S>::quiet_NaN();
    return Vec3<S>(q, q, q);
  }
  bool ok_;
  PackedVertices<S, Shape::kHullCapacity> p_;  // packs nothing unless ok_
};

// What GJK wraps each operand in: a climbing support, a packed vertex copy, or forwarding.
template <class S, class Shape>
using Prepared = std::conditional_t<has_climb<S, Shape>::value, Climbing<S, Shape>, PreparedScan<S, Shape>>;

}  // namespace gjk_detail
}  // namespace dz
