// Obstacle set of the delta-search (human geometry, Section III.G): static storage for up to
// kMaxShapes convex shapes (points, spheres, capsules, triangles, convex polytopes). Polytope
// vertices live in one shared pool of kMaxObstacleVertices entries, each polytope owning a range.
// Every shape carries an inflation radius rho (human-motion margin + gjk_touch_tolerance) that is
// applied through the support function, h'(d) = h(d) + rho |d|, i.e. the stored shape is the
// Minkowski sum shape + B(0, rho): a superset of the input (conservative).
// Every shape also keeps its caller-visible input index (DeltaResult::limiting_obstacle) and an
// inflated bounding sphere for the broad phase; the set keeps one sphere enclosing them all, one
// per cluster of kObstacleClusterSize consecutive shapes and one per group of
// kObstacleGroupClusters consecutive clusters (the broad phase's levels).
#pragma once
#include <cstddef>
#include <cstdint>

#include "safety/core/capacities.hpp"
#include "safety/core/status.hpp"
#include "safety/core/vec.hpp"
#include "safety/geometry/shapes.hpp"
#include "safety/gjk/gjk.hpp"

namespace dz {

// Shared vertex pool of all polytope obstacles of one query: kMaxObstacleVertices (capacities.hpp).
// WCET: one polytope support call is O(its vertex count) <= kMaxPolytopeVertices; a whole pass
// over the set (validate, broad phase setup) is O(kMaxShapes + kMaxObstacleVertices).

// Input domain (docs/safety-domain.md): every coordinate |x_i| <= kMaxCoordinate.
// Per component, so that NaN anywhere gives false: Eigen's lpNorm<Infinity>() (a maxCoeff) drops
// a NaN in the second or third component, e.g. (1, NaN, 2) -> 2 (measured; the caller must not
// rely on it for NaN). Three compares are also cheaper than the vectorised reduction.
template <class S>
inline bool in_coordinate_domain(const Vec3<S>& p) {
  const S m = S(kMaxCoordinate);
  return std::fabs(p.x()) <= m && std::fabs(p.y()) <= m && std::fabs(p.z()) <= m;
}

enum class ObstacleKind : std::uint8_t { Point, Sphere, Capsule, Triangle, Polytope };

// Broad-phase clusters (issue 12): shapes [g K, (g + 1) K) in storage order form cluster g, with a
// sphere that encloses their inflated bounding spheres; a zone that clears the cluster's sphere
// clears all K members with one test. Consecutive adds of one body part (a capsule's triangles)
// make tight clusters; any order is correct, only slower. The search uses them for sets of at
// least kObstacleClusterMinShapes shapes (below that the extra test does not pay).
inline constexpr std::size_t kObstacleClusterSize = 8;
inline constexpr std::size_t kObstacleClusterMinShapes = 4 * kObstacleClusterSize;
inline constexpr std::size_t kMaxObstacleClusters =
    (kMaxShapes + kObstacleClusterSize - 1) / kObstacleClusterSize;
// The level above (issue 12, seventh round): group h = clusters [h G, (h + 1) G), with a sphere
// that encloses the inflated bounding spheres of all their shapes (G = kObstacleGroupClusters).
inline constexpr std::size_t kObstacleGroupClusters = 8;
inline constexpr std::size_t kMaxObstacleGroups =
    (kMaxObstacleClusters + kObstacleGroupClusters - 1) / kObstacleGroupClusters;

// One stored shape. Point/Sphere/Capsule are kept as a "swept segment" core [a, b] with total
// radius r + rho (r = 0 for points, a = b for points and spheres); Triangle keeps its 3 vertices
// inline; Polytope refers to [first, first + count) of the pool. `inflate` is rho (documented,
// already included in `radius` for swept kinds).
template <class S>
struct ObstacleShape {
  ObstacleKind kind{ObstacleKind::Point};
  Vec3<S> a{Vec3<S>::Zero()};
  Vec3<S> b{Vec3<S>::Zero()};
  Vec3<S> c{Vec3<S>::Zero()};    // third triangle vertex
  S radius{0};                   // swept kinds: core radius + inflate
  S inflate{0};                  // rho = margin + gjk touch tolerance
  std::uint32_t first{0};        // polytope: first pool index
  std::uint32_t count{0};        // polytope: vertex count
  int input_index{-1};
  BoundingSphere<S> bound{};     // inflated bounding sphere (contains the inflated shape)
  S bound_scale{0};              // |bound.c|_inf (the broad test's rounding scale, shape part)
};

template <class S>
class ObstacleSet {
 public:
  static constexpr std::size_t kCapacity = kMaxShapes;
  static constexpr std::size_t kVertexCapacity = kMaxObstacleVertices;

  // `touch_tolerance` is added to every shape's inflation (default gjk_touch_tolerance<S>()): a
  // GJK that reports Separated for overlaps up to that depth then still never misses a collision
  // with the uninflated shape. Storage is ~120 kB (double) / ~60 kB (float): give the set static
  // storage on the target, not the stack.
  // A tolerance below gjk_touch_tolerance<S>() (0 included) would let GJK's Separated answers hide
  // overlaps with the uninflated shape; one above kMaxShapeRadius leaves the domain. Either
  // poisons the set for its whole life (status() OutOfRange, NonFinite for NaN/Inf; clear() keeps
  // it), so every search over it answers that status with delta = 0.
  explicit ObstacleSet(S touch_tolerance = gjk_touch_tolerance<S>())
      : touch_tol_(touch_tolerance), tol_status_(check_touch_tolerance(touch_tolerance)),
        status_(tol_status_) {
    // `{}` does not zero Eigen's fixed-size vectors (docs/numerics.md, the WireModel defect):
    // zero the pool so that no byte of the set is ever indeterminate.
    for (std::size_t i = 0; i < kVertexCapacity; ++i) pool_[i] = Vec3<S>::Zero();  // bound: kVertexCapacity
  }

  // Sticky status: Ok, or the first refusal of an add_* (or the touch tolerance's). A set that
  // refused an add is valid but INCOMPLETE (part of the human is missing), so it is poisoned
  // until clear(): validate() returns this status and delta_search answers it with delta = 0.
  // Further adds to a poisoned set are refused with the same status and store nothing.
  Status status() const { return status_; }

  // All add_* take the human margin (>= 0, m) and an optional input index (default: the running
  // ordinal of the add call). CapacityExceeded, NonFinite or OutOfRange on bad input; on error
  // nothing is stored and the set is POISONED (status(), sticky until clear()). Domain
  // (docs/safety-domain.md): every coordinate |x_i| <= kMaxCoordinate, r + margin <=
  // kMaxShapeRadius; else OutOfRange.
  Status add_point(const Vec3<S>& p, S margin = S(0), int index = -1) {
    if (status_ != Status::Ok) return status_;
    return record(add_swept(ObstacleKind::Point, p, p, S(0), margin, index));
  }
  Status add_sphere(const Vec3<S>& c, S r, S margin = S(0), int index = -1) {
    if (status_ != Status::Ok) return status_;
    return record(add_swept(ObstacleKind::Sphere, c, c, r, margin, index));
  }
  Status add_capsule(const Vec3<S>& a, const Vec3<S>& b, S r, S margin = S(0), int index = -1) {
    if (status_ != Status::Ok) return status_;
    return record(add_swept(ObstacleKind::Capsule, a, b, r, margin, index));
  }
  Status add_triangle(const Vec3<S>& v0, const Vec3<S>& v1, const Vec3<S>& v2, S margin = S(0),
                      int index = -1) {
    if (status_ != Status::Ok) return status_;
    return record(add_triangle_impl(v0, v1, v2, margin, index));
  }
  // Convex hull of n points (vertices need not all be extreme). InvalidArgument if n == 0 or
  // n > kMaxPolytopeVertices; CapacityExceeded if the pool is full.
  Status add_convex(const Vec3<S>* v, std::size_t n, S margin = S(0), int index = -1) {
    if (status_ != Status::Ok) return status_;
    return record(add_convex_impl(v, n, margin, index));
  }
  template <std::size_t C>
  Status add_convex(const ConvexPolytope<S, C>& p, S margin = S(0), int index = -1) {
    if (status_ != Status::Ok) return status_;
    const Status st = p.validate();
    if (st != Status::Ok) return record(st);
    return add_convex(p.v, p.n, margin, index);
  }

  // Empties the set and lifts a refused add's poison (not a bad touch tolerance's).
  void clear() {
    n_ = 0;
    n_vertices_ = 0;
    next_ordinal_ = 0;
    overall_ = BoundingSphere<S>{};
    status_ = tol_status_;
  }

  std::size_t size() const { return n_; }
  bool empty() const { return n_ == 0; }
  std::size_t vertex_count() const { return n_vertices_; }
  S touch_tolerance() const { return touch_tol_; }
  const ObstacleShape<S>& shape(std::size_t i) const { return shapes_[i]; }
  const Vec3<S>& pool_vertex(std::size_t i) const { return pool_[i]; }
  // Sphere that contains every inflated shape (meaningless if empty()).
  const BoundingSphere<S>& overall_bound() const { return overall_; }
  // Clusters (kObstacleClusterSize consecutive shapes): count, sphere enclosing the inflated
  // bounding spheres of shapes [cluster_begin(g), cluster_end(g)).
  std::size_t cluster_count() const {
    return (n_ + kObstacleClusterSize - 1) / kObstacleClusterSize;
  }
  const BoundingSphere<S>& cluster_bound(std::size_t g) const { return clusters_[g]; }
  // Groups of kObstacleGroupClusters consecutive clusters: count, sphere enclosing the inflated
  // bounding spheres of every shape of clusters [group_begin(h), group_end(h)).
  std::size_t group_count() const {
    return (cluster_count() + kObstacleGroupClusters - 1) / kObstacleGroupClusters;
  }
  const BoundingSphere<S>& group_bound(std::size_t h) const { return groups_[h]; }
  static std::size_t group_begin(std::size_t h) { return h * kObstacleGroupClusters; }
  std::size_t group_end(std::size_t h) const {
    const std::size_t e = (h + 1) * kObstacleGroupClusters;
    return e < cluster_count() ? e : cluster_count();
  }
  static std::size_t cluster_begin(std::size_t g) { return g * kObstacleClusterSize; }
  std::size_t cluster_end(std::size_t g) const {
    const std::size_t e = (g + 1) * kObstacleClusterSize;
    return e < n_ ? e : n_;
  }

  // Support mapping of inflated shape i: h_i(d) + rho_i |d|  (d need not be unit).
  Vec3<S> support(std::size_t i, const Vec3<S>& d) const {
    const ObstacleShape<S>& s = shapes_[i];
    const Vec3<S> u = unit_or_zero(d);
    switch (s.kind) {
      case ObstacleKind::Point:
      case ObstacleKind::Sphere:
      case ObstacleKind::Capsule: {
        const Vec3<S>& e = (d.dot(s.b - s.a) > S(0)) ? s.b : s.a;
        return e + s.radius * u;
      }
      case ObstacleKind::Triangle: {
        const S da = d.dot(s.a), db = d.dot(s.b), dc = d.dot(s.c);
        const Vec3<S>& e = (da >= db) ? (da >= dc ? s.a : s.c) : (db >= dc ? s.b : s.c);
        return e + s.inflate * u;
      }
      case ObstacleKind::Polytope: {
        const Vec3<S>* v = pool_ + s.first;
        return v[argmax_dot(v, s.count, d)] + s.inflate * u;  // s.count <= kMaxPolytopeVertices
      }
    }
    return s.a;  // unreachable for a valid kind
  }
  // An interior point of inflated shape i.
  Vec3<S> center(std::size_t i) const {
    const ObstacleShape<S>& s = shapes_[i];
    switch (s.kind) {
      case ObstacleKind::Triangle: return (s.a + s.b + s.c) / S(3);
      case ObstacleKind::Polytope: return s.c;
      default: return S(0.5) * (s.a + s.b);
    }
  }

  // Structural re-check of the whole set (guards against corrupted storage). O(n + vertices).
  // Per shape, a fast conjunction first (shape_ok); only a shape that fails it is re-checked
  // in detail for its status (shape_status).
  Status validate() const {
    if (status_ != Status::Ok) return status_;
    if (n_ > kCapacity || n_vertices_ > kVertexCapacity) return Status::CapacityExceeded;
    if (!is_finite(touch_tol_)) return Status::NonFinite;
    const S cap = radius_cap();
    for (std::size_t i = 0; i < n_; ++i) {  // bound: kMaxShapes
      if (shape_ok(shapes_[i], cap)) continue;
      const Status st = shape_status(shapes_[i], cap);
      return st != Status::Ok ? st : Status::InternalMismatch;  // the two checks disagree
    }
    for (std::size_t i = 0; i < n_vertices_; ++i) {  // bound: kMaxObstacleVertices
      if (!is_finite(pool_[i])) return Status::NonFinite;
      if (!in_coordinate_domain(pool_[i])) return Status::OutOfRange;
    }
    for (std::size_t g = 0; g < cluster_count(); ++g) {  // bound: kMaxObstacleClusters
      if (!is_finite(clusters_[g].c) || !is_finite(clusters_[g].r)) return Status::NonFinite;
      if (clusters_[g].r < S(0)) return Status::OutOfRange;
    }
    for (std::size_t h = 0; h < group_count(); ++h) {  // bound: kMaxObstacleGroups
      if (!is_finite(groups_[h].c) || !is_finite(groups_[h].r)) return Status::NonFinite;
      if (groups_[h].r < S(0)) return Status::OutOfRange;
    }
    if (n_ > 0) {  // the sphere of the whole set (the candidate pass's first level)
      if (!is_finite(overall_.c) || !is_finite(overall_.r)) return Status::NonFinite;
      if (overall_.r < S(0)) return Status::OutOfRange;
    }
    return Status::Ok;
  }

 private:
  // shape_status(s, cap) == Ok exactly when this holds, without its separate finiteness test of
  // the vertices, radius and inflation: a vertex in the coordinate domain is finite (NaN fails a
  // comparison of in_coordinate_domain), so is a radius or an inflation in [0, cap]. bound.c is
  // tested on its own (|bound.c|_inf of Eigen can drop a NaN component).
  bool shape_ok(const ObstacleShape<S>& s, S cap) const {
    const bool kind_ok =
        s.kind == ObstacleKind::Polytope
            ? (s.count != 0 && s.count <= kMaxPolytopeVertices &&
               std::size_t(s.first) + std::size_t(s.count) <= n_vertices_)
            : (s.kind == ObstacleKind::Point || s.kind == ObstacleKind::Sphere ||
               s.kind == ObstacleKind::Capsule || s.kind == ObstacleKind::Triangle);
    return in_coordinate_domain(s.a) && in_coordinate_domain(s.b) && in_coordinate_domain(s.c) &&
           s.radius >= S(0) && s.radius <= cap && s.inflate >= S(0) && s.inflate <= cap &&
           s.bound.r >= S(0) && all_finite<S>(s.bound.c, s.bound.r) &&
           s.bound_scale == inf_norm(s.bound.c) && kind_ok;
  }
  // The detailed per-shape check, with the status of the first failure.
  Status shape_status(const ObstacleShape<S>& s, S cap) const {
    if (!all_finite<S>(s.a, s.b, s.c, s.radius, s.inflate, s.bound.c, s.bound.r))
      return Status::NonFinite;
    if (s.radius < S(0) || s.inflate < S(0) || s.bound.r < S(0)) return Status::OutOfRange;
    if (!(s.bound_scale == s.bound.c.template lpNorm<Eigen::Infinity>()))  // NaN too
      return Status::InternalMismatch;
    if (!in_coordinate_domain(s.a) || !in_coordinate_domain(s.b) || !in_coordinate_domain(s.c) ||
        s.radius > cap || s.inflate > cap)
      return Status::OutOfRange;
    if (s.kind == ObstacleKind::Polytope) {
      if (s.count == 0 || s.count > kMaxPolytopeVertices ||
          std::size_t(s.first) + std::size_t(s.count) > n_vertices_)
        return Status::InvalidArgument;
    } else if (s.kind != ObstacleKind::Point && s.kind != ObstacleKind::Sphere &&
               s.kind != ObstacleKind::Capsule && s.kind != ObstacleKind::Triangle) {
      return Status::InvalidArgument;
    }
    return Status::Ok;
  }
  Status add_triangle_impl(const Vec3<S>& v0, const Vec3<S>& v1, const Vec3<S>& v2, S margin,
                           int index) {
    ObstacleShape<S> s;
    s.kind = ObstacleKind::Triangle;
    s.a = v0;
    s.b = v1;
    s.c = v2;
    const Status st = check_common(margin, s);
    if (st != Status::Ok) return st;
    if (!is_finite(v0) || !is_finite(v1) || !is_finite(v2)) return Status::NonFinite;
    if (!in_coordinate_domain(v0) || !in_coordinate_domain(v1) || !in_coordinate_domain(v2))
      return Status::OutOfRange;
    const Vec3<S> ctr = (v0 + v1 + v2) / S(3);
    const S r = max_num((v0 - ctr).norm(), max_num((v1 - ctr).norm(), (v2 - ctr).norm()));
    s.bound = {ctr, r + s.inflate};
    return commit(s, index);
  }
  Status add_convex_impl(const Vec3<S>* v, std::size_t n, S margin, int index) {
    if (v == nullptr || n == 0 || n > kMaxPolytopeVertices) return Status::InvalidArgument;
    ObstacleShape<S> s;
    s.kind = ObstacleKind::Polytope;
    const Status st = check_common(margin, s);
    if (st != Status::Ok) return st;
    if (n > kVertexCapacity - n_vertices_) return Status::CapacityExceeded;
    Vec3<S> ctr = Vec3<S>::Zero();
    for (std::size_t i = 0; i < n; ++i) {  // bound: kMaxPolytopeVertices
      if (!is_finite(v[i])) return Status::NonFinite;
      if (!in_coordinate_domain(v[i])) return Status::OutOfRange;
      ctr += v[i];
    }
    ctr /= static_cast<S>(n);
    S r = S(0);
    for (std::size_t i = 0; i < n; ++i) r = max_num(r, (v[i] - ctr).norm());  // bound: idem
    if (!is_finite(ctr) || !is_finite(r)) return Status::NonFinite;
    s.first = static_cast<std::uint32_t>(n_vertices_);
    s.count = static_cast<std::uint32_t>(n);
    s.c = ctr;
    s.bound = {ctr, r + s.inflate};
    for (std::size_t i = 0; i < n; ++i) pool_[n_vertices_ + i] = v[i];  // bound: idem
    const Status cs = commit(s, index);
    if (cs == Status::Ok) n_vertices_ += n;
    return cs;
  }
  // Keeps the first refusal: the set is poisoned until clear().
  Status record(Status st) {
    if (st != Status::Ok && status_ == Status::Ok) status_ = st;
    return st;
  }
  static Status check_touch_tolerance(S t) {
    if (!is_finite(t)) return Status::NonFinite;
    return (t >= gjk_touch_tolerance<S>() && t <= S(kMaxShapeRadius)) ? Status::Ok
                                                                        : Status::OutOfRange;
  }
  // Largest stored radius/inflation: (r + margin) + touch tolerance, plus rounding slack.
  S radius_cap() const {
    return (S(kMaxShapeRadius) + touch_tol_) * (S(1) + S(4) * eps<S>());
  }
  Status check_common(S margin, ObstacleShape<S>& s) const {
    // The touch tolerance was checked once by the constructor (a bad one poisons the set, and a
    // poisoned set never reaches here).
    if (n_ >= kCapacity) return Status::CapacityExceeded;
    if (!is_finite(margin)) return Status::NonFinite;
    if (margin < S(0) || margin > S(kMaxShapeRadius)) return Status::OutOfRange;
    s.inflate = margin + touch_tol_;
    return is_finite(s.inflate) ? Status::Ok : Status::NonFinite;
  }
  Status add_swept(ObstacleKind kind, const Vec3<S>& a, const Vec3<S>& b, S r, S margin, int index) {
    ObstacleShape<S> s;
    s.kind = kind;
    const Status st = check_common(margin, s);
    if (st != Status::Ok) return st;
    if (!is_finite(a) || !is_finite(b) || !is_finite(r)) return Status::NonFinite;
    if (r < S(0) || !(r + margin <= S(kMaxShapeRadius))) return Status::OutOfRange;
    if (!in_coordinate_domain(a) || !in_coordinate_domain(b)) return Status::OutOfRange;
    s.a = a;
    s.b = b;
    s.radius = r + s.inflate;
    const S half = S(0.5) * (b - a).norm();
    s.bound = {S(0.5) * (a + b), half + s.radius};
    if (!is_finite(s.radius) || !is_finite(s.bound.c) || !is_finite(s.bound.r))
      return Status::NonFinite;
    return commit(s, index);
  }
  // Sphere enclosing `all` and `s` (exact enclosing sphere of the two, with a relative slack so
  // rounding never makes it smaller than the true enclosure).
  static BoundingSphere<S> enclose(const BoundingSphere<S>& all, const BoundingSphere<S>& s) {
    const Vec3<S> dc = s.c - all.c;
    const S dist = dc.norm();
    if (!(dist + s.r > all.r)) return all;
    if (dist + all.r <= s.r) return s;
    const S new_r = S(0.5) * (all.r + dist + s.r);
    const Vec3<S> new_c = all.c + ((new_r - all.r) / dist) * dc;
    const S sl = S(16) * eps<S>() * (S(1) + new_c.template lpNorm<Eigen::Infinity>() + new_r);
    return BoundingSphere<S>{new_c, new_r + sl};
  }
  // Stores the shape, grows the overall sphere and the sphere of its cluster.
  Status commit(ObstacleShape<S>& s, int index) {
    const S slack = S(16) * eps<S>() * (S(1) + s.bound.c.template lpNorm<Eigen::Infinity>() + s.bound.r);
    s.bound.r += slack;
    s.bound_scale = inf_norm(s.bound.c);  // the value shape_ok compares with
    s.input_index = index >= 0 ? index : next_ordinal_;
    const BoundingSphere<S> all = n_ == 0 ? s.bound : enclose(overall_, s.bound);
    const std::size_t g = n_ / kObstacleClusterSize;
    const BoundingSphere<S> cl =
        n_ % kObstacleClusterSize == 0 ? s.bound : enclose(clusters_[g], s.bound);
    const std::size_t h = g / kObstacleGroupClusters;
    const BoundingSphere<S> gr = n_ % (kObstacleClusterSize * kObstacleGroupClusters) == 0
                                     ? s.bound
                                     : enclose(groups_[h], s.bound);
    if (!is_finite(all.c) || !is_finite(all.r) || !is_finite(s.bound.r) || !is_finite(cl.c) ||
        !is_finite(cl.r) || !is_finite(gr.c) || !is_finite(gr.r))
      return Status::NonFinite;
    overall_ = all;
    clusters_[g] = cl;
    groups_[h] = gr;
    shapes_[n_++] = s;
    ++next_ordinal_;
    return Status::Ok;
  }

  ObstacleShape<S> shapes_[kCapacity]{};
  Vec3<S> pool_[kVertexCapacity];  // zeroed by the constructor
  std::size_t n_{0};
  std::size_t n_vertices_{0};
  int next_ordinal_{0};
  S touch_tol_{0};
  Status tol_status_{Status::Ok};  // the touch tolerance's verdict, fixed at construction
  Status status_{Status::Ok};      // sticky: first refusal since construction or clear()
  BoundingSphere<S> overall_{};
  BoundingSphere<S> clusters_[kMaxObstacleClusters]{};
  BoundingSphere<S> groups_[kMaxObstacleGroups]{};
};

// Support-mapping view of one inflated obstacle, the B argument of gjk_distance/gjk_intersect.
template <class S>
struct ObstacleView {
  const ObstacleSet<S>* set;
  std::size_t index;
  Vec3<S> support(const Vec3<S>& d) const { return set->support(index, d); }
  Vec3<S> center() const { return set->center(index); }
};

}  // namespace dz
