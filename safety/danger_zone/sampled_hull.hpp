// Representation (b): the paper's sampled convex hull (Algorithm 1 with CONVEX = true), made
// conservative. Vertices sample the two spherical caps of the round cone conv(B_a U B_b); each
// cap extends to its tangency circle (latitude phi, sin(phi) = (R_a - R_b)/L), so cap a + cone
// band + cap b is a closed convex polytope with a fixed UV topology (uv_topology.hpp). The
// sample radii are pushed outwards by eps_c = max over caps of (rho - 1) R, with the
// circumscription factor rho = 1/(cos(dlat/2) + cos(dlon/2) - 1), so that conv(vertices)
// CONTAINS conv(B_a U B_b) (proof: docs/geometry.md, section 3).
// Degenerate cases: one ball containing the other (all samples on the bigger ball), L = 0
// (a single ball), R = 0 (samples collapse onto o_a / o_b: the zone is the segment).
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "safety/core/trig.hpp"
#include "safety/danger_zone/danger_zone.hpp"
#include "safety/danger_zone/local_frame.hpp"
#include "safety/danger_zone/uv_topology.hpp"

namespace dz {

// Lower bound on cos(gamma), gamma = largest angle from a direction inside a latitude-longitude
// cell (steps dlat, dlon) to the nearest cell corner: cos(gamma) >= cos(dlat/2) + cos(dlon/2) - 1.
template <class S>
inline S cell_cos_bound(S dlat, S dlon) {
  return core_cos(S(0.5) * dlat) + core_cos(S(0.5) * dlon) - S(1);
}

// Relative rounding margin added to every sample radius (covers trig/sum rounding).
template <class S>
constexpr S kHullRoundingUlps = S(16);

// Rings = latitude rings per cap (pole excluded), Sectors = longitudes. V = 2 + 2*Rings*Sectors.
// WCET: build() is O(kVertices) with 2*Rings + Sectors + 2 trig calls; support() scans kVertices.
template <class S, std::size_t Rings, std::size_t Sectors>
struct SampledHull {
  static_assert(Rings >= 2 && Sectors >= 6, "resolution too coarse for the circumscription bound");
  using Topology = UvTopology<2 * Rings, Sectors>;
  static constexpr std::size_t kRings = Rings;
  static constexpr std::size_t kSectors = Sectors;
  static constexpr std::size_t kVertices = Topology::kVertices;
  static constexpr std::size_t kTriangles = Topology::kTriangles;

  Vec3<S> vertex[kVertices];

  // O(kVertices), no allocation. On error the hull is left in a safe "empty" state (built() false).
  Status build(const DangerZone<S>& z);

  Vec3<S> support(const Vec3<S>& d) const { return vertex[argmax_dot(vertex, kVertices, d)]; }
  Vec3<S> center() const { return center_; }
  // Vertex-list interface of GJK's packed support (safety/gjk/support.hpp); 0 when not built.
  static constexpr std::size_t kHullCapacity = kVertices;
  const Vec3<S>* hull_vertices() const { return vertex; }
  std::size_t hull_vertex_count() const { return built_ ? kVertices : 0; }
  BoundingSphere<S> bounding_sphere() const { return bsphere_; }
  static const std::uint16_t (&triangles())[kTriangles][3] {
    return UvTable<2 * Rings, Sectors>::kTable.t;
  }
  bool built() const { return built_; }
  // Circumscription factors actually used for cap a / cap b (>= 1).
  S rho_a() const { return rho_a_; }
  S rho_b() const { return rho_b_; }
  // Every point of the polytope is within this distance of conv(B_a U B_b).
  S outward_bound() const { return outward_; }
  // Worst-case factor of this resolution (a cap spanning the full latitude range pi).
  static S worst_case_rho() {
    return S(1) / cell_cos_bound(kPi<S> / S(Rings), S(2) * kPi<S> / S(Sectors));
  }

 private:
  Vec3<S> center_{Vec3<S>::Zero()};
  BoundingSphere<S> bsphere_{};
  S rho_a_{1}, rho_b_{1}, outward_{0};
  bool built_{false};
};

template <class S, std::size_t Rings, std::size_t Sectors>
Status SampledHull<S, Rings, Sectors>::build(const DangerZone<S>& z) {
  built_ = false;
  const Status st = z.validate();
  if (st != Status::Ok) return st;
  const Vec3<S> axis = z.o_b - z.o_a;
  const S L = axis.norm();
  const S scale = z.o_a.cwiseAbs().maxCoeff() + z.o_b.cwiseAbs().maxCoeff() + z.R_a + z.R_b;
  if (!is_finite(L) || !is_finite(scale)) return Status::NonFinite;  // overflow

  Vec3<S> ca = z.o_a, cb = z.o_b, n = Vec3<S>::UnitZ();
  S Ra = z.R_a, Rb = z.R_b, sin_phi = S(0), extra = S(0);
  if (L <= S(16) * eps<S>() * scale) {
    // L = 0 (zero-length link or rounding residue): one ball around the midpoint holds both.
    ca = cb = S(0.5) * (z.o_a + z.o_b);
    Ra = Rb = max_num(z.R_a, z.R_b) + S(0.5) * L;
    extra = L;  // a point of that ball is within L of the bigger end ball
  } else {
    n = axis / L;
    if (std::fabs(Ra - Rb) >= L) {  // one ball contains the other: sample the bigger one only
      const bool a_big = Ra >= Rb;
      ca = cb = a_big ? z.o_a : z.o_b;
      Ra = Rb = a_big ? z.R_a : z.R_b;
    } else {
      sin_phi = (Ra - Rb) / L;  // tangency latitude of the cone band
    }
  }
  const LocalFrame<S> f = local_frame(n);
  const S half_pi = S(0.5) * kPi<S>;
  const S phi = core_asin(max_num(S(-1), min_num(S(1), sin_phi)));
  const S dlat_a = (phi + half_pi) / S(Rings);
  const S dlat_b = (half_pi - phi) / S(Rings);
  const S dlon = S(2) * kPi<S> / S(Sectors);
  const S ca_bound = cell_cos_bound(dlat_a, dlon);
  const S cb_bound = cell_cos_bound(dlat_b, dlon);
  if (!(ca_bound > S(0)) || !(cb_bound > S(0))) return Status::Degenerate;  // unreachable
  rho_a_ = S(1) / ca_bound;
  rho_b_ = S(1) / cb_bound;
  const S ulps = kHullRoundingUlps<S> * eps<S>();
  // Additive inflation eps_c = max((rho_a - 1) R_a, (rho_b - 1) R_b): the samples lie ON the round
  // cone of radii R + eps_c, which has the same tangency latitude phi, so the polytope is an
  // inscribed, convex polytope of it, and it contains the original cone (docs section 3).
  // Exactly the centres when R_a = R_b = 0.
  const bool any_r = Ra > S(0) || Rb > S(0);
  const S infl = any_r ? max_num((rho_a_ - S(1)) * Ra, (rho_b_ - S(1)) * Rb) * (S(1) + ulps) +
                             ulps * scale
                       : S(0);
  const S ra = Ra + infl;
  const S rb = Rb + infl;

  Vec3<S> radial[Sectors];
  for (std::size_t j = 0; j < Sectors; ++j) {  // bound: Sectors
    const S th = dlon * S(j);
    radial[j] = core_cos(th) * f.s + core_sin(th) * f.t;
  }
  vertex[0] = ca - ra * f.n;  // pole a (latitude -pi/2)
  for (std::size_t m = 0; m < 2 * Rings; ++m) {  // bound: 2 * Rings
    const bool on_a = m < Rings;
    const S lat = on_a ? -half_pi + dlat_a * S(m + 1) : half_pi - dlat_b * S(2 * Rings - m);
    S sl, cl;
    core_sin_cos(lat, sl, cl);
    const Vec3<S>& c = on_a ? ca : cb;
    const S r = on_a ? ra : rb;
    for (std::size_t j = 0; j < Sectors; ++j) {  // bound: Sectors
      vertex[1 + m * Sectors + j] = c + r * (sl * f.n + cl * radial[j]);
    }
  }
  vertex[kVertices - 1] = cb + rb * f.n;  // pole b (latitude +pi/2)

  center_ = S(0.5) * (z.o_a + z.o_b);
  S rmax = S(0);
  for (std::size_t i = 0; i < kVertices; ++i) {  // bound: kVertices
    rmax = max_num(rmax, (vertex[i] - center_).norm());
  }
  bsphere_ = {center_, rmax * (S(1) + ulps)};
  outward_ = infl + extra + (any_r ? ulps * scale : S(0));  // R = 0: vertices are o_a, o_b
  for (std::size_t i = 0; i < kVertices; ++i) {  // bound: kVertices
    if (!is_finite(vertex[i])) return Status::NonFinite;
  }
  built_ = true;
  return Status::Ok;
}

// Paper's experiment: "ca. 200 points, ca. 400 triangles": 5 rings x 20 sectors per cap
// -> 202 vertices, 400 triangles (dlat = dlon = 18 deg for phi = 0).
template <class S>
using SampledHull200 = SampledHull<S, 5, 20>;
// Table II: 435 vertices. V = 2 + 2*Rings*Sectors is even, so 435 is impossible; nearest is
// 434 = 2 + 2*8*27 (864 triangles; dlat = 11.25 deg, dlon = 13.3 deg for phi = 0).
template <class S>
using SampledHull435 = SampledHull<S, 8, 27>;

}  // namespace dz
