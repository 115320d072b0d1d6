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

namespace swept_detail {

// The gap of the header comment for a triangle with N = (v1 - v0) x (v2 - v0), nn = |N| > 0.
// Every edge's t-reduced problem either holds its minimum or names the vertex problem that does
// (swept_distance.hpp), and the three vertex problems are shared by the two edges that meet there
// (each solved at most once). The face candidates are all >= the plane bound min over l of
// |n.(o(l) - v0)| - R(l) - rho (computed with the same roundings), so when the axis does not cross
// the plane and that bound is >= the edges' minimum, they cannot lower it and are skipped: the
// result is bit-identical to evaluating them (issue 12, sixth round). skip_face = false evaluates
// them always (the tests' reference for the skip).
template <class S>
inline S round_cone_triangle_gap_core(const DangerZone<S>& z, const Vec3<S>& v0, const Vec3<S>& v1,
                                      const Vec3<S>& v2, S rho, const Vec3<S>& N3, S nn,
                                      bool skip_face = true) {
  constexpr S kInf = std::numeric_limits<S>::infinity();
  if (!all_finite<S>(z.o_a, z.o_b, z.R_a, z.R_b, v0, v1, v2, rho) || !(nn > S(0)))
    return -kInf;  // fail safe: collision (min_num would drop NaN); precondition violated
  const P3<S> v[3] = {p3(v0), p3(v1), p3(v2)};
  const P3<S> oa = p3(z.o_a), ob = p3(z.o_b);
  const P3<S> a = ob - oa;
  const S c = z.R_b - z.R_a;
  const P3<S> P[3] = {oa - v[0], oa - v[1], oa - v[2]};  // o_a - v_i
  S vertex[3] = {kInf, kInf, kInf};
  bool solved[3] = {false, false, false};
  auto vertex_value = [&](int i) {
    if (!solved[i]) {
      vertex[i] = min_norm_minus_linear(P[i], a, c).value;
      solved[i] = true;
    }
    return vertex[i];
  };
  S f = kInf;
  for (int i = 0; i < 3; ++i) {  // bound: the 3 edges [v_i, v_j]
    const int j = i == 2 ? 0 : i + 1;
    const P3<S> b = v[j] - v[i];
    const S bb = dot(b, b);
    const S pb = dot(P[i], b);
    const S ab = dot(a, b);
    const P3<S> pp = P[i] - (pb / bb) * b;  // t eliminated by projecting
    const P3<S> ap = a - (ab / bb) * b;
    const Min1<S> m = min_norm_minus_linear(pp, ap, c);
    const S t_free = (pb + m.arg * ab) / bb;
    S fe;
    if (t_free < S(0))
      fe = vertex_value(i);  // the edge t = 0 holds the minimum (swept_distance.hpp)
    else if (t_free > S(1))
      fe = vertex_value(j);  // the edge t = 1
    else
      fe = norm(P[i] + m.arg * a - t_free * b) - c * m.arg;  // NaN t_free: NaN
    const S ge = fe - z.R_a - rho;
    if (!(ge == ge)) return -kInf;  // NaN (bb = 0 from an underflow): collision
    f = ge < f ? ge : f;
  }
  const P3<S> N = p3(N3);
  const P3<S> n = P3<S>{N.x / nn, N.y / nn, N.z / nn};
  const S sa = dot(n, P[0]);      // n.(o_a - v0)
  const S sb = dot(n, ob - v[0]);  // n.(o_b - v0)
  const bool crosses = (sa <= S(0) && sb >= S(0)) || (sa >= S(0) && sb <= S(0));
  const S plane = min_num(std::fabs(sa) - z.R_a, std::fabs(sb) - z.R_b) - rho;
  if (!skip_face || crosses || !(plane >= f)) {
    // Inward edge normals (N x edge): x projects into T iff all three are >= 0.
    const P3<S> m0 = cross(N, v[1] - v[0]), m1 = cross(N, v[2] - v[1]), m2 = cross(N, v[0] - v[2]);
    auto inside = [&](const P3<S>& x) DZ_HOT_INLINE {
      return dot(m0, x - v[0]) >= S(0) && dot(m1, x - v[1]) >= S(0) && dot(m2, x - v[2]) >= S(0);
    };
    if (inside(oa)) f = min_num(f, std::fabs(sa) - z.R_a - rho);  // l = 0
    if (inside(ob)) f = min_num(f, std::fabs(sb) - z.R_b - rho);  // l = 1
    if (crosses) {  // the axis meets the plane
      const S den = sa - sb;
      S l = den != S(0) ? sa / den : S(0);
      l = l < S(0) ? S(0) : (l > S(1) ? S(1) : l);
      if (inside(oa + l * a)) f = min_num(f, -(z.R_a + l * c) - rho);
    }
  }
  return std::isnan(f) ? -kInf : f;
}

}  // namespace swept_detail

// Signed gap between round cone z and triangle (v0, v1, v2) inflated by rho; -inf if non-finite.
// Precondition: triangle_closed_form_kappa(v0, v1, v2) > 0.
template <class S>
inline S round_cone_triangle_gap(const DangerZone<S>& z, const Vec3<S>& v0, const Vec3<S>& v1,
                                 const Vec3<S>& v2, S rho) {
  const Vec3<S> N = (v1 - v0).cross(v2 - v0);
  return swept_detail::round_cone_triangle_gap_core(z, v0, v1, v2, rho, N, N.norm());
}

// Rounding slack: collision is declared when gap <= slack (conservative). kappa from
// triangle_closed_form_kappa.
template <class S>
inline S round_cone_triangle_slack(const DangerZone<S>& z, const Vec3<S>& v0, const Vec3<S>& v1,
                                   const Vec3<S>& v2, S rho, S kappa) {
  const S scale = S(1) + inf_norm(z.o_a) + inf_norm(z.o_b) + inf_norm(v0) + inf_norm(v1) +
                  inf_norm(v2) + z.R_a + z.R_b + rho;
  return S(64) * eps<S>() * scale * kappa;
}


// The closed form in one pass (the narrow phase's entry): false if the triangle is not
// conditioned (the caller keeps GJK), else gap and slack as round_cone_triangle_gap and
// round_cone_triangle_slack give them (the normal and kappa computed once).
template <class S>
inline bool round_cone_triangle_closed_form(const DangerZone<S>& z, const Vec3<S>& v0,
                                            const Vec3<S>& v1, const Vec3<S>& v2, S rho, S& gap,
                                            S& slack) {
  const Vec3<S> e1 = v1 - v0;
  const Vec3<S> e2 = v2 - v0;
  const Vec3<S> N = e1.cross(e2);
  const S nn = N.norm();
  const S ee = e1.norm() * e2.norm();
  if (!(nn >= S(kTriangleMinSine) * ee) || !(nn > S(0)) || !is_finite(nn) || !is_finite(ee))
    return false;  // the test of triangle_closed_form_kappa
  const S kappa = S(1) + ee / nn;
  gap = swept_detail::round_cone_triangle_gap_core(z, v0, v1, v2, rho, N, nn);
  slack = round_cone_triangle_slack(z, v0, v1, v2, rho, kappa);
  return true;
}

}  // namespace dz
