// Robot description of the CLI inputs: a preset name ("comau_smartsix") or an inline DH object
// {"convention": "standard"|"modified", "dh": [[d, a, alpha, theta_offset], ...], ...}.
// See docs/state-format.md. Host code: throws InputError naming the field.
#pragma once
#include <string>
#include <vector>

#include "safety/kinematics/dh_chain.hpp"
#include "sim/lib/json_fields.hpp"

namespace dz::sim {

struct RobotSpec {
  std::string name;                 // preset name, or "inline"
  DhChain<double, kMaxJoints> chain;  // validated chain (clearance 0 on every link)
};

// Defaults of an inline chain when its limits are not given (documented in state-format.md).
inline constexpr double kInlineDefaultQLimit = kMaxJointAngle;  // rad: the core's FK domain
inline constexpr double kInlineDefaultQdMax = 1000.0;     // rad/s
inline constexpr double kInlineDefaultQddMax = 1000.0;    // rad/s^2

// Parses `v` found at `path` (normally "robot").
RobotSpec parse_robot(const Json& v, const std::string& path);

// q (rad) and qd (rad/s) of length n_joints, finite, within [q_min, q_max] and |qd| <= qd_max.
std::vector<double> parse_joint_positions(const Json& v, const std::string& path,
                                          const RobotSpec& robot);
std::vector<double> parse_joint_velocities(const Json& v, const std::string& path,
                                           const RobotSpec& robot);

// Same chain in another scalar (e.g. float); InputError(path) if it no longer validates.
template <class S>
DhChain<S, kMaxJoints> cast_chain(const DhChain<double, kMaxJoints>& c);

// q/qd as a fixed-size joint vector (entries past n_joints are zero).
template <class S>
JointVector<S, kMaxJoints> to_joint_vector(const std::vector<double>& x);

}  // namespace dz::sim
