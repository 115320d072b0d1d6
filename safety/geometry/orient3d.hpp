// Certified sign of the 3-D orientation determinant, the predicate of the hull builder
// (hull_topology.hpp). Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust
// Geometric Predicates", Discrete Comput. Geom. 18 (1997): the determinant of the rounded
// differences, accepted only when it exceeds his first error bound
//   |det - exact| <= o3derrboundA * permanent,   o3derrboundA = (7 + 56 e) e,  e = 2^-53,
// in double. Below the bound the sign is reported as unknown (0): the builder then gives up (the
// topology is optional, a polytope without it keeps the exact scan), so no exact-arithmetic stage
// is needed. Inputs: double coordinates (float vertices convert exactly), |x| <= 1e100 so that no
// product overflows; a permanent below 1e-280 (products near underflow, where the bound would not
// hold) is reported as unknown too.
#pragma once

#include "safety/core/vec.hpp"

namespace dz {

// +1: p lies strictly on the side of the normal (b - a) x (c - a) of triangle (a, b, c);
// -1: strictly on the other side; 0: coplanar or not certain in double (or non-finite input).
inline int orient3d_sign(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& c,
                         const Vec3<double>& p) {
  constexpr double e = 1.0 / 9007199254740992.0;  // 2^-53, half an ulp of 1
  constexpr double kErrA = (7.0 + 56.0 * e) * e;
  // Shewchuk's orient3d(a, b, c, p) = det[a - p, b - p, c - p] = -det[b - a, c - a, p - a].
  const double adx = a.x() - p.x(), bdx = b.x() - p.x(), cdx = c.x() - p.x();
  const double ady = a.y() - p.y(), bdy = b.y() - p.y(), cdy = c.y() - p.y();
  const double adz = a.z() - p.z(), bdz = b.z() - p.z(), cdz = c.z() - p.z();
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double perm = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * std::fabs(adz) +
                      (std::fabs(cdxady) + std::fabs(adxcdy)) * std::fabs(bdz) +
                      (std::fabs(adxbdy) + std::fabs(bdxady)) * std::fabs(cdz);
  if (!(perm >= 1e-280) || !(perm <= 1e280)) return 0;  // near under/overflow, NaN: unknown
  const double bound = kErrA * perm;
  if (det > bound) return -1;  // Shewchuk positive: p below (a, b, c) counter-clockwise
  if (-det > bound) return +1;
  return 0;
}

}  // namespace dz
