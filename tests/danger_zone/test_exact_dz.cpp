// The exact zone (dz_exact.hpp): membership, the cross-section F(x), eq. (13), and the distance
// bracket, against brute force over s.
#include <gtest/gtest.h>

#include <cstdio>

#include "dz_test_util.hpp"
#include "safety/danger_zone/dz_exact.hpp"

namespace {

using dzt::V3;

double brute_min_g(const dzt::Case& c, const V3& p, int n) {
  double best = HUGE_VAL;
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    best = std::fmin(best, (p - dzt::o_s(c, s)).norm() - dzt::R_s(c, s));
  }
  return best;
}

TEST(ExactDz, MembershipAndDistanceAgreeWithBruteForce) {
  std::mt19937_64 g(21);
  double worst_gap = 0;
  int inside = 0, outside = 0;
  for (int i = 0; i < dzt::scaled(3000); ++i) {
    const dzt::Case c = dzt::random_case(g);
    dz::ExactDz<double> e;
    ASSERT_EQ(dz::make_exact_dz(c.link, c.Tb, c.delta, e), dz::Status::Ok);
    const double scale = 1.0 + e.L + e.R_a() + e.R_b();
    for (int k = 0; k < 4; ++k) {
      const V3 p = 0.5 * (e.o_a + e.o_b) + dzt::rand_in_ball(g, 0.6 * scale);
      const double brute = brute_min_g(c, p, 4000);
      dz::DzDistance<double> d;
      ASSERT_EQ(dz::exact_dz_distance(c.link, c.Tb, c.delta, p, d), dz::Status::Ok);
      EXPECT_LE(d.lower, brute + 1e-12) << i;          // lower never above the truth
      EXPECT_LE(d.upper, brute + 1e-9 * scale) << i;   // upper at least as good as 4000 samples
      EXPECT_GE(d.upper, d.lower);
      worst_gap = std::fmax(worst_gap, d.upper - d.lower);
      // membership sign (away from the boundary) matches the distance sign
      const double m = e.membership(p);
      if (brute < -1e-6) { EXPECT_GT(m, 0.0) << i; ++inside; }
      if (brute > 1e-6) { EXPECT_LT(m, 0.0) << i; ++outside; }
    }
  }
  EXPECT_GT(inside, dzt::scaled(200));
  EXPECT_GT(outside, dzt::scaled(500));
  EXPECT_LT(worst_gap, 5e-3);  // Lipschitz bracket: <= lip * h / (2 * 64 * 16)
  std::printf("  distance bracket: worst upper - lower = %.3g m\n", worst_gap);
}

// Eq. (13): where valid, p(s) lies on the sphere of s and on the boundary of DZ, and F(x(s)) = y^2.
TEST(ExactDz, EnvelopeOfEq13IsOnTheBoundary) {
  std::mt19937_64 g(22);
  int checked = 0;
  for (int i = 0; i < dzt::scaled(4000); ++i) {
    const dzt::Case c = dzt::random_case(g);
    dz::ExactDz<double> e;
    ASSERT_EQ(dz::make_exact_dz(c.link, c.Tb, c.delta, e), dz::Status::Ok);
    if (!e.envelope_valid() || e.L < 1e-6) continue;
    const V3 n = (e.o_b - e.o_a) / e.L;
    const dz::LocalFrame<double> f = dz::local_frame<double>(n);
    const double scale = e.L + e.R_a() + e.R_b();
    for (int k = 0; k <= 10; ++k) {
      const double s = k / 10.0;
      double x, y;
      e.envelope(s, x, y);
      double s_star;
      EXPECT_NEAR(e.profile_sq(x, s_star), y * y, 1e-10 * scale * scale);
      const double th = 0.7 * k;
      const V3 p = e.o_a + x * n + y * (std::cos(th) * f.s + std::sin(th) * f.t);
      EXPECT_NEAR((p - dzt::o_s(c, s)).norm(), dzt::R_s(c, s), 1e-10 * scale);  // on sphere s
      EXPECT_NEAR(e.membership(p), 0.0, 1e-10 * scale * scale);                 // on the boundary
      ++checked;
    }
  }
  EXPECT_GT(checked, dzt::scaled(10000));
}

TEST(ExactDz, ConvexRadiusBoundOfTheRoundCone) {
  // R_s <= (1-s) R_a + s R_b (docs/geometry.md): the exact zone lies inside (a).
  std::mt19937_64 g(23);
  for (int i = 0; i < dzt::scaled(2000); ++i) {
    const dzt::Case c = dzt::random_case(g);
    dz::ExactDz<double> e;
    ASSERT_EQ(dz::make_exact_dz(c.link, c.Tb, c.delta, e), dz::Status::Ok);
    for (int k = 0; k <= 20; ++k) {
      const double s = k / 20.0;
      EXPECT_LE(e.R(s), (1 - s) * e.R_a() + s * e.R_b() + 1e-12);
      EXPECT_NEAR(e.R(s), dzt::R_s(c, s), 1e-12);
    }
  }
}

TEST(ExactDz, ZeroVelocityIsTheSegment) {
  dzt::Case c;
  c.link.r_a = V3(0, 0, 0);
  c.link.r_b = V3(1, 0, 0);
  dz::DzDistance<double> d;
  ASSERT_EQ(dz::exact_dz_distance(c.link, c.Tb, c.delta, V3(0.5, 0.3, 0.4), d), dz::Status::Ok);
  EXPECT_NEAR(d.upper, 0.5, 1e-12);
  // The truth is 0.5: lower never above it, and below it by at most the Piyavskii bracket of a
  // refined cell, lip h / 2 with h = 1 / (kDzDistanceCells kDzDistanceRefine) (dz_exact.hpp).
  dz::ExactDz<double> e;
  ASSERT_EQ(dz::make_exact_dz(c.link, c.Tb, c.delta, e), dz::Status::Ok);
  const double h = 1.0 / double(dz::kDzDistanceCells * dz::kDzDistanceRefine);
  EXPECT_LE(d.lower, 0.5);
  EXPECT_LE(d.lower, d.upper);
  EXPECT_GE(d.lower, 0.5 - 0.5 * e.lipschitz() * h - 1e-15);
  ASSERT_EQ(dz::exact_dz_distance(c.link, c.Tb, c.delta, V3(2, 0, 0), d), dz::Status::Ok);
  EXPECT_NEAR(d.upper, 1.0, 1e-12);
}

TEST(ExactDz, NonFiniteInputIsAnError) {
  dzt::Case c;
  dz::DzDistance<double> d;
  EXPECT_EQ(dz::exact_dz_distance(c.link, c.Tb, c.delta, V3(std::nan(""), 0, 0), d), dz::Status::NonFinite);
  c.link.v_a.z() = HUGE_VAL;
  EXPECT_EQ(dz::exact_dz_distance(c.link, c.Tb, c.delta, V3(0, 0, 0), d), dz::Status::NonFinite);
  c.link.v_a.z() = 0;
  EXPECT_EQ(dz::exact_dz_distance(c.link, -0.1, c.delta, V3(0, 0, 0), d), dz::Status::OutOfRange);
  EXPECT_EQ(dz::exact_dz_distance(c.link, c.Tb, 1.5, V3(0, 0, 0), d), dz::Status::OutOfRange);
  c.link.v_a = V3(1e200, 1e200, 0);  // k^2 |v|^2 overflows
  EXPECT_EQ(dz::exact_dz_distance(c.link, c.Tb, c.delta, V3(0, 0, 0), d), dz::Status::NonFinite);
}

}  // namespace
