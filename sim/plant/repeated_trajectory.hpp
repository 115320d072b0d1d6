// A palletizing cycle: the base trajectory forward, a dwell at the goal, backward, a dwell at the
// start, ... `legs` times (odd legs run q_n(T - tau), their velocity negated).
#pragma once
#include "sim/plant/trajectory.hpp"

namespace dz::sim {

class PingPongTrajectory : public NominalTrajectory {
 public:
  // `base` must outlive this object. legs >= 1, dwell >= 0 (s).
  PingPongTrajectory(const NominalTrajectory& base, int legs, double dwell);
  double duration() const override { return legs_ * (base_.duration() + dwell_); }
  std::size_t n_joints() const override { return base_.n_joints(); }
  TrajectorySample sample(double tau) const override;

 private:
  const NominalTrajectory& base_;
  int legs_;
  double dwell_;
};

}  // namespace dz::sim
