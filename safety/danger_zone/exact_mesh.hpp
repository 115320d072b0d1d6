// Representation (c): the paper's "almost exact" non-convex boundary mesh (Algorithm 1 with
// CONVEX = false): N1 rings per cap, N2 mantle rings from the envelope of eq. (13), the contour
// rotated N3 times about the axis; vertex count 2 + N3 (2 N1 + N2), triangle list computed once
// at compile time (Fig. 6: isomorphic topology for every state; no run-time reconstruction).
// Conservative: the profile radii are Y = sqrt(F(x) + beta) / cos(pi/N3), F = squared exact
// cross-section radius, beta >= (longest cap chord)^2 / 4 (0 on the mantle); the mesh CONTAINS the exact
// zone (docs/geometry.md, section (c)). outward_bound() bounds how far vertices lie outside it.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "safety/danger_zone/danger_zone.hpp"
#include "safety/danger_zone/dz_exact.hpp"
#include "safety/danger_zone/local_frame.hpp"
#include "safety/danger_zone/uv_topology.hpp"

namespace dz {

// WCET: build() is O(kVertices) with O(N1 + N3) trig calls and O(2 N1 + N2) square roots.
template <class S, std::size_t N1, std::size_t N2, std::size_t N3>
struct ExactMesh {
  static_assert(N1 >= 1 && N3 >= 6, "resolution too coarse");
  static constexpr std::size_t kRings = 2 * N1 + N2;
  using Topology = UvTopology<kRings, N3>;
  static constexpr std::size_t kVertices = Topology::kVertices;
  static constexpr std::size_t kTriangles = Topology::kTriangles;

  Vec3<S> vertex[kVertices];

  // z must be make_danger_zone(link, Tb, delta) (checked: a mismatch is InvalidArgument).
  Status build(const DangerZone<S>& z, const LinkState<S>& link, S Tb, S delta);
  static const std::uint16_t (&triangles())[kTriangles][3] { return UvTable<kRings, N3>::kTable.t; }
  // Every vertex lies within this distance of the exact zone.
  S outward_bound() const { return outward_; }
  // beta of the chordal bound (m^2) and the rotational factor 1/cos(pi/N3) used.
  S beta() const { return beta_; }
  bool built() const { return built_; }
  // Convenience for convex-hull style users (a support mapping of the mesh's convex hull).
  Vec3<S> support(const Vec3<S>& d) const { return vertex[argmax_dot(vertex, kVertices, d)]; }
  Vec3<S> center() const { return S(0.5) * (vertex[0] + vertex[kVertices - 1]); }

 private:
  S outward_{0}, beta_{0};
  bool built_{false};
};

template <class S, std::size_t N1, std::size_t N2, std::size_t N3>
Status ExactMesh<S, N1, N2, N3>::build(const DangerZone<S>& z, const LinkState<S>& link, S Tb,
                                        S delta) {
  built_ = false;
  const Status zs = z.validate();
  if (zs != Status::Ok) return zs;
  ExactDz<S> e;
  const Status es = make_exact_dz(link, Tb, delta, e);
  if (es != Status::Ok) return es;
  const S scale = e.o_a.cwiseAbs().maxCoeff() + e.o_b.cwiseAbs().maxCoeff() + e.R_a() + e.R_b();
  if (!is_finite(scale)) return Status::NonFinite;
  const S tol = S(64) * eps<S>() * scale;  // two computations of the same zone
  if ((z.o_a - e.o_a).cwiseAbs().maxCoeff() > tol || (z.o_b - e.o_b).cwiseAbs().maxCoeff() > tol ||
      std::fabs(z.R_a - e.R_a()) > tol || std::fabs(z.R_b - e.R_b()) > tol)
    return Status::InvalidArgument;

  Vec3<S> n = Vec3<S>::UnitZ();
  if (e.L <= S(16) * eps<S>() * scale) {
    // L = 0 (or a rounding residue): B(o_s,R_s) is inside B(o_a, max(R_a,R_b) + L).
    const S r = max_num(e.R_a(), e.R_b()) + e.L;
    e.o_b = e.o_a;
    e.A = r * r;
    e.B = e.C = e.L = S(0);
  } else {
    n = (e.o_b - e.o_a) / e.L;
  }
  const LocalFrame<S> f = local_frame(n);
  const S L = e.L, Ra = e.R_a(), Rb = e.R_b();
  const S pos_eps = S(8) * eps<S>() * scale;  // rounding of the vertex coordinates
  S x[kRings], F[kRings];

  if (!(Ra > S(0)) && !(Rb > S(0))) {
    // Zero velocity (R_s = 0 for all s): DZ is the segment; every vertex collapses onto it.
    for (std::size_t m = 0; m < kRings; ++m) x[m] = L * S(m + 1) / S(kRings + 1);  // bound: kRings
    vertex[0] = e.o_a;
    for (std::size_t m = 0; m < kRings; ++m)        // bound: kRings
      for (std::size_t j = 0; j < N3; ++j)          // bound: N3
        vertex[1 + m * N3 + j] = e.o_a + x[m] * n;
    vertex[kVertices - 1] = e.o_b;
    outward_ = beta_ = S(0);
    built_ = true;
    return Status::Ok;
  }

  // Sample positions x along the axis (any non-decreasing choice is conservative; this one
  // follows Algorithm 1: cap a by angle, mantle by eq. 13, cap b by angle).
  S c_a = S(0), r_a = Ra, c_b = L, r_b = Rb, xj_a, xj_b;
  const bool env = e.envelope_valid();
  if (env) {                      // eq. 13 valid for all s: junctions are the envelope ends
    S y;
    e.envelope(S(0), xj_a, y);
    e.envelope(S(1), xj_b, y);
  } else if (Ra >= Rb + L) {      // B_a contains B_b: both caps on B_a
    c_b = S(0); r_b = Ra; xj_a = xj_b = S(0);
  } else if (Rb >= Ra + L) {      // B_b contains B_a: both caps on B_b
    c_a = L; r_a = Rb; xj_a = xj_b = L;
  } else {                        // DZ = B_a U B_b, crease on the intersection circle
    xj_a = xj_b = (Ra * Ra - Rb * Rb + L * L) / (S(2) * L);
  }
  auto clamp1 = [](S v) { return max_num(S(-1), min_num(S(1), v)); };
  const S psi_a = r_a > S(0) ? std::acos(clamp1((c_a - xj_a) / r_a)) : S(0);
  const S psi_b = r_b > S(0) ? std::acos(clamp1((xj_b - c_b) / r_b)) : S(0);
  const S ring_den = S(N1) - S(0.3);  // first ring at 0.7 of a step: shorter pole chord
  for (std::size_t k = 0; k < N1; ++k) {  // bound: N1
    const S frac = (S(k + 1) - S(0.3)) / ring_den;
    x[k] = c_a - r_a * std::cos(psi_a * frac);
    x[kRings - 1 - k] = c_b + r_b * std::cos(psi_b * frac);
  }
  for (std::size_t j = 0; j < N2; ++j) {  // bound: N2
    S xe = xj_a, y;
    if (env) e.envelope(S(j + 1) / S(N2 + 1), xe, y);  // eq. 13
    x[N1 + j] = xe;
  }
  const S x_min = min_num(-Ra, L - Rb), x_max = max_num(Ra, L + Rb);
  x[0] = max_num(x[0], x_min);
  for (std::size_t m = 1; m < kRings; ++m) x[m] = max_num(x[m], x[m - 1]);  // bound: kRings
  x[kRings - 1] = min_num(x[kRings - 1], x_max);
  for (std::size_t m = 0; m + 1 < kRings; ++m) x[m] = min_num(x[m], x[kRings - 1]);  // bound: kRings

  // Chordal bound (docs/geometry.md, section c), per chain. Cap chains (pole .. junction ring):
  // F'' >= -2 there, so beta_cap >= (longest chord)^2 / 4 (interior chords from the un-inflated
  // profile, which bounds the inflated one; pole chords from a closed form). Mantle segments
  // (eq. 13 valid): sqrt(F) is convex in x there, chords lie outside, no inflation needed.
  S s_star;
  for (std::size_t m = 0; m < kRings; ++m) F[m] = max_num(S(0), e.profile_sq(x[m], s_star));  // bound: kRings
  auto chord_beta = [&](std::size_t m) {  // segment m -> m + 1
    const S dx = x[m + 1] - x[m], dy = std::sqrt(F[m + 1]) - std::sqrt(F[m]);
    return S(0.25) * (dx * dx + dy * dy);
  };
  auto pole_beta = [&](S D, S F0) {
    const S zz = S(0.5) * (D + std::sqrt(S(3) * D * D + S(2) * F0));
    return zz * zz;
  };
  S beta_a = pole_beta(x[0] - x_min + pos_eps, F[0]);
  S beta_b = pole_beta(x_max - x[kRings - 1] + pos_eps, F[kRings - 1]);
  for (std::size_t k = 0; k + 1 < N1; ++k) {  // bound: N1 - 1 segments per cap
    beta_a = max_num(beta_a, chord_beta(k));
    beta_b = max_num(beta_b, chord_beta(kRings - 2 - k));
  }
  if (!env) {  // crease / containment: the mantle rings sit on the cap chains' junction
    beta_a = beta_b = max_num(beta_a, beta_b);
  }
  const S sc = L + Ra + Rb;
  const S beta_r = S(32) * eps<S>() * sc * sc;  // rounding of F
  beta_a += beta_r;
  beta_b += beta_r;
  beta_ = max_num(beta_a, beta_b);

  const S crot = std::cos(kPi<S> / S(N3));
  Vec3<S> radial[N3];
  for (std::size_t j = 0; j < N3; ++j) {  // bound: N3
    const S th = S(2) * kPi<S> * S(j) / S(N3);
    radial[j] = std::cos(th) * f.s + std::sin(th) * f.t;
  }
  const S xpa = min_num(-std::sqrt(Ra * Ra + beta_a), L - std::sqrt(Rb * Rb + beta_a)) - pos_eps;
  const S xpb = max_num(std::sqrt(Ra * Ra + beta_b), L + std::sqrt(Rb * Rb + beta_b)) + pos_eps;
  vertex[0] = e.o_a + xpa * n;
  vertex[kVertices - 1] = e.o_a + xpb * n;
  // Distance bound of a pole: to the nearer end ball.
  S out = min_num(std::fabs(xpa) - Ra, std::fabs(xpa - L) - Rb);
  out = max_num(out, min_num(std::fabs(xpb) - Ra, std::fabs(xpb - L) - Rb));
  for (std::size_t m = 0; m < kRings; ++m) {  // bound: kRings
    const S b = m < N1 ? beta_a : (m >= N1 + N2 ? beta_b : (env ? beta_r : beta_a));
    const S Y = std::sqrt(F[m] + b) / crot + pos_eps;
    for (std::size_t j = 0; j < N3; ++j) vertex[1 + m * N3 + j] = e.o_a + x[m] * n + Y * radial[j];  // bound: N3
    // Distance of this ring to the ball of its maximiser s*: sqrt((x - s*L)^2 + Y^2) - R_{s*}.
    e.profile_sq(x[m], s_star);
    const S dxs = x[m] - s_star * L;
    out = max_num(out, std::sqrt(dxs * dxs + Y * Y) - e.R(s_star));
  }
  outward_ = out + pos_eps;
  for (std::size_t i = 0; i < kVertices; ++i)  // bound: kVertices
    if (!is_finite(vertex[i])) return Status::NonFinite;
  built_ = true;
  return Status::Ok;
}

// Default resolution: N1 = 6, N2 = 8, N3 = 20 -> 402 vertices, 800 triangles.
template <class S>
using ExactMeshDefault = ExactMesh<S, 6, 8, 20>;

}  // namespace dz
