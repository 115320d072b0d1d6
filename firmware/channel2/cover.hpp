// Channel 2 geometry: a covering of every inflated human shape by spheres (docs/firmware.md,
// "Channels"). Sphere: itself, radius r + margin. Capsule (segment a-b, radius R = r + margin):
// n centres c_j evenly spaced on a-b (spacing h), each of radius sqrt(R^2 + (h/2)^2). Covering:
// a point x within R of the segment has a closest segment point p with (x - p) orthogonal to the
// axis (or p an end, itself a centre) and a centre within h/2 of p along the axis, so
// |x - c_j|^2 = |x - p|^2 + |p - c_j|^2 <= R^2 + h^2/4 (Pythagoras). Polytope (inflated by its
// own r on the wire): centroid c, radius max_i |v_i - c| + r + margin (every point of the hull
// is a convex combination of the v_i).
// Every radius is rounded OUT by a relative slack. Built from the decoded shapes, not from the
// core's ObstacleSet, so a fault in the set's storage or inflation is not shared.
#pragma once
#include <cmath>
#include <cstddef>

#include "firmware/io/inputs.hpp"
#include "safety/core/status.hpp"
#include "safety/geometry/shapes.hpp"

namespace dz::fw {

// Spheres per capsule (the spacing h <= R / kCapsuleSpacingDivisor unless that needs more).
inline constexpr std::size_t kMaxSpheresPerCapsule = 16;
inline constexpr std::size_t kCapsuleSpacingDivisor = 4;  // h <= R/4: radius <= 1.0078 R
inline constexpr std::size_t kMaxCoverSpheres = kFwMaxHumanShapes * kMaxSpheresPerCapsule;
static_assert(kMaxCoverSpheres <= kMaxShapes, "the closed form takes at most kMaxShapes spheres");

template <class S>
struct SphereCover {
  Sphere<S> s[kMaxCoverSpheres];
  std::size_t n{0};
};

namespace cover_detail {
// Outward rounding of a computed radius: a few ulps relative plus a tiny absolute term.
template <class S>
inline S round_out(S r) {
  return r * (S(1) + S(16) * eps<S>()) + S(16) * eps<S>();
}
template <class S>
inline bool finite_shape(const HumanShape<S>& h) {
  if (!is_finite(h.a) || !is_finite(h.b) || !is_finite(h.r)) return false;
  for (std::size_t i = 0; i < h.n_vertices && i < kFwMaxPolytopeVertices; ++i)  // bound: kFwMaxPolytopeVertices
    if (!is_finite(h.v[i])) return false;
  return true;
}
}  // namespace cover_detail

// Number of centres of a capsule of axis length L and inflated radius R: ceil(D L / R) + 1,
// capped at kMaxSpheresPerCapsule (the radius formula stays a covering for any n >= 1).
template <class S>
inline std::size_t capsule_centres(S L, S R) {
  if (!(L > S(0))) return 1;
  if (!(R > S(0))) return kMaxSpheresPerCapsule;
  const S want = std::ceil(S(kCapsuleSpacingDivisor) * L / R) + S(1);
  if (!(want < S(kMaxSpheresPerCapsule))) return kMaxSpheresPerCapsule;
  return want < S(2) ? std::size_t(2) : static_cast<std::size_t>(want);
}

// Covers shapes[0..n) inflated by `margin` (m, >= 0). NonFinite / OutOfRange for bad values,
// InvalidArgument for a bad kind or vertex count, CapacityExceeded for n > kFwMaxHumanShapes.
// `out` is complete only on Ok (a partial cover is never used: every caller treats != Ok as
// delta = 0).
template <class S>
inline Status build_cover(const HumanShape<S>* shapes, std::size_t n, S margin,
                          SphereCover<S>& out) {
  out.n = 0;
  if (n > kFwMaxHumanShapes) return Status::CapacityExceeded;
  if (n > 0 && shapes == nullptr) return Status::InvalidArgument;
  if (!is_finite(margin)) return Status::NonFinite;
  if (margin < S(0)) return Status::OutOfRange;
  for (std::size_t k = 0; k < n; ++k) {  // bound: kFwMaxHumanShapes
    const HumanShape<S>& h = shapes[k];
    if (!cover_detail::finite_shape(h)) return Status::NonFinite;
    if (h.r < S(0)) return Status::OutOfRange;
    switch (h.kind) {
      case HumanShapeKind::Sphere: {
        out.s[out.n++] = Sphere<S>{h.a, cover_detail::round_out(h.r + margin)};
        break;
      }
      case HumanShapeKind::Capsule: {
        const S R = h.r + margin;
        const Vec3<S> axis = h.b - h.a;
        const S L = axis.norm();
        const std::size_t m = capsule_centres(L, R);
        const S hs = m > 1 ? L / S(m - 1) : S(0);  // spacing h
        const S rad = cover_detail::round_out(std::sqrt(R * R + S(0.25) * hs * hs));
        for (std::size_t j = 0; j < m; ++j) {  // bound: kMaxSpheresPerCapsule
          const S t = m > 1 ? S(j) / S(m - 1) : S(0);
          out.s[out.n++] = Sphere<S>{h.a + t * axis, rad};
        }
        break;
      }
      case HumanShapeKind::Polytope: {
        const std::size_t nv = h.n_vertices;
        if (nv < 1 || nv > kFwMaxPolytopeVertices) return Status::InvalidArgument;
        Vec3<S> c = Vec3<S>::Zero();
        for (std::size_t i = 0; i < nv; ++i) c += h.v[i];  // bound: kFwMaxPolytopeVertices
        c /= S(nv);
        S r = S(0);
        for (std::size_t i = 0; i < nv; ++i) r = std::fmax(r, (h.v[i] - c).norm());  // bound: idem
        out.s[out.n++] = Sphere<S>{c, cover_detail::round_out(r + h.r + margin)};
        break;
      }
      default:
        out.n = 0;
        return Status::InvalidArgument;
    }
  }
  for (std::size_t i = 0; i < out.n; ++i) {  // bound: kMaxCoverSpheres
    if (!is_finite(out.s[i].c) || !is_finite(out.s[i].r)) {
      out.n = 0;
      return Status::NonFinite;
    }
  }
  return Status::Ok;
}

}  // namespace dz::fw
