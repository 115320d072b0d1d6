// Proves that the safety/ API performs zero heap allocations, in float and double.
// The hook itself is tested first, so this test can fail.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "safety/danger_zone/danger_zone.hpp"
#include "safety/geometry/shapes.hpp"
#include "tests/noheap/alloc_counter.hpp"

namespace dz {
namespace {

#define DZ_REQUIRE_HOOK()                                                      \
  if (!test::alloc_hook_active()) GTEST_SKIP() << "allocation hook is inert under sanitizers"

TEST(NoHeap, HookCountsAllocations) {
  DZ_REQUIRE_HOOK();
  test::arm_alloc_counter();
  auto p = std::make_unique<int>(42);
  void* volatile m = std::malloc(16);  // volatile: the pair must not be elided
  const std::size_t n = test::disarm_alloc_counter();
  std::free(m);
  EXPECT_GE(n, 2u);
  EXPECT_EQ(*p, 42);
}

template <class S>
std::size_t exercise_geometry() {
  LinkState<S> l;
  l.r_a = {S(0.1), S(0.2), S(0.3)};
  l.r_b = {S(0.5), S(0.2), S(0.9)};
  l.v_a = {S(0.3), S(-0.2), S(0.1)};
  l.v_b = {S(1.0), S(0.4), S(-0.6)};
  test::arm_alloc_counter();
  DangerZone<S> z;
  volatile S sink = S(0);
  if (make_danger_zone(l, S(0.28), S(0.7), z) == Status::Ok) sink = sink + z.support(Vec3<S>(1, 2, 3)).x();
  ConvexPolytope<S> poly;
  for (int i = 0; i < 100; ++i) (void)poly.push(Vec3<S>(S(i), S(i % 7), S(i % 3)));
  sink = sink + poly.support(Vec3<S>(1, 1, 1)).y() + poly.bounding_sphere().r;
  (void)sink;
  return test::disarm_alloc_counter();
}

TEST(NoHeap, GeometryDouble) {
  DZ_REQUIRE_HOOK();
  EXPECT_EQ(exercise_geometry<double>(), 0u);
}
TEST(NoHeap, GeometryFloat) {
  DZ_REQUIRE_HOOK();
  EXPECT_EQ(exercise_geometry<float>(), 0u);
}

}  // namespace
}  // namespace dz
