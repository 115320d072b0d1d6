// Volumes for the Table III study (test side, double): the round cone (a) in closed form, the
// exact zone as a solid of revolution V = pi * integral F+(x) dx (F is one quadratic per piece,
// so Simpson's rule on the pieces is exact), and a Hammersley QMC estimate (docs/references.md).
#pragma once
#include <algorithm>
#include <cmath>

#include "safety/danger_zone/danger_zone.hpp"
#include "safety/danger_zone/dz_exact.hpp"
#include "dz_test_util.hpp"
#include "safety/danger_zone/local_frame.hpp"

namespace dzt {

constexpr double kPiD = dz::kPi<double>;

inline double ball_volume(double r) { return 4.0 / 3.0 * kPiD * r * r * r; }

// Volume of conv(B(o_a,R_a) U B(o_b,R_b)): two spherical caps + the frustum of the tangent cone.
inline double round_cone_volume(const dz::DangerZone<double>& z) {
  const double L = (z.o_b - z.o_a).norm(), Ra = z.R_a, Rb = z.R_b;
  if (std::fabs(Ra - Rb) >= L) return ball_volume(std::fmax(Ra, Rb));
  const double sp = (Ra - Rb) / L, cp2 = 1.0 - sp * sp;
  auto cap = [](double R, double h) { return kPiD * h * h * (3.0 * R - h) / 3.0; };
  const double ha = Ra * (1.0 + sp), hb = Rb * (1.0 - sp);
  const double H = L * cp2, ra = Ra * std::sqrt(cp2), rb = Rb * std::sqrt(cp2);
  return cap(Ra, ha) + cap(Rb, hb) + kPiD * H * (ra * ra + ra * rb + rb * rb) / 3.0;
}

// pi * integral of F+(x) over [x_min, x_max], split where F changes formula.
inline double exact_dz_volume(const dz::ExactDz<double>& e) {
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

inline double radical_inverse(unsigned k, unsigned base) {
  double inv = 1.0 / base, f = inv, r = 0;
  while (k > 0) {
    r += f * (k % base);
    k /= base;
    f *= inv;
  }
  return r;
}

// Hammersley QMC volume of {p : inside(p)} within the box [lo, hi] (docs/references.md).
template <class Inside>
double hammersley_volume(const V3& lo, const V3& hi, unsigned n, Inside inside) {
  unsigned count = 0;
  const V3 ext = hi - lo;
  for (unsigned k = 0; k < n; ++k) {
    const V3 u(static_cast<double>(k) / n, radical_inverse(k, 2), radical_inverse(k, 3));
    if (inside(V3(lo + u.cwiseProduct(ext)))) ++count;
  }
  return ext.prod() * count / n;
}

}  // namespace dzt
