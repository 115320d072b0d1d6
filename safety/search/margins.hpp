// Human-motion margin (paper Sections III.G and V.A; ISO/TS 15066 clause 5.5.4, ISO 13855).
// The human geometry is inflated by the distance the human can cover before the robot is at rest,
// plus the intrusion distance and the position uncertainties. Two documented policies
// (docs/braking-and-margins.md section 3):
//   IsoTs15066        : K (age + T_r + T_b) + C + Z_d + Z_r      (S_h + C + Z_d + Z_r, the default)
//                       K = 1.6 m/s, or 2.0 m/s where the separation is <= 0.5 m (ISO 13855).
//                       Conservative at the boundary: 2.0 m/s whenever the 1.6 m/s margin would
//                       bring the separation to <= 0.5 m (separation - margin_1.6 <= 0.5).
//   PaperReproduction : v_H (age + control_period) + C + Z_d + Z_r, v_H = 1.6 m/s (Section V.A).
//                       Not a worst-case human travel: it ignores the human's motion during T_r
//                       and T_b. Only for reproducing the paper (make_paper_reproduction_params).
// The robot's own travel (S_r + S_s of ISO/TS 15066) is the danger zone itself (braking.hpp).
#pragma once
#include <cmath>
#include <cstdint>
#include <limits>

#include "safety/core/capacities.hpp"
#include "safety/core/status.hpp"
#include "safety/core/vec.hpp"

namespace dz {

enum class MarginPolicy : std::uint8_t { PaperReproduction = 0, IsoTs15066 = 1 };

inline constexpr MarginPolicy kDefaultMarginPolicy = MarginPolicy::IsoTs15066;

template <class S>
struct MarginConstants {
  static constexpr S kWalkingSpeed = S(1.6);     // m/s, ISO 13855 K / paper v_H
  static constexpr S kArmSpeed = S(2.0);         // m/s, ISO 13855 K for separation <= 0.5 m
  static constexpr S kNearSeparation = S(0.5);   // m, ISO 13855 boundary
  static constexpr S kControlPeriod = S(0.002);  // s, paper Section V.A (C4G open, 2 ms)
  // Defaults of MarginParams (docs/braking-and-margins.md section 3 justifies each):
  static constexpr S kIntrusion = S(0.208);      // m, C = 8 (d - 14 mm), d = 40 mm (ISO 13855)
  static constexpr S kSensorUncertainty = S(0.1);  // m, Z_d placeholder: the sensor's tolerance
  static constexpr S kRobotUncertainty = S(0.01);  // m, Z_r placeholder: the robot's accuracy
};

// The configurable part of the margin. validate(): NonFinite for NaN/Inf, OutOfRange for a
// negative term or C + Z_d + Z_r above kMaxShapeRadius, InvalidArgument for a bad policy.
template <class S>
struct MarginParams {
  MarginPolicy policy{kDefaultMarginPolicy};
  S C{MarginConstants<S>::kIntrusion};             // m, intrusion distance (ISO 13855)
  S Z_d{MarginConstants<S>::kSensorUncertainty};   // m, human position uncertainty (sensor)
  S Z_r{MarginConstants<S>::kRobotUncertainty};    // m, robot position uncertainty

  Status validate() const {
    if (policy != MarginPolicy::PaperReproduction && policy != MarginPolicy::IsoTs15066)
      return Status::InvalidArgument;
    if (!is_finite(C) || !is_finite(Z_d) || !is_finite(Z_r)) return Status::NonFinite;
    if (C < S(0) || Z_d < S(0) || Z_r < S(0)) return Status::OutOfRange;
    if (!(C + Z_d + Z_r <= S(kMaxShapeRadius))) return Status::OutOfRange;
    return Status::Ok;
  }
};

// The paper's margin with no intrusion distance and no uncertainties (Section V.A).
template <class S>
constexpr MarginParams<S> paper_margin_params() {
  MarginParams<S> p;
  p.policy = MarginPolicy::PaperReproduction;
  p.C = S(0);
  p.Z_d = S(0);
  p.Z_r = S(0);
  return p;
}

// age: age of the perception data (s), >= 0. control_period, Tr, Tb: s, >= 0, with Tr the
// reaction time and Tb the stopping time alone (with adaptive braking its largest value, eq. 14
// at delta = 1). separation: current human-robot distance (m); may be +inf (no human); a negative
// value (overlap) is treated as <= 0.5 m. Every input is validated whichever policy uses it.
// NonFinite for NaN (or -inf separation, Inf times); OutOfRange for negative times; the errors of
// MarginParams::validate(). Prefer the SafetyParams overload (safety_params.hpp), which takes
// every time from one validated parameter set.
template <class S>
inline Status human_margin(const MarginParams<S>& params, S age, S control_period, S Tr, S Tb,
                           S separation, S& margin_out) {
  const Status ps = params.validate();
  if (ps != Status::Ok) return ps;
  if (!is_finite(age) || !is_finite(control_period) || !is_finite(Tr) || !is_finite(Tb))
    return Status::NonFinite;
  if (std::isnan(separation) || separation == -std::numeric_limits<S>::infinity())
    return Status::NonFinite;
  if (age < S(0) || control_period < S(0) || Tr < S(0) || Tb < S(0)) return Status::OutOfRange;
  using K = MarginConstants<S>;
  const S fixed = params.C + params.Z_d + params.Z_r;  // C + Z_d + Z_r
  S m = S(0);
  if (params.policy == MarginPolicy::PaperReproduction) {
    m = K::kWalkingSpeed * (age + control_period) + fixed;  // Section V.A
  } else {
    const S t = age + Tr + Tb;  // S_h = K (age + T_r + T_b)
    const S m_walk = K::kWalkingSpeed * t + fixed;
    // Conservative boundary: if the walking margin already reaches the 0.5 m band, use 2.0 m/s.
    m = (separation - m_walk <= K::kNearSeparation) ? K::kArmSpeed * t + fixed : m_walk;
  }
  if (!is_finite(m)) return Status::NonFinite;
  margin_out = m;
  return Status::Ok;
}

}  // namespace dz
