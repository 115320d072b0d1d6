#include "sim/plant/trajectory.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "safety/kinematics/wire_model.hpp"

namespace dz::sim {

QuinticTrajectory::QuinticTrajectory(const JointVec& q_s, const JointVec& q_g, std::size_t n,
                                     double T)
    : q_s_(q_s), q_g_(q_g), n_(n), T_(T) {
  if (!(T > 0) || n < 1 || n > kMaxJoints)
    throw std::invalid_argument("quintic trajectory: duration must be > 0, 1 <= n <= 7");
}

TrajectorySample QuinticTrajectory::sample(double tau) const {
  const double u = std::clamp(tau / T_, 0.0, 1.0);
  const double u2 = u * u, u3 = u2 * u;
  const double p = u3 * (10 - 15 * u + 6 * u2);
  const double dp = 30 * u2 * (1 - 2 * u + u2) / T_;          // d/dtau
  const double ddp = 60 * u * (1 - 3 * u + 2 * u2) / (T_ * T_);
  TrajectorySample s;
  const JointVec d = q_g_ - q_s_;
  s.q = q_s_ + p * d;
  s.qd = dp * d;
  s.qdd = ddp * d;
  return s;
}

void TrapezoidProfile::eval(double tau, double& s, double& sd, double& sdd) const {
  const double v = cruise(), a = v / t_acc;
  if (tau <= 0) { s = 0; sd = 0; sdd = 0; return; }
  if (tau >= T) { s = length; sd = 0; sdd = 0; return; }
  if (tau < t_acc) { s = 0.5 * a * tau * tau; sd = a * tau; sdd = a; return; }
  if (tau <= T - t_acc) { s = 0.5 * v * t_acc + v * (tau - t_acc); sd = v; sdd = 0; return; }
  const double u = T - tau;
  s = length - 0.5 * a * u * u;
  sd = a * u;
  sdd = -a;
}

namespace {
void check_profile(double T, double t_acc, const char* what) {
  if (!(T > 0) || !(t_acc > 0) || !(2 * t_acc <= T))
    throw std::invalid_argument(std::string(what) + ": need 0 < 2 t_acc <= T");
}
}  // namespace

JointPathTrajectory::JointPathTrajectory(std::vector<JointVec> waypoints, std::size_t n, double T,
                                         double t_acc)
    : wp_(std::move(waypoints)), n_(n) {
  check_profile(T, t_acc, "joint path");
  if (wp_.size() < 2 || n < 1 || n > kMaxJoints)
    throw std::invalid_argument("joint path: need >= 2 waypoints and 1 <= n <= 7");
  cum_.push_back(0);
  for (std::size_t i = 1; i < wp_.size(); ++i)
    cum_.push_back(cum_.back() + (wp_[i] - wp_[i - 1]).head(Eigen::Index(n)).norm());
  if (!(cum_.back() > 0)) throw std::invalid_argument("joint path: zero length");
  prof_ = TrapezoidProfile{cum_.back(), T, t_acc};
}

TrajectorySample JointPathTrajectory::sample(double tau) const {
  double s = 0, sd = 0, sdd = 0;
  prof_.eval(tau, s, sd, sdd);
  std::size_t i = std::size_t(std::upper_bound(cum_.begin(), cum_.end(), s) - cum_.begin());
  i = std::clamp<std::size_t>(i, 1, wp_.size() - 1);
  const double seg = cum_[i] - cum_[i - 1];
  const JointVec dir = seg > 0 ? JointVec((wp_[i] - wp_[i - 1]) / seg) : JointVec(JointVec::Zero());
  TrajectorySample out;
  out.q = wp_[i - 1] + (s - cum_[i - 1]) * dir;
  out.qd = sd * dir;
  out.qdd = sdd * dir;
  return out;
}

Vec3<double> tool_point(const DhChain<double, kMaxJoints>& chain, const JointVec& q) {
  WireModel<double, kMaxJoints> w;
  if (wire_model(chain, q, JointVec::Zero(), w) != Status::Ok)
    throw std::runtime_error("tool_point: forward kinematics failed");
  return w.origin[w.n_frames - 1];
}

namespace {
// Position Jacobian of the tool point w.r.t. joints 0..2.
Eigen::Matrix3d tool_jacobian3(const DhChain<double, kMaxJoints>& chain, const JointVec& q) {
  WireModel<double, kMaxJoints> w;
  if (wire_model(chain, q, JointVec::Zero(), w) != Status::Ok)
    throw std::runtime_error("IK: forward kinematics failed");
  Eigen::Matrix3d J;
  for (std::size_t j = 0; j < 3; ++j) J.col(Eigen::Index(j)) = w.jacobian(w.n_frames - 1, j);
  return J;
}

// Damped Newton on joints 0..2 for tool_point(q) = target. Returns the residual (m).
double solve_ik(const DhChain<double, kMaxJoints>& chain, const Vec3<double>& target, JointVec& q) {
  constexpr int kMaxIter = 100;
  double res = 0;
  for (int it = 0; it < kMaxIter; ++it) {
    const Vec3<double> e = target - tool_point(chain, q);
    res = e.norm();
    if (res < 1e-10) break;
    const Eigen::Matrix3d J = tool_jacobian3(chain, q);
    const double lambda = 1e-6;
    const Eigen::Vector3d dq =
        (J.transpose() * J + lambda * Eigen::Matrix3d::Identity()).ldlt().solve(J.transpose() * e);
    q.head<3>() += dq;
  }
  return (target - tool_point(chain, q)).norm();
}
}  // namespace

CartesianPathTrajectory::CartesianPathTrajectory(const DhChain<double, kMaxJoints>& chain,
                                                 CartesianPath path, const JointVec& q_seed,
                                                 double T, double t_acc, double table_step)
    : path_(std::move(path)), n_(chain.n_joints), step_(table_step) {
  check_profile(T, t_acc, "Cartesian path");
  if (!(path_.length > 0) || !path_.point || !(table_step > 0))
    throw std::invalid_argument("Cartesian path: need a point function and a positive length");
  prof_ = TrapezoidProfile{path_.length, T, t_acc};
  const std::size_t m = std::size_t(std::ceil(path_.length / step_)) + 1;
  step_ = path_.length / double(m - 1);
  JointVec q = q_seed;
  for (std::size_t i = 0; i < m; ++i) {
    const double r = solve_ik(chain, path_.point(double(i) * step_), q);
    max_residual_ = std::max(max_residual_, r);
    if (!(r <= 1e-6))
      throw std::runtime_error("Cartesian path: point out of reach at s = " +
                               std::to_string(double(i) * step_) + " m");
    q_tab_.push_back(q);
  }
  // dq/ds: central differences of the table (one-sided at the ends).
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 < m ? i + 1 : m - 1;
    dq_tab_.push_back((q_tab_[b] - q_tab_[a]) / (double(b - a) * step_));
  }
}

void CartesianPathTrajectory::q_of_s(double s, JointVec& q, JointVec& dq, JointVec& d2q) const {
  const double x = std::clamp(s / step_, 0.0, double(q_tab_.size() - 1));
  std::size_t i = std::size_t(x);
  if (i + 1 >= q_tab_.size()) i = q_tab_.size() - 2;
  const double u = x - double(i), h = step_;
  // Cubic Hermite basis and its derivatives in u.
  const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
  const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
  const double d00 = 6 * u * u - 6 * u, d10 = 3 * u * u - 4 * u + 1;
  const double d01 = -6 * u * u + 6 * u, d11 = 3 * u * u - 2 * u;
  const double e00 = 12 * u - 6, e10 = 6 * u - 4, e01 = -12 * u + 6, e11 = 6 * u - 2;
  const JointVec& p0 = q_tab_[i];
  const JointVec& p1 = q_tab_[i + 1];
  const JointVec m0 = dq_tab_[i] * h, m1 = dq_tab_[i + 1] * h;
  q = h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1;
  dq = (d00 * p0 + d10 * m0 + d01 * p1 + d11 * m1) / h;
  d2q = (e00 * p0 + e10 * m0 + e01 * p1 + e11 * m1) / (h * h);
}

TrajectorySample CartesianPathTrajectory::sample(double tau) const {
  double s = 0, sd = 0, sdd = 0;
  prof_.eval(tau, s, sd, sdd);
  TrajectorySample out;
  JointVec dq, d2q;
  q_of_s(s, out.q, dq, d2q);
  out.qd = sd * dq;                      // dq/dtau = dq/ds ds/dtau
  out.qdd = sdd * dq + sd * sd * d2q;
  return out;
}

}  // namespace dz::sim
