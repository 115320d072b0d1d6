// Braking-time policies (paper Section II eq. 5, Section III.D eq. 14). See docs/braking-and-margins.md.
//
// Times (docs/braking-and-margins.md table 1), each applied exactly once:
//   T_r  reaction: the robot keeps its commanded velocity until braking starts (>= 1 period)
//   T_b  stopping: braking to standstill; Constant: the policy's Tb, Adaptive: eq. 14
// The zone of eqs. 1-12 reaches T |v_s| along v_s (the ball B(r_s + T v_s / 2, T |v_s| / 2) has
// r_s + T v_s on its boundary), so the time it needs is the paper's "T_b augmented with the
// reaction time T_r" (Section II): T = T_r + T_b. The reaction travel T_r |v| is exact at constant
// speed; the stopping term T_b |v| bounds the travel of any stop of duration T_b whose speed does
// not increase (twice the travel of a linear velocity decay).
// With qd = delta * qd_n every policy gives a time that is affine in delta:
//   T(delta) = T_r + T_b(delta) = c0 + c1 * delta            (BrakingLaw)
//   Constant: c0 = Tr + Tb, c1 = 0
//   Adaptive: c0 = Tr,      c1 = m = max_i |qd_n,i| / qdd_max,i   (eq. 14 + reaction time Tr)
// The danger zone of eqs. 10-12 depends on delta only through the product
//   k(delta) = delta * T(delta) = c0 delta + c1 delta^2,
// which is strictly increasing on delta >= 0 when c0 > 0 (dk/ddelta = c0 + 2 c1 delta > 0) and
// non-decreasing when c0 = 0, c1 >= 0. Hence the zone scale delta*T/2 is monotone (it grows like
// delta^2 in the adaptive mode) and the bisection of Algorithm 2 remains valid.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "safety/core/capacities.hpp"
#include "safety/core/status.hpp"
#include "safety/core/vec.hpp"

namespace dz {

template <class S>
struct BrakingPolicy {
  // Unscoped so both BrakingPolicy<S>::Constant and BrakingPolicy<S>::Mode::Constant work.
  enum Mode : std::uint8_t { Constant = 0, Adaptive = 1 };
  Mode mode{Constant};
  S Tb{S(0.2823)};            // s, stopping time T_b (paper Section IV.A); used when Constant
  S Tr{S(0)};                 // s, reaction time T_r, added in both modes (>= 0; strict: >= one
                              // control period, safety_params.hpp)
  S qdd_max[kMaxJoints]{};    // rad/s^2, deceleration bounds of eq. 14 (> 0 on active joints)
  std::size_t n_joints{0};    // active entries of qdd_max (Adaptive needs 1..kMaxJoints)

  // The checks every use needs (make_braking_law); the strict rules of the firmware and `dz check`
  // are in make_safety_params (safety_params.hpp).
  // NonFinite for NaN/Inf; OutOfRange for Tb < 0, Tr < 0, qdd_max <= 0 (active joints), or a
  // Constant policy with Tb == 0 (a zero braking time would switch the safety function off);
  // InvalidArgument for a bad mode or (Adaptive) n_joints outside [1, kMaxJoints].
  Status validate() const {
    if (mode != Constant && mode != Adaptive) return Status::InvalidArgument;
    if (!is_finite(Tb) || !is_finite(Tr)) return Status::NonFinite;
    if (Tb < S(0) || Tr < S(0)) return Status::OutOfRange;
    if (mode == Constant) return Tb > S(0) ? Status::Ok : Status::OutOfRange;
    if (n_joints < 1 || n_joints > kMaxJoints) return Status::InvalidArgument;
    for (std::size_t i = 0; i < n_joints; ++i) {  // bound: kMaxJoints
      if (!is_finite(qdd_max[i])) return Status::NonFinite;
    }
    for (std::size_t i = 0; i < n_joints; ++i) {  // bound: kMaxJoints
      if (!(qdd_max[i] > S(0))) return Status::OutOfRange;
    }
    return Status::Ok;
  }
};

// T(delta) = T_r + T_b(delta) = c0 + c1 delta for qd = delta * qd_n (see the header comment).
template <class S>
struct BrakingLaw {
  S c0{0};
  S c1{0};
  // The time of eqs. 1-12 at delta: reaction plus stopping time, T_r + T_b(delta).
  S Tb(S delta) const { return c0 + c1 * delta; }
  // k(delta) = delta * T(delta): the only way delta enters eqs. 3, 10-12.
  S product(S delta) const { return delta * (c0 + c1 * delta); }
  // 1/2 delta T(delta): o_s = r_s + scale * v_s^n, R_s = scale * |v_s^n| (eqs. 10-12).
  S zone_scale(S delta) const { return S(0.5) * product(delta); }

  // Largest delta in [0, 1] with product(delta) <= K (K may be +inf). Exact inverse of the
  // increasing map k(delta), written in the cancellation-free form 2K / (c0 + sqrt(c0^2 + 4 c1 K)).
  // Precondition: c0, c1 >= 0 and finite, not both zero (BrakingLaw from make_braking_law).
  S delta_for_product(S K) const {
    if (!(K > S(0))) return S(0);   // K <= 0 (or NaN): no motion allowed
    if (!is_finite(K)) return S(1); // no constraint
    if (product(S(1)) <= K) return S(1);
    const S den = c0 + std::sqrt(c0 * c0 + S(4) * c1 * K);
    if (!(den > S(0))) return S(0);
    const S d = S(2) * K / den;
    return d < S(1) ? (d > S(0) ? d : S(0)) : S(1);
  }
};

namespace braking_detail {
template <class S>
inline Status check_qd(const S* qd, std::size_t n) {
  if (n > kMaxJoints) return Status::InvalidArgument;
  if (n > 0 && qd == nullptr) return Status::InvalidArgument;
  for (std::size_t i = 0; i < n; ++i) {  // bound: kMaxJoints
    if (!is_finite(qd[i])) return Status::NonFinite;
  }
  return Status::Ok;
}
}  // namespace braking_detail

// The affine law T(delta) = T_r + T_b(delta) for the nominal velocity qd_n (n entries). Constant
// mode ignores qd_n (it may be nullptr with n = 0) but still rejects NaN entries. Adaptive needs n <= policy.n_joints.
template <class S>
inline Status make_braking_law(const BrakingPolicy<S>& policy, const S* qd_n, std::size_t n,
                               BrakingLaw<S>& out) {
  const Status ps = policy.validate();
  if (ps != Status::Ok) return ps;
  const Status qs = braking_detail::check_qd(qd_n, n);
  if (qs != Status::Ok) return qs;
  BrakingLaw<S> law;
  if (policy.mode == BrakingPolicy<S>::Constant) {
    law.c0 = policy.Tr + policy.Tb;  // reaction, then the constant stopping time
    law.c1 = S(0);
    if (!is_finite(law.c0)) return Status::NonFinite;  // overflow of Tr + Tb
  } else {
    if (n < 1 || n > policy.n_joints) return Status::InvalidArgument;
    S m = S(0);
    for (std::size_t i = 0; i < n; ++i) {  // bound: kMaxJoints
      m = max_num(m, std::fabs(qd_n[i]) / policy.qdd_max[i]);  // eq. 14
    }
    if (!is_finite(m)) return Status::NonFinite;  // overflow of |qd| / qdd_max
    law.c0 = policy.Tr;  // reaction; the stopping time delta * m of eq. 14 is c1 delta
    law.c1 = m;
    if (!(law.c0 > S(0)) && !(law.c1 > S(0))) {
      // Tr = 0 and qd_n = 0: T_b = 0, the robot does not move; the zone is empty for every delta.
      law.c0 = S(0);
    }
  }
  out = law;
  return Status::Ok;
}

template <class S, int N>
inline Status make_braking_law(const BrakingPolicy<S>& policy,
                               const Eigen::Matrix<S, N, 1>& qd_n, std::size_t n,
                               BrakingLaw<S>& out) {
  if (n > std::size_t(N)) return Status::InvalidArgument;
  return make_braking_law(policy, qd_n.data(), n, out);
}

namespace braking_detail {
// T_r + T_b(qd) (with_reaction) or T_b(qd) alone, at the actual joint velocity qd.
template <class S>
inline Status time_at(const BrakingPolicy<S>& policy, const S* qd, std::size_t n,
                      bool with_reaction, S& out) {
  BrakingLaw<S> law;
  const Status st = make_braking_law(policy, qd, n, law);
  if (st != Status::Ok) return st;
  const S stop = policy.mode == BrakingPolicy<S>::Constant ? policy.Tb : law.c1;  // eq. 14
  const S t = with_reaction ? policy.Tr + stop : stop;
  if (!is_finite(t)) return Status::NonFinite;
  out = t;
  return Status::Ok;
}
}  // namespace braking_detail

// T_r + T_b(qd), the time of eqs. 1-12 at the actual joint velocity qd:
// Constant -> Tr + Tb; Adaptive -> Tr + max_i |qd_i| / qdd_max,i.
template <class S>
inline Status zone_time(const BrakingPolicy<S>& policy, const S* qd, std::size_t n, S& T_out) {
  return braking_detail::time_at(policy, qd, n, true, T_out);
}

template <class S, int N>
inline Status zone_time(const BrakingPolicy<S>& policy, const Eigen::Matrix<S, N, 1>& qd,
                        std::size_t n, S& T_out) {
  if (n > std::size_t(N)) return Status::InvalidArgument;
  return zone_time(policy, qd.data(), n, T_out);
}

// T_b(qd), the stopping time alone (no reaction time) at the actual joint velocity qd:
// Constant -> Tb; Adaptive -> max_i |qd_i| / qdd_max,i (eq. 14). The human margin uses it.
template <class S>
inline Status stopping_time(const BrakingPolicy<S>& policy, const S* qd, std::size_t n,
                            S& Tb_out) {
  return braking_detail::time_at(policy, qd, n, false, Tb_out);
}

// 1/2 delta T(delta) = 1/2 delta (T_r + T_b(delta qd_n)): the scale of the danger zone
// (eqs. 10-12). Monotone in delta.
// OutOfRange for delta outside [0, 1].
template <class S>
inline Status zone_scale(const BrakingPolicy<S>& policy, S delta, const S* qd_n, std::size_t n,
                         S& scale_out) {
  if (!is_finite(delta)) return Status::NonFinite;
  if (delta < S(0) || delta > S(1)) return Status::OutOfRange;
  BrakingLaw<S> law;
  const Status st = make_braking_law(policy, qd_n, n, law);
  if (st != Status::Ok) return st;
  const S k = law.zone_scale(delta);
  if (!is_finite(k)) return Status::NonFinite;
  scale_out = k;
  return Status::Ok;
}

template <class S, int N>
inline Status zone_scale(const BrakingPolicy<S>& policy, S delta,
                         const Eigen::Matrix<S, N, 1>& qd_n, std::size_t n, S& scale_out) {
  if (n > std::size_t(N)) return Status::InvalidArgument;
  return zone_scale(policy, delta, qd_n.data(), n, scale_out);
}

// Eq. 5: T_b = J_max qd_1max / tau_1max (Stop Category 1 or 2 estimate). All inputs > 0.
template <class S>
inline Status braking_time_estimate(S J_max, S qd1_max, S tau1_max, S& Tb_out) {
  if (!is_finite(J_max) || !is_finite(qd1_max) || !is_finite(tau1_max)) return Status::NonFinite;
  if (!(J_max > S(0)) || !(qd1_max > S(0)) || !(tau1_max > S(0))) return Status::OutOfRange;
  const S t = J_max * qd1_max / tau1_max;
  if (!is_finite(t)) return Status::NonFinite;
  Tb_out = t;
  return Status::Ok;
}

}  // namespace dz
