// Obstacles of the closed form and the input-domain checks it shares with the delta-search
// (docs/safety-domain.md, limits in capacities.hpp).
#pragma once
#include <cmath>
#include <cstddef>

#include "safety/core/capacities.hpp"
#include "safety/core/status.hpp"
#include "safety/danger_zone/link_state.hpp"
#include "safety/geometry/shapes.hpp"
#include "safety/search/braking.hpp"
#include "safety/search/obstacle_set.hpp"  // in_coordinate_domain (shared with the delta-search)

namespace dz {

// Obstacles of the closed form: views on caller-owned arrays (no copies, no heap).
template <class S>
struct ClosedFormObstacles {
  const Vec3<S>* points{nullptr};
  std::size_t n_points{0};
  const Sphere<S>* spheres{nullptr};
  std::size_t n_spheres{0};
  std::size_t size() const { return n_points + n_spheres; }
  // Structural check only (values are validated where they are used).
  Status validate() const {
    if (n_points > kMaxShapes || n_spheres > kMaxShapes || size() > kMaxShapes)
      return Status::CapacityExceeded;
    if ((n_points > 0 && points == nullptr) || (n_spheres > 0 && spheres == nullptr))
      return Status::InvalidArgument;
    return Status::Ok;
  }
};

// ---- Input domain (docs/safety-domain.md), the delta-search's limits of capacities.hpp. ----
// Each returns NonFinite for NaN/Inf, OutOfRange beyond a limit (the value at a limit is inside).

// Link endpoints |x_i| <= kMaxCoordinate (per component), endpoint speeds |v| <= kMaxLinkSpeed:
// the LinkState form of wire_in_domain (wire_model.hpp).
template <class S>
inline Status link_in_domain(const LinkState<S>& link) {
  const Status ls = link.validate();
  if (ls != Status::Ok) return ls;
  if (!in_coordinate_domain(link.r_a) || !in_coordinate_domain(link.r_b) ||
      !(link.v_a.norm() <= S(kMaxLinkSpeed)) || !(link.v_b.norm() <= S(kMaxLinkSpeed)))
    return Status::OutOfRange;
  return Status::Ok;
}

// Point coordinates and sphere centres within kMaxCoordinate, radii within kMaxShapeRadius.
// All NaN/Inf checks come first so that a NaN is reported as NonFinite whatever its position.
template <class S>
inline Status obstacles_in_domain(const ClosedFormObstacles<S>& obs) {
  const Status os = obs.validate();
  if (os != Status::Ok) return os;
  for (std::size_t i = 0; i < obs.n_points; ++i) {  // bound: kMaxShapes
    if (!is_finite(obs.points[i])) return Status::NonFinite;
  }
  for (std::size_t i = 0; i < obs.n_spheres; ++i) {  // bound: kMaxShapes
    const Status ss = obs.spheres[i].validate();
    if (ss != Status::Ok) return ss;
  }
  for (std::size_t i = 0; i < obs.n_points; ++i) {  // bound: kMaxShapes
    if (!in_coordinate_domain(obs.points[i])) return Status::OutOfRange;
  }
  for (std::size_t i = 0; i < obs.n_spheres; ++i) {  // bound: kMaxShapes
    if (!in_coordinate_domain(obs.spheres[i].c) || !(obs.spheres[i].r <= S(kMaxShapeRadius)))
      return Status::OutOfRange;
  }
  return Status::Ok;
}

// T_b(delta) = c0 + c1 delta (eq. 14): c0, c1 >= 0 and the largest braking time T_b(1) = c0 + c1
// within kMaxBrakingTime (as the delta-search checks law.c0, law.c1 and law.Tb(1)).
template <class S>
inline Status braking_law_in_domain(const BrakingLaw<S>& law) {
  if (!is_finite(law.c0) || !is_finite(law.c1)) return Status::NonFinite;
  if (law.c0 < S(0) || law.c1 < S(0)) return Status::OutOfRange;
  const S tb_max = S(kMaxBrakingTime);
  if (!(law.c0 <= tb_max) || !(law.c1 <= tb_max) || !(law.Tb(S(1)) <= tb_max))
    return Status::OutOfRange;
  return Status::Ok;
}

}  // namespace dz
