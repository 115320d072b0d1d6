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
  double worst_gap = 0, worst_residual = 0;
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
    // The obstacle inflation T only lowers delta; 1e-9: rounding of the two computations.
    EXPECT_LE(e.delta, cf.delta_upper + 1e-9) << trial;
    EXPECT_LE(a.delta, cf.delta_upper + 1e-9) << trial;
    // Lower end: every piece lies within e = T_b |v_b - v_a| / (4K) of the exact DZ
    // (zone_policies.hpp, delta <= 1), and a GJK collision answer means a distance <= T to the
    // point inflated by T, so a collision at delta puts the exact DZ within e + 2T of the point:
    // the exact method's first colliding delta is >= the closed-form threshold for balls of
    // radius e + 2T, and its answer at most one bisection cell 2^-steps below that.
    double e_res = 0;
    for (std::size_t i = 0; i < n; ++i)
      e_res = std::fmax(e_res, ce.braking.Tb * (links[i].v_b - links[i].v_a).norm() / (4.0 * kExactPieces));
    Sphere<D> balls[8];
    for (std::size_t j = 0; j < s.n_points; ++j)
      balls[j] = Sphere<D>{s.points[j], e_res + 2 * gjk_touch_tolerance<D>()};
    ClosedFormObstacles<D> inflated;
    inflated.spheres = balls;
    inflated.n_spheres = s.n_points;
    const auto cfe = closed_form_delta(links, n, static_cast<const D*>(nullptr), inflated, law);
    ASSERT_EQ(cfe.status, Status::Ok);
    const double cell = std::ldexp(1.0, -int(bisection_steps(ce.tolerance)));
    EXPECT_GE(e.delta, cfe.delta - cell - 1e-12) << trial;
    worst_residual = std::fmax(worst_residual, cf.delta - cfe.delta);
    if (e.delta > a.delta) ++strictly_better;
    if (cf.delta < 1) ++scaled;
    worst_gap = std::fmax(worst_gap, cf.delta - e.delta);
  }
  EXPECT_GT(scaled, 20);
  EXPECT_GT(strictly_better, 0);  // the non-convex zone does gain somewhere
  // The per-scene lower end above, over all scenes: one bisection cell plus the largest delta
  // cost of the piece residual.
  const double cell = std::ldexp(1.0, -int(bisection_steps(1e-3)));
  EXPECT_LE(worst_gap, cell + worst_residual + 1e-12);
  std::printf("exact method: worst (closed form - exact) = %.4g (bound: cell %.4g + residual %.4g),"
              " better than analytic in %d\n", worst_gap, cell, worst_residual, strictly_better);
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
    // Independent re-check (test_delta_search_util.hpp reference, no GJK): the hull contains the
    // round cone, so the cone at delta is free; the hull at the next cell collides and lies within
    // (rho - 1) R_max of the cone (sampled_hull.hpp, worst-case rho of the 200-vertex hull), so
    // the cone there is within that + T of an obstacle.
    EXPECT_TRUE(ref_free_at(s.chain, s.q, s.qd, *s.set, cs, h.delta)) << trial;
    if (h.delta < 1) {
      const D hi = std::fmin(1.0, h.delta + std::ldexp(1.0, -int(bisection_steps(cs.tolerance))));
      LinkState<D> links[kMaxJoints + 1];
      const std::size_t n = links_of(s.chain, s.q, s.qd, links);
      D R_max = 0;
      for (std::size_t i = 0; i < n; ++i)
        R_max = std::fmax(R_max, 0.5 * hi * cs.braking.Tb * std::fmax(links[i].v_a.norm(), links[i].v_b.norm()));
      const D bound = (SampledHull200<D>::worst_case_rho() - 1) * R_max * (1 + 1e-9) +
                      gjk_touch_tolerance<D>() + 1e-12;
      EXPECT_LE(ref_cone_gap(s.chain, s.q, s.qd, *s.set, cs, hi), bound) << trial;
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

TEST(DeltaSearchMethods, FloatInstantiationsAgreeWithDoubleAndAreVerified) {
  const auto chain = comau<float>();
  const auto chain_d = comau<double>();
  JV<float> q, qd;
  nominal_state(q, qd);
  JV<double> q_d, qd_d;
  nominal_state(q_d, qd_d);
  auto set = std::make_unique<ObstacleSet<float>>(gjk_touch_tolerance<float>());
  auto set_d = std::make_unique<ObstacleSet<double>>(gjk_touch_tolerance<double>());
  // A point on the tip's path at t = T_b / 2 (delta ~ 1/2 for the analytic zone), float-exact.
  LinkState<double> links[kMaxJoints + 1];
  const std::size_t n = links_of(chain_d, q_d, qd_d, links);
  const Vec3<float> p = Vec3<double>(links[n - 1].r_b + 0.5 * 0.2823 * links[n - 1].v_b).cast<float>();
  ASSERT_EQ(set->add_point(p), Status::Ok);
  ASSERT_EQ(set_d->add_point(p.cast<double>()), Status::Ok);
  for (ZoneMethod m : {ZoneMethod::Analytic, ZoneMethod::Sampled, ZoneMethod::Exact}) {
    const auto r = delta_search(chain, q, qd, *set, config<float>(m));
    const auto rd = delta_search(chain_d, q_d, qd_d, *set_d, config<double>(m));
    ASSERT_EQ(r.status, Status::Ok);
    ASSERT_EQ(rd.status, Status::Ok);
    EXPECT_GT(r.delta, 0.0f);
    EXPECT_LT(r.delta, 1.0f);
    // docs/wcet.md (float): |delta_f - delta_d| <= 2 tol away from tangential growth.
    EXPECT_NEAR(double(r.delta), rd.delta, 2e-3) << int(m);
    // The float answer is free in the double reference: the round cone for Analytic and Sampled
    // (their zones contain it), the exact DZ for Exact (its pieces lie inside the cone); float
    // inflates by 3e-5 m, far above its FK rounding (~1e-7 m).
    const double T = gjk_touch_tolerance<double>() + 1e-12;
    const double gap = m == ZoneMethod::Exact
        ? ref_min_gap(chain_d, q_d, qd_d, *set_d, config<double>(m), double(r.delta), exact_dz_pair_gap)
        : ref_cone_gap(chain_d, q_d, qd_d, *set_d, config<double>(m), double(r.delta));
    EXPECT_GE(gap, -T) << int(m);
  }
}

}  // namespace
