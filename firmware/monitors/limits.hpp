// Joint positions and nominal velocities within the configured limits, and the decoded
// RobotState consistent with the configured robot (docs/firmware.md, "Monitors").
#pragma once
#include <cmath>
#include <cstdint>

#include "firmware/io/inputs.hpp"
#include "safety/kinematics/dh_chain.hpp"

namespace dz::fw {

enum class LimitVerdict : std::uint8_t { Ok = 0, JointCount = 1, NonFinite = 2, Position = 3, Velocity = 4, Delta = 5 };

// q within [q_min, q_max], |qd_n| <= qd_max, the controller's delta in [0, 1], every value finite.
template <class S, std::size_t N>
inline LimitVerdict check_robot_limits(const DhChain<S, N>& chain, const RobotStateIn<S>& r) {
  if (r.n_joints != chain.n_joints || r.n_joints > N) return LimitVerdict::JointCount;
  for (std::size_t i = 0; i < r.n_joints; ++i)  // bound: N
    if (!is_finite(r.q[i]) || !is_finite(r.qd_n[i])) return LimitVerdict::NonFinite;
  if (!is_finite(r.delta_applied)) return LimitVerdict::NonFinite;
  for (std::size_t i = 0; i < r.n_joints; ++i) {  // bound: N
    if (r.q[i] < chain.q_min[i] || r.q[i] > chain.q_max[i]) return LimitVerdict::Position;
    if (std::fabs(r.qd_n[i]) > chain.qd_max[i]) return LimitVerdict::Velocity;
  }
  if (!(r.delta_applied >= S(0) && r.delta_applied <= S(1))) return LimitVerdict::Delta;
  return LimitVerdict::Ok;
}

}  // namespace dz::fw
