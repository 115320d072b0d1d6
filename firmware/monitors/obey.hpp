// "The robot obeys" (docs/firmware.md, "Monitors"). The joint velocity estimated from two
// consecutive accepted RobotStates, qd_est = (q_k - q_{k-1}) / (t_k - t_{k-1}) (controller
// timestamps), must stay within the ENVELOPE a robot that obeys can reach:
//   target_i(k) = delta_cmd(k) |qd_n,i(k)|                 the speed the last command allows
//   hold_i(k)   = max of target_i over the last hold_cycles cycles   (reaction time T_r:
//                 the robot may keep the previous command that long, braking.hpp)
//   env_i(k)    = max(hold_i(k), env_i(k-1) - decel_i dt)  (then it decelerates at decel_i or
//                 faster: qdd_max of eq. 14, or qd_max / T_b for the constant policy)
// Violation: |qd_est,i| > max(env_i(k-1), env_i(k)) + tol_i (the mean velocity over
// [t_{k-1}, t_k] is bounded by the envelope at the start of the interval, or by the command
// sent at its start, which hold_i(k) includes). trip after trip_cycles consecutive violations.
// A robot that keeps its speed v after delta drops trips after at most
//   T_trip = T_r + tol / decel + (trip_cycles + 1) * period        (docs/firmware.md).
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "firmware/io/inputs.hpp"
#include "safety/core/capacities.hpp"
#include "safety/core/status.hpp"
#include "safety/core/vec.hpp"

namespace dz::fw {

// Cycles of reaction-time hold (ceil(T_r / period) + 1 <= this). WCET: O(this * kMaxJoints).
inline constexpr std::size_t kMaxHoldCycles = 64;

template <class S>
struct ObeyConfig {
  std::size_t n_joints{0};
  S decel[kMaxJoints]{};    // rad/s^2, > 0
  S tol[kMaxJoints]{};      // rad/s, >= 0 (estimation noise: q resolution / period)
  std::size_t hold_cycles{1};   // 1..kMaxHoldCycles
  std::uint32_t trip_cycles{1}; // >= 1
  Micros max_dt_us{10000};      // a larger gap between two states restarts the estimate
};

enum class ObeyVerdict : std::uint8_t { NoEstimate = 0, Ok = 1, Violation = 2, Trip = 3 };

template <class S>
struct ObeyMonitor {
  bool have_prev{false};
  S q_prev[kMaxJoints]{};
  Micros t_prev{0};
  S env[kMaxJoints]{};
  S hold_ring[kMaxHoldCycles][kMaxJoints]{};
  std::size_t ring_pos{0};
  std::uint32_t consecutive{0};
  S qd_est[kMaxJoints]{};  // last estimate (rad/s), valid when have_estimate
  bool have_estimate{false};
  S worst_excess{0};       // rad/s, largest |qd_est| - env - tol seen (diagnostics)

  void reset() { *this = ObeyMonitor{}; }

  // One accepted RobotState. delta_cmd: the delta of the command most recently SENT (in [0,1]).
  ObeyVerdict update(const ObeyConfig<S>& cfg, const S* q, const S* qd_n, Micros t_robot,
                     S delta_cmd) {
    const std::size_t n = cfg.n_joints <= kMaxJoints ? cfg.n_joints : kMaxJoints;
    const std::size_t hc = cfg.hold_cycles >= 1 && cfg.hold_cycles <= kMaxHoldCycles ? cfg.hold_cycles : kMaxHoldCycles;
    const S dcmd = (delta_cmd >= S(0) && delta_cmd <= S(1)) ? delta_cmd : S(1);  // NaN: widest
    // The target of this cycle into the hold ring.
    for (std::size_t i = 0; i < n; ++i) hold_ring[ring_pos][i] = dcmd * std::fabs(qd_n[i]);  // bound: kMaxJoints
    ring_pos = (ring_pos + 1) % hc;
    S hold[kMaxJoints]{};
    for (std::size_t c = 0; c < hc; ++c)              // bound: kMaxHoldCycles
      for (std::size_t i = 0; i < n; ++i)             // bound: kMaxJoints
        hold[i] = std::fmax(hold[i], hold_ring[c][i]);
    ObeyVerdict v = ObeyVerdict::NoEstimate;
    have_estimate = false;
    if (have_prev && t_robot > t_prev && t_robot - t_prev <= cfg.max_dt_us) {
      const S dt = S(t_robot - t_prev) * S(1e-6);
      bool violated = false;
      for (std::size_t i = 0; i < n; ++i) {  // bound: kMaxJoints
        qd_est[i] = (q[i] - q_prev[i]) / dt;
        // The command sent at the start of this interval is in hold (the ring holds it now).
        const S env_new = std::fmax(hold[i], env[i] - cfg.decel[i] * dt);
        const S excess = std::fabs(qd_est[i]) - std::fmax(env[i], env_new) - cfg.tol[i];
        if (!(excess <= S(0))) violated = true;  // NaN violates
        if (excess > worst_excess) worst_excess = excess;
        env[i] = env_new;
      }
      have_estimate = true;
      consecutive = violated ? consecutive + 1 : 0;
      v = violated ? (consecutive >= cfg.trip_cycles ? ObeyVerdict::Trip : ObeyVerdict::Violation)
                   : ObeyVerdict::Ok;
    } else {
      // First state or a gap: the envelope restarts at the hold (the robot may move at it).
      for (std::size_t i = 0; i < n; ++i) env[i] = std::fmax(env[i], hold[i]);  // bound: kMaxJoints
    }
    for (std::size_t i = 0; i < n; ++i) q_prev[i] = q[i];  // bound: kMaxJoints
    t_prev = t_robot;
    have_prev = true;
    return v;
  }
};

}  // namespace dz::fw
