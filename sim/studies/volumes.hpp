// Closed-form volumes of the danger zones (Part II, Table III), double, header-only (the tests
// use them): the round cone (a) conv(B(o_a,R_a) U B(o_b,R_b)), the exact zone of eq. 11 as a
// solid of revolution V = pi * integral F+(x) dx (F is one quadratic per piece, so Simpson's rule
// on the pieces is exact), and the capsule of the Scalera reconstruction.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>

#include <Eigen/Geometry>

#include "safety/danger_zone/danger_zone.hpp"
#include "safety/danger_zone/dz_exact.hpp"

namespace dz::sim {

constexpr double kPiD = 3.14159265358979323846;

inline double ball_volume(double r) { return 4.0 / 3.0 * kPiD * r * r * r; }
inline double capsule_volume(double L, double r) { return kPiD * r * r * L + ball_volume(r); }

// Volume of conv(B(o_a,R_a) U B(o_b,R_b)): two spherical caps + the frustum of the tangent cone.
inline double round_cone_volume(const DangerZone<double>& z) {
  const double L = (z.o_b - z.o_a).norm(), Ra = z.R_a, Rb = z.R_b;
  if (std::fabs(Ra - Rb) >= L) return ball_volume(std::fmax(Ra, Rb));
  const double sp = (Ra - Rb) / L, cp2 = 1.0 - sp * sp;
  auto cap = [](double R, double h) { return kPiD * h * h * (3.0 * R - h) / 3.0; };
  const double ha = Ra * (1.0 + sp), hb = Rb * (1.0 - sp);
  const double H = L * cp2, ra = Ra * std::sqrt(cp2), rb = Rb * std::sqrt(cp2);
  return cap(Ra, ha) + cap(Rb, hb) + kPiD * H * (ra * ra + ra * rb + rb * rb) / 3.0;
}

// pi * integral of F+(x) over [x_min, x_max], split where F changes formula.
inline double exact_dz_volume(const ExactDz<double>& e) {
  const double L = e.L, Ra = e.R_a(), Rb = e.R_b();
  const double x_min = std::fmin(-Ra, L - Rb), x_max = std::fmax(Ra, L + Rb);
  double br[6] = {x_min, x_max, x_min, x_min, x_min, x_min};
  int nb = 2;
  if (L > 0) {
    if (e.envelope_valid()) {
      br[nb++] = -e.B / L;                // x(0) of eq. 13
      br[nb++] = L - (e.B + e.C) / L;     // x(1)
    } else {
      br[nb++] = (Ra * Ra - Rb * Rb + L * L) / (2.0 * L);  // crease of B_a U B_b
    }
  }
  for (int i = 0; i < nb; ++i) br[i] = std::clamp(br[i], x_min, x_max);
  std::sort(br, br + nb);
  double v = 0;
  for (int i = 0; i + 1 < nb; ++i) {
    const double a = br[i], b = br[i + 1];
    if (!(b > a)) continue;
    constexpr int kSub = 8;  // composite Simpson (exact for the quadratic pieces)
    const double h = (b - a) / kSub;
    double sum = 0;
    for (int k = 0; k <= 2 * kSub; ++k) {
      const double x = a + 0.5 * h * k;
      double s_star;
      const double f = std::fmax(0.0, e.profile_sq(x, s_star));
      sum += f * (k == 0 || k == 2 * kSub ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0));
    }
    v += sum * (0.5 * h) / 3.0;
  }
  return kPiD * v;
}

// Signed volume enclosed by a closed triangle mesh (divergence theorem); Mesh has kVertices,
// kTriangles, vertex[] and triangles() (SampledHull200, ExactMeshDefault).
template <class Mesh>
double mesh_volume(const Mesh& m) {
  const auto& tri = Mesh::triangles();
  double v = 0;
  for (std::size_t f = 0; f < Mesh::kTriangles; ++f) {
    const Vec3<double> a = m.vertex[tri[f][0]].template cast<double>();
    const Vec3<double> b = m.vertex[tri[f][1]].template cast<double>();
    const Vec3<double> c = m.vertex[tri[f][2]].template cast<double>();
    v += a.dot(b.cross(c));
  }
  return v / 6.0;
}

}  // namespace dz::sim
