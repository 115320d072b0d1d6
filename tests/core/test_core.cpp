#include <gtest/gtest.h>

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

}  // namespace
}  // namespace dz
