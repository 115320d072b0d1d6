#include "sim/plant/controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dz::sim {

Controller::Controller(const NominalTrajectory& traj, double dt) : traj_(traj), dt_(dt) {
  if (!(dt > 0)) throw std::invalid_argument("controller: dt must be > 0");
  set_tau(0, 1);
  st_.s = 0;  // at rest before the first command
  st_.qd.setZero();
}

void Controller::set_tau(double tau, double s) {
  const TrajectorySample x = traj_.sample(tau);
  st_.tau = tau;
  st_.s = s;
  st_.q = x.q;
  st_.qd_n = x.qd;
  st_.qd = s * x.qd;
}

void Controller::step(double delta) {
  if (!(delta >= 0)) delta = 0;  // NaN -> stop
  delta = std::min(delta, 1.0);
  const double s = std::clamp(applied_scaling(delta), 0.0, 1.0);
  const double tau = std::min(st_.tau + s * dt_, traj_.duration());  // tau_{k+1} = tau_k + s dt
  st_.t += dt_;
  set_tau(tau, s);
}

LaggedController::LaggedController(const NominalTrajectory& traj, double dt,
                                   const JointVec& qdd_max)
    : Controller(traj, dt), qdd_max_(qdd_max) {
  for (std::size_t i = 0; i < traj.n_joints(); ++i)
    if (!(qdd_max[Eigen::Index(i)] > 0))
      throw std::invalid_argument("lagged controller: qdd_max must be > 0");
}

double LaggedController::applied_scaling(double delta) const {
  const PlantState& st = state();
  double rate = std::numeric_limits<double>::infinity();  // max |ds/dt|
  for (std::size_t i = 0; i < trajectory().n_joints(); ++i) {
    const double v = std::fabs(st.qd_n[Eigen::Index(i)]);
    if (v > 0) rate = std::min(rate, qdd_max_[Eigen::Index(i)] / v);
  }
  const double ds = rate * dt();
  return std::clamp(delta, st.s - ds, st.s + ds);
}

}  // namespace dz::sim
