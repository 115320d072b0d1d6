// Brute-force references for the closed form (test-only, double precision): dense sampling of s
// with a golden-section polish around the best sample, then bisection in delta.
#pragma once
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include <Eigen/Geometry>

#include "safety/danger_zone/link_state.hpp"
#include "safety/search/braking.hpp"
#include "tests/search/draw3.hpp"

namespace dz {
namespace bf {

constexpr double kInf = std::numeric_limits<double>::infinity();

// inf over s in [0,1] with den(s) > 0 of num(s)/den(s), by sampling + golden polish.
inline double ratio_inf(const std::function<double(double)>& num,
                        const std::function<double(double)>& den, int samples = 4001) {
  auto f = [&](double s) {
    const double d = den(s);
    return d > 0 ? num(s) / d : kInf;
  };
  double best = kInf;
  int ib = -1;
  for (int i = 0; i < samples; ++i) {
    const double s = double(i) / double(samples - 1);
    const double v = f(s);
    if (v < best) { best = v; ib = i; }
  }
  if (ib < 0) return kInf;
  const double h = 1.0 / double(samples - 1);
  double a = std::fmax(0.0, (ib - 1) * h), b = std::fmin(1.0, (ib + 1) * h);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 100; ++it) {
    if (f1 < f2) { b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = f(x1); }
    else { a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = f(x2); }
  }
  return std::fmin(best, std::fmin(f1, f2));
}

// Largest delta in [0,1] with delta T_b(delta) <= K, by bisection (independent of the formula).
inline double delta_of(const BrakingLaw<double>& law, double K) {
  if (!(K > 0)) return 0.0;
  if (law.product(1.0) <= K) return 1.0;
  double lo = 0, hi = 1;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    (law.product(m) <= K ? lo : hi) = m;
  }
  return lo;
}

inline double point_K(const LinkState<double>& l, const Vec3<double>& ro) {
  return ratio_inf([&](double s) { return (ro - l.r(s)).squaredNorm(); },
                   [&](double s) { return (ro - l.r(s)).dot(l.v(s)); });
}

inline double sphere_K(const LinkState<double>& l, const Vec3<double>& c, double rho) {
  return ratio_inf([&](double s) { return (c - l.r(s)).squaredNorm() - rho * rho; },
                   [&](double s) { return (c - l.r(s)).dot(l.v(s)) + rho * l.v(s).norm(); });
}

inline Vec3<double> rand_vec(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  return scale * dz::test::draw3<Vec3<double>>(U, rng);
}

// Random link state: rigid-ish motions (rotation + translation) or arbitrary endpoint velocities.
inline LinkState<double> rand_link(std::mt19937& rng) {
  std::uniform_real_distribution<double> P(0.0, 1.0);
  LinkState<double> l;
  l.r_a = rand_vec(rng, 0.5);
  l.r_b = l.r_a + rand_vec(rng, 0.8);
  if (P(rng) < 0.5) {  // rigid motion: v = v0 + w x r
    const Vec3<double> w = rand_vec(rng, 3.0), v0 = rand_vec(rng, 1.5);
    l.v_a = v0 + w.cross(l.r_a);
    l.v_b = v0 + w.cross(l.r_b);
  } else {
    l.v_a = rand_vec(rng, 2.0);
    l.v_b = rand_vec(rng, 2.0);
  }
  const double gain = std::exp(std::log(0.5) + (std::log(20.0) - std::log(0.5)) * P(rng));
  l.v_a *= gain;
  l.v_b *= gain;
  // Stay inside the core's input domain (kMaxLinkSpeed = 100 m/s, docs/safety-domain.md).
  const double vmax = std::max(l.v_a.norm(), l.v_b.norm());
  if (vmax > 90.0) {
    l.v_a *= 90.0 / vmax;
    l.v_b *= 90.0 / vmax;
  }
  return l;
}

// A point near the link (within ~scale of a random point of the segment).
inline Vec3<double> near_point(std::mt19937& rng, const LinkState<double>& l, double scale) {
  std::uniform_real_distribution<double> P(-0.2, 1.2);
  const double s = P(rng);  // sequenced before rand_vec's draws
  return l.r(s) + rand_vec(rng, scale);
}

inline BrakingLaw<double> rand_law(std::mt19937& rng) {
  std::uniform_real_distribution<double> P(0.0, 1.0);
  BrakingLaw<double> law;
  if (P(rng) < 0.5) {
    law.c0 = 0.05 + 0.45 * P(rng);  // constant
  } else {
    law.c0 = 0.005 + 0.1 * P(rng);  // adaptive: Tr + delta m
    law.c1 = 0.6 * P(rng);
  }
  return law;
}

}  // namespace bf
}  // namespace dz
