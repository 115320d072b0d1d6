// Shared helpers of the kinematics tests: random joint states inside the preset limits.
#pragma once
#include <random>

#include "safety/kinematics/presets.hpp"
#include "safety/kinematics/wire_model.hpp"

namespace dz {
namespace kin_test {

using Chain = DhChain<double, kMaxJoints>;
using JV = JointVector<double, kMaxJoints>;
using Wire = WireModel<double, kMaxJoints>;

inline constexpr Preset kAllPresets[] = {Preset::ComauSmartSix, Preset::Ur5e, Preset::Ur10e,
                                         Preset::FrankaPanda, Preset::KukaIiwa14};

inline Chain preset(Preset p) {
  Chain c;
  if (make_preset(p, c) != Status::Ok) c.n_joints = 0;  // makes every later call fail loudly
  return c;
}

// q uniform in [q_min, q_max], qd uniform in [-qd_max, qd_max]; unused entries 0.
inline void random_state(const Chain& c, std::mt19937_64& rng, JV& q, JV& qd) {
  q.setZero();
  qd.setZero();
  for (std::size_t i = 0; i < c.n_joints; ++i) {
    std::uniform_real_distribution<double> uq(c.q_min[i], c.q_max[i]);
    std::uniform_real_distribution<double> uqd(-c.qd_max[i], c.qd_max[i]);
    q[Eigen::Index(i)] = uq(rng);
    qd[Eigen::Index(i)] = uqd(rng);
  }
}

}  // namespace kin_test
}  // namespace dz
