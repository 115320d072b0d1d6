// delta-search (Algorithm 2, bounded bisection): behaviour of the analytic path and error handling.
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

#include "test_delta_search_util.hpp"
#include "tests/search/draw3.hpp"

using namespace dz;
using namespace dz_test;

namespace {

using D = double;

struct Scene {
  Chain<D> chain = comau<D>();
  JV<D> q, qd;
  LinkState<D> links[kMaxJoints + 1];
  std::size_t n = 0;
  Scene() {
    nominal_state(q, qd);
    n = links_of(chain, q, qd, links);
  }
  // A point in front of the tip (last link end) along its velocity: the tip ball at delta
  // contains r_b + t v_b iff t <= Tb delta.
  Vec3<D> ahead_of_tip(D t) const { return links[n - 1].r_b + t * links[n - 1].v_b; }
  D vmax() const {
    D v = 0;
    for (std::size_t i = 0; i < n; ++i) v = std::fmax(v, std::fmax(links[i].v_a.norm(), links[i].v_b.norm()));
    return v;
  }
};

std::unique_ptr<ObstacleSet<D>> make_set() {
  return std::make_unique<ObstacleSet<D>>(gjk_touch_tolerance<D>());
}

TEST(DeltaSearch, HumanFarGivesOne) {
  Scene s;
  auto set = make_set();
  ASSERT_EQ(set->add_capsule({5, 5, 0}, {5, 5, 1.8}, 0.25, 0.1), Status::Ok);
  const auto r = delta_search(s.chain, s.q, s.qd, *set, config<D>());
  ASSERT_EQ(r.status, Status::Ok);
  EXPECT_EQ(r.delta, 1.0);
  EXPECT_EQ(r.limiting_link, -1);
  EXPECT_EQ(r.limiting_obstacle, -1);
  EXPECT_EQ(r.iterations, 0u);
  EXPECT_GT(r.separation, 3.0);
  EXPECT_EQ(r.n_links, s.n);
  for (std::size_t i = 0; i < r.n_links; ++i) EXPECT_EQ(r.per_link_delta[i], 1.0);
}

TEST(DeltaSearch, EmptySetGivesOneAndInfiniteSeparation) {
  Scene s;
  auto set = make_set();
  const auto r = delta_search(s.chain, s.q, s.qd, *set, config<D>());
  ASSERT_EQ(r.status, Status::Ok);
  EXPECT_EQ(r.delta, 1.0);
  EXPECT_TRUE(std::isinf(r.separation));
}

TEST(DeltaSearch, HumanNearScalesAndTouches) {
  Scene s;
  auto set = make_set();
  const D Tb = 0.2823;
  ASSERT_EQ(set->add_point(s.ahead_of_tip(0.5 * Tb), 0.0, 7), Status::Ok);
  const auto cfg = config<D>();
  const auto r = delta_search(s.chain, s.q, s.qd, *set, cfg);
  ASSERT_EQ(r.status, Status::Ok);
  EXPECT_GT(r.delta, 0.05);
  EXPECT_LE(r.delta, 0.5 + cfg.tolerance);
  EXPECT_EQ(r.limiting_obstacle, 7);
  EXPECT_GE(r.limiting_link, 0);
  EXPECT_GE(r.iterations, bisection_steps(cfg.tolerance));
  EXPECT_LE(r.iterations, bisection_steps(cfg.tolerance) * r.n_links);
  // At delta the zone almost touches: the gap is at most one bisection cell of zone growth.
  EXPECT_LE(r.separation, 2.0 * cfg.tolerance * Tb * s.vmax() + 1e-9);
  // delta is verified free, delta + tolerance collides (optimality of bisection).
  EXPECT_TRUE(ref_free_at(s.chain, s.q, s.qd, *set, cfg, r.delta));
  EXPECT_TRUE(ref_collides_at(s.chain, s.q, s.qd, *set, cfg, std::fmin(1.0, r.delta + cfg.tolerance)));
}

TEST(DeltaSearch, VerifiedAndOptimalOnRandomScenes) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<D> u(-1, 1);
  const auto chain = comau<D>();
  int scaled = 0;
  for (int trial = 0; trial < 200; ++trial) {
    JV<D> q, qd;
    q.setZero();
    qd.setZero();
    for (int j = 0; j < 6; ++j) {
      q[j] = 0.5 * (chain.q_min[j] + chain.q_max[j]) + 0.4 * u(rng) * (chain.q_max[j] - chain.q_min[j]);
      q[j] = std::fmax(-3.0, std::fmin(3.0, q[j]));
      qd[j] = 0.8 * u(rng) * chain.qd_max[j];
    }
    auto set = make_set();
    for (int k = 0; k < 5; ++k) {
      const Vec3<D> e = dz::test::draw3<Vec3<D>>(u, rng);
      const D r = 0.05 + 0.05 * (u(rng) + 1);
      ASSERT_EQ(set->add_sphere({0.9 * e.x(), 0.9 * e.y(), 0.6 + 0.6 * e.z()}, r, 0.0), Status::Ok);
    }
    const auto cfg = (trial % 2) ? config<D>() : adaptive_config<D>(chain);
    const auto r = delta_search(chain, q, qd, *set, cfg);
    ASSERT_EQ(r.status, Status::Ok);
    ASSERT_GE(r.delta, 0.0);
    ASSERT_LE(r.delta, 1.0);
    if (r.delta > 0) {
      EXPECT_TRUE(ref_free_at(chain, q, qd, *set, cfg, r.delta)) << trial;
    }
    if (r.delta < 1) {
      EXPECT_TRUE(ref_collides_at(chain, q, qd, *set, cfg, std::fmin(1.0, r.delta + cfg.tolerance)))
          << trial;
    }
    if (r.delta > 0 && r.delta < 1) ++scaled;
  }
  EXPECT_GT(scaled, 20);  // the random scenes exercise the bisection, not only 0 and 1
}

TEST(DeltaSearch, TooCloseStopsAndRecoversAsHumanLeaves) {
  Scene s;
  const Vec3<D> mid = s.links[2].r(0.5);  // middle of the forearm link
  D prev = -1;
  bool saw_zero = false, saw_partial = false, saw_one = false;
  for (int k = 0; k <= 40; ++k) {
    auto set = make_set();
    const D dist = 0.025 * k;  // human centre moves away along +z
    ASSERT_EQ(set->add_sphere(mid + Vec3<D>(0, 0, dist), 0.1, 0.0), Status::Ok);
    const auto r = delta_search(s.chain, s.q, s.qd, *set, config<D>());
    ASSERT_EQ(r.status, Status::Ok);
    if (k == 0) {
      EXPECT_EQ(r.delta, 0.0);  // sphere touches the link segment
    }
    EXPECT_GE(r.delta, prev - 1e-3) << k;  // (quasi-)monotone recovery
    prev = r.delta;
    saw_zero |= r.delta == 0.0;
    saw_partial |= r.delta > 0.0 && r.delta < 1.0;
    saw_one |= r.delta == 1.0;
  }
  EXPECT_TRUE(saw_zero);
  EXPECT_TRUE(saw_partial);
  EXPECT_TRUE(saw_one);
}

TEST(DeltaSearch, ObstacleOnLinkGivesZero) {
  Scene s;
  auto set = make_set();
  const Vec3<D> p = s.links[1].r(0.5);
  ASSERT_EQ(set->add_capsule(p - Vec3<D>(0.1, 0, 0), p + Vec3<D>(0.1, 0, 0), 0.01, 0.0, 3), Status::Ok);
  const auto r = delta_search(s.chain, s.q, s.qd, *set, config<D>());
  ASSERT_EQ(r.status, Status::Ok);
  EXPECT_EQ(r.delta, 0.0);
  EXPECT_EQ(r.per_link_delta[1], 0.0);
  EXPECT_EQ(r.limiting_link, 1);
  EXPECT_EQ(r.limiting_obstacle, 3);
  EXPECT_EQ(r.separation, 0.0);
}

TEST(DeltaSearch, ZeroVelocityGivesOneEvenWithObstacleOnLink) {
  Scene s;
  JV<D> zero = JV<D>::Zero();
  auto set = make_set();
  ASSERT_EQ(set->add_sphere(s.links[1].r(0.5), 0.05, 0.0), Status::Ok);
  const auto r = delta_search(s.chain, s.q, zero, *set, config<D>());
  ASSERT_EQ(r.status, Status::Ok);
  EXPECT_EQ(r.delta, 1.0);
  EXPECT_EQ(r.iterations, 0u);
  EXPECT_EQ(r.separation, 0.0);  // the static link touches the sphere
}

TEST(DeltaSearch, InvalidInputsGiveErrorAndZero) {
  Scene s;
  auto set = make_set();
  ASSERT_EQ(set->add_point({5, 5, 5}), Status::Ok);
  const auto cfg = config<D>();
  const D nan = std::numeric_limits<D>::quiet_NaN(), inf = std::numeric_limits<D>::infinity();
  auto expect_fail = [](const DeltaResult<D>& r) {
    EXPECT_NE(r.status, Status::Ok);
    EXPECT_EQ(r.delta, 0.0);
  };
  JV<D> q = s.q, qd = s.qd;
  q[2] = nan;
  expect_fail(delta_search(s.chain, q, s.qd, *set, cfg));
  EXPECT_EQ(delta_search(s.chain, q, s.qd, *set, cfg).status, Status::NonFinite);
  qd[4] = inf;
  expect_fail(delta_search(s.chain, s.q, qd, *set, cfg));
  Chain<D> bad = s.chain;
  bad.n_joints = 0;
  expect_fail(delta_search(bad, s.q, s.qd, *set, cfg));
  for (D tol : {0.0, 1.0, -0.1, 2.0, nan, inf}) {
    auto c = cfg;
    c.tolerance = tol;
    expect_fail(delta_search(s.chain, s.q, s.qd, *set, c));
  }
  auto c = cfg;
  c.braking.Tb = -1;
  expect_fail(delta_search(s.chain, s.q, s.qd, *set, c));
  c = cfg;
  c.method = static_cast<ZoneMethod>(9);
  expect_fail(delta_search(s.chain, s.q, s.qd, *set, c));
  // Invalid obstacles are rejected at insertion, store nothing and poison the set (sticky
  // status): a search over it answers that status with delta = 0 until clear().
  auto refused = [&](Status got, Status want) {
    EXPECT_EQ(got, want);
    EXPECT_EQ(set->size(), 1u);
    EXPECT_EQ(set->validate(), want);
    const DeltaResult<D> r = delta_search(s.chain, s.q, s.qd, *set, cfg);
    EXPECT_EQ(r.status, want);
    EXPECT_EQ(r.delta, 0.0);
    set->clear();
    EXPECT_EQ(set->add_point({5, 5, 5}), Status::Ok);
  };
  refused(set->add_point({nan, 0, 0}), Status::NonFinite);
  refused(set->add_sphere({0, 0, 0}, -1), Status::OutOfRange);
  refused(set->add_sphere({0, 0, 0}, 1, -0.1), Status::OutOfRange);
  refused(set->add_capsule({0, 0, 0}, {inf, 0, 0}, 0.1), Status::NonFinite);
  refused(set->add_triangle({0, 0, 0}, {1, 0, 0}, {0, nan, 0}), Status::NonFinite);
  refused(set->add_convex(nullptr, 3), Status::InvalidArgument);
  Vec3<D> none[1] = {Vec3<D>::Zero()};
  refused(set->add_convex(none, 0), Status::InvalidArgument);
  EXPECT_EQ(set->size(), 1u);
  EXPECT_EQ(set->validate(), Status::Ok);
}

TEST(ObstacleSet, CapacityOverflow) {
  auto set = make_set();
  for (std::size_t i = 0; i < kMaxShapes; ++i) ASSERT_EQ(set->add_point({D(i) / D(64), 0, 0}), Status::Ok);
  EXPECT_EQ(set->add_point({0, 0, 0}), Status::CapacityExceeded);
  EXPECT_EQ(set->add_sphere({0, 0, 0}, 1), Status::CapacityExceeded);
  EXPECT_EQ(set->size(), kMaxShapes);
  EXPECT_EQ(set->status(), Status::CapacityExceeded);
  set->clear();
  static Vec3<D> v[kMaxPolytopeVertices];
  for (std::size_t i = 0; i < kMaxPolytopeVertices; ++i) v[i] = Vec3<D>(std::cos(D(i)), std::sin(D(i)), D(i % 7));
  std::size_t added = 0;
  Status st = Status::Ok;
  while ((st = set->add_convex(v, kMaxPolytopeVertices)) == Status::Ok) ++added;
  EXPECT_EQ(st, Status::CapacityExceeded);
  EXPECT_EQ(added, kMaxObstacleVertices / kMaxPolytopeVertices);
  set->clear();  // the refusal poisoned the set
  static Vec3<D> big[kMaxPolytopeVertices + 1];
  EXPECT_EQ(set->add_convex(big, kMaxPolytopeVertices + 1), Status::InvalidArgument);
}

TEST(ObstacleSet, DefaultInflationIsTheGjkTouchTolerance) {
  auto d = std::make_unique<ObstacleSet<D>>();
  EXPECT_EQ(d->touch_tolerance(), gjk_touch_tolerance<D>());
  ASSERT_EQ(d->add_point({0, 0, 0}), Status::Ok);
  EXPECT_EQ(d->shape(0).radius, gjk_touch_tolerance<D>());
  auto f = std::make_unique<ObstacleSet<float>>();
  EXPECT_EQ(f->touch_tolerance(), gjk_touch_tolerance<float>());
  EXPECT_EQ(std::make_unique<ObstacleSet<D>>(-1.0)->add_point({0, 0, 0}), Status::OutOfRange);
}

TEST(ObstacleSet, InflationIsSupersetAndBoundsContainShapes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<D> u(-1, 1);
  auto set = make_set();
  const D margin = 0.05;
  Vec3<D> tri[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0.5}};
  Vec3<D> poly[8];
  for (auto& p : poly) p = dz::test::draw3<Vec3<D>>(u, rng);
  ASSERT_EQ(set->add_point({1, 2, 3}, margin), Status::Ok);
  ASSERT_EQ(set->add_sphere({-1, 0, 1}, 0.3, margin), Status::Ok);
  ASSERT_EQ(set->add_capsule({0, 0, 0}, {0, 0, 1}, 0.2, margin), Status::Ok);
  ASSERT_EQ(set->add_triangle(tri[0], tri[1], tri[2], margin), Status::Ok);
  ASSERT_EQ(set->add_convex(poly, 8, margin, 42), Status::Ok);
  EXPECT_EQ(set->shape(4).input_index, 42);
  EXPECT_EQ(set->shape(3).input_index, 3);
  const D rho = margin + gjk_touch_tolerance<D>();
  for (int t = 0; t < 500; ++t) {
    const Vec3<D> d = dz::test::draw3<Vec3<D>>(u, rng);
    const Vec3<D> du = d.normalized();
    // support value of the inflated shape = support value of the raw shape + rho |d|
    EXPECT_NEAR(d.dot(set->support(0, d)), d.dot(Vec3<D>(1, 2, 3)) + rho * d.norm(), 1e-12);
    EXPECT_NEAR(d.dot(set->support(1, d)), d.dot(Vec3<D>(-1, 0, 1)) + (0.3 + rho) * d.norm(), 1e-12);
    D h = -1e9;
    for (auto& p : poly) h = std::fmax(h, d.dot(p));
    EXPECT_NEAR(d.dot(set->support(4, d)), h + rho * d.norm(), 1e-12);
    D ht = std::fmax(d.dot(tri[0]), std::fmax(d.dot(tri[1]), d.dot(tri[2])));
    EXPECT_NEAR(d.dot(set->support(3, d)), ht + rho * d.norm(), 1e-12);
    for (std::size_t i = 0; i < set->size(); ++i) {
      const auto& b = set->shape(i).bound;
      const Vec3<D> p = set->support(i, du);
      EXPECT_LE((p - b.c).norm(), b.r) << i;  // extreme points inside the shape's bound
      EXPECT_LE((p - set->overall_bound().c).norm(), set->overall_bound().r) << i;
    }
  }
}

TEST(DeltaSearch, ShrinkingObstaclesNeverLowersDelta) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<D> u(-1, 1);
  Scene s;
  for (int trial = 0; trial < 60; ++trial) {
    Vec3<D> c[4];
    D r[4];
    for (int k = 0; k < 4; ++k) {
      const Vec3<D> e = dz::test::draw3<Vec3<D>>(u, rng);
      c[k] = Vec3<D>(0.8 * e.x(), 0.8 * e.y(), 0.8 + 0.5 * e.z());
      r[k] = 0.1 + 0.05 * u(rng);
    }
    D prev = -1;
    for (D f : {1.0, 0.8, 0.5, 0.2, 0.0}) {
      auto set = make_set();
      for (int k = 0; k < 4; ++k) ASSERT_EQ(set->add_sphere(c[k], f * r[k]), Status::Ok);
      const auto res = delta_search(s.chain, s.q, s.qd, *set, config<D>());
      ASSERT_EQ(res.status, Status::Ok);
      EXPECT_GE(res.delta, prev) << trial << " f=" << f;
      prev = res.delta;
    }
  }
}

TEST(DeltaSearch, AdaptiveBrakingPredicateIsMonotone) {
  Scene s;
  const auto cfg = adaptive_config<D>(s.chain, 0.02);
  for (D t : {0.05, 0.1, 0.2, 0.3}) {
    auto set = make_set();
    ASSERT_EQ(set->add_point(s.ahead_of_tip(t)), Status::Ok);
    bool collided = false;
    for (int k = 1; k <= 200; ++k) {  // once colliding, colliding for every larger delta
      const bool c = ref_cone_gap(s.chain, s.q, s.qd, *set, cfg, D(k) / 200) <= 0;
      if (collided) {
        EXPECT_TRUE(c) << t << " " << k;
      }
      collided |= c;
    }
    const auto r = delta_search(s.chain, s.q, s.qd, *set, cfg);
    ASSERT_EQ(r.status, Status::Ok);
    EXPECT_TRUE(ref_free_at(s.chain, s.q, s.qd, *set, cfg, r.delta));
    if (r.delta < 1) {
      EXPECT_TRUE(ref_collides_at(s.chain, s.q, s.qd, *set, cfg, r.delta + cfg.tolerance));
    }
    // Adaptive T_b <= constant worst case here, so it never scales more.
    const auto rc = delta_search(s.chain, s.q, s.qd, *set, config<D>());
    EXPECT_GE(r.delta, rc.delta - cfg.tolerance);
  }
}

TEST(DeltaSearch, SharedUpperBoundGivesSameDeltaWithLessWork) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<D> u(-1, 1);
  Scene s;
  std::uint64_t calls_exact = 0, calls_shared = 0;
  for (int trial = 0; trial < 50; ++trial) {
    auto set = make_set();
    for (int k = 0; k < 6; ++k)
      ASSERT_EQ(set->add_sphere({0.8 * u(rng), 0.8 * u(rng), 0.8 + 0.5 * u(rng)}, 0.1), Status::Ok);
    auto c1 = config<D>();
    auto c2 = c1;
    c2.exact_per_link = false;
    const auto a = delta_search(s.chain, s.q, s.qd, *set, c1);
    const auto b = delta_search(s.chain, s.q, s.qd, *set, c2);
    ASSERT_EQ(b.status, Status::Ok);
    calls_exact += a.support_calls;
    calls_shared += b.support_calls;
    EXPECT_TRUE(ref_free_at(s.chain, s.q, s.qd, *set, c2, b.delta));
    EXPECT_NEAR(a.delta, b.delta, c1.tolerance);
    for (std::size_t i = 0; i < b.n_links; ++i) EXPECT_GE(b.per_link_delta[i], b.delta);
  }
  EXPECT_LT(calls_shared, calls_exact);
  std::printf("support calls: exact per link %llu, shared upper bound %llu\n",
              (unsigned long long)calls_exact, (unsigned long long)calls_shared);
}

TEST(DeltaSearch, ThickLinks) {
  Scene s;
  const Vec3<D> mid = s.links[2].r(0.5);
  auto set = make_set();
  ASSERT_EQ(set->add_sphere(mid + Vec3<D>(0, 0, 0.45), 0.1), Status::Ok);  // 0.35 m from the segment
  const auto thin = delta_search(s.chain, s.q, s.qd, *set, config<D>());
  Chain<D> thick = s.chain;
  thick.clearance[2] = 0.1;
  const auto r1 = delta_search(thick, s.q, s.qd, *set, config<D>());
  ASSERT_EQ(r1.status, Status::Ok);
  EXPECT_LE(r1.delta, thin.delta);          // clearance never allows more speed
  thick.clearance[2] = 0.4;                 // inside the clearance: the link must rest
  const auto r2 = delta_search(thick, s.q, s.qd, *set, config<D>());
  ASSERT_EQ(r2.status, Status::Ok);
  EXPECT_EQ(r2.delta, 0.0);
  EXPECT_EQ(r2.limiting_link, 2);
  EXPECT_EQ(r2.limiting_obstacle, 0);
  const auto r3 = delta_search(thick, s.q, JV<D>(JV<D>::Zero()), *set, config<D>());  // at rest: fine
  EXPECT_EQ(r3.delta, 1.0);
}

TEST(DeltaSearch, FloatAgreesWithDouble) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto cd = comau<double>();
  const auto cf = comau<float>();
  double worst = 0;
  int agree = 0;
  for (int trial = 0; trial < 200; ++trial) {
    JV<double> qd_, vd_;
    JV<float> qf, vf;
    qd_.setZero(); vd_.setZero(); qf.setZero(); vf.setZero();
    for (int j = 0; j < 6; ++j) {
      qd_[j] = double(float(1.2 * u(rng)));
      vd_[j] = double(float(0.8 * u(rng) * cd.qd_max[j]));
      qf[j] = float(qd_[j]);
      vf[j] = float(vd_[j]);
    }
    auto sd = std::make_unique<ObstacleSet<double>>(gjk_touch_tolerance<double>());
    auto sf = std::make_unique<ObstacleSet<float>>(gjk_touch_tolerance<float>());
    for (int k = 0; k < 4; ++k) {
      const float x = float(0.9 * u(rng)), y = float(0.9 * u(rng)), z = float(0.7 + 0.6 * u(rng));
      const float rr = float(0.05 + 0.1 * (u(rng) + 1) / 2);
      ASSERT_EQ(sd->add_sphere({double(x), double(y), double(z)}, double(rr)), Status::Ok);
      ASSERT_EQ(sf->add_sphere({x, y, z}, rr), Status::Ok);
    }
    const auto rd = delta_search(cd, qd_, vd_, *sd, config<double>());
    const auto rf = delta_search(cf, qf, vf, *sf, config<float>());
    ASSERT_EQ(rd.status, Status::Ok);
    ASSERT_EQ(rf.status, Status::Ok);
    const double gap = std::fabs(double(rf.delta) - rd.delta);
    worst = std::fmax(worst, gap);
    if (gap <= 2e-3) ++agree;
    // The float answer, re-checked in double against the double obstacles, is collision-free:
    // float inflates by its touch tolerance 3e-5 m, far above float's FK rounding (~2.4e-7 m).
    EXPECT_TRUE(ref_free_at(cd, qd_, vd_, *sd, config<double>(), double(rf.delta))) << trial;
  }
  // Documented bound (docs/wcet.md, float section): |delta_f - delta_d| <= 2 tol except where the
  // zone boundary grows tangentially to the obstacle (e.g. near a link's resting apex), where the
  // 1e-5 m tolerance difference maps to a larger delta difference; the float side then is the
  // smaller (conservative) one or is still verified free in double (checked above).
  EXPECT_GE(agree, 190);
  RecordProperty("worst_float_double_gap", std::to_string(worst));
  std::printf("worst |delta_float - delta_double| = %.3g, within 2e-3: %d/200\n", worst, agree);
}

struct AnalyticCollider {
  const ObstacleSet<D>* set;
  int calls = 0;
  bool collides(const DangerZone<D>& z, std::size_t j) {
    ++calls;
    return gjk_intersect<D>(z, ObstacleView<D>{set, j}).collides();
  }
};

TEST(DeltaSearch, CustomColliderRunsTheSameBisection) {
  Scene s;
  auto set = make_set();
  ASSERT_EQ(set->add_point(s.ahead_of_tip(0.1)), Status::Ok);
  ASSERT_EQ(set->add_sphere({3, 3, 3}, 0.1), Status::Ok);
  AnalyticCollider col{set.get()};
  const auto a = delta_search(s.chain, s.q, s.qd, *set, config<D>());
  const auto b = delta_search_with(s.chain, s.q, s.qd, *set, config<D>(), col);
  ASSERT_EQ(b.status, Status::Ok);
  EXPECT_EQ(a.delta, b.delta);
  EXPECT_EQ(a.limiting_link, b.limiting_link);
  EXPECT_GT(col.calls, 0);
  struct Always {
    bool collides(const DangerZone<D>&, std::size_t) { return true; }
  } always;
  EXPECT_EQ(delta_search_with(s.chain, s.q, s.qd, *set, config<D>(), always).delta, 0.0);
}

}  // namespace

// The caller-owned workspace (search_workspace.hpp) carries no state between queries: a workspace
// full of garbage, reused across scenes, scalars and methods, gives bit-identically the result of
// a fresh one on the stack (delta, every per-link delta, separation, counters).
template <class S>
void expect_workspace_stateless(SearchWorkspace& ws, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const auto chain = comau<S>();
  for (int trial = 0; trial < 30; ++trial) {
    JV<S> q, qd;
    q.setZero();
    qd.setZero();
    for (int j = 0; j < 6; ++j) {
      q[j] = S(1.2 * u(rng));
      qd[j] = S(0.8 * u(rng) * double(chain.qd_max[j]));
    }
    auto set = std::make_unique<ObstacleSet<S>>(gjk_touch_tolerance<S>());
    for (int k = 0; k < 6; ++k)
      ASSERT_EQ(set->add_sphere({S(0.9 * u(rng)), S(0.9 * u(rng)), S(0.7 + 0.6 * u(rng))},
                                S(0.05 + 0.05 * (u(rng) + 1))),
                Status::Ok);
    const ZoneMethod m = trial % 3 == 0 ? ZoneMethod::Exact : ZoneMethod::Analytic;
    SearchConfig<S> cfg = config<S>(m);
    cfg.exact_per_link = trial % 2 == 0;
    std::memset(static_cast<void*>(&ws), trial % 2 ? 0xA5 : 0xFF, sizeof ws);  // NaN axes, stamps
    const auto a = delta_search(chain, q, qd, *set, cfg, ws);
    const auto b = delta_search(chain, q, qd, *set, cfg);
    ASSERT_EQ(a.status, Status::Ok);
    EXPECT_EQ(a.delta, b.delta) << trial;
    EXPECT_EQ(a.separation, b.separation) << trial;
    EXPECT_EQ(a.support_calls, b.support_calls) << trial;
    EXPECT_EQ(a.iterations, b.iterations) << trial;
    EXPECT_EQ(a.limiting_obstacle, b.limiting_obstacle) << trial;
    for (std::size_t i = 0; i < a.n_links; ++i) EXPECT_EQ(a.per_link_delta[i], b.per_link_delta[i]);
  }
}

TEST(DeltaSearch, WorkspaceCarriesNoStateBetweenQueries) {
  static SearchWorkspace ws;  // static storage, as on the target
  std::mt19937 rng(77);
  expect_workspace_stateless<double>(ws, rng);
  expect_workspace_stateless<float>(ws, rng);
}
