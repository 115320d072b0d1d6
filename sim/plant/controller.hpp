// Robot controller models in scaled time (paper Section V.A). The safety function commands
// delta_k in [0, 1] every control period dt (2 ms); the robot follows q_n(tau):
//   ScaledTimeController   tau_{k+1} = tau_k + delta_k dt, q_{k+1} = q_n(tau_{k+1})  (immediate)
//   LaggedController       the applied scaling s follows delta_k with its rate bounded so that
//                          the joint velocity change it causes respects qdd_max:
//                            |s_{k+1} - s_k| <= dt * min_i qdd_max_i / |qd_n,i(tau_k)|,
//                          tau_{k+1} = tau_k + s_{k+1} dt. delta is obeyed with a lag.
// The actual joint velocity of the robot after step k is qd = s_{k+1} qd_n(tau_{k+1}) (s = delta
// for the immediate model); the referee checks that velocity.
#pragma once
#include <memory>

#include "sim/plant/trajectory.hpp"

namespace dz::sim {

struct PlantState {
  double t{0};      // s, wall time
  double tau{0};    // s, nominal time
  double s{0};      // applied speed scaling in [0, 1] (the delta the robot actually runs at)
  JointVec q = JointVec::Zero();     // rad, q_n(tau)
  JointVec qd_n = JointVec::Zero();  // rad/s, nominal velocity dq_n/dtau at tau
  JointVec qd = JointVec::Zero();    // rad/s, actual velocity s * qd_n
};

class Controller {
 public:
  // `traj` must outlive the controller. dt: control period (s), > 0.
  Controller(const NominalTrajectory& traj, double dt);
  virtual ~Controller() = default;
  const PlantState& state() const { return st_; }
  const NominalTrajectory& trajectory() const { return traj_; }
  double dt() const { return dt_; }
  bool finished() const { return st_.tau >= traj_.duration(); }
  // One control period with the commanded scaling delta (clamped to [0, 1]; NaN -> 0).
  void step(double delta);

 protected:
  virtual double applied_scaling(double delta) const = 0;  // s_{k+1} from st_ and delta

 private:
  void set_tau(double tau, double s);
  const NominalTrajectory& traj_;
  double dt_;
  PlantState st_;
};

class ScaledTimeController : public Controller {
 public:
  using Controller::Controller;

 protected:
  double applied_scaling(double delta) const override { return delta; }
};

class LaggedController : public Controller {
 public:
  // qdd_max: joint deceleration bounds (rad/s^2, > 0 on the n active joints).
  LaggedController(const NominalTrajectory& traj, double dt, const JointVec& qdd_max);

 protected:
  double applied_scaling(double delta) const override;

 private:
  JointVec qdd_max_;
};

}  // namespace dz::sim
