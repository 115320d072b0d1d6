// Unit tests of braking.hpp (eqs. 5, 14) and clearance.hpp (eqs. 15-18). The reaction time, the
// parameter set and the margins: test_safety_params.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "safety/search/braking.hpp"
#include "safety/search/clearance.hpp"
#include "tests/search/draw3.hpp"

namespace dz {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

BrakingPolicy<double> comau_adaptive(double Tr) {
  BrakingPolicy<double> p;
  p.mode = BrakingPolicy<double>::Adaptive;
  p.Tr = Tr;
  const double qdd[6] = {6.5, 8.5, 10, 15, 20, 20};  // paper Section IV.A
  for (std::size_t i = 0; i < 6; ++i) p.qdd_max[i] = qdd[i];
  p.n_joints = 6;
  return p;
}

TEST(Braking, ConstantReturnsTb) {
  BrakingPolicy<double> p;  // default: Constant, Tb = 0.2823 (paper), Tr = 0
  double Tb = 0;
  ASSERT_EQ(zone_time(p, static_cast<const double*>(nullptr), 0, Tb), Status::Ok);
  EXPECT_DOUBLE_EQ(Tb, 0.2823);
  const double qd[3] = {1, -2, 3};
  ASSERT_EQ(zone_time(p, qd, 3, Tb), Status::Ok);
  EXPECT_DOUBLE_EQ(Tb, 0.2823);
  EXPECT_EQ(BrakingPolicy<double>::Mode::Constant, p.mode);
}

TEST(Braking, AdaptiveIsEq14PlusReactionTime) {
  const BrakingPolicy<double> p = comau_adaptive(0.05);
  const double qd[6] = {1.3, -1.7, 0.5, 3.0, 0.0, -4.2};
  double Tb = 0;
  ASSERT_EQ(zone_time(p, qd, 6, Tb), Status::Ok);
  // max(1.3/6.5, 1.7/8.5, 0.5/10, 3/15, 0, 4.2/20) = 0.21
  EXPECT_NEAR(Tb, 0.05 + 0.21, 1e-15);
  // Never 0: at rest the reaction time remains.
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  ASSERT_EQ(zone_time(p, zero, 6, Tb), Status::Ok);
  EXPECT_DOUBLE_EQ(Tb, 0.05);
  // Eigen overload.
  Eigen::Matrix<double, 7, 1> v = Eigen::Matrix<double, 7, 1>::Zero();
  v[3] = -30.0;
  ASSERT_EQ(zone_time(p, v, 6, Tb), Status::Ok);
  EXPECT_DOUBLE_EQ(Tb, 0.05 + 2.0);
}

TEST(Braking, RejectsBadInputs) {
  BrakingPolicy<double> p = comau_adaptive(0.05);
  double Tb = -1;
  const double qd[6] = {1, 1, 1, 1, 1, kNaN};
  EXPECT_EQ(zone_time(p, qd, 6, Tb), Status::NonFinite);
  EXPECT_DOUBLE_EQ(Tb, -1);  // untouched on error
  const double ok[7] = {1, 1, 1, 1, 1, 1, 1};
  EXPECT_EQ(zone_time(p, ok, 7, Tb), Status::InvalidArgument);  // more joints than bounds
  EXPECT_EQ(zone_time(p, ok, 0, Tb), Status::InvalidArgument);
  EXPECT_EQ(zone_time(p, static_cast<const double*>(nullptr), 6, Tb), Status::InvalidArgument);
  p.qdd_max[2] = 0.0;
  EXPECT_EQ(zone_time(p, ok, 6, Tb), Status::OutOfRange);
  p.qdd_max[2] = -3.0;
  EXPECT_EQ(zone_time(p, ok, 6, Tb), Status::OutOfRange);
  p.qdd_max[2] = kNaN;
  EXPECT_EQ(zone_time(p, ok, 6, Tb), Status::NonFinite);
  p = comau_adaptive(-0.01);
  EXPECT_EQ(zone_time(p, ok, 6, Tb), Status::OutOfRange);
  p = comau_adaptive(kNaN);
  EXPECT_EQ(zone_time(p, ok, 6, Tb), Status::NonFinite);
  p = comau_adaptive(0.0);
  p.n_joints = 0;
  EXPECT_EQ(zone_time(p, ok, 6, Tb), Status::InvalidArgument);
  BrakingPolicy<double> c;
  c.Tb = -0.1;
  EXPECT_EQ(zone_time(c, ok, 6, Tb), Status::OutOfRange);
  c.Tb = 0.0;  // a zero braking time would disable the safety function
  EXPECT_EQ(zone_time(c, ok, 6, Tb), Status::OutOfRange);
  c.Tb = kInf;
  EXPECT_EQ(zone_time(c, ok, 6, Tb), Status::NonFinite);
  c.Tb = 0.3;
  EXPECT_EQ(zone_time(c, qd, 6, Tb), Status::NonFinite);  // NaN qd even in Constant mode
  const double huge[6] = {1e308, 0, 0, 0, 0, 0};
  BrakingPolicy<double> a = comau_adaptive(0.0);
  a.qdd_max[0] = 1e-300;
  EXPECT_EQ(zone_time(a, huge, 6, Tb), Status::NonFinite);  // overflow
}

TEST(Braking, ZoneScaleIsHalfDeltaTbAndMonotone) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-3.0, 3.0), T(0.0, 0.2);
  for (int trial = 0; trial < 200; ++trial) {
    const BrakingPolicy<double> p = comau_adaptive(T(rng));
    double qd[6];
    for (double& x : qd) x = U(rng);
    double m = 0;
    for (std::size_t i = 0; i < 6; ++i) m = std::fmax(m, std::fabs(qd[i]) / p.qdd_max[i]);
    double prev = -1;
    for (int k = 0; k <= 100; ++k) {
      const double delta = k / 100.0;
      double sc = 0;
      ASSERT_EQ(zone_scale(p, delta, qd, 6, sc), Status::Ok);
      EXPECT_NEAR(sc, 0.5 * delta * (p.Tr + delta * m), 1e-14);  // T(delta) = Tr + delta m
      EXPECT_GE(sc, prev);                                         // monotone in delta
      if (p.Tr > 0 && k > 0) {
        EXPECT_GT(sc, prev);  // strictly if Tr > 0
      }
      prev = sc;
    }
  }
  // Pure eq. 14 (Tr = 0): the scale grows like delta^2.
  const BrakingPolicy<double> p0 = comau_adaptive(0.0);
  const double qd[6] = {1, 0, 0, 0, 0, 0};
  double s1 = 0, s2 = 0;
  ASSERT_EQ(zone_scale(p0, 0.25, qd, 6, s1), Status::Ok);
  ASSERT_EQ(zone_scale(p0, 0.5, qd, 6, s2), Status::Ok);
  EXPECT_NEAR(s2 / s1, 4.0, 1e-12);
  double s = 0;
  EXPECT_EQ(zone_scale(p0, 1.5, qd, 6, s), Status::OutOfRange);
  EXPECT_EQ(zone_scale(p0, -0.1, qd, 6, s), Status::OutOfRange);
  EXPECT_EQ(zone_scale(p0, kNaN, qd, 6, s), Status::NonFinite);
}

TEST(Braking, DeltaForProductInvertsTheProduct) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> C(0.0, 0.6), K(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    BrakingLaw<double> law;
    law.c0 = C(rng) + 1e-3;
    law.c1 = trial % 3 == 0 ? 0.0 : C(rng);
    const double k = K(rng);
    const double d = law.delta_for_product(k);
    ASSERT_GE(d, 0.0);
    ASSERT_LE(d, 1.0);
    if (law.product(1.0) <= k) {
      EXPECT_EQ(d, 1.0);
    } else {
      EXPECT_NEAR(law.product(d), k, 1e-14);
    }
  }
  BrakingLaw<double> law;
  law.c0 = 0.3;
  EXPECT_EQ(law.delta_for_product(0.0), 0.0);
  EXPECT_EQ(law.delta_for_product(-1.0), 0.0);
  EXPECT_EQ(law.delta_for_product(kNaN), 0.0);
  EXPECT_EQ(law.delta_for_product(kInf), 1.0);
  EXPECT_NEAR(law.delta_for_product(0.15), 0.5, 1e-15);
}

TEST(Braking, Eq5Estimate) {
  double Tb = 0;
  ASSERT_EQ(braking_time_estimate(12.0, 2.443, 100.0, Tb), Status::Ok);
  EXPECT_NEAR(Tb, 12.0 * 2.443 / 100.0, 1e-15);
  EXPECT_EQ(braking_time_estimate(0.0, 2.0, 100.0, Tb), Status::OutOfRange);
  EXPECT_EQ(braking_time_estimate(1.0, -2.0, 100.0, Tb), Status::OutOfRange);
  EXPECT_EQ(braking_time_estimate(1.0, 2.0, 0.0, Tb), Status::OutOfRange);
  EXPECT_EQ(braking_time_estimate(kNaN, 2.0, 1.0, Tb), Status::NonFinite);
  EXPECT_EQ(braking_time_estimate(1e300, 1e300, 1e-300, Tb), Status::NonFinite);
}

TEST(Braking, FloatMatchesDouble) {
  BrakingPolicy<float> p;
  p.mode = BrakingPolicy<float>::Adaptive;
  p.Tr = 0.05f;
  p.n_joints = 2;
  p.qdd_max[0] = 6.5f;
  p.qdd_max[1] = 8.5f;
  const float qd[2] = {1.3f, -3.4f};
  float Tb = 0;
  ASSERT_EQ(zone_time(p, qd, 2, Tb), Status::Ok);
  EXPECT_NEAR(Tb, 0.05f + 0.4f, 1e-6f);
}

TEST(Clearance, BetaStarEq17) {
  double b = -1;
  ASSERT_EQ(beta_star(0.1, 0.4, b), Status::Ok);
  EXPECT_DOUBLE_EQ(b, 0.75);
  ASSERT_EQ(beta_star(0.5, 0.4, b), Status::Ok);
  EXPECT_DOUBLE_EQ(b, 0.0);  // inside the clearance
  ASSERT_EQ(beta_star(0.0, 0.4, b), Status::Ok);
  EXPECT_DOUBLE_EQ(b, 1.0);  // thin link
  ASSERT_EQ(beta_star(0.1, 0.0, b), Status::Ok);
  EXPECT_DOUBLE_EQ(b, 0.0);
  ASSERT_EQ(beta_star(0.1, -1.0, b), Status::Ok);
  EXPECT_DOUBLE_EQ(b, 0.0);
  ASSERT_EQ(beta_star(0.0, 0.0, b), Status::Ok);
  EXPECT_DOUBLE_EQ(b, 0.0);  // contact
  ASSERT_EQ(beta_star(0.1, kInf, b), Status::Ok);
  EXPECT_DOUBLE_EQ(b, 1.0);  // no obstacle
  EXPECT_EQ(beta_star(-0.1, 0.4, b), Status::OutOfRange);
  EXPECT_EQ(beta_star(kNaN, 0.4, b), Status::NonFinite);
  EXPECT_EQ(beta_star(0.1, kNaN, b), Status::NonFinite);
}

TEST(Clearance, ApparentBrakingTime) {
  ApparentBraking<double> a;
  ASSERT_EQ(apparent_braking_time(0.3, 0.75, a), Status::Ok);
  EXPECT_FALSE(a.must_rest);
  EXPECT_DOUBLE_EQ(a.Tb_star, 0.4);
  ASSERT_EQ(apparent_braking_time(0.3, 0.0, a), Status::Ok);  // never divides by zero
  EXPECT_TRUE(a.must_rest);
  EXPECT_TRUE(std::isinf(a.Tb_star));
  ASSERT_EQ(apparent_braking_time(0.3, 1e-310, a), Status::Ok);  // overflow -> must rest
  EXPECT_TRUE(a.must_rest);
  EXPECT_EQ(apparent_braking_time(0.3, 1.5, a), Status::OutOfRange);
  EXPECT_EQ(apparent_braking_time(-0.3, 0.5, a), Status::OutOfRange);
  EXPECT_EQ(apparent_braking_time(kNaN, 0.5, a), Status::NonFinite);
  EXPECT_EQ(apparent_braking_time(0.3, kNaN, a), Status::NonFinite);
}

// (18) with T_b* = T_b / beta* implies (15) whenever |r_os| >= d_min (random samples).
TEST(Clearance, Eq18ImpliesEq15) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0), P(0.0, 1.0);
  int holds18 = 0, holds18_not15 = 0, not18 = 0;
  for (int i = 0; i < 200000; ++i) {
    const Vec3<double> r_os = dz::test::draw3<Vec3<double>>(U, rng);
    const Vec3<double> v_s = 3.0 * dz::test::draw3<Vec3<double>>(U, rng);
    const double Tb = 0.01 + 0.5 * P(rng);
    const double Delta = 0.3 * P(rng);
    const double d_min = r_os.norm() * (0.05 + 0.95 * P(rng));  // d_min <= |r_os|
    double beta = 0;
    ASSERT_EQ(beta_star(Delta, d_min, beta), Status::Ok);
    ApparentBraking<double> ab;
    ASSERT_EQ(apparent_braking_time(Tb, beta, ab), Status::Ok);
    // (18) multiplied by |r_os| T_b*: T_b* r_os.v_s <= |r_os|^2; must_rest means r_os.v_s <= 0.
    const bool c18 = ab.must_rest ? r_os.dot(v_s) <= 0.0
                                  : ab.Tb_star * r_os.dot(v_s) <= r_os.squaredNorm();
    if (!c18) { ++not18; continue; }
    ++holds18;
    if (!condition_15_holds(r_os, v_s, Tb, Delta)) ++holds18_not15;
  }
  EXPECT_GT(holds18, 50000);  // the test is not vacuous
  EXPECT_GT(not18, 10000);
  EXPECT_EQ(holds18_not15, 0);
}

}  // namespace
}  // namespace dz
