#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "safety/danger_zone/danger_zone.hpp"

namespace dz {
namespace {

TEST(DangerZoneAnalytic, ScalesWithDelta) {
  LinkState<double> l;
  l.r_a = {0, 0, 0};
  l.r_b = {1, 0, 0};
  l.v_a = {0, 2, 0};
  l.v_b = {0, 4, 0};
  DangerZone<double> z;
  ASSERT_EQ(make_danger_zone(l, 0.5, 0.5, z), Status::Ok);
  EXPECT_DOUBLE_EQ(z.R_a, 0.25);  // 0.5 * 0.5 * 0.5 * 2
  EXPECT_DOUBLE_EQ(z.R_b, 0.5);
  EXPECT_DOUBLE_EQ(z.o_b.y(), 0.5);
  EXPECT_EQ(make_danger_zone(l, -1.0, 1.0, z), Status::OutOfRange);
  l.v_a.x() = std::nan("");
  EXPECT_EQ(make_danger_zone(l, 0.5, 1.0, z), Status::NonFinite);
}

TEST(DangerZoneAnalytic, SupportIsExactForRoundCone) {
  DangerZone<double> z;
  z.o_a = {0, 0, 0};
  z.o_b = {2, 0, 0};
  z.R_a = 1;
  z.R_b = 0.5;
  // Along +y the bigger ball wins: support = (0, 1, 0).
  const Vec3<double> s = z.support(Vec3<double>(0, 3, 0));
  EXPECT_NEAR((s - Vec3<double>(0, 1, 0)).norm(), 0.0, 1e-12);
  // Along +x the far end of ball b wins: (2.5, 0, 0).
  EXPECT_NEAR((z.support(Vec3<double>(1, 0, 0)) - Vec3<double>(2.5, 0, 0)).norm(), 0.0, 1e-12);
}

// The branch-free finiteness probes and min_num / max_num (safety/core/vec.hpp) against the
// library on every class of value: they must agree exactly, both scalars, every position.
template <class S>
void probes_agree_with_the_library() {
  const S inf = std::numeric_limits<S>::infinity(), nan = std::numeric_limits<S>::quiet_NaN();
  const S mx = std::numeric_limits<S>::max(), dn = std::numeric_limits<S>::denorm_min();
  const S vals[] = {S(0), -S(0), S(1), S(-2.5), mx, -mx, dn, -dn, inf, -inf, nan};
  int nonfinite_seen = 0;
  for (S a : vals) {
    for (S b : vals) {
      for (S c : vals) {
        const Vec3<S> v(a, b, c);
        const bool want = std::isfinite(a) && std::isfinite(b) && std::isfinite(c);
        EXPECT_EQ(is_finite(v), want);
        EXPECT_EQ((all_finite<S>(v, a)), want && std::isfinite(a));
        EXPECT_EQ((all_finite<S>(a, b, c)), want);  // max + max overflows in a plain sum
        nonfinite_seen += !want;
      }
      const S m = min_num(a, b), M = max_num(a, b), fm = std::fmin(a, b), fM = std::fmax(a, b);
      if (std::isnan(fm)) {
        EXPECT_TRUE(std::isnan(m));
      } else {
        EXPECT_EQ(m, fm);
        // The sign of a zero result is left open by C (fmin(+0, -0)); GCC folds it one way and
        // glibc's call answers the other, so only the value is compared.
      }
      if (std::isnan(fM)) {
        EXPECT_TRUE(std::isnan(M));
      } else {
        EXPECT_EQ(M, fM);
      }
    }
  }
  EXPECT_GT(nonfinite_seen, 100);
}
TEST(CoreProbes, FiniteProbesAndMinMaxAgreeWithTheLibraryDouble) { probes_agree_with_the_library<double>(); }
TEST(CoreProbes, FiniteProbesAndMinMaxAgreeWithTheLibraryFloat) { probes_agree_with_the_library<float>(); }

}  // namespace
}  // namespace dz
