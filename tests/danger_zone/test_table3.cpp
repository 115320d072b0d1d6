// Volume study (Table III) and the volume formulas it relies on.
#include <gtest/gtest.h>

#include "comau_study.hpp"

namespace {

using dzt::V3;

TEST(Volume, HammersleyTestVectors) {  // docs/references.md (Hammersley test vectors), N = 1000
  EXPECT_DOUBLE_EQ(dzt::radical_inverse(1, 2), 0.5);
  EXPECT_NEAR(dzt::radical_inverse(1, 3), 0.333333, 1e-6);
  EXPECT_DOUBLE_EQ(dzt::radical_inverse(2, 2), 0.25);
  EXPECT_NEAR(dzt::radical_inverse(2, 3), 0.666667, 1e-6);
  EXPECT_DOUBLE_EQ(dzt::radical_inverse(3, 2), 0.75);
  EXPECT_NEAR(dzt::radical_inverse(3, 3), 0.111111, 1e-6);
}

// A zone with linearly varying radius IS the round cone: the two independent formulas agree.
TEST(Volume, RoundConeFormulaMatchesTheIntegral) {
  std::mt19937_64 g(41);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < dzt::scaled(2000); ++i) {
    dz::DangerZone<double> z;
    z.o_a = dzt::rand_in_ball(g, 1.0);
    z.o_b = z.o_a + (i % 10 == 0 ? 0.0 : u(g)) * dzt::rand_unit(g);
    z.R_a = i % 7 == 0 ? 0.0 : 0.5 * u(g);
    z.R_b = 0.5 * u(g);
    dz::ExactDz<double> e;
    e.o_a = z.o_a;
    e.o_b = z.o_b;
    e.L = (z.o_b - z.o_a).norm();
    e.A = z.R_a * z.R_a;
    e.B = z.R_a * (z.R_b - z.R_a);
    e.C = (z.R_b - z.R_a) * (z.R_b - z.R_a);
    const double va = dzt::round_cone_volume(z), ve = dzt::exact_dz_volume(e);
    EXPECT_NEAR(va, ve, 1e-10 * (va + 1e-12)) << i;
  }
  dz::DangerZone<double> ball;
  ball.R_a = ball.R_b = 1.0;
  EXPECT_NEAR(dzt::round_cone_volume(ball), 4.0 / 3.0 * dzt::kPiD, 1e-14);
  ball.o_b = V3(2, 0, 0);  // capsule: cylinder + ball
  EXPECT_NEAR(dzt::round_cone_volume(ball), 4.0 / 3.0 * dzt::kPiD + 2 * dzt::kPiD, 1e-13);
}

// The integral of the exact zone against Hammersley QMC with the closed-form membership.
TEST(Volume, ExactIntegralMatchesHammersleyQmc) {
  std::mt19937_64 g(42);
  int checked = 0;
  const int n_states = dzt::kWorkDivisor == 1 ? 40 : 8;
  for (int i = 0; i < n_states; ++i) {
    const dzt::Case c = dzt::random_case(g);
    dz::ExactDz<double> e;
    dz::DangerZone<double> z;
    ASSERT_EQ(dz::make_exact_dz(c.link, c.Tb, c.delta, e), dz::Status::Ok);
    ASSERT_EQ(dz::make_danger_zone(c.link, c.Tb, c.delta, z), dz::Status::Ok);
    const double ve = dzt::exact_dz_volume(e);
    if (ve < 1e-4) continue;
    V3 lo, hi;  // axis-aligned box of the round cone from its support function
    for (int a = 0; a < 3; ++a) {
      lo[a] = z.support(-V3::Unit(a))[a];
      hi[a] = z.support(V3::Unit(a))[a];
    }
    const double vq = dzt::hammersley_volume(lo, hi, 400000,
                                             [&](const V3& p) { return e.membership(p) >= 0; });
    EXPECT_NEAR(vq, ve, 0.01 * ve + 2e-5 * (hi - lo).prod()) << i;  // QMC error of a thin zone
    const double va = dzt::round_cone_volume(z);
    EXPECT_GE(va, ve * (1 - 1e-12));  // (a) contains the exact zone
    ++checked;
  }
  EXPECT_GT(checked, n_states / 4);
}

TEST(Volume, ComauTable3) {
  const dzt::Table3 t = dzt::comau_table3(dzt::scaled(10000), 2823, true);
  dzt::print_table3(t, true);
  EXPECT_EQ(t.status_errors, 0);
  for (int i = 0; i < dzt::kComauLinks; ++i) {
    EXPECT_GT(t.n_used[i], dzt::scaled(9000)) << i;
    EXPECT_TRUE(std::isfinite(t.sigma_a[i]) && std::isfinite(t.sigma_b[i]) &&
                std::isfinite(t.sigma_c[i]));
    EXPECT_GE(t.min_a[i], -1e-6) << "round cone smaller than the exact zone, link " << i + 1;
    EXPECT_GE(t.sigma_b[i], t.sigma_a[i]);  // circumscribed hull contains the round cone
    EXPECT_GE(t.sigma_c[i], 0.0);           // conservative mesh contains the exact zone
    EXPECT_LT(t.sigma_c[i], 0.15);
  }
  // Link 1 (O0 fixed: R_s linear in s) and link 5 (zero length: one ball) have no error.
  // (|error| up to 1e-6 only from rounding in zones of a few mm^3)
  EXPECT_LT(t.max_a[0], 1e-6);
  EXPECT_LT(t.max_a[4], 1e-6);
  EXPECT_GT(t.min_a[0], -1e-6);
  EXPECT_GT(t.min_a[4], -1e-6);
  // The paper's Table III (percent, printed to 0.1: +-0.05 rounding) against our mean, whose
  // Monte-Carlo standard error SE is measured from the sample; 4 SE: a false alarm has
  // probability ~6e-5 (normal approximation of the mean of n ~ 10^4 states).
  // Links 3 and 6 reproduce the paper's values.
  for (int i : {2, 5}) {
    EXPECT_NEAR(100 * t.sigma_a[i], dzt::kPaperTable3[i], 0.05 + 4 * 100 * t.se_a[i]) << i + 1;
  }
  // Links 2 and 4 do not: ours are significantly higher (docs/geometry.md section 5: the paper
  // does not state its qd distribution). Asserted both ways, so a change of either side shows:
  // significantly above the paper, and equal to docs/geometry.md's 10^5-state figures (10.51 %,
  // 8.46 %, printed to 0.005) within 4 SE of the difference: the same seed makes these 10^4
  // states the first tenth of those 10^5, so Var(m_1e4 - m_1e5) = s^2 (1/n - 1/(10 n)).
  const double documented[2] = {10.51, 8.46};
  for (int k = 0; k < 2; ++k) {
    const int i = k == 0 ? 1 : 3;
    const double se = 100 * t.se_a[i] * std::sqrt(1.0 - 0.1);
    EXPECT_GT(100 * t.sigma_a[i], dzt::kPaperTable3[i] + 0.05 + 4 * se) << i + 1;
    EXPECT_NEAR(100 * t.sigma_a[i], documented[k], 0.005 + 4 * se) << i + 1;
  }
  for (int i = 0; i < dzt::kComauLinks; ++i)
    std::printf("link %d: sigma %.3f %% +- %.3f %% (1 SE), paper %.1f %%\n", i + 1,
                100 * t.sigma_a[i], 100 * t.se_a[i], dzt::kPaperTable3[i]);
  EXPECT_GE(t.min_b_minus_a, -1e-12);
  EXPECT_GE(t.min_c_minus_exact, -1e-12);
}

}  // namespace
