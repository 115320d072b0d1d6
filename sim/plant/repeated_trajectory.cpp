#include "sim/plant/repeated_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dz::sim {

PingPongTrajectory::PingPongTrajectory(const NominalTrajectory& base, int legs, double dwell)
    : base_(base), legs_(legs), dwell_(dwell) {
  if (legs < 1 || !(dwell >= 0)) throw std::invalid_argument("ping-pong: legs >= 1, dwell >= 0");
}

TrajectorySample PingPongTrajectory::sample(double tau) const {
  const double T = base_.duration(), leg = T + dwell_;
  tau = std::clamp(tau, 0.0, duration());
  int k = int(std::floor(tau / leg));
  if (k >= legs_) k = legs_ - 1;
  const double local = std::min(tau - k * leg, T);  // dwell: rest at the leg's goal
  if (k % 2 == 0) return base_.sample(local);
  TrajectorySample s = base_.sample(T - local);
  s.qd = -s.qd;
  return s;
}

}  // namespace dz::sim
