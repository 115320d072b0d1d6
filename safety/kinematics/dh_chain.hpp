// Denavit-Hartenberg chain description of a serial manipulator with revolute joints only.
// Standard DH: A_i = Rz(q_i + theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i); joint i turns about z_{i-1}.
// Modified (Craig) DH: A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(q_i + theta_i) Tz(d_i); joint i turns
// about z_i. For Modified chains DhRow::a / DhRow::alpha hold a_{i-1} / alpha_{i-1} of the table.
// See docs/kinematics.md.
#pragma once
#include <cstddef>
#include <cstdint>

#include "safety/core/capacities.hpp"
#include "safety/core/status.hpp"
#include "safety/core/vec.hpp"

namespace dz {

enum class DhConvention : std::uint8_t { Standard, Modified };

template <class S>
struct DhRow {
  S d{0};
  S a{0};
  S alpha{0};
  S theta_offset{0};
  bool is_finite_row() const {
    return all_finite<S>(d, a, alpha, theta_offset);
  }
};

// Joint-space vector with capacity N; only the first n_joints entries are read.
template <class S, std::size_t N>
using JointVector = Eigen::Matrix<S, int(N), 1>;

namespace kin_detail {
// Non-deduced context: S and N come from the chain, so Eigen expressions (q + h * qd,
// JV::Zero()) convert to a fixed-size JointVector instead of failing template deduction.
template <class T>
struct NonDeduced {
  using type = T;
};
template <class S, std::size_t N>
using JointArg = typename NonDeduced<JointVector<S, N>>::type;
}  // namespace kin_detail

// N = capacity (compile time), n_joints = active joint count (run time, 1 <= n_joints <= N).
// WCET: every loop over joints/links is bounded by N (kMaxJoints for presets), see capacities.hpp.
template <class S, std::size_t N = kMaxJoints>
struct DhChain {
  static_assert(N >= 1, "a chain has at least one joint");
  static constexpr std::size_t kCapacity = N;

  DhConvention convention{DhConvention::Standard};
  std::size_t n_joints{0};
  DhRow<S> row[N]{};
  bool has_flange{false};  // one fixed row after the last joint (no joint variable)
  DhRow<S> flange{};
  S q_min[N]{};    // rad
  S q_max[N]{};    // rad
  S qd_max[N]{};   // rad/s, > 0
  S qdd_max[N]{};  // rad/s^2, > 0 (deceleration bound for eq. 14)
  S clearance[N + 1]{};  // per-link clearance Delta_i (m), >= 0

  // Links are segments O(i-1)->O(i): one per joint plus one for the flange row.
  std::size_t n_links() const { return n_joints + (has_flange ? std::size_t(1) : std::size_t(0)); }
  std::size_t n_frames() const { return n_links() + 1; }

  // InvalidArgument if n_joints is not in [1, N]; NonFinite if an active entry is NaN/Inf;
  // OutOfRange if q_min >= q_max, a limit beyond +-kMaxJointAngle (the FK domain,
  // capacities.hpp), qd_max <= 0, qdd_max <= 0 or clearance < 0.
  Status validate() const {
    if (n_joints < 1 || n_joints > N) return Status::InvalidArgument;
    if (convention != DhConvention::Standard && convention != DhConvention::Modified)
      return Status::InvalidArgument;
    for (std::size_t i = 0; i < n_joints; ++i) {  // bound: N
      if (!all_finite<S>(row[i].d, row[i].a, row[i].alpha, row[i].theta_offset, q_min[i], q_max[i],
                         qd_max[i], qdd_max[i]))
        return Status::NonFinite;
    }
    if (has_flange && !flange.is_finite_row()) return Status::NonFinite;
    const std::size_t nl = n_links();
    for (std::size_t i = 0; i < nl; ++i) {  // bound: N + 1
      if (!is_finite(clearance[i])) return Status::NonFinite;
    }
    for (std::size_t i = 0; i < n_joints; ++i) {  // bound: N
      if (!(q_min[i] < q_max[i]) || !(qd_max[i] > S(0)) || !(qdd_max[i] > S(0)))
        return Status::OutOfRange;
      if (!(q_min[i] >= -S(kMaxJointAngle)) || !(q_max[i] <= S(kMaxJointAngle)))
        return Status::OutOfRange;
    }
    for (std::size_t i = 0; i < nl; ++i) {  // bound: N + 1
      if (!(clearance[i] >= S(0))) return Status::OutOfRange;
    }
    return Status::Ok;
  }
};

// Ok if q_min <= q <= q_max and |qd| <= qd_max on every active joint (the limits lie within
// +-kMaxJointAngle by validate(), so this also enforces the FK domain). Every robot-level entry
// of the core (delta_search, closed_form_delta) calls it with qd = qd_n: a state outside the
// limits answers OutOfRange, delta = 0. An invalid chain answers validate()'s status, NaN/Inf in q
// or qd NonFinite, a value beyond a limit OutOfRange.
template <class S, std::size_t N>
Status check_joint_limits(const DhChain<S, N>& chain, const kin_detail::JointArg<S, N>& q,
                          const kin_detail::JointArg<S, N>& qd) {
  const Status cs = chain.validate();  // its own status: e.g. OutOfRange for limits beyond 64 rad
  if (cs != Status::Ok) return cs;
  const std::size_t n = chain.n_joints;
  for (std::size_t i = 0; i < n; ++i) {  // bound: N
    const Eigen::Index k = Eigen::Index(i);
    if (!is_finite(q[k]) || !is_finite(qd[k])) return Status::NonFinite;
  }
  for (std::size_t i = 0; i < n; ++i) {  // bound: N
    const Eigen::Index k = Eigen::Index(i);
    if (q[k] < chain.q_min[i] || q[k] > chain.q_max[i]) return Status::OutOfRange;
    if (std::fabs(qd[k]) > chain.qd_max[i]) return Status::OutOfRange;
  }
  return Status::Ok;
}

}  // namespace dz
