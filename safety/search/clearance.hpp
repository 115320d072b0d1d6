// Thick links (paper Section III.F, eqs. 15-18): a link is the capsule of radius Delta (the
// clearance) around its segment. The sufficient condition (18) replaces T_b by the apparent
// braking time T_b* = T_b / beta*, beta* = max(0, 1 - Delta / d_min) (eq. 17), where d_min is the
// distance from the link SEGMENT to the obstacle (the whole human, or any subset of it that
// contains every point the condition is applied to; see docs/braking-and-margins.md).
#pragma once
#include <cmath>
#include <limits>

#include "safety/core/status.hpp"
#include "safety/core/vec.hpp"

namespace dz {

// Eq. 17. d_min <= 0 (contact) -> 0. NonFinite for NaN; OutOfRange for Delta < 0.
// d_min = +inf (no obstacle) is allowed and gives 1.
template <class S>
inline Status beta_star(S Delta, S d_min, S& beta_out) {
  if (!is_finite(Delta) || std::isnan(d_min)) return Status::NonFinite;
  if (Delta < S(0)) return Status::OutOfRange;
  if (!(d_min > S(0))) { beta_out = S(0); return Status::Ok; }
  if (!is_finite(d_min)) { beta_out = S(1); return Status::Ok; }
  const S b = S(1) - Delta / d_min;
  beta_out = b > S(0) ? b : S(0);
  return Status::Ok;
}

// Result of eq. 18's T_b* = T_b / beta*. When beta* == 0 the link is inside its clearance of the
// obstacle: no motion is allowed (must_rest = true) and Tb_star is left +inf, never computed by a
// division by zero.
template <class S>
struct ApparentBraking {
  S Tb_star{std::numeric_limits<S>::infinity()};
  bool must_rest{true};
};

// NonFinite for NaN/Inf Tb or NaN beta; OutOfRange for Tb < 0 or beta outside [0, 1].
template <class S>
inline Status apparent_braking_time(S Tb, S beta, ApparentBraking<S>& out) {
  if (!is_finite(Tb) || !is_finite(beta)) return Status::NonFinite;
  if (Tb < S(0) || beta < S(0) || beta > S(1)) return Status::OutOfRange;
  ApparentBraking<S> r;
  if (beta > S(0)) {
    const S t = Tb / beta;
    if (!is_finite(t)) { out = r; return Status::Ok; }  // beta so small it overflows: must rest
    r.Tb_star = t;
    r.must_rest = false;
  }
  out = r;
  return Status::Ok;
}

// Condition (15) for one pair: v_os <= max(0, |r_os| - Delta) / T_b, evaluated multiplied by |r_os|
// (no division): T_b (r_os . v_s) <= |r_os| max(0, |r_os| - Delta). Used by tests and monitors.
template <class S>
inline bool condition_15_holds(const Vec3<S>& r_os, const Vec3<S>& v_s, S Tb, S Delta) {
  const S d = r_os.norm();
  const S gap = d - Delta;
  return Tb * r_os.dot(v_s) <= d * (gap > S(0) ? gap : S(0));
}

}  // namespace dz
