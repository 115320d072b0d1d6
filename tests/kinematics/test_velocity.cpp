// Wire-model velocities and the Jacobian accessor, each against central finite differences of the
// FK positions, and float against double.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "kin_test_util.hpp"

namespace dz {
namespace {

using namespace kin_test;

Wire fk(const Chain& c, const JV& q) {
  Wire w;
  EXPECT_EQ(wire_model(c, q, JV::Zero(), w), Status::Ok);
  return w;
}

TEST(KinematicsVelocity, MatchesCentralFiniteDifferences) {
  // dO_k/dt along q(t) = q + t qd: (O(q + h qd) - O(q - h qd)) / 2h. Truncation ~ h^2 |O'''| and
  // round-off ~ eps |O| / h are both below 1e-9 m/s with h = 1e-6 s.
  constexpr double kH = 1e-6;
  constexpr double kRelTol = 1e-6;
  constexpr double kFloor = 1e-3;  // m/s: below this speed the error is measured absolutely
  std::mt19937_64 rng(777);
  for (Preset p : kAllPresets) {
    const Chain c = preset(p);
    double worst = 0.0;
    for (int t = 0; t < 300; ++t) {
      JV q, qd;
      random_state(c, rng, q, qd);
      Wire w;
      ASSERT_EQ(wire_model(c, q, qd, w), Status::Ok);
      const Wire wp = fk(c, q + kH * qd);
      const Wire wm = fk(c, q - kH * qd);
      for (std::size_t k = 0; k < w.n_frames; ++k) {
        const Vec3<double> fd = (wp.origin[k] - wm.origin[k]) / (2 * kH);
        const double rel = (w.velocity[k] - fd).norm() / std::max(w.velocity[k].norm(), kFloor);
        worst = std::max(worst, rel);
        ASSERT_LE(rel, kRelTol) << preset_name(p) << " O" << k;
      }
    }
    std::printf("[measured] %s: max relative velocity error vs FD = %.3g\n", preset_name(p), worst);
  }
}

TEST(KinematicsVelocity, BaseOriginIsStillAndJacobianMatchesFiniteDifferences) {
  // Column j of the Jacobian of O_k against the central difference of the FK positions along the
  // joint e_j alone: (O(q + h e_j) - O(q - h e_j)) / 2h. An independent reference: it uses only
  // wire_model's positions, never its velocities or joint axes. Error: truncation h^2 |d3O| / 6
  // (~1e-12 m/rad for a 2 m reach) plus round-off eps |O| / h (~7e-10 m/rad for |O| <= 3 m), so
  // 1e-8 m/rad is ~10x above both.
  constexpr double kH = 1e-6;
  constexpr double kTol = 1e-8;
  std::mt19937_64 rng(99);
  for (Preset p : kAllPresets) {
    const Chain c = preset(p);
    double worst = 0.0;
    int nonzero = 0;
    for (int t = 0; t < 50; ++t) {
      JV q, qd;
      random_state(c, rng, q, qd);
      Wire w;
      ASSERT_EQ(wire_model(c, q, qd, w), Status::Ok);
      EXPECT_EQ(w.velocity[0], Vec3<double>::Zero());
      for (std::size_t j = 0; j < c.n_joints; ++j) {
        JV e = JV::Zero();
        e[Eigen::Index(j)] = kH;
        const Wire wp = fk(c, q + e);
        const Wire wm = fk(c, q - e);
        for (std::size_t k = 0; k < w.n_frames; ++k) {
          const Vec3<double> fd = (wp.origin[k] - wm.origin[k]) / (2 * kH);
          const double err = (w.jacobian(k, j) - fd).norm();
          worst = std::max(worst, err);
          ASSERT_LE(err, kTol) << preset_name(p) << " O" << k << " joint " << j;
          nonzero += fd.norm() > 1e-3;
        }
      }
      // Joints beyond O_k do not move it.
      EXPECT_EQ(w.jacobian(1, 1), Vec3<double>::Zero());
      EXPECT_EQ(w.jacobian(0, 0), Vec3<double>::Zero());
    }
    EXPECT_GT(nonzero, 50 * int(c.n_joints));  // most columns are non-trivial: not vacuous
    std::printf("[measured] %s: max |Jacobian column - FD| = %.3g m/rad\n", preset_name(p), worst);
  }
}

TEST(KinematicsVelocity, ZeroJointSpeedGivesZeroVelocity) {
  for (Preset p : kAllPresets) {
    JV q = JV::Constant(0.2);
    Wire w;
    ASSERT_EQ(wire_model(preset(p), q, JV::Zero(), w), Status::Ok);
    for (std::size_t k = 0; k < w.n_frames; ++k) EXPECT_EQ(w.velocity[k], Vec3<double>::Zero());
  }
}

// Float vs double on identical (float-representable) inputs.
// Measured (2000 random states per preset, full joint ranges and speeds): position error
// <= 3.2e-7 m, velocity error <= 4.6e-7 * (1 m/s + |v|). Asserted here: 2e-6 (a regression
// tripwire ~5x above the measurement). docs/kinematics.md recommends consumers that need a
// float-vs-double margin use 1e-5 m / 1e-5 relative.
TEST(KinematicsPrecision, FloatAgreesWithDouble) {
  constexpr double kPosBound = 2e-6;  // m
  constexpr double kVelBound = 2e-6;  // relative to (1 m/s + |v|)
  std::mt19937_64 rng(2024);
  for (Preset p : kAllPresets) {
    const Chain cd = preset(p);
    DhChain<float, kMaxJoints> cf;
    ASSERT_EQ(make_preset(p, cf), Status::Ok);
    double worst_pos = 0.0, worst_vel = 0.0;
    for (int t = 0; t < 2000; ++t) {
      JV q, qd;
      random_state(cd, rng, q, qd);
      JointVector<float, kMaxJoints> qf = q.cast<float>(), qdf = qd.cast<float>();
      q = qf.cast<double>();
      qd = qdf.cast<double>();
      Wire wd;
      WireModel<float, kMaxJoints> wf;
      ASSERT_EQ(wire_model(cd, q, qd, wd), Status::Ok);
      ASSERT_EQ(wire_model(cf, qf, qdf, wf), Status::Ok);
      ASSERT_EQ(wd.n_frames, wf.n_frames);
      for (std::size_t k = 0; k < wd.n_frames; ++k) {
        const double ep = (wf.origin[k].cast<double>() - wd.origin[k]).norm();
        const double ev =
            (wf.velocity[k].cast<double>() - wd.velocity[k]).norm() / (1.0 + wd.velocity[k].norm());
        worst_pos = std::max(worst_pos, ep);
        worst_vel = std::max(worst_vel, ev);
      }
    }
    std::printf("[measured] %s: float-double max position error %.3g m, velocity %.3g (rel)\n",
                preset_name(p), worst_pos, worst_vel);
    EXPECT_LE(worst_pos, kPosBound) << preset_name(p);
    EXPECT_LE(worst_vel, kVelBound) << preset_name(p);
  }
}

}  // namespace
}  // namespace dz
