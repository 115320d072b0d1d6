// Human-motion margin (paper Sections III.G and V.A; ISO 13855 approach speeds, facts.md section 4).
// The human geometry is inflated by the distance the human can cover before the robot is safe.
// Two documented policies (docs/braking-and-margins.md):
//   Paper     : v_H (age + control_period),   v_H = 1.6 m/s              (Section V.A)
//   Iso13855  : v_H (age + Tr + Tb),          v_H = 1.6 m/s, or 2.0 m/s where the separation is
//               <= 0.5 m. Conservative at the boundary: 2.0 m/s is used whenever the 1.6 m/s margin
//               would bring the separation to <= 0.5 m (separation - margin_1.6 <= 0.5).
// Firmware default: Iso13855. The simulator (paper reproduction) uses Paper.
#pragma once
#include <cmath>
#include <cstdint>

#include "safety/core/status.hpp"
#include "safety/core/vec.hpp"

namespace dz {

enum class MarginPolicy : std::uint8_t { Paper = 0, Iso13855 = 1 };

inline constexpr MarginPolicy kFirmwareMarginPolicy = MarginPolicy::Iso13855;
inline constexpr MarginPolicy kSimulatorMarginPolicy = MarginPolicy::Paper;

template <class S>
struct MarginConstants {
  static constexpr S kWalkingSpeed = S(1.6);     // m/s, ISO 13855 / paper v_H
  static constexpr S kArmSpeed = S(2.0);         // m/s, ISO 13855 for separation <= 0.5 m
  static constexpr S kNearSeparation = S(0.5);   // m, ISO 13855 boundary
  static constexpr S kControlPeriod = S(0.002);  // s, paper Section V.A (C4G open, 2 ms)
};

// age: age of the perception data (s), >= 0. control_period, Tr, Tb: s, >= 0. Tb is the braking
// time the robot would need (with adaptive braking pass T_b at delta = 1, its largest value).
// separation: current human-robot distance (m); may be +inf (no human); a negative value
// (overlap) is treated as <= 0.5 m. Used by Iso13855 only, but every input is validated.
// NonFinite for NaN (or -inf separation, Inf times); OutOfRange for negative times or bad policy.
template <class S>
inline Status human_margin(MarginPolicy policy, S age, S control_period, S Tr, S Tb, S separation,
                           S& margin_out) {
  if (!is_finite(age) || !is_finite(control_period) || !is_finite(Tr) || !is_finite(Tb))
    return Status::NonFinite;
  if (std::isnan(separation) || separation == -std::numeric_limits<S>::infinity())
    return Status::NonFinite;
  if (age < S(0) || control_period < S(0) || Tr < S(0) || Tb < S(0)) return Status::OutOfRange;
  using C = MarginConstants<S>;
  S m = S(0);
  if (policy == MarginPolicy::Paper) {
    m = C::kWalkingSpeed * (age + control_period);
  } else if (policy == MarginPolicy::Iso13855) {
    const S t = age + Tr + Tb;
    const S m_walk = C::kWalkingSpeed * t;
    // Conservative boundary: if the walking margin already reaches the 0.5 m band, use 2.0 m/s.
    m = (separation - m_walk <= C::kNearSeparation) ? C::kArmSpeed * t : m_walk;
  } else {
    return Status::OutOfRange;
  }
  if (!is_finite(m)) return Status::NonFinite;
  margin_out = m;
  return Status::Ok;
}

}  // namespace dz
