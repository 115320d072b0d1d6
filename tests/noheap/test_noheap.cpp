// Proves that the safety/ API performs zero heap allocations, in float and double, on inputs that
// reach the interesting branch of every entry point: each call below is made while the counting
// hook is armed, on a scene where its answer lies strictly inside (0, 1) (delta-search, closed
// form, beta*), or is the named GJK status (Intersecting / Separated) with a checked distance, and
// each answer is asserted AFTER the hook is disarmed, so that a path that silently stopped running
// fails the test. One test per module, so a failure names the module that allocated.
// The hook itself is tested first, so this test can fail. Under a sanitizer the hook is inert and
// every test reports SKIPPED (GTEST_SKIP), never passed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>

#include "safety/danger_zone/danger_zone.hpp"
#include "safety/danger_zone/dz_exact.hpp"
#include "safety/danger_zone/exact_mesh.hpp"
#include "safety/danger_zone/sampled_hull.hpp"
#include "safety/geometry/hull_polytope.hpp"
#include "safety/geometry/shapes.hpp"
#include "safety/gjk/gjk.hpp"
#include "safety/kinematics/presets.hpp"
#include "safety/kinematics/wire_model.hpp"
#include "safety/search/braking.hpp"
#include "safety/search/clearance.hpp"
#include "safety/search/closed_form.hpp"
#include "safety/search/delta_search.hpp"
#include "safety/search/margins.hpp"
#include "safety/search/safety_params.hpp"
#include "safety/search/swept_distance.hpp"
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

// Counts the allocations made by f() (f must not allocate itself: results go to plain storage).
template <class F>
std::size_t allocations_of(F&& f) {
  test::arm_alloc_counter();
  f();
  return test::disarm_alloc_counter();
}

template <class S>
bool in_open_unit(S x) {
  return x > S(0) && x < S(1);
}

using JV6 = JointVector<double, kMaxJoints>;

// The scene: Comau Smart Six at a mid-workspace pose, brisk speeds (inside q/qd limits), and one
// obstacle of each kind just ahead of the tip: the tip ball of eqs. 10-12 at delta contains
// r_b + t v_b iff t <= T_b delta, so an obstacle surface at t = T_b / 2 gives delta ~ 1/2.
template <class S>
struct World {
  using JV = JointVector<S, kMaxJoints>;
  DhChain<S, kMaxJoints> chain;
  JV q = JV::Zero(), qd = JV::Zero();
  LinkState<S> links[kMaxJoints + 1];
  std::size_t n_links = 0;
  Vec3<S> ahead;  // r_b + (T_b / 2) v_b of the tip link
  Vec3<S> dir;    // unit v_b of the tip link
  Vec3<S> side;   // a unit vector orthogonal to dir
  ObstacleSet<S> set_of_kind[5];  // point, sphere, capsule, triangle, polytope
  ObstacleSet<S> all;             // the five together
  ConvexPolytope<S> cube;         // 2 cm cube whose face contains `ahead`
  SampledHull200<S> hull200;
  SampledHull435<S> hull435;
  ExactMeshDefault<S> mesh;
  BrakingPolicy<S> adaptive;  // eq. 14 with the preset's qdd_max, T_r = 50 ms
  static constexpr S kTb = S(0.2823);

  World() {
    (void)make_preset(Preset::ComauSmartSix, chain);
    const double q6[6] = {0.3, 0.2, -0.4, 0.5, 0.6, 0.1};
    const double qd6[6] = {1.2, -0.9, 1.1, 1.5, -1.0, 2.0};
    for (int i = 0; i < 6; ++i) {
      q[i] = S(q6[i]);
      qd[i] = S(qd6[i]);
    }
    WireModel<S, kMaxJoints> w;
    (void)wire_model(chain, q, qd, w);
    (void)link_states(w, links, n_links);
    adaptive.mode = BrakingPolicy<S>::Adaptive;
    adaptive.Tr = S(0.05);
    adaptive.n_joints = 6;
    for (std::size_t i = 0; i < 6; ++i) adaptive.qdd_max[i] = chain.qdd_max[i];
    const LinkState<S>& tip = links[n_links - 1];
    dir = tip.v_b.normalized();
    side = dir.unitOrthogonal();
    ahead = tip.r_b + S(0.5) * kTb * tip.v_b;
    const Vec3<S> up = dir.cross(side);
    const S h = S(0.01);
    cube.n = 0;
    for (int i = 0; i < 8; ++i) {
      const S a = (i & 1) ? h : -h, b = (i & 2) ? h : -h, c = (i & 4) ? S(2) * h : S(0);
      (void)cube.push(Vec3<S>(ahead + a * side + b * up + c * dir));
    }
    (void)set_of_kind[0].add_point(ahead);
    (void)set_of_kind[1].add_sphere(Vec3<S>(ahead + h * dir), h);
    (void)set_of_kind[2].add_capsule(Vec3<S>(ahead + h * dir - h * side),
                                     Vec3<S>(ahead + h * dir + h * side), h);
    (void)set_of_kind[3].add_triangle(Vec3<S>(ahead + h * side), Vec3<S>(ahead - h * side + h * up),
                                      Vec3<S>(ahead - h * side - h * up));
    (void)set_of_kind[4].add_convex(cube);
  }
};

template <class S>
World<S>& world() {
  static World<S> w;  // static storage: the obstacle sets are ~100 kB each
  return w;
}

template <class S>
struct NoHeap : ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(NoHeap, Scalars);

TYPED_TEST(NoHeap, SceneIsInsideTheJointLimits) {
  using S = TypeParam;
  World<S>& w = world<S>();
  EXPECT_EQ(check_joint_limits(w.chain, w.q, w.qd), Status::Ok);
  EXPECT_EQ(w.n_links, 6u);
  EXPECT_GT(w.links[w.n_links - 1].v_b.norm(), S(1));
}

TYPED_TEST(NoHeap, Kinematics) {
  using S = TypeParam;
  DZ_REQUIRE_HOOK();
  World<S>& w = world<S>();
  static DhChain<S, kMaxJoints> chain;
  static WireModel<S, kMaxJoints> wire;
  static LinkState<S> links[kMaxJoints + 1];
  Status st[4];
  std::size_t nl = 0;
  Vec3<S> jv = Vec3<S>::Zero();
  const std::size_t n = allocations_of([&] {
    st[0] = make_preset(Preset::Ur5e, chain);
    st[1] = check_joint_limits(w.chain, w.q, w.qd);
    st[2] = wire_model(w.chain, w.q, w.qd, wire);
    st[3] = link_states(wire, links, nl);
    for (std::size_t j = 0; j < 6; ++j) jv += wire.jacobian(wire.n_frames - 1, j) * w.qd[Eigen::Index(j)];
  });
  EXPECT_EQ(n, 0u);
  for (Status s : st) EXPECT_EQ(s, Status::Ok);
  EXPECT_EQ(chain.n_joints, 6u);
  EXPECT_EQ(nl, w.n_links);
  // J qd is the tip velocity (eq. of the wire model): the Jacobian path ran on real numbers.
  const S tol = std::is_same<S, float>::value ? S(1e-4) : S(1e-10);
  EXPECT_LE((jv - wire.velocity[wire.n_frames - 1]).norm(), tol * (S(1) + jv.norm()));
  EXPECT_GT(jv.norm(), S(1));
}

// The tip's full-speed zone in its three representations (round cone, two sampled hulls, mesh).
template <class S>
void build_tip_zones(World<S>& w, DangerZone<S>& z, Status (&st)[4]) {
  const LinkState<S>& tip = w.links[w.n_links - 1];
  st[0] = make_danger_zone(tip, w.kTb, S(1), z);
  st[1] = w.hull200.build(z);
  st[2] = w.hull435.build(z);
  st[3] = w.mesh.build(z, tip, w.kTb, S(1));
}
// The same, outside the armed hook, for tests that only need the zones built.
template <class S>
bool tip_zones_ok(World<S>& w, DangerZone<S>& z) {
  Status st[4];
  build_tip_zones(w, z, st);
  return st[0] == Status::Ok && st[1] == Status::Ok && st[2] == Status::Ok && st[3] == Status::Ok;
}

TYPED_TEST(NoHeap, DangerZones) {
  using S = TypeParam;
  DZ_REQUIRE_HOOK();
  World<S>& w = world<S>();
  const LinkState<S>& tip = w.links[w.n_links - 1];
  DangerZone<S> z;
  Status st[4], sd[2];
  DzDistance<S> inside{}, outside{};
  const std::size_t n = allocations_of([&] {
    build_tip_zones(w, z, st);
    // The point ahead is inside the full-speed zone; one 1 m further along v_b is outside.
    sd[0] = exact_dz_distance(tip, w.kTb, S(1), w.ahead, inside);
    sd[1] = exact_dz_distance(tip, w.kTb, S(1), Vec3<S>(w.ahead + w.dir), outside);
  });
  EXPECT_EQ(n, 0u);
  for (Status s : st) EXPECT_EQ(s, Status::Ok);
  for (Status s : sd) EXPECT_EQ(s, Status::Ok);
  EXPECT_TRUE(w.hull200.built());
  EXPECT_TRUE(w.hull435.built());
  EXPECT_TRUE(w.mesh.built());
  EXPECT_GT(w.mesh.outward_bound(), S(0));
  EXPECT_LT(inside.upper, S(0));
  EXPECT_GT(outside.lower, S(0));
  EXPECT_LE(outside.lower, outside.upper);
}

TYPED_TEST(NoHeap, Gjk) {
  using S = TypeParam;
  DZ_REQUIRE_HOOK();
  World<S>& w = world<S>();
  DangerZone<S> z;
  ASSERT_TRUE(tip_zones_ok(w, z));
  const LinkState<S>& tip = w.links[w.n_links - 1];
  // Two spheres 0.3 m apart surface to surface; a capsule 0.2 m beyond the zone's far end.
  const Sphere<S> s1{Vec3<S>(S(1), S(0), S(1)), S(0.1)}, s2{Vec3<S>(S(1.5), S(0), S(1)), S(0.1)};
  const Vec3<S> far_c = z.o_b + (z.R_b + S(0.25)) * w.dir;
  const Capsule<S> cap{Vec3<S>(far_c - S(0.1) * w.side), Vec3<S>(far_c + S(0.1) * w.side), S(0.05)};
  const Triangle<S> tri{{Vec3<S>(tip.r_b + S(0.5) * w.side), Vec3<S>(tip.r_b - S(0.5) * w.side),
                         Vec3<S>(tip.r_b + S(0.5) * w.dir)}};
  const Point<S> inside{w.ahead};
  const Vec3<S> guess = w.dir;
  GjkResult<S> r[9];
  const std::size_t n = allocations_of([&] {
    r[0] = gjk_distance<S>(s1, s2);                 // Separated, distance 0.3
    r[1] = gjk_intersect<S>(z, inside);             // Intersecting (point inside the zone)
    r[2] = gjk_intersect<S>(z, cap);                // Separated
    r[3] = gjk_distance<S>(z, cap);                 // Separated, distance ~0.2
    r[4] = gjk_distance<S>(w.hull200, cap);         // packed vertex-list support
    r[5] = gjk_intersect<S>(w.hull435, tri);        // Intersecting
    r[6] = gjk_distance<S>(z, w.cube, guess, S(0)); // warm start, Intersecting (cube in the zone)
    r[7] = gjk_intersect<S>(w.mesh, cap, guess);    // warm start, Separated
    r[8] = gjk_distance<S>(w.mesh, cap);            // Separated
  });
  EXPECT_EQ(n, 0u);
  const S tol = std::is_same<S, float>::value ? S(1e-4) : S(1e-8);
  EXPECT_EQ(r[0].status, GjkStatus::Separated);
  EXPECT_NEAR(r[0].distance, S(0.3), tol);
  EXPECT_EQ(r[1].status, GjkStatus::Intersecting);
  EXPECT_EQ(r[2].status, GjkStatus::Separated);
  EXPECT_EQ(r[3].status, GjkStatus::Separated);
  // The capsule axis is orthogonal to v_b at 0.25 m beyond the far ball's pole: gap 0.2 m.
  const S gap = round_cone_capsule_gap(z, cap.a, cap.b, cap.r);
  EXPECT_NEAR(r[3].distance, gap, S(100) * tol);
  EXPECT_NEAR(gap, S(0.2), S(0.01));
  EXPECT_EQ(r[4].status, GjkStatus::Separated);
  // The hull contains the round cone and lies within outward_bound() of it.
  EXPECT_LE(r[4].distance, r[3].distance + tol);
  EXPECT_GE(r[4].distance, r[3].distance - w.hull200.outward_bound() - tol);
  EXPECT_EQ(r[5].status, GjkStatus::Intersecting);
  EXPECT_EQ(r[6].status, GjkStatus::Intersecting);
  EXPECT_EQ(r[7].status, GjkStatus::Separated);
  EXPECT_EQ(r[8].status, GjkStatus::Separated);
  EXPECT_GT(r[8].distance, S(0.1));
}

// The hull topology's builder and the climbing support (hull_polytope.hpp): a 60-point
// Fibonacci sphere of radius 0.2 m, 0.3 m beyond the zone's far ball.
TYPED_TEST(NoHeap, HullTopologyAndClimb) {
  using S = TypeParam;
  DZ_REQUIRE_HOOK();
  World<S>& w = world<S>();
  DangerZone<S> z;
  ASSERT_TRUE(tip_zones_ok(w, z));
  const Vec3<S> c = z.o_b + (z.R_b + S(0.5)) * w.dir;
  static ConvexPolytope<S> p;
  p.n = 0;
  for (int i = 0; i < 60; ++i) {
    const double y = 1.0 - (2.0 * i + 1.0) / 60.0, r = std::sqrt(1.0 - y * y), a = 2.399963 * i;
    ASSERT_EQ(p.push(Vec3<S>(c + S(0.2) * Vec3<double>(r * std::cos(a), y, r * std::sin(a)).cast<S>())), Status::Ok);
  }
  static HullBuildWorkspace<kMaxPolytopeVertices> ws;
  static HullPolytope<S> h;
  Status built = Status::InternalMismatch;
  GjkResult<S> r[3];
  const std::size_t n = allocations_of([&] {
    built = h.build(p, ws);
    r[0] = gjk_intersect<S>(z, h);  // Separated
    r[1] = gjk_distance<S>(z, h);   // Separated, distance ~0.3
    r[2] = gjk_distance<S>(z, p);   // the same through the packed scan
  });
  EXPECT_EQ(n, 0u);
  ASSERT_EQ(built, Status::Ok);
  EXPECT_TRUE(h.climbing());
  EXPECT_EQ(r[0].status, GjkStatus::Separated);
  EXPECT_EQ(r[1].status, GjkStatus::Separated);
  EXPECT_EQ(r[2].status, GjkStatus::Separated);
  const S tol = std::is_same<S, float>::value ? S(1e-4) : S(1e-8);
  EXPECT_NEAR(r[1].distance, r[2].distance, tol);
  EXPECT_NEAR(r[1].distance, S(0.3), S(0.02));
}

TYPED_TEST(NoHeap, PoliciesAndClosedForm) {
  using S = TypeParam;
  DZ_REQUIRE_HOOK();
  World<S>& w = world<S>();
  const BrakingPolicy<S>& adaptive = w.adaptive;
  BrakingPolicy<S> constant;  // T_b = 0.2823 s, T_r = 0
  const Vec3<S> pts[2] = {w.ahead, Vec3<S>(S(-3), S(3), S(0.5))};
  const Sphere<S> sph[1] = {{Vec3<S>(w.ahead + S(0.02) * w.dir), S(0.02)}};
  S clearance[kMaxLinks] = {};
  clearance[w.n_links - 1] = S(0.05);
  Status st[8];
  BrakingLaw<S> law_c, law_a;
  S beta = S(0), margin = S(0), tb = S(0), margin_p = S(0);
  SafetyParamsSpec<S> spec;
  spec.braking = adaptive;
  spec.braking.Tr = S(0.05);  // >= one control period (strict rule R1)
  SafetyParams<S> params;
  ApparentBraking<S> app;
  bool c15 = false;
  ClosedFormResult<S> cf[3];
  const std::size_t n = allocations_of([&] {
    st[0] = make_braking_law(constant, w.qd, 6, law_c);
    st[1] = make_braking_law(adaptive, w.qd, 6, law_a);
    st[2] = beta_star(S(0.05), S(0.4), beta);
    st[3] = apparent_braking_time(w.kTb, beta, app);
    st[4] = human_margin(MarginParams<S>{}, S(0.03), S(0.002), S(0.05), w.kTb, S(0.8), margin);
    st[5] = zone_time(adaptive, w.qd, 6, tb);
    st[6] = make_safety_params(spec, params);
    st[7] = human_margin(params, S(0.03), w.qd, 6, S(0.8), margin_p);
    c15 = condition_15_holds(Vec3<S>(S(0.5), S(0), S(0)), Vec3<S>(S(1), S(0), S(0)), w.kTb, S(0.05));
    cf[0] = closed_form_delta(w.links, w.n_links, static_cast<const S*>(nullptr),
                              ClosedFormObstacles<S>{pts, 2, nullptr, 0}, law_c);
    cf[1] = closed_form_delta(w.links, w.n_links, clearance,
                              ClosedFormObstacles<S>{pts, 2, sph, 1}, law_a);
    cf[2] = closed_form_delta(w.chain, w.q, w.qd, ClosedFormObstacles<S>{nullptr, 0, sph, 1}, constant);
  });
  EXPECT_EQ(n, 0u);
  for (Status s : st) EXPECT_EQ(s, Status::Ok);
  EXPECT_NEAR(beta, S(0.875), S(1e-6));  // 1 - 0.05 / 0.4 (eq. 17)
  EXPECT_FALSE(app.must_rest);
  EXPECT_NEAR(app.Tb_star, w.kTb / S(0.875), S(1e-5));
  EXPECT_GT(margin, S(0.5));
  EXPECT_GT(tb, adaptive.Tr);
  EXPECT_TRUE(params.valid());
  // The parameter set's margin is K (age + T_r + T_b(1)) + C + Z_d + Z_r with T_b(1) the stopping
  // time at the nominal qd (outside the counted region: only the plumbing is compared here).
  S tb1 = S(0), ref = S(0);
  ASSERT_EQ(stopping_time(adaptive, w.qd.data(), 6, tb1), Status::Ok);
  ASSERT_EQ(human_margin(spec.margin, S(0.03), spec.control_period, spec.braking.Tr, tb1, S(0.8), ref),
            Status::Ok);
  EXPECT_EQ(margin_p, ref);
  EXPECT_GT(margin_p, S(0.318));  // C + Z_d + Z_r = 0.208 + 0.1 + 0.01 alone
  EXPECT_TRUE(c15);  // 0.2823 * 0.5 <= 0.5 * 0.45
  for (const auto& c : cf) {
    EXPECT_EQ(c.status, Status::Ok);
    EXPECT_TRUE(in_open_unit(c.delta)) << c.delta;
    EXPECT_GE(c.delta_upper, c.delta);
  }
  // Point on the tip's path at t = T_b / 2: the closed form's delta is 1/2 (within rounding).
  EXPECT_NEAR(cf[0].delta, S(0.5), S(1e-3));
  EXPECT_EQ(cf[0].limiting_obstacle, 0);
  EXPECT_EQ(cf[1].limiting_link, int(w.n_links) - 1);
}

// Caller-supplied predicate of delta_search_with: the round cone against the obstacle set by GJK.
template <class S>
struct GjkCollider {
  const ObstacleSet<S>* set{nullptr};
  bool collides(const DangerZone<S>& zone, std::size_t j) {
    return gjk_intersect<S>(zone, ObstacleView<S>{set, j}).collides();
  }
};

template <class S>
struct SearchRun {
  DeltaResult<S> r;
  int expect_obstacle;
};

TYPED_TEST(NoHeap, DeltaSearchEveryPath) {
  using S = TypeParam;
  DZ_REQUIRE_HOOK();
  World<S>& w = world<S>();
  const BrakingPolicy<S>& adaptive = w.adaptive;
  // The five kinds together; the point (index 0) is the nearest and limits delta. The set is
  // rebuilt every firmware cycle: clear, every add_*, a refused add (sticky status) and
  // validate run under the hook too.
  ConvexPolytope<S> cube = w.cube;  // 0.15 m further along v_b, inflated by a 1 cm margin
  for (std::size_t i = 0; i < cube.n; ++i) cube.v[i] += S(0.15) * w.dir;
  Status add_st[8];
  const std::size_t n_set = allocations_of([&] {
    w.all.clear();
    add_st[0] = w.all.add_point(Vec3<S>(S(99), S(0), S(0)));  // refused: poisons the set
    add_st[1] = w.all.validate();
    w.all.clear();
    add_st[2] = w.all.add_point(w.ahead);
    add_st[3] = w.all.add_sphere(Vec3<S>(w.ahead + S(0.05) * w.dir), S(0.02));
    add_st[4] = w.all.add_capsule(Vec3<S>(w.ahead + S(0.08) * w.dir - S(0.02) * w.side),
                                  Vec3<S>(w.ahead + S(0.08) * w.dir + S(0.02) * w.side), S(0.01));
    add_st[5] = w.all.add_triangle(Vec3<S>(w.ahead + S(0.1) * w.dir + S(0.02) * w.side),
                                   Vec3<S>(w.ahead + S(0.1) * w.dir - S(0.02) * w.side),
                                   Vec3<S>(w.ahead + S(0.12) * w.dir));
    add_st[6] = w.all.add_convex(cube, S(0.01));
    add_st[7] = w.all.validate();
  });
  EXPECT_EQ(n_set, 0u);
  EXPECT_EQ(add_st[0], Status::OutOfRange);
  EXPECT_EQ(add_st[1], Status::OutOfRange);
  for (int k = 2; k < 8; ++k) EXPECT_EQ(add_st[k], Status::Ok) << k;
  ASSERT_EQ(w.all.size(), 5u);
  constexpr int kRuns = 3 * 2 * 2 * 2 * 2 + 3 * 5 + 4;
  static SearchRun<S> runs[kRuns];
  int n_runs = 0;
  GjkCollider<S> collider{&w.all};
  const std::size_t n = allocations_of([&] {
    // Every method x narrow phase x exact_per_link x warm start x braking mode.
    for (int m = 0; m < 3; ++m)
      for (int np = 0; np < 2; ++np)
        for (int epl = 0; epl < 2; ++epl)
          for (int warm = 0; warm < 2; ++warm)
            for (int br = 0; br < 2; ++br) {
              SearchConfig<S> cfg;
              cfg.method = static_cast<ZoneMethod>(m);
              cfg.narrow = np ? NarrowPhase::ClosedForm : NarrowPhase::Gjk;
              cfg.exact_per_link = epl != 0;
              cfg.warm_start = warm != 0;
              if (br) cfg.braking = adaptive;
              runs[n_runs++] = {delta_search(w.chain, w.q, w.qd, w.all, cfg), 0};
            }
    // Every obstacle kind alone, with every method (GJK on its support mapping).
    for (int m = 0; m < 3; ++m)
      for (int k = 0; k < 5; ++k) {
        SearchConfig<S> cfg;
        cfg.method = static_cast<ZoneMethod>(m);
        runs[n_runs++] = {delta_search(w.chain, w.q, w.qd, w.set_of_kind[k], cfg), 0};
      }
    // A thick tip link (beta* in (0, 1), eq. 17), no separation pass, and the custom predicate.
    SearchConfig<S> cfg;
    w.chain.clearance[w.n_links - 1] = S(0.05);
    runs[n_runs++] = {delta_search(w.chain, w.q, w.qd, w.all, cfg), 0};
    cfg.narrow = NarrowPhase::ClosedForm;
    runs[n_runs++] = {delta_search(w.chain, w.q, w.qd, w.all, cfg), 0};
    w.chain.clearance[w.n_links - 1] = S(0);
    cfg.compute_separation = false;
    runs[n_runs++] = {delta_search(w.chain, w.q, w.qd, w.all, cfg), 0};
    runs[n_runs++] = {delta_search_with(w.chain, w.q, w.qd, w.all, SearchConfig<S>{}, collider), 0};
  });
  EXPECT_EQ(n, 0u);
  ASSERT_EQ(n_runs, kRuns);
  for (int i = 0; i < kRuns; ++i) {
    const DeltaResult<S>& r = runs[i].r;
    EXPECT_EQ(r.status, Status::Ok) << "run " << i;
    EXPECT_TRUE(in_open_unit(r.delta)) << "run " << i << ": delta " << r.delta;
    EXPECT_GT(r.iterations, 0u) << "run " << i;  // the bisection ran
    EXPECT_EQ(r.limiting_link, int(w.n_links) - 1) << "run " << i;
    EXPECT_EQ(r.limiting_obstacle, runs[i].expect_obstacle) << "run " << i;
    EXPECT_GT(r.support_calls, 0u) << "run " << i;  // narrow phase (or separation pass) ran
  }
  // The separation pass ran (default compute_separation) and is a small positive gap.
  EXPECT_GT(runs[0].r.separation, S(0));
  EXPECT_LT(runs[0].r.separation, S(0.01));
}

}  // namespace
}  // namespace dz
