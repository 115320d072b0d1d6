// Shared helpers of the danger-zone tests: random link states (with the degenerate cases mixed
// in), support functions, points ON the exact zone (spheres B(o_s, R_s) and eq. 13 envelope).
#pragma once
#include <cmath>
#include <cstdint>
#include <random>

#include <Eigen/Geometry>

#include "safety/danger_zone/danger_zone.hpp"
#include "safety/danger_zone/local_frame.hpp"
#include "sim/studies/volumes.hpp"

namespace dzt {

// Work scale of the property tests. Release (what CI times) runs the full counts (>= 10^4 random
// states); an unoptimised Debug build of fixed-size Eigen is ~100x slower, so it runs 1/25.
#ifdef NDEBUG
constexpr int kWorkDivisor = 1;
#else
constexpr int kWorkDivisor = 25;
#endif
constexpr int scaled(int n) { return n / kWorkDivisor > 0 ? n / kWorkDivisor : 1; }

using V3 = dz::Vec3<double>;

struct Case {
  dz::LinkState<double> link;
  double Tb{0.2823};
  double delta{1.0};
  int kind{0};  // which generator produced it (for diagnostics)
};

inline V3 rand_in_ball(std::mt19937_64& g, double r) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 64; ++i) {  // rejection sampling (bounded)
    V3 p(u(g), u(g), u(g));
    if (p.squaredNorm() <= 1.0) return r * p;
  }
  return V3::Zero();
}

inline V3 rand_unit(std::mt19937_64& g) {
  std::normal_distribution<double> nd(0.0, 1.0);
  V3 p(nd(g), nd(g), nd(g));
  const double n = p.norm();
  return n > 0 ? V3(p / n) : V3::UnitX();
}

constexpr int kKinds = 10;

// Random states: r in a 1.5 m ball, |v| <= 3 m/s, Tb in [0.05, 0.5], delta mostly 1; the
// kinds 1..9 are the degenerate cases of the brief.
inline Case random_case(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Case c;
  c.Tb = 0.05 + 0.45 * u01(g);
  c.delta = u01(g) < 0.8 ? 1.0 : u01(g);
  auto& l = c.link;
  l.r_a = rand_in_ball(g, 1.5);
  l.r_b = rand_in_ball(g, 1.5);
  l.v_a = rand_in_ball(g, 3.0);
  l.v_b = rand_in_ball(g, 3.0);
  const double p = u01(g);
  c.kind = p < 0.55 ? 0 : 1 + static_cast<int>((p - 0.55) / 0.05);
  switch (c.kind) {
    case 1: l.v_a = V3::Zero(); break;                                    // static end a
    case 2: l.v_a = l.v_b = V3::Zero(); break;                            // zero velocity
    case 3: l.r_b = l.r_a; break;                                         // zero-length link
    case 4: l.r_b = l.r_a; l.v_b = l.v_a; break;                          // single ball
    case 5: {                                                              // b contains a
      l.v_b = 3.0 * rand_unit(g);
      const double k = 0.5 * c.Tb * c.delta;
      l.r_a = l.r_b + k * l.v_b + 0.3 * k * 3.0 * rand_unit(g);
      l.v_a = 0.1 * l.v_a;
      break;
    }
    case 6: l.r_b = l.r_a + V3(0.3 + u01(g), 0, 0); l.v_b = l.v_a; break;  // axis parallel to x
    case 7: l.v_b = -l.v_a; break;                                        // R_s = 0 mid-link
    case 8: l.r_b = l.r_a + 0.05 * rand_unit(g); break;                   // short link, fast
    case 9: l.v_b = l.v_a + 0.01 * rand_unit(g); break;                   // near-translation
    default: break;
  }
  return c;
}

// Exact analytic support value of the round cone h(u) for unit u.
inline double h_round_cone(const dz::DangerZone<double>& z, const V3& u) {
  return std::fmax(z.o_a.dot(u) + z.R_a, z.o_b.dot(u) + z.R_b);
}

// o_s and R_s (eqs. 11-12), computed directly from the link state (independent of the code
// under test).
inline V3 o_s(const Case& c, double s) {
  const double k = 0.5 * c.Tb * c.delta;
  return c.link.r(s) + k * c.link.v(s);
}
inline double R_s(const Case& c, double s) { return 0.5 * c.Tb * c.delta * c.link.v(s).norm(); }

// Solid angle of triangle (a, b, c) seen from p (van Oosterom & Strackee).
inline double solid_angle(const V3& a0, const V3& b0, const V3& c0, const V3& p) {
  const V3 a = a0 - p, b = b0 - p, c = c0 - p;
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double num = a.dot(b.cross(c));
  const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(num, den);
}

template <class Mesh>
double winding_number(const Mesh& m, const V3& p) {
  const auto& tri = Mesh::triangles();
  double w = 0;
  for (std::size_t f = 0; f < Mesh::kTriangles; ++f) {
    w += solid_angle(m.vertex[tri[f][0]].template cast<double>(),
                     m.vertex[tri[f][1]].template cast<double>(),
                     m.vertex[tri[f][2]].template cast<double>(), p);
  }
  return w / (4.0 * dz::kPi<double>);
}

template <class Mesh>
double support_value(const Mesh& m, const V3& d) {
  double best = -HUGE_VAL;
  for (std::size_t i = 0; i < Mesh::kVertices; ++i)
    best = std::fmax(best, d.dot(m.vertex[i].template cast<double>()));
  return best;
}

// Signed volume enclosed by a closed triangle mesh (shared with the studies).
using dz::sim::mesh_volume;

}  // namespace dzt
