// Closed-form gap between an analytic danger zone (round cone) and an inflated triangle
// T + B(0, rho): the closed-form narrow phase of triangles (issue 12), beside swept_distance.hpp.
// The cone is U_l B(o(l), R(l)), o(l) = o_a + l (o_b - o_a), R(l) = R_a + l (R_b - R_a), l in [0,1],
// so gap = min_l dist(o(l), T) - R(l) - rho, and dist(x, T) = min(the plane distance when x
// projects into T, the distances to the three edges). Hence
//   gap = min(three round cone - segment gaps (swept_distance.hpp, capsule radius rho),
//             min over l in L of |n.(o(l) - v0)| - R(l) - rho),
// L = {l : o(l) projects into T}, an interval. On L the second term is convex piecewise linear
// in l: its minimum is at an end of L or where the axis crosses the plane. An end of L inside
// (0,1) projects onto an edge, where the plane distance is that edge's distance (already a
// candidate), so the face adds only l = 0, l = 1 (when they project into T) and the crossing
// (when its point lies in T: the axis pierces T, the gap is -R(l) - rho). Every candidate is the
// value at a feasible point, so the result is exact up to the rounding of one evaluation.
// Conditioning: the plane normal n = (e1 x e2)/|e1 x e2| carries a relative direction error of
// about eps |e1||e2| / |e1 x e2| (1/sin of the angle at v0), so it is used only for triangles with
// |e1 x e2| >= kTriangleMinSine |e1||e2| (the others keep GJK), and the rounding slack is
// multiplied by kappa = 1 + |e1||e2| / |e1 x e2| <= 1 + 1/kTriangleMinSine.
#pragma once
#include <cmath>
#include <limits>

#include "safety/core/vec.hpp"
#include "safety/danger_zone/danger_zone.hpp"
#include "safety/search/swept_distance.hpp"

namespace dz {

inline constexpr double kTriangleMinSine = 0.05;  // closed form for triangles with sin >= this

// kappa of triangle (v0, v1, v2) if it is conditioned for the closed form, else 0 (use GJK).
template <class S>
inline S triangle_closed_form_kappa(const Vec3<S>& v0, const Vec3<S>& v1, const Vec3<S>& v2) {
  const Vec3<S> e1 = v1 - v0;
  const Vec3<S> e2 = v2 - v0;
  const S nn = e1.cross(e2).norm();
  const S ee = e1.norm() * e2.norm();
  if (!(nn >= S(kTriangleMinSine) * ee) || !(nn > S(0)) || !is_finite(nn) || !is_finite(ee))
    return S(0);
  return S(1) + ee / nn;
}

// Signed gap between round cone z and triangle (v0, v1, v2) inflated by rho; -inf if non-finite.
// Precondition: triangle_closed_form_kappa(v0, v1, v2) > 0.
template <class S>
inline S round_cone_triangle_gap(const DangerZone<S>& z, const Vec3<S>& v0, const Vec3<S>& v1,
                                 const Vec3<S>& v2, S rho) {
  S f = round_cone_capsule_gap(z, v0, v1, rho);  // the edges (-inf on non-finite input)
  f = min_num(f, round_cone_capsule_gap(z, v1, v2, rho));
  f = min_num(f, round_cone_capsule_gap(z, v2, v0, rho));
  const Vec3<S> N = (v1 - v0).cross(v2 - v0);
  const S nn = N.norm();
  if (!(nn > S(0))) return -std::numeric_limits<S>::infinity();  // precondition violated
  const Vec3<S> n = N / nn;
  // Inward edge normals (N x edge): x projects into T iff all three are >= 0.
  const Vec3<S> m0 = N.cross(v1 - v0), m1 = N.cross(v2 - v1), m2 = N.cross(v0 - v2);
  auto inside = [&](const Vec3<S>& x) {
    return m0.dot(x - v0) >= S(0) && m1.dot(x - v1) >= S(0) && m2.dot(x - v2) >= S(0);
  };
  const S sa = n.dot(z.o_a - v0);
  const S sb = n.dot(z.o_b - v0);
  if (inside(z.o_a)) f = min_num(f, std::fabs(sa) - z.R_a - rho);  // l = 0
  if (inside(z.o_b)) f = min_num(f, std::fabs(sb) - z.R_b - rho);  // l = 1
  if ((sa <= S(0) && sb >= S(0)) || (sa >= S(0) && sb <= S(0))) {  // the axis meets the plane
    const S den = sa - sb;
    S l = den != S(0) ? sa / den : S(0);
    l = l < S(0) ? S(0) : (l > S(1) ? S(1) : l);
    if (inside(Vec3<S>(z.o_a + l * (z.o_b - z.o_a))))
      f = min_num(f, -(z.R_a + l * (z.R_b - z.R_a)) - rho);
  }
  return std::isnan(f) ? -std::numeric_limits<S>::infinity() : f;
}

// Rounding slack: collision is declared when gap <= slack (conservative). kappa from
// triangle_closed_form_kappa.
template <class S>
inline S round_cone_triangle_slack(const DangerZone<S>& z, const Vec3<S>& v0, const Vec3<S>& v1,
                                   const Vec3<S>& v2, S rho, S kappa) {
  const S scale = S(1) + z.o_a.template lpNorm<Eigen::Infinity>() +
                  z.o_b.template lpNorm<Eigen::Infinity>() + v0.template lpNorm<Eigen::Infinity>() +
                  v1.template lpNorm<Eigen::Infinity>() + v2.template lpNorm<Eigen::Infinity>() +
                  z.R_a + z.R_b + rho;
  return S(64) * eps<S>() * scale * kappa;
}

}  // namespace dz
