// Nominal trajectories of the robot controller model (paper Section V.A): q_n(tau) and its
// derivative dq_n/dtau, tau the nominal time in [0, duration()]. Before 0 the trajectory holds its
// start, after duration() its goal, both with zero velocity. Host-only (sim/): double, STL.
//   QuinticTrajectory        q_s -> q_g, zero boundary velocity and acceleration
//   TrapezoidProfile         path parameter s(tau) in [0, L]: accel, cruise, decel (trapezoidal)
//   JointPathTrajectory      trapezoidal profile along a piecewise-linear joint path
//   CartesianPathTrajectory  trapezoidal profile along a Cartesian path of the tool point,
//                            joint values from a position IK table (docs/simulator.md section 1)
#pragma once
#include <cstddef>
#include <functional>
#include <vector>

#include "safety/core/capacities.hpp"
#include "safety/core/vec.hpp"
#include "safety/kinematics/dh_chain.hpp"

namespace dz::sim {

using JointVec = JointVector<double, kMaxJoints>;

struct TrajectorySample {
  JointVec q = JointVec::Zero();    // rad, q_n(tau)
  JointVec qd = JointVec::Zero();   // rad/s, dq_n/dtau (the nominal joint velocity qd_n)
  JointVec qdd = JointVec::Zero();  // rad/s^2, d^2q_n/dtau^2
};

class NominalTrajectory {
 public:
  virtual ~NominalTrajectory() = default;
  virtual double duration() const = 0;         // s, nominal time of the whole motion
  virtual std::size_t n_joints() const = 0;
  virtual TrajectorySample sample(double tau) const = 0;
};

// Quintic polynomial q_s + (q_g - q_s)(10 u^3 - 15 u^4 + 6 u^5), u = tau / T.
class QuinticTrajectory : public NominalTrajectory {
 public:
  QuinticTrajectory(const JointVec& q_s, const JointVec& q_g, std::size_t n, double T);
  double duration() const override { return T_; }
  std::size_t n_joints() const override { return n_; }
  TrajectorySample sample(double tau) const override;

 private:
  JointVec q_s_, q_g_;
  std::size_t n_;
  double T_;
};

// Trapezoidal velocity profile of a path parameter s in [0, length]: constant acceleration for
// t_acc, cruise, constant deceleration for t_acc, total duration T (requires 0 < 2 t_acc <= T).
// Cruise speed = length / (T - t_acc).
struct TrapezoidProfile {
  double length{1}, T{1}, t_acc{0.2};
  double cruise() const { return length / (T - t_acc); }
  void eval(double tau, double& s, double& sd, double& sdd) const;
};

// Trapezoidal profile along the polyline through `waypoints` in joint space (arc length in the
// Euclidean joint norm). The direction changes at interior waypoints are velocity jumps: give a
// single segment, or dense waypoints, for a smooth motion.
class JointPathTrajectory : public NominalTrajectory {
 public:
  JointPathTrajectory(std::vector<JointVec> waypoints, std::size_t n, double T, double t_acc);
  double duration() const override { return prof_.T; }
  std::size_t n_joints() const override { return n_; }
  TrajectorySample sample(double tau) const override;
  const TrapezoidProfile& profile() const { return prof_; }

 private:
  std::vector<JointVec> wp_;
  std::vector<double> cum_;  // arc length at each waypoint
  std::size_t n_;
  TrapezoidProfile prof_;
};

// A Cartesian path of the tool point p(s), s in [0, length] the arc length (m), with its unit
// tangent. Used by CartesianPathTrajectory.
struct CartesianPath {
  double length{0};
  std::function<Vec3<double>(double)> point;
};

// Trapezoidal profile along a Cartesian path of the tool point (the last frame origin). Joint
// values: a table q(s) built once by a damped Newton position IK on joints 1..3 (the wrist joints
// 4..n keep their values in q_seed), every `table_step` metres of arc length, each solve seeded by
// the previous one; between entries q(s) is a cubic Hermite interpolation (C1). Throws
// std::runtime_error if a point is out of reach (IK residual > 1e-6 m).
class CartesianPathTrajectory : public NominalTrajectory {
 public:
  CartesianPathTrajectory(const DhChain<double, kMaxJoints>& chain, CartesianPath path,
                          const JointVec& q_seed, double T, double t_acc,
                          double table_step = 0.002);
  double duration() const override { return prof_.T; }
  std::size_t n_joints() const override { return n_; }
  TrajectorySample sample(double tau) const override;
  const TrapezoidProfile& profile() const { return prof_; }
  const CartesianPath& path() const { return path_; }
  // Largest IK residual over the table (m).
  double max_ik_residual() const { return max_residual_; }

 private:
  void q_of_s(double s, JointVec& q, JointVec& dq_ds, JointVec& d2q_ds2) const;
  CartesianPath path_;
  std::size_t n_;
  TrapezoidProfile prof_;
  double step_;
  std::vector<JointVec> q_tab_, dq_tab_;  // q(s_i), dq/ds(s_i)
  double max_residual_{0};
};

// Tool point (last frame origin) of `chain` at q, base frame (m).
Vec3<double> tool_point(const DhChain<double, kMaxJoints>& chain, const JointVec& q);

}  // namespace dz::sim
