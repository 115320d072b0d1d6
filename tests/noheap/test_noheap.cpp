// Proves that the whole safety/ API performs zero heap allocations, in float and double:
// kinematics (FK + Jacobian), the three danger-zone representations, GJK (intersection and
// distance on every primitive), braking/clearance/margins, the closed form and the
// delta-search with every zone method and both braking modes.
// The hook itself is tested first, so this test can fail.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "safety/danger_zone/danger_zone.hpp"
#include "safety/danger_zone/dz_exact.hpp"
#include "safety/danger_zone/exact_mesh.hpp"
#include "safety/danger_zone/sampled_hull.hpp"
#include "safety/geometry/shapes.hpp"
#include "safety/gjk/gjk.hpp"
#include "safety/kinematics/presets.hpp"
#include "safety/kinematics/wire_model.hpp"
#include "safety/search/braking.hpp"
#include "safety/search/clearance.hpp"
#include "safety/search/closed_form.hpp"
#include "safety/search/delta_search.hpp"
#include "safety/search/margins.hpp"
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

// Static storage for the large objects (the target keeps them static too).
template <class S>
struct World {
  DhChain<S> chain;
  ObstacleSet<S> obstacles;
  SampledHull200<S> hull200;
  SampledHull435<S> hull435;
  ExactMeshDefault<S> mesh;
  ConvexPolytope<S> poly;
};

template <class S>
World<S>& world() {
  static World<S> w;
  return w;
}

template <class S>
std::size_t exercise_everything(std::uint32_t& checksum) {
  World<S>& w = world<S>();
  using JV = JointVector<S, kMaxJoints>;
  JV q = JV::Zero(), qd = JV::Zero();
  const S q6[6] = {S(0.1), S(0.3), S(-0.4), S(0.2), S(0.5), S(-0.3)};
  const S qd6[6] = {S(1.0), S(-0.8), S(0.9), S(1.5), S(-1.2), S(2.0)};
  for (int i = 0; i < 6; ++i) {
    q[i] = q6[i];
    qd[i] = qd6[i];
  }
  std::uint32_t ok = 0;
  volatile S sink = S(0);

  test::arm_alloc_counter();
  // Kinematics.
  ok += make_preset(Preset::ComauSmartSix, w.chain) == Status::Ok;
  WireModel<S, kMaxJoints> wire;
  ok += wire_model(w.chain, q, qd, wire) == Status::Ok;
  ok += check_joint_limits(w.chain, q, qd) == Status::Ok;
  LinkState<S> links[kMaxJoints + 1];
  std::size_t n_links = 0;
  ok += link_states(wire, links, n_links) == Status::Ok;

  // Danger zones: analytic, sampled (200 / 435), exact mesh and the exact zone itself.
  DangerZone<S> z;
  const S Tb = S(0.2823);
  ok += make_danger_zone(links[2], Tb, S(1), z) == Status::Ok;
  ok += w.hull200.build(z) == Status::Ok;
  ok += w.hull435.build(z) == Status::Ok;
  ok += w.mesh.build(z, links[2], Tb, S(1)) == Status::Ok;
  sink = sink + w.hull200.support(Vec3<S>(1, 0, 0)).x() + w.hull435.support(Vec3<S>(0, 1, 0)).y() +
         w.mesh.vertex[3].z();

  // GJK on every primitive against the zone.
  w.poly.n = 0;
  for (int i = 0; i < 100; ++i)
    (void)w.poly.push(Vec3<S>(S(0.5) + S(0.01) * S(i % 10), S(0.02) * S(i % 7), S(0.9) + S(0.01) * S(i % 3)));
  Sphere<S> sph{Vec3<S>(S(0.6), S(0), S(1.0)), S(0.1)};
  Capsule<S> cap{Vec3<S>(S(0.4), S(-0.3), S(1.0)), Vec3<S>(S(0.4), S(0.3), S(1.0)), S(0.05)};
  Triangle<S> tri{{Vec3<S>(1, 0, 0), Vec3<S>(0, 1, 0), Vec3<S>(0, 0, 1)}};
  Point<S> pt{Vec3<S>(S(2), S(2), S(2))};
  const auto r1 = gjk_distance<S>(z, w.poly);
  const auto r2 = gjk_intersect<S>(z, sph);
  const auto r3 = gjk_distance<S>(w.hull200, cap);
  const auto r4 = gjk_intersect<S>(w.hull435, tri);
  const auto r5 = gjk_distance<S>(z, pt);
  checksum += r1.support_calls + r2.support_calls + r3.support_calls + r4.support_calls + r5.support_calls;

  // Exact-zone oracle.
  DzDistance<S> dd;
  ok += exact_dz_distance(links[2], Tb, S(1), Vec3<S>(S(1), S(1), S(1)), dd) == Status::Ok;
  sink = sink + dd.lower + dd.upper;

  // Policies.
  BrakingPolicy<S> adaptive;
  adaptive.mode = BrakingPolicy<S>::Adaptive;
  adaptive.Tr = S(0.05);
  adaptive.n_joints = 6;
  for (std::size_t i = 0; i < 6; ++i) adaptive.qdd_max[i] = w.chain.qdd_max[i];
  BrakingLaw<S> law;
  ok += make_braking_law(adaptive, qd.data(), 6, law) == Status::Ok;
  S beta = S(0), margin = S(0);
  ok += beta_star(S(0.05), S(0.4), beta) == Status::Ok;
  ok += human_margin(MarginParams<S>{}, S(0.03), S(0.002), S(0.05), Tb, S(0.8), margin) ==
        Status::Ok;
  sink = sink + beta + margin;

  // Closed form (points and spheres).
  const Vec3<S> pts[2] = {Vec3<S>(S(0.8), S(0.1), S(1.1)), Vec3<S>(S(-0.5), S(0.5), S(0.5))};
  ClosedFormObstacles<S> cfo;
  cfo.points = pts;
  cfo.n_points = 2;
  cfo.spheres = &sph;
  cfo.n_spheres = 1;
  const auto cf = closed_form_delta(links, n_links, w.chain.clearance, cfo, law);
  ok += cf.status == Status::Ok;

  // delta-search: every method, both braking modes, thick links, all shape kinds.
  w.obstacles.clear();
  ok += w.obstacles.add_point(pts[0]) == Status::Ok;
  ok += w.obstacles.add_sphere(sph.c, sph.r) == Status::Ok;
  ok += w.obstacles.add_capsule(cap.a, cap.b, cap.r, S(0.01)) == Status::Ok;
  ok += w.obstacles.add_triangle(tri.v[0], tri.v[1], tri.v[2]) == Status::Ok;
  ok += w.obstacles.add_convex(w.poly) == Status::Ok;
  SearchConfig<S> cfg;
  for (int m = 0; m < 3; ++m) {
    cfg.method = static_cast<ZoneMethod>(m);
    cfg.braking = BrakingPolicy<S>{};
    const auto d1 = delta_search(w.chain, q, qd, w.obstacles, cfg);
    cfg.braking = adaptive;
    const auto d2 = delta_search(w.chain, q, qd, w.obstacles, cfg);
    ok += d1.status == Status::Ok;
    ok += d2.status == Status::Ok;
    checksum += d1.support_calls + d2.support_calls;
  }
  w.chain.clearance[2] = S(0.08);
  cfg.method = ZoneMethod::Analytic;
  ok += delta_search(w.chain, q, qd, w.obstacles, cfg).status == Status::Ok;
  w.chain.clearance[2] = S(0);
  const std::size_t allocations = test::disarm_alloc_counter();
  (void)sink;
  checksum += ok;
  // 25 calls above must have succeeded: a refactor that silently skips work fails here.
  EXPECT_EQ(ok, 25u);
  return allocations;
}

TEST(NoHeap, WholeSafetyApiDouble) {
  DZ_REQUIRE_HOOK();
  std::uint32_t checksum = 0;
  EXPECT_EQ(exercise_everything<double>(checksum), 0u);
  EXPECT_GT(checksum, 0u);
}

TEST(NoHeap, WholeSafetyApiFloat) {
  DZ_REQUIRE_HOOK();
  std::uint32_t checksum = 0;
  EXPECT_EQ(exercise_everything<float>(checksum), 0u);
  EXPECT_GT(checksum, 0u);
}

}  // namespace
}  // namespace dz
