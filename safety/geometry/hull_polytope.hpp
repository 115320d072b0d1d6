// Convex polytope with a precomputed hull topology (hull_topology.hpp): its support climbs the
// vertex graph instead of scanning every vertex. Immutable once built (the vertices are private,
// so the topology cannot go stale).
//
// Climb (support_from): from a start vertex, move to the neighbour with the largest d.w while it
// increases; at a local maximum v accept v only with a certified margin,
//   max_w fl(d.w) < fl(d.v) - kHullClimbMargin * eps * (|d_x| + |d_y| + |d_z|) * M - min,
// M = the largest |coordinate| of the vertices: each fl(d.x) errs by at most gamma_3 |d|_1 M, so the
// margin (8 eps against the 3.5 eps the two dot products and the margin's own rounding need)
// proves d.(w - v) < 0 exactly for every neighbour, hence (topology verified) v is the exact
// maximiser of d.x over the polytope. Every other outcome (a near tie at the top, NaN, or more
// than kHullClimbBudget(n) neighbour evaluations) falls back to the exact scan of
// ConvexPolytope::support, so the answer is either the exact maximiser or the scan's vertex: the
// two differ only where two vertices' rounded d.x are within rounding of each other.
// Cost per call: at most kHullClimbBudget(n) = n neighbour dot products plus, on the fallback, the
// n-vertex scan (docs/gjk.md, "Hull topology"); typically a few vertex degrees.
#pragma once
#include <cstddef>
#include <cstdint>

#include "safety/core/capacities.hpp"
#include "safety/core/status.hpp"
#include "safety/core/vec.hpp"
#include "safety/geometry/hull_topology.hpp"
#include "safety/geometry/shapes.hpp"

namespace dz {

inline constexpr double kHullClimbMargin = 8.0;  // in units of eps, see above
// Neighbour evaluations a climb may spend before it falls back to the scan: n.
constexpr std::size_t kHullClimbBudget(std::size_t n) { return n; }

template <class S, std::size_t Capacity = kMaxPolytopeVertices>
class HullPolytope {
 public:
  static constexpr std::size_t kCapacity = Capacity;

  // Copies p and builds its topology. Ok: the climb is available (climbing()); Degenerate: the
  // polytope is usable with the exact scan only; other statuses: p itself is invalid (then
  // support() answers NaN points, i.e. GJK reads collision).
  Status build(const ConvexPolytope<S, Capacity>& p, HullBuildWorkspace<Capacity>& ws) {
    ok_ = false;
    topo_.valid = false;
    const Status st = p.validate();
    if (st != Status::Ok) return st;
    poly_ = p;
    center_ = poly_.center();
    S m = S(0);
    for (std::size_t i = 0; i < poly_.n; ++i)  // bound: n <= Capacity
      m = max_num(m, poly_.v[i].template lpNorm<Eigen::Infinity>());
    max_abs_ = m;
    ok_ = true;
    // Start table: the extreme vertex along each signed axis and each octant diagonal (exact
    // scans), so that a climb begins a step or two from its answer.
    for (std::size_t k = 0; k < 6; ++k) {  // bound: 6 signed axes
      Vec3<S> u = Vec3<S>::Zero();
      u[static_cast<Eigen::Index>(k / 2)] = (k % 2) != 0 ? S(-1) : S(1);
      axis_start_[k] = static_cast<std::uint16_t>(argmax_dot(poly_.v, poly_.n, u));
    }
    for (std::size_t k = 0; k < 8; ++k) {  // bound: 8 octants
      const Vec3<S> u((k & 1u) != 0 ? S(-1) : S(1), (k & 2u) != 0 ? S(-1) : S(1),
                      (k & 4u) != 0 ? S(-1) : S(1));
      octant_start_[k] = static_cast<std::uint16_t>(argmax_dot(poly_.v, poly_.n, u));
    }
    if (poly_.n < 4) return Status::Degenerate;
    return build_hull_topology(poly_.v, poly_.n, ws, topo_);
  }

  bool valid() const { return ok_; }
  bool climbing() const { return ok_ && topo_.valid; }
  std::size_t size() const { return ok_ ? poly_.n : 0; }
  const Vec3<S>& vertex(std::size_t i) const { return poly_.v[i]; }
  const HullTopology<Capacity>& topology() const { return topo_; }
  std::size_t start_vertex() const { return topo_.start; }

  Vec3<S> support(const Vec3<S>& d) const {
    std::size_t hint = topo_.start;
    return support_from(d, hint);
  }
  // Support from a start vertex; hint receives the answer's index (the next call's start).
  Vec3<S> support_from(const Vec3<S>& d, std::size_t& hint) const {
    if (!ok_) return nan_point();
    hint = climbing() ? climb(d, hint < poly_.n ? hint : topo_.start) : argmax_dot(poly_.v, poly_.n, d);
    return poly_.v[hint];
  }
  Vec3<S> center() const { return ok_ ? center_ : nan_point(); }
  BoundingSphere<S> bounding_sphere() const { return poly_.bounding_sphere(); }
  Status validate() const { return ok_ ? Status::Ok : Status::InvalidArgument; }

 private:
  static Vec3<S> nan_point() {
    const S q = std::numeric_limits<S>::quiet_NaN();
    return Vec3<S>(q, q, q);
  }

  // The best of the hint, the octant's and the dominant axis's extreme vertex (three independent
  // loads instead of a chain of dependent steps).
  std::size_t start_for(const Vec3<S>& d, std::size_t hint, S& t) const {
    const S ax = std::fabs(d.x()), ay = std::fabs(d.y()), az = std::fabs(d.z());
    const std::size_t dom = ax >= ay ? (ax >= az ? 0u : 2u) : (ay >= az ? 1u : 2u);
    const std::size_t a = axis_start_[2 * dom + (d[static_cast<Eigen::Index>(dom)] < S(0) ? 1u : 0u)];
    const std::size_t o = octant_start_[(d.x() < S(0) ? 1u : 0u) | (d.y() < S(0) ? 2u : 0u) |
                                        (d.z() < S(0) ? 4u : 0u)];
    const S th = dot3(d, poly_.v[hint]), ta = dot3(d, poly_.v[a]), to = dot3(d, poly_.v[o]);
    std::size_t i = hint;
    t = th;
    if (ta > t) { i = a; t = ta; }
    if (to > t) { i = o; t = to; }
    return i;
  }

  std::size_t climb(const Vec3<S>& d, std::size_t hint) const {
    S t = S(0);
    std::size_t i = start_for(d, hint, t);
    if (topo_.first[i] == topo_.first[i + 1]) {  // an interior point (NaN d): restart
      i = topo_.start;
      t = dot3(d, poly_.v[i]);
    }
    std::size_t budget = kHullClimbBudget(poly_.n);
    for (std::size_t step = 0; step < poly_.n; ++step) {  // bound: n (d.v strictly increases)
      const std::size_t b = topo_.first[i], e = topo_.first[i + 1];
      if (e - b > budget) break;  // budget spent: the scan decides
      budget -= e - b;
      std::size_t best = i;
      S tb = -std::numeric_limits<S>::infinity();
      for (std::size_t k = b; k < e; ++k) {  // bound: the degree, within the budget
        const std::size_t j = topo_.nbr[k];
        const S tj = dot3(d, poly_.v[j]);
        if (tj > tb) { tb = tj; best = j; }
      }
      if (tb > t) {
        i = best;
        t = tb;
        continue;
      }
      const S l1 = (std::fabs(d.x()) + std::fabs(d.y())) + std::fabs(d.z());
      const S margin = S(kHullClimbMargin) * eps<S>() * l1 * max_abs_ + std::numeric_limits<S>::min();
      if (tb < t - margin) return i;  // certified: the exact maximiser (NaN: false)
      break;                          // near tie at the top: the scan decides
    }
    return argmax_dot(poly_.v, poly_.n, d);
  }

  ConvexPolytope<S, Capacity> poly_{};
  HullTopology<Capacity> topo_{};
  Vec3<S> center_{Vec3<S>::Zero()};
  S max_abs_{0};
  std::uint16_t axis_start_[6]{};
  std::uint16_t octant_start_[8]{};
  bool ok_{false};
};

}  // namespace dz
