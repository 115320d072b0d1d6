// Human margin of one cycle (docs/firmware.md, "Degraded vision"): the core's ISO/TS 15066 margin
// K (age + T_r + T_b) + C + Z_d + Z_r (margins.hpp, through the validated SafetyParams), with
// age = the frame's reported capture-to-send latency + its time since reception, plus
//   SensorStatus::Degraded -> + degraded_extra (m) and the age counted x degraded_age_factor,
//   SensorStatus::Blind    -> no margin (the cycle stops: PROTECTIVE_STOP, cause SensorBlind).
#pragma once
#include <cstddef>

#include "firmware/io/inputs.hpp"
#include "safety/search/safety_params.hpp"

namespace dz::fw {

template <class S>
struct VisionMarginConfig {
  S degraded_extra{S(0.1)};       // m, >= 0
  S degraded_age_factor{S(2)};    // >= 1
};

template <class S>
inline Status cycle_margin(const SafetyParams<S>& params, const VisionMarginConfig<S>& cfg,
                           SensorStatus status, S age, const S* qd_n, std::size_t n, S separation,
                           S& margin_out) {
  if (status == SensorStatus::Blind) return Status::OutOfRange;
  if (status != SensorStatus::Ok && status != SensorStatus::Degraded) return Status::InvalidArgument;
  if (!is_finite(cfg.degraded_extra) || !is_finite(cfg.degraded_age_factor)) return Status::NonFinite;
  if (!(cfg.degraded_extra >= S(0)) || !(cfg.degraded_age_factor >= S(1))) return Status::OutOfRange;
  const bool degraded = status == SensorStatus::Degraded;
  const S a = degraded ? age * cfg.degraded_age_factor : age;
  S m = S(0);
  const Status st = human_margin(params, a, qd_n, n, separation, m);
  if (st != Status::Ok) return st;
  m += degraded ? cfg.degraded_extra : S(0);
  if (!is_finite(m) || !(m <= S(kMaxShapeRadius))) return Status::OutOfRange;
  margin_out = m;
  return Status::Ok;
}

}  // namespace dz::fw
