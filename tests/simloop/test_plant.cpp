// Robot controller model: nominal trajectories, the bridge path and scaled time (Section V.A).
#include <gtest/gtest.h>

#include <cmath>

#include "safety/kinematics/presets.hpp"
#include "sim/plant/bridge_path.hpp"
#include "sim/plant/controller.hpp"

namespace dz::sim {
namespace {

DhChain<double, kMaxJoints> comau() {
  DhChain<double, kMaxJoints> c;
  EXPECT_EQ(make_preset(Preset::ComauSmartSix, c), Status::Ok);
  return c;
}

TEST(Quintic, BoundaryConditionsAndMidpoint) {
  JointVec a = JointVec::Zero(), b = JointVec::Zero();
  a[0] = -1; b[0] = 2; b[1] = 0.5;
  const QuinticTrajectory tr(a, b, 6, 2.0);
  const TrajectorySample s0 = tr.sample(0), s1 = tr.sample(2.0), m = tr.sample(1.0);
  EXPECT_DOUBLE_EQ(s0.q[0], -1);
  EXPECT_DOUBLE_EQ(s1.q[0], 2);
  EXPECT_EQ(s0.qd.norm(), 0);
  EXPECT_EQ(s1.qd.norm(), 0);
  EXPECT_EQ(s0.qdd.norm(), 0);
  EXPECT_NEAR(s1.qdd.norm(), 0, 1e-12);
  EXPECT_NEAR(m.q[0], 0.5, 1e-12);                 // symmetric
  EXPECT_NEAR(m.qd[0], 3.0 * 15.0 / 8.0 / 2.0, 1e-12);  // peak 15/8 (q_g - q_s)/T
  // qd is the derivative of q (central difference).
  const double h = 1e-6;
  EXPECT_NEAR((tr.sample(0.7 + h).q[1] - tr.sample(0.7 - h).q[1]) / (2 * h), tr.sample(0.7).qd[1],
              1e-7);
}

TEST(Trapezoid, PaperProfileCoversLengthAtCruise) {
  const TrapezoidProfile p{2.632, 5.0, 1.0};
  EXPECT_NEAR(p.cruise(), 0.658, 1e-12);
  double s, sd, sdd;
  p.eval(2.5, s, sd, sdd);
  EXPECT_NEAR(sd, 0.658, 1e-12);
  EXPECT_NEAR(s, 1.316, 1e-12);  // symmetric profile: half the length at half time
  p.eval(5.0, s, sd, sdd);
  EXPECT_DOUBLE_EQ(s, 2.632);
  EXPECT_EQ(sd, 0);
  p.eval(0.5, s, sd, sdd);
  EXPECT_NEAR(sd, 0.329, 1e-12);
}

TEST(JointPath, SingleSegmentIsLinearInterpolation) {
  JointVec a = JointVec::Zero(), b = JointVec::Zero();
  a[0] = -1; b[0] = 1;
  const JointPathTrajectory tr({a, b}, 6, 5.0, 1.0);
  EXPECT_NEAR(tr.sample(2.5).q[0], 0.0, 1e-12);
  EXPECT_NEAR(tr.sample(2.5).qd[0], 2.0 / 4.0, 1e-12);
  EXPECT_NEAR(tr.sample(9.0).q[0], 1.0, 1e-12);
}

TEST(BridgePath, LengthCruiseSpeedAndToolPointFollowTheCurve) {
  const auto c = comau();
  const BridgeGeometry g;
  const auto tr = make_bridge_trajectory(c, g);
  EXPECT_NEAR(tr->path().length, 2.632, 1e-12);
  EXPECT_LT(tr->max_ik_residual(), 1e-8);
  // The tool point is on the curve and moves at the profile's speed.
  const double h = 1e-4;
  for (double tau : {0.5, 1.7, 2.5, 3.3, 4.6}) {
    double s, sd, sdd;
    tr->profile().eval(tau, s, sd, sdd);
    const TrajectorySample x = tr->sample(tau);
    EXPECT_LT((tool_point(c, x.q) - tr->path().point(s)).norm(), 2e-6) << tau;
    const Vec3<double> v =
        (tool_point(c, tr->sample(tau + h).q) - tool_point(c, tr->sample(tau - h).q)) / (2 * h);
    EXPECT_NEAR(v.norm(), sd, 2e-3 * std::fmax(sd, 0.1)) << tau;
    // Nominal joint velocities within the Comau's limits.
    for (int i = 0; i < 6; ++i) EXPECT_LT(std::fabs(x.qd[i]), c.qd_max[i]) << tau;
  }
  const Vec3<double> start = tool_point(c, tr->sample(0).q), goal = tool_point(c, tr->sample(5).q);
  EXPECT_NEAR(start.y(), -0.8, 1e-6);
  EXPECT_NEAR(goal.y(), 0.8, 1e-6);
  EXPECT_NEAR(start.z(), 0.35, 1e-6);
}

TEST(ScaledTime, ConstantDeltaStretchesTimeExactly) {
  const auto c = comau();
  const auto tr = make_bridge_trajectory(c);
  ScaledTimeController ctl(*tr, 0.002);
  int k = 0;
  for (; k < 100000 && !ctl.finished(); ++k) ctl.step(0.5);
  EXPECT_EQ(k, 5000);  // tau advances by 0.5 * 2 ms per step: 5 s nominal in 10 s
  EXPECT_NEAR(ctl.state().t, 10.0, 1e-9);
  // Stop: tau and q frozen, actual velocity zero.
  ScaledTimeController c2(*tr, 0.002);
  for (int i = 0; i < 100; ++i) c2.step(1.0);
  const double tau = c2.state().tau;
  EXPECT_NEAR(tau, 0.2, 1e-12);
  const JointVec q = c2.state().q;
  c2.step(0.0);
  EXPECT_EQ(c2.state().tau, tau);
  EXPECT_EQ((c2.state().q - q).norm(), 0);
  EXPECT_EQ(c2.state().qd.norm(), 0);
  c2.step(std::nan(""));  // NaN -> stop
  EXPECT_EQ(c2.state().tau, tau);
  c2.step(0.25);
  EXPECT_NEAR(c2.state().tau, tau + 0.0005, 1e-15);
  EXPECT_NEAR((c2.state().qd - 0.25 * c2.state().qd_n).norm(), 0, 1e-15);
}

TEST(Lagged, DecelerationIsBoundedAndDeltaReachedLater) {
  const auto c = comau();
  const auto tr = make_bridge_trajectory(c);
  JointVec qdd = JointVec::Zero();
  for (int i = 0; i < 6; ++i) qdd[i] = c.qdd_max[i];
  LaggedController lag(*tr, 0.002, qdd);
  ScaledTimeController imm(*tr, 0.002);
  for (int i = 0; i < 1250; ++i) { lag.step(1.0); imm.step(1.0); }  // cruise at t = 2.5 s
  EXPECT_NEAR(lag.state().s, 1.0, 1e-12);
  int steps_to_stop = 0;
  for (; steps_to_stop < 10000 && lag.state().s > 0; ++steps_to_stop) {
    const JointVec before = lag.state().qd;
    lag.step(0.0);
    // The speed-scaling part of the joint deceleration respects qdd_max (plus the path's own
    // curvature term s^2 qdd_n, which shrinks as s does).
    for (int j = 0; j < 6; ++j) {
      const double dv = std::fabs(lag.state().qd[j] - before[j]) / 0.002;
      const double curv = std::fabs(tr->sample(lag.state().tau).qdd[j]) + 0.05;
      EXPECT_LE(dv, qdd[j] * 1.01 + curv) << steps_to_stop << " joint " << j;
    }
  }
  imm.step(0.0);
  EXPECT_EQ(imm.state().s, 0.0);  // immediate model: stopped in one period
  EXPECT_GT(steps_to_stop, 1);    // lagged: several periods
  EXPECT_LT(steps_to_stop, 200);  // ... but within 0.4 s at these bounds
  EXPECT_GT(lag.state().tau, imm.state().tau);  // it travelled further along the path
}

}  // namespace
}  // namespace dz::sim
