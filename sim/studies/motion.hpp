// Random nominal motions of the Comau for the studies (Part I scenarios, Part II "paths" states):
// duration T ~ U[t_min, t_max]; q_s, q_g uniform within the joint limits clipped to +-pi, redrawn
// until the flange origins are at least min_tcp_distance apart ("far apart") and the quintic's
// peak joint speed 1.875 |q_g - q_s| / T is within qd_max. Bounded: throws after kMaxDraws.
#pragma once
#include "sim/baselines/baselines.hpp"
#include "sim/campaign/rng.hpp"

namespace dz::sim {

inline constexpr int kMaxDraws = 10000;

struct NominalMotion {
  JV q_s = JV::Zero(), q_g = JV::Zero();
  double T{1};
  double tcp_distance{0};  // m, |O_6(q_g) - O_6(q_s)|
};

NominalMotion draw_nominal_motion(RunRng& rng, double t_min, double t_max, double min_tcp_distance);

}  // namespace dz::sim
