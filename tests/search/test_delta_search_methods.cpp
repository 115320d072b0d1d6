// delta-search with the three zone representations: ordering and conservativeness against the
// closed-form optimum for point obstacles (closed_form.hpp, exact).
#include <cmath>
#include <memory>

#include "safety/search/closed_form.hpp"
#include "test_delta_search_util.hpp"
#include "tests/search/draw3.hpp"

using namespace dz;
using namespace dz_test;

namespace {

using D = double;

struct RandomScene {
  Chain<D> chain = comau<D>();
  JV<D> q, qd;
  std::unique_ptr<ObstacleSet<D>> set = std::make_unique<ObstacleSet<D>>(gjk_touch_tolerance<D>());
  Vec3<D> points[8];
  std::size_t n_points = 0;
  explicit RandomScene(std::mt19937& rng, bool points_only) {
    std::uniform_real_distribution<D> u(-1, 1);
    q.setZero();
    qd.setZero();
    for (int j = 0; j < 6; ++j) {
      q[j] = std::fmax(-2.5, std::fmin(2.5, 0.5 * (chain.q_min[j] + chain.q_max[j]) +
                                                0.35 * u(rng) * (chain.q_max[j] - chain.q_min[j])));
      qd[j] = 0.8 * u(rng) * chain.qd_max[j];
    }
    LinkState<D> links[kMaxJoints + 1];
    const std::size_t n = links_of(chain, q, qd, links);
    for (int k = 0; k < 6; ++k) {
      Vec3<D> c;
      if (points_only) {
        const D s = 0.5 * (u(rng) + 1);
        const Vec3<D> e = dz::test::draw3<Vec3<D>>(u, rng);
        c = links[std::size_t(k) % n].r(s) + 0.35 * e;
      } else {
        const Vec3<D> e = dz::test::draw3<Vec3<D>>(u, rng);
        c = Vec3<D>(0.9 * e.x(), 0.9 * e.y(), 0.7 + 0.6 * e.z());
      }
      if (points_only) {
        points[n_points++] = c;
        EXPECT_EQ(set->add_point(c), Status::Ok);
      } else {
        const D ex = 0.1 * u(rng);
        const D ey = 0.1 * u(rng);
        EXPECT_EQ(set->add_capsule(c, c + Vec3<D>(ex, ey, 0.3), 0.08, 0.02), Status::Ok);
      }
    }
  }
};

TEST(DeltaSearchMethods, ExactIsBetweenAnalyticAndTheClosedFormOptimum) {
  std::mt19937 rng(31);
  int strictly_better = 0, scaled = 0;
  double worst_gap = 0;
  for (int trial = 0; trial < 150; ++trial) {
    RandomScene s(rng, true);
    const auto ca = config<D>(ZoneMethod::Analytic);
    const auto ce = config<D>(ZoneMethod::Exact);
    const auto a = delta_search(s.chain, s.q, s.qd, *s.set, ca);
    const auto e = delta_search(s.chain, s.q, s.qd, *s.set, ce);
    ASSERT_EQ(a.status, Status::Ok);
    ASSERT_EQ(e.status, Status::Ok);
    // Pieces lie inside the round cone: the exact method never scales more (same dyadic grid).
    EXPECT_GE(e.delta, a.delta) << trial;
    // Closed-form optimum for points: the union of pieces contains the exact DZ, so the exact
    // method never exceeds it (1e-6: the 1 nm touch inflation of the obstacle set).
    LinkState<D> links[kMaxJoints + 1];
    const std::size_t n = links_of(s.chain, s.q, s.qd, links);
    BrakingLaw<D> law;
    ASSERT_EQ(make_braking_law(ce.braking, s.qd, s.chain.n_joints, law), Status::Ok);
    ClosedFormObstacles<D> obs;
    obs.points = s.points;
    obs.n_points = s.n_points;
    const auto cf = closed_form_delta(links, n, static_cast<const D*>(nullptr), obs, law);
    ASSERT_EQ(cf.status, Status::Ok);
    EXPECT_LE(e.delta, cf.delta_upper + 1e-6) << trial;
    EXPECT_LE(a.delta, cf.delta_upper + 1e-6) << trial;
    if (e.delta > a.delta) ++strictly_better;
    if (cf.delta < 1) ++scaled;
    worst_gap = std::fmax(worst_gap, cf.delta - e.delta);
  }
  EXPECT_GT(scaled, 20);
  EXPECT_GT(strictly_better, 0);  // the non-convex zone does gain somewhere
  // Residual of K = 32 pieces plus one bisection cell (documented in zone_policies.hpp).
  EXPECT_LE(worst_gap, 0.05);
  std::printf("exact method: worst (closed form - exact) = %.4g, better than analytic in %d\n",
              worst_gap, strictly_better);
}

TEST(DeltaSearchMethods, SampledHullIsMoreConservativeAndVerified) {
  std::mt19937 rng(77);
  int scaled = 0;
  for (int trial = 0; trial < 100; ++trial) {
    RandomScene s(rng, false);
    const auto ca = config<D>(ZoneMethod::Analytic);
    const auto cs = config<D>(ZoneMethod::Sampled);
    const auto a = delta_search(s.chain, s.q, s.qd, *s.set, ca);
    const auto h = delta_search(s.chain, s.q, s.qd, *s.set, cs);
    ASSERT_EQ(h.status, Status::Ok);
    // The circumscribed hull contains the round cone.
    EXPECT_LE(h.delta, a.delta + ca.tolerance) << trial;
    // Re-check: the sampled hulls at delta are free of every obstacle.
    if (h.delta > 0) {
      LinkState<D> links[kMaxJoints + 1];
      const std::size_t n = links_of(s.chain, s.q, s.qd, links);
      for (std::size_t i = 0; i < n; ++i) {
        if (links[i].v_a.isZero(0) && links[i].v_b.isZero(0)) continue;
        DangerZone<D> z;
        ASSERT_EQ(make_danger_zone(links[i], cs.braking.Tb, h.delta, z), Status::Ok);
        SampledHull200<D> hull;
        ASSERT_EQ(hull.build(z), Status::Ok);
        for (std::size_t j = 0; j < s.set->size(); ++j)
          EXPECT_FALSE(gjk_intersect<D>(hull, ObstacleView<D>{s.set.get(), j}).collides()) << trial;
      }
    }
    if (h.delta > 0 && h.delta < 1) ++scaled;
  }
  EXPECT_GT(scaled, 10);
}

TEST(DeltaSearchMethods, AllMethodsAgreeOnTheEasyCases) {
  std::mt19937 rng(3);
  RandomScene s(rng, false);
  for (ZoneMethod m : {ZoneMethod::Analytic, ZoneMethod::Sampled, ZoneMethod::Exact}) {
    auto far = std::make_unique<ObstacleSet<D>>(gjk_touch_tolerance<D>());
    ASSERT_EQ(far->add_sphere({6, 0, 0}, 0.3), Status::Ok);
    EXPECT_EQ(delta_search(s.chain, s.q, s.qd, *far, config<D>(m)).delta, 1.0);
    LinkState<D> links[kMaxJoints + 1];
    links_of(s.chain, s.q, s.qd, links);
    auto on = std::make_unique<ObstacleSet<D>>(gjk_touch_tolerance<D>());
    ASSERT_EQ(on->add_sphere(links[2].r(0.3), 0.02), Status::Ok);
    const auto r = delta_search(s.chain, s.q, s.qd, *on, config<D>(m));
    EXPECT_EQ(r.status, Status::Ok);
    EXPECT_EQ(r.delta, 0.0);
    EXPECT_EQ(r.limiting_link, 2);
  }
}

TEST(DeltaSearchMethods, FloatInstantiationsWork) {
  const auto chain = comau<float>();
  JV<float> q, qd;
  nominal_state(q, qd);
  auto set = std::make_unique<ObstacleSet<float>>(gjk_touch_tolerance<float>());
  ASSERT_EQ(set->add_capsule({0.6f, 0.2f, 0.0f}, {0.6f, 0.2f, 1.8f}, 0.2f, 0.05f), Status::Ok);
  for (ZoneMethod m : {ZoneMethod::Analytic, ZoneMethod::Sampled, ZoneMethod::Exact}) {
    const auto r = delta_search(chain, q, qd, *set, config<float>(m));
    EXPECT_EQ(r.status, Status::Ok);
    EXPECT_GE(r.delta, 0.0f);
    EXPECT_LE(r.delta, 1.0f);
  }
}

}  // namespace
