// Hammersley point set in the unit cube (the quasi-Monte Carlo volumes of Part II):
// x_k = (k / N, phi_2(k), phi_3(k)), k = 0 .. N-1, phi_b the radical inverse in base b
// (Hammersley & Handscomb 1964; docs/reproduction.md). Header-only: the tests use it too.
#pragma once
#include <cstdint>

#include "safety/core/vec.hpp"

namespace dz::sim {

inline double radical_inverse(std::uint64_t k, unsigned base) {
  const double inv = 1.0 / base;
  double f = inv, r = 0;
  for (; k > 0; k /= base, f *= inv) r += f * double(k % base);
  return r;
}

inline Vec3<double> hammersley_point(std::uint64_t k, std::uint64_t n) {
  return Vec3<double>(double(k) / double(n), radical_inverse(k, 2), radical_inverse(k, 3));
}

// An axis-aligned box and the map of the unit cube onto it.
struct QmcBox {
  Vec3<double> lo{Vec3<double>::Zero()}, hi{Vec3<double>::Zero()};
  double volume() const { return (hi - lo).prod(); }
  Vec3<double> map(const Vec3<double>& u) const { return lo + u.cwiseProduct(hi - lo); }
  void include(const Vec3<double>& c, double r) {  // grow to contain the ball B(c, r)
    lo = lo.cwiseMin(c - Vec3<double>::Constant(r));
    hi = hi.cwiseMax(c + Vec3<double>::Constant(r));
  }
  static QmcBox empty() {
    QmcBox b;
    b.lo = Vec3<double>::Constant(1e300);
    b.hi = Vec3<double>::Constant(-1e300);
    return b;
  }
};

// QMC volume of {x in box : inside(x)} with the first n Hammersley points.
template <class Inside>
double hammersley_volume(const QmcBox& box, std::uint64_t n, Inside inside) {
  std::uint64_t hits = 0;
  for (std::uint64_t k = 0; k < n; ++k)
    if (inside(box.map(hammersley_point(k, n)))) ++hits;
  return box.volume() * double(hits) / double(n);
}

}  // namespace dz::sim
