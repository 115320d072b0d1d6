// The libccd adapter: answers on clear cases, the fail-unsafe "cap reached = no intersection"
// quirk and its mitigation, NaN, float shapes, call counting.
#include <gtest/gtest.h>

#include <limits>

#include "safety/danger_zone/danger_zone.hpp"
#include "safety/geometry/shapes.hpp"
#include "sim/lib/ccd_adapter.hpp"

namespace {

using V = dz::Vec3<double>;
using dz::sim::ccd_gjk;
using dz::sim::ccd_intersect_gjk;
using dz::sim::ccd_intersect_mpr;
using dz::sim::make_ccd_shape;

TEST(CcdAdapter, ClearCases) {
  const dz::Sphere<double> a{V(0, 0, 0), 0.5};
  const dz::Sphere<double> far{V(0.3, 2.0, -0.1), 0.5};
  const dz::Sphere<double> near{V(0.3, 0.6, -0.1), 0.5};
  EXPECT_FALSE(ccd_intersect_gjk(a, far).collides);
  EXPECT_FALSE(ccd_intersect_mpr(a, far).collides);
  EXPECT_TRUE(ccd_intersect_gjk(a, near).collides);
  EXPECT_TRUE(ccd_intersect_mpr(a, near).collides);
  const auto r = ccd_intersect_gjk(a, far);
  EXPECT_GT(r.support_calls, 0u);
  EXPECT_EQ(r.support_calls % 2, 0u);  // one call per object per libccd support
  EXPECT_FALSE(r.cap_reached);
}

TEST(CcdAdapter, CapReachedIsCollisionNotFree) {
  // Overlapping spheres: with a cap of 1 iteration libccd's GJK gives up and reports
  // "no intersection" (raw 0) -- the fail-unsafe quirk. The adapter answers collision.
  const dz::Sphere<double> a{V(0, 0, 0), 0.5};
  const dz::Sphere<double> b{V(0.2, 0.7, 0.1), 0.5};
  const auto r = ccd_gjk(make_ccd_shape(a), make_ccd_shape(b), 1);
  EXPECT_EQ(r.raw, 0);
  EXPECT_TRUE(r.cap_reached);
  EXPECT_TRUE(r.collides);
  // With the normal cap the same pair is found intersecting.
  const auto ok = ccd_gjk(make_ccd_shape(a), make_ccd_shape(b));
  EXPECT_EQ(ok.raw, 1);
  EXPECT_FALSE(ok.cap_reached);
}

TEST(CcdAdapter, NonFiniteInputCollides) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const dz::Sphere<double> far{V(10, 0, 0), 0.1};
  EXPECT_TRUE(ccd_intersect_gjk(dz::Sphere<double>{V(nan, 0, 0), 0.1}, far).collides);
  EXPECT_TRUE(ccd_intersect_mpr(dz::Sphere<double>{V(0, 0, 0), nan}, far).collides);
}

TEST(CcdAdapter, FloatShapesAndZone) {
  dz::DangerZone<float> z;
  z.o_b = dz::Vec3<float>(1, 0, 0);
  z.R_a = 0.1f;
  z.R_b = 0.3f;
  const dz::Sphere<float> in{dz::Vec3<float>(1.0f, 0.35f, 0), 0.1f};
  const dz::Sphere<float> out{dz::Vec3<float>(1.0f, 0.5f, 0), 0.1f};
  EXPECT_TRUE(ccd_intersect_gjk(z, in).collides);
  EXPECT_TRUE(ccd_intersect_mpr(z, in).collides);
  EXPECT_FALSE(ccd_intersect_gjk(z, out).collides);
  EXPECT_FALSE(ccd_intersect_mpr(z, out).collides);
}

}  // namespace
