// Precomputed hull topology of a point set: the vertex adjacency of its convex hull, which lets a
// support query climb from vertex to vertex instead of scanning every point (hull_polytope.hpp).
// Built once per polytope (incremental hull, O(n F) certified orientation tests), then verified
// from scratch: every face is a supporting plane with every other point strictly below it
// (orient3d_sign, certified in double), and every directed edge has its twin (a closed oriented
// surface, V - E + F = 2). A set that is not in strictly general position (four coplanar hull
// points, duplicates, fewer than four affinely independent points, or any orientation the double
// filter cannot certify) gets no topology (Status::Degenerate): its users keep the exact scan.
// Why the verified topology suffices for the climb: when every face plane supports the set with
// the other points strictly below, the cone at a hull vertex spanned by its edges contains the set,
// so a direction with d.(w - v) < 0 for every neighbour w of v has v as its unique maximiser.
// Bounds: C points, at most 2C - 4 faces and 6C - 12 directed edges (Euler), every loop below
// runs over those named capacities (docs/gjk.md, "Hull topology").
#pragma once
#include <cstddef>
#include <cstdint>

#include "safety/core/status.hpp"
#include "safety/core/vec.hpp"
#include "safety/geometry/orient3d.hpp"

namespace dz {

template <std::size_t C>
struct HullTopology {
  static_assert(C >= 4 && C <= 4096, "hull capacity");
  static constexpr std::size_t kMaxFaces = 2 * C - 4;
  static constexpr std::size_t kMaxArcs = 3 * kMaxFaces;  // directed edges = 2 E = 3 F
  std::uint16_t first[C + 1]{};  // neighbours of vertex i: nbr[first[i] .. first[i + 1])
  std::uint16_t nbr[kMaxArcs]{};
  std::uint16_t n{0};            // points the topology was built for (interior ones: no arcs)
  std::uint16_t start{0};        // a hull vertex (where a climb without a hint begins)
  bool valid{false};
};

// Scratch of the builder (the edge table is C x C): kept out of the shape, passed in by the caller.
template <std::size_t C>
struct HullBuildWorkspace {
  static constexpr std::size_t kMaxFaces = HullTopology<C>::kMaxFaces;
  std::uint16_t face[kMaxFaces][3];
  bool alive[kMaxFaces];
  bool visible[kMaxFaces];
  std::uint16_t free_slots[kMaxFaces];
  std::uint16_t edge_face[C * C];  // directed edge (a, b) -> 1 + face holding it, 0: none
  std::uint16_t horizon[HullTopology<C>::kMaxArcs][2];
};

namespace hull_detail {

template <class S>
inline Vec3<double> to_double(const Vec3<S>& v) {
  return Vec3<double>(static_cast<double>(v.x()), static_cast<double>(v.y()),
                      static_cast<double>(v.z()));
}

template <std::size_t C>
class Builder {
 public:
  Builder(const Vec3<double>* p, std::size_t n, HullBuildWorkspace<C>& ws) : p_(p), n_(n), ws_(ws) {}

  Status run(HullTopology<C>& out) {
    for (std::size_t i = 0; i < C * C; ++i) ws_.edge_face[i] = 0;  // bound: C^2
    for (std::size_t f = 0; f < kF; ++f) ws_.alive[f] = false;     // bound: kMaxFaces
    std::size_t t[4];
    if (!initial_tetrahedron(t)) return Status::Degenerate;
    const int s = orient3d_sign(p_[t[0]], p_[t[1]], p_[t[2]], p_[t[3]]);
    if (s == 0) return Status::Degenerate;
    if (s > 0) {  // make t3 lie below (t0, t1, t2): then these four faces point outwards
      const std::size_t x = t[1];
      t[1] = t[2];
      t[2] = x;
    }
    n_free_ = 0;
    for (std::size_t f = kF; f > 0; --f) ws_.free_slots[n_free_++] = static_cast<std::uint16_t>(f - 1);  // bound: kMaxFaces
    if (!add_face(t[0], t[1], t[2]) || !add_face(t[0], t[3], t[1]) || !add_face(t[1], t[3], t[2]) ||
        !add_face(t[2], t[3], t[0]))
      return Status::Degenerate;
    for (std::size_t i = 0; i < n_; ++i) {  // bound: n <= C
      if (i == t[0] || i == t[1] || i == t[2] || i == t[3]) continue;
      const Status st = insert(i);
      if (st != Status::Ok) return st;
    }
    return finish(out);
  }

 private:
  static constexpr std::size_t kF = HullTopology<C>::kMaxFaces;

  std::uint16_t& edge(std::size_t a, std::size_t b) { return ws_.edge_face[a * C + b]; }

  // Four affinely independent points, each chosen as the farthest from the previous ones' span.
  bool initial_tetrahedron(std::size_t* t) {
    t[0] = 0;
    double best = 0.0;
    t[1] = 0;
    for (std::size_t i = 1; i < n_; ++i) {  // bound: n <= C
      const double d = (p_[i] - p_[0]).squaredNorm();
      if (d > best) { best = d; t[1] = i; }
    }
    if (!(best > 0.0)) return false;
    best = 0.0;
    t[2] = 0;
    for (std::size_t i = 1; i < n_; ++i) {  // bound: n <= C
      const double d = (p_[t[1]] - p_[0]).cross(p_[i] - p_[0]).squaredNorm();
      if (d > best) { best = d; t[2] = i; }
    }
    if (!(best > 0.0)) return false;
    best = 0.0;
    t[3] = 0;
    const Vec3<double> nrm = (p_[t[1]] - p_[0]).cross(p_[t[2]] - p_[0]);
    for (std::size_t i = 1; i < n_; ++i) {  // bound: n <= C
      const double d = std::fabs(nrm.dot(p_[i] - p_[0]));
      if (d > best) { best = d; t[3] = i; }
    }
    return best > 0.0 && t[3] != t[1] && t[3] != t[2];
  }

  bool add_face(std::size_t a, std::size_t b, std::size_t c) {
    if (n_free_ == 0) return false;
    const std::uint16_t f = ws_.free_slots[--n_free_];
    const std::size_t v[3] = {a, b, c};
    for (std::size_t k = 0; k < 3; ++k) {  // bound: 3 edges
      std::uint16_t& e = edge(v[k], v[(k + 1) % 3]);
      if (e != 0) return false;  // the directed edge is taken: not a manifold
      e = static_cast<std::uint16_t>(f + 1);
      ws_.face[f][k] = static_cast<std::uint16_t>(v[k]);
    }
    ws_.alive[f] = true;
    return true;
  }

  void remove_face(std::size_t f) {
    for (std::size_t k = 0; k < 3; ++k) edge(ws_.face[f][k], ws_.face[f][(k + 1) % 3]) = 0;  // bound: 3
    ws_.alive[f] = false;
    ws_.free_slots[n_free_++] = static_cast<std::uint16_t>(f);
  }

  int side(std::size_t f, std::size_t i) const {
    return orient3d_sign(p_[ws_.face[f][0]], p_[ws_.face[f][1]], p_[ws_.face[f][2]], p_[i]);
  }

  Status insert(std::size_t i) {
    bool any = false;
    for (std::size_t f = 0; f < kF; ++f) {  // bound: kMaxFaces
      ws_.visible[f] = false;
      if (!ws_.alive[f]) continue;
      const int s = side(f, i);
      if (s == 0) return Status::Degenerate;  // coplanar or not certain: no topology
      ws_.visible[f] = s > 0;
      any = any || s > 0;
    }
    if (!any) return Status::Ok;  // strictly inside the current hull
    std::size_t nh = 0;
    for (std::size_t f = 0; f < kF; ++f) {  // bound: kMaxFaces
      if (!ws_.alive[f] || !ws_.visible[f]) continue;
      for (std::size_t k = 0; k < 3; ++k) {  // bound: 3 edges
        const std::size_t a = ws_.face[f][k], b = ws_.face[f][(k + 1) % 3];
        const std::uint16_t g = edge(b, a);
        if (g == 0) return Status::InternalMismatch;  // every edge has a twin
        if (ws_.visible[g - 1]) continue;
        if (nh >= HullTopology<C>::kMaxArcs) return Status::CapacityExceeded;
        ws_.horizon[nh][0] = static_cast<std::uint16_t>(a);
        ws_.horizon[nh][1] = static_cast<std::uint16_t>(b);
        ++nh;
      }
    }
    for (std::size_t f = 0; f < kF; ++f)  // bound: kMaxFaces
      if (ws_.alive[f] && ws_.visible[f]) remove_face(f);
    for (std::size_t h = 0; h < nh; ++h)  // bound: kMaxArcs
      if (!add_face(ws_.horizon[h][0], ws_.horizon[h][1], i)) return Status::Degenerate;
    return Status::Ok;
  }

  // Verify from scratch, then write the adjacency.
  Status finish(HullTopology<C>& out) {
    std::size_t faces = 0, arcs = 0;
    bool on_hull[C] = {};
    for (std::size_t f = 0; f < kF; ++f) {  // bound: kMaxFaces
      if (!ws_.alive[f]) continue;
      ++faces;
      for (std::size_t k = 0; k < 3; ++k) {  // bound: 3 edges
        const std::size_t a = ws_.face[f][k], b = ws_.face[f][(k + 1) % 3];
        on_hull[a] = true;
        if (edge(b, a) == 0) return Status::InternalMismatch;  // open surface
        ++arcs;
      }
      for (std::size_t i = 0; i < n_; ++i) {  // bound: n <= C
        if (i == ws_.face[f][0] || i == ws_.face[f][1] || i == ws_.face[f][2]) continue;
        if (side(f, i) != -1) return Status::Degenerate;  // not strictly below: no certificate
      }
    }
    std::size_t verts = 0;
    for (std::size_t i = 0; i < n_; ++i) verts += on_hull[i] ? 1u : 0u;  // bound: n <= C
    if (verts + faces != arcs / 2 + 2) return Status::InternalMismatch;  // Euler: V - E + F = 2
    // Adjacency in CSR form: the heads of the directed edges leaving each vertex.
    std::size_t k = 0;
    for (std::size_t a = 0; a < n_; ++a) {  // bound: n <= C
      out.first[a] = static_cast<std::uint16_t>(k);
      for (std::size_t b = 0; b < n_; ++b)  // bound: n <= C
        if (edge(a, b) != 0) {
          if (k >= HullTopology<C>::kMaxArcs) return Status::CapacityExceeded;
          out.nbr[k++] = static_cast<std::uint16_t>(b);
        }
    }
    for (std::size_t a = n_; a <= C; ++a) out.first[a] = static_cast<std::uint16_t>(k);  // bound: C + 1
    out.n = static_cast<std::uint16_t>(n_);
    out.start = ws_.face[first_alive()][0];
    out.valid = true;
    return Status::Ok;
  }

  std::size_t first_alive() const {
    for (std::size_t f = 0; f < kF; ++f)  // bound: kMaxFaces
      if (ws_.alive[f]) return f;
    return 0;
  }

  const Vec3<double>* p_;
  std::size_t n_;
  HullBuildWorkspace<C>& ws_;
  std::size_t n_free_{0};
};

}  // namespace hull_detail

// Builds the hull topology of v[0..n), 4 <= n <= C, finite. On any status but Ok, out.valid is
// false (callers keep the exact scan).
template <class S, std::size_t C>
Status build_hull_topology(const Vec3<S>* v, std::size_t n, HullBuildWorkspace<C>& ws,
                           HullTopology<C>& out) {
  out.valid = false;
  if (v == nullptr || n < 4 || n > C) return Status::InvalidArgument;
  Vec3<double> p[C];
  for (std::size_t i = 0; i < n; ++i) {  // bound: n <= C
    if (!is_finite(v[i])) return Status::NonFinite;
    p[i] = hull_detail::to_double(v[i]);
  }
  hull_detail::Builder<C> b(p, n, ws);
  const Status st = b.run(out);
  if (st != Status::Ok) out.valid = false;
  return st;
}

}  // namespace dz
