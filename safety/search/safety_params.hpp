// The validated parameter set of the safety function: braking policy (reaction and stopping
// time), human-margin parameters and control period. The firmware and `dz check` build it with
// make_safety_params (strict rules); make_paper_reproduction_params is the named escape hatch for
// the paper's idealised values. Rules and their reasons: docs/braking-and-margins.md section 4.
#pragma once
#include <cstddef>
#include <cstdint>

#include "safety/core/capacities.hpp"
#include "safety/core/status.hpp"
#include "safety/core/vec.hpp"
#include "safety/search/braking.hpp"
#include "safety/search/margins.hpp"

namespace dz {

// What the caller configures. Nothing here is trusted until a make_* function accepted it.
template <class S>
struct SafetyParamsSpec {
  BrakingPolicy<S> braking{};
  MarginParams<S> margin{};
  S control_period{MarginConstants<S>::kControlPeriod};  // s
};

enum class ParamsProfile : std::uint8_t { Strict = 0, PaperReproduction = 1 };

template <class S>
class SafetyParams;

namespace safety_params_detail {
template <class S>
Status build(const SafetyParamsSpec<S>& spec, ParamsProfile profile, SafetyParams<S>& out);
}  // namespace safety_params_detail

// A parameter set that passed one of the make_* functions (valid() == true), or an empty one.
// Read-only: the only way to change it is to build a new one.
template <class S>
class SafetyParams {
 public:
  bool valid() const { return valid_; }
  ParamsProfile profile() const { return profile_; }
  const BrakingPolicy<S>& braking() const { return spec_.braking; }
  const MarginParams<S>& margin() const { return spec_.margin; }
  S control_period() const { return spec_.control_period; }

 private:
  friend Status safety_params_detail::build<S>(const SafetyParamsSpec<S>&, ParamsProfile,
                                               SafetyParams<S>&);
  SafetyParamsSpec<S> spec_{};
  ParamsProfile profile_{ParamsProfile::Strict};
  bool valid_{false};
};

namespace safety_params_detail {

// Rules of both profiles: every value finite and inside the core's domain.
template <class S>
inline Status check_domain(const SafetyParamsSpec<S>& spec) {
  const BrakingPolicy<S>& b = spec.braking;
  Status st = b.validate();  // NaN, Tb <= 0 (Constant), Tr < 0, qdd_max <= 0, n_joints
  if (st != Status::Ok) return st;
  st = spec.margin.validate();
  if (st != Status::Ok) return st;
  if (!is_finite(spec.control_period)) return Status::NonFinite;
  if (!(spec.control_period > S(0))) return Status::OutOfRange;
  const S t_max = S(kMaxBrakingTime);
  if (!(spec.control_period <= t_max) || !(b.Tr <= t_max)) return Status::OutOfRange;
  // Constant: the whole zone time T_r + T_b (Adaptive: T_r + T_b(1) is checked per call).
  if (b.mode == BrakingPolicy<S>::Constant && !(b.Tr + b.Tb <= t_max)) return Status::OutOfRange;
  return Status::Ok;
}

// The strict rules on top of check_domain.
template <class S>
inline Status check_strict(const SafetyParamsSpec<S>& spec) {
  // R1: the robot runs at least one control period on the last command before any stop.
  if (!(spec.braking.Tr >= spec.control_period)) return Status::OutOfRange;
  // R2: the paper's margin is a reproduction policy only.
  if (spec.margin.policy != MarginPolicy::IsoTs15066) return Status::InvalidArgument;
  return Status::Ok;
}

template <class S>
Status build(const SafetyParamsSpec<S>& spec, ParamsProfile profile, SafetyParams<S>& out) {
  Status st = check_domain(spec);
  if (st == Status::Ok && profile == ParamsProfile::Strict) st = check_strict(spec);
  if (st != Status::Ok) return st;
  SafetyParams<S> p;
  p.spec_ = spec;
  p.profile_ = profile;
  p.valid_ = true;
  out = p;
  return Status::Ok;
}

}  // namespace safety_params_detail

// The constructor the firmware and `dz check` use. Ok only if every strict rule holds:
//   domain: the errors of BrakingPolicy::validate() and MarginParams::validate(); NonFinite for a
//           NaN/Inf control period; OutOfRange unless 0 < control_period <= kMaxBrakingTime,
//           Tr <= kMaxBrakingTime and (Constant) Tr + Tb <= kMaxBrakingTime;
//   R1:     OutOfRange unless Tr >= control_period (both modes; so Adaptive has Tr > 0);
//   R2:     InvalidArgument unless margin.policy == IsoTs15066.
// `out` is written only on Ok.
template <class S>
inline Status make_safety_params(const SafetyParamsSpec<S>& spec, SafetyParams<S>& out) {
  return safety_params_detail::build(spec, ParamsProfile::Strict, out);
}

// ESCAPE HATCH for paper-reproduction studies only (simulator, `dz check` with
// "parameters": "paper_reproduction"): the domain rules of make_safety_params, without R1 and R2,
// so Tr = 0 (eq. 14 literally, a constant T_b without reaction) and the PaperReproduction margin
// are accepted. The result has profile() == PaperReproduction; the firmware refuses such a set.
template <class S>
inline Status make_paper_reproduction_params(const SafetyParamsSpec<S>& spec,
                                             SafetyParams<S>& out) {
  return safety_params_detail::build(spec, ParamsProfile::PaperReproduction, out);
}

// The human margin of a validated set (margins.hpp) at perception age `age` (s) and the nominal
// joint velocity qd_n (n entries; Constant mode accepts nullptr with n = 0): T_r from the set,
// T_b the stopping time alone at delta = 1 (its largest value over delta in [0, 1]).
// InvalidArgument for a set that no make_* function accepted.
template <class S>
inline Status human_margin(const SafetyParams<S>& params, S age, const S* qd_n, std::size_t n,
                           S separation, S& margin_out) {
  if (!params.valid()) return Status::InvalidArgument;
  S Tb = S(0);
  const Status st = stopping_time(params.braking(), qd_n, n, Tb);
  if (st != Status::Ok) return st;
  return human_margin(params.margin(), age, params.control_period(), params.braking().Tr, Tb,
                      separation, margin_out);
}

template <class S, int N>
inline Status human_margin(const SafetyParams<S>& params, S age,
                           const Eigen::Matrix<S, N, 1>& qd_n, std::size_t n, S separation,
                           S& margin_out) {
  if (n > std::size_t(N)) return Status::InvalidArgument;
  return human_margin(params, age, qd_n.data(), n, separation, margin_out);
}

}  // namespace dz
