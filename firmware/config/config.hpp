// The firmware's one configuration table (docs/firmware.md, "Configuration"): robot model and
// limits, the T_b policy and margins (the core's strict SafetyParamsSpec), channel-2, monitor and
// state-machine parameters, timeouts, capacities, and the CRC-32C that seals them. SELFTEST and
// every cycle re-check the CRC (config_crc over a fixed field order, never over struct padding);
// validate_config applies the consistency rules (one Status per rule, docs/firmware.md).
#pragma once
#include <cstdint>
#include <cstring>

#include "firmware/channel2/channel2.hpp"
#include "firmware/monitors/crc_rate.hpp"
#include "firmware/monitors/obey.hpp"
#include "firmware/monitors/vision_margin.hpp"
#include "firmware/protocol/crc32c.hpp"
#include "firmware/state/state_machine.hpp"
#include "safety/kinematics/presets.hpp"
#include "safety/search/safety_params.hpp"

namespace dz::fw {

inline constexpr std::uint32_t kConfigVersion = 1;

template <class S>
struct FwConfig {
  std::uint32_t version{kConfigVersion};
  DhChain<S, kMaxJoints> chain{};        // robot model, joint limits, clearances
  SafetyParamsSpec<S> safety{};          // braking (T_r, T_b policy), margin, control period
  S search_tolerance{S(1.0 / 512)};      // delta bisection tolerance
  Channel2Config<S> channel2{};
  VisionMarginConfig<S> vision_margin{};
  Micros period_us{2000};                // control period
  Micros cycle_budget_us{1000};          // step() longer than this is a FAULT (measured by caller)
  Micros vision_max_age_us{100000};      // latency + time since reception
  Micros robot_watchdog_us{6000};        // no accepted RobotState for this long
  std::uint32_t max_robot_gap{2};        // lost RobotStates between two accepted ones
  std::uint32_t max_vision_gap{3};
  Micros hold_us[kStopCauseCount]{};     // per cause, docs/firmware.md
  S obey_tol[kMaxJoints]{};              // rad/s
  std::uint32_t obey_trip_cycles{3};
  std::uint32_t actual_zone_trip_cycles{5};
  S standstill_tol{S(0.02)};             // rad/s: |qd_est| below this on every joint = at rest
  Micros stop_escalation_us{1500000};    // PROTECTIVE_STOP without standstill -> FAULT
  std::uint32_t diag_period_cycles{50};  // one Diagnostics every 100 ms
  // CRC reject-rate monitor (docs/protocol.md 8.5): more than crc_reject_limit CRC rejects on one
  // link within crc_window_us is a stop cause; 1 per hour keeps the residual rate below 1e-9/h.
  std::uint32_t crc_reject_limit{1};
  Micros crc_window_us{3600000000ull};
  std::uint32_t cap_shapes{kFwMaxHumanShapes};
  std::uint32_t cap_vertices{kFwMaxPolytopeVertices};
  std::uint32_t crc{0};                  // config_crc() of every field above
};

namespace config_detail {
struct CrcAcc {
  std::uint32_t reg{proto::kCrc32cInit};
  void bytes(const void* p, std::size_t n) {
    reg = proto::crc32c_update(reg, static_cast<const std::uint8_t*>(p), n);
  }
  void u32(std::uint32_t v) {
    std::uint8_t b[4];
    for (int i = 0; i < 4; ++i) b[i] = static_cast<std::uint8_t>(v >> (8 * i));  // bound: 4
    bytes(b, 4);
  }
  void u64(std::uint64_t v) {
    u32(static_cast<std::uint32_t>(v));
    u32(static_cast<std::uint32_t>(v >> 32));
  }
  void f(float v) {
    std::uint32_t u = 0;
    std::memcpy(&u, &v, 4);
    u32(u);
  }
  void f(double v) {
    std::uint64_t u = 0;
    std::memcpy(&u, &v, 8);
    u64(u);
  }
  void row(const DhRow<float>& r) { f(r.d); f(r.a); f(r.alpha); f(r.theta_offset); }
  void row(const DhRow<double>& r) { f(r.d); f(r.a); f(r.alpha); f(r.theta_offset); }
};
}  // namespace config_detail

// CRC-32C over every field but `crc`, little-endian, IEEE bit patterns, fixed order.
template <class S>
inline std::uint32_t config_crc(const FwConfig<S>& c) {
  config_detail::CrcAcc a;
  a.u32(c.version);
  a.u32(static_cast<std::uint32_t>(c.chain.convention));
  a.u64(c.chain.n_joints);
  for (std::size_t i = 0; i < kMaxJoints; ++i) {  // bound: kMaxJoints
    a.row(c.chain.row[i]);
    a.f(c.chain.q_min[i]); a.f(c.chain.q_max[i]); a.f(c.chain.qd_max[i]); a.f(c.chain.qdd_max[i]);
  }
  a.u32(c.chain.has_flange ? 1u : 0u);
  a.row(c.chain.flange);
  for (std::size_t i = 0; i < kMaxJoints + 1; ++i) a.f(c.chain.clearance[i]);  // bound: kMaxJoints + 1
  const BrakingPolicy<S>& b = c.safety.braking;
  a.u32(static_cast<std::uint32_t>(b.mode)); a.f(b.Tb); a.f(b.Tr); a.u64(b.n_joints);
  for (std::size_t i = 0; i < kMaxJoints; ++i) a.f(b.qdd_max[i]);  // bound: kMaxJoints
  a.u32(static_cast<std::uint32_t>(c.safety.margin.policy));
  a.f(c.safety.margin.C); a.f(c.safety.margin.Z_d); a.f(c.safety.margin.Z_r);
  a.f(c.safety.control_period);
  a.f(c.search_tolerance);
  a.f(c.channel2.agree_band); a.f(c.channel2.fk_tol);
  a.f(c.vision_margin.degraded_extra); a.f(c.vision_margin.degraded_age_factor);
  a.u64(c.period_us); a.u64(c.cycle_budget_us); a.u64(c.vision_max_age_us);
  a.u64(c.robot_watchdog_us); a.u32(c.max_robot_gap); a.u32(c.max_vision_gap);
  for (std::size_t i = 0; i < kStopCauseCount; ++i) a.u64(c.hold_us[i]);  // bound: kStopCauseCount
  for (std::size_t i = 0; i < kMaxJoints; ++i) a.f(c.obey_tol[i]);        // bound: kMaxJoints
  a.u32(c.obey_trip_cycles); a.u32(c.actual_zone_trip_cycles); a.f(c.standstill_tol);
  a.u64(c.stop_escalation_us); a.u32(c.diag_period_cycles);
  a.u32(c.crc_reject_limit); a.u64(c.crc_window_us);
  a.u32(c.cap_shapes); a.u32(c.cap_vertices);
  return proto::crc32c_final(a.reg);
}

template <class S>
inline void seal_config(FwConfig<S>& c) { c.crc = config_crc(c); }

// Consistency rules beyond the core's (docs/firmware.md): InvalidArgument for a wrong version,
// capacities different from the build's, or a braking policy whose joint count differs from the
// chain's; OutOfRange for a period/budget/timeout/hold/tolerance outside its documented range;
// otherwise the status of chain.validate() and make_safety_params (strict). params_out on Ok.
template <class S>
inline Status validate_config(const FwConfig<S>& c, SafetyParams<S>& params_out) {
  if (c.version != kConfigVersion) return Status::InvalidArgument;
  if (c.cap_shapes != kFwMaxHumanShapes || c.cap_vertices != kFwMaxPolytopeVertices)
    return Status::InvalidArgument;
  Status st = c.chain.validate();
  if (st != Status::Ok) return st;
  if (c.safety.braking.mode == BrakingPolicy<S>::Adaptive && c.safety.braking.n_joints != c.chain.n_joints)
    return Status::InvalidArgument;
  SafetyParams<S> p;
  st = make_safety_params(c.safety, p);
  if (st != Status::Ok) return st;
  // The period on the wire and the core's control period are the same number.
  const S period = S(c.period_us) * S(1e-6);
  if (c.period_us < 500 || c.period_us > 20000) return Status::OutOfRange;
  if (!(std::fabs(period - c.safety.control_period) <= S(1e-6))) return Status::InvalidArgument;
  if (c.cycle_budget_us == 0 || c.cycle_budget_us > c.period_us) return Status::OutOfRange;
  if (!(c.search_tolerance > S(0) && c.search_tolerance <= S(0.05))) return Status::OutOfRange;
  if (!(c.channel2.agree_band >= S(0) && c.channel2.agree_band <= S(1))) return Status::OutOfRange;
  if (!(c.channel2.fk_tol > S(0) && c.channel2.fk_tol <= S(0.01))) return Status::OutOfRange;
  if (!(c.vision_margin.degraded_extra >= S(0) && c.vision_margin.degraded_extra <= S(0.5)) ||
      !(c.vision_margin.degraded_age_factor >= S(1) && c.vision_margin.degraded_age_factor <= S(10)))
    return Status::OutOfRange;
  if (c.vision_max_age_us < c.period_us || c.vision_max_age_us > 1000000) return Status::OutOfRange;
  if (c.robot_watchdog_us < 2 * c.period_us || c.robot_watchdog_us > 100000) return Status::OutOfRange;
  for (std::size_t i = 0; i < kStopCauseCount; ++i)  // bound: kStopCauseCount
    if (c.hold_us[i] > 60000000) return Status::OutOfRange;
  for (std::size_t i = 0; i < c.chain.n_joints; ++i)  // bound: kMaxJoints
    if (!(c.obey_tol[i] >= S(0) && c.obey_tol[i] <= c.chain.qd_max[i])) return Status::OutOfRange;
  if (c.obey_trip_cycles < 1 || c.obey_trip_cycles > 50 || c.actual_zone_trip_cycles < 1 ||
      c.actual_zone_trip_cycles > 50)
    return Status::OutOfRange;
  if (!(c.standstill_tol > S(0))) return Status::OutOfRange;
  if (c.stop_escalation_us < c.period_us || c.stop_escalation_us > 10000000) return Status::OutOfRange;
  if (c.diag_period_cycles < 1 || c.diag_period_cycles > 10000) return Status::OutOfRange;
  if (c.crc_reject_limit > kMaxCrcRejectLimit || c.crc_window_us < 1000000 ||
      c.crc_window_us > 86400000000ull)
    return Status::OutOfRange;
  // The reaction-time hold of the obey monitor must fit its ring (kMaxHoldCycles).
  if (!(c.safety.braking.Tr <= S(kMaxHoldCycles - 1) * period)) return Status::OutOfRange;
  params_out = p;
  return Status::Ok;
}

// The shipped default: UR5e, constant T_b = 0.2823 s (paper), T_r = 10 ms, ISO/TS 15066 margin.
template <class S>
inline FwConfig<S> default_config() {
  FwConfig<S> c;
  (void)make_preset(Preset::Ur5e, c.chain);
  c.safety.braking.mode = BrakingPolicy<S>::Constant;
  c.safety.braking.Tb = S(0.2823);
  c.safety.braking.Tr = S(0.01);
  c.safety.braking.n_joints = c.chain.n_joints;
  for (std::size_t i = 0; i < kMaxJoints; ++i) c.safety.braking.qdd_max[i] = c.chain.qdd_max[i];  // bound: kMaxJoints
  c.safety.control_period = S(0.002);
  // Hold times: 0.5 s for the vision causes and the zone, 1 s for robot-side causes.
  const Micros hold[kStopCauseCount] = {500000, 500000, 1000000, 500000, 1000000, 1000000,
                                        1000000, 1000000, 500000, 1000000, 1000000, 1000000,
                                        500000};
  for (std::size_t i = 0; i < kStopCauseCount; ++i) c.hold_us[i] = hold[i];  // bound: kStopCauseCount
  for (std::size_t i = 0; i < kMaxJoints; ++i) c.obey_tol[i] = S(0.05);       // bound: kMaxJoints
  seal_config(c);
  return c;
}

}  // namespace dz::fw
