// MONOTONICITY (issue 3 section 5): shrinking obstacles (smaller radii and margins, shorter
// capsules, fewer shapes) never lowers delta -- for the delta-search (every zone method) and for
// the closed form. The bisection runs the same dyadic grid, so delta is the grid floor of the
// threshold and must not decrease at all.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "safety/search/closed_form.hpp"
#include "test_closed_form_bruteforce.hpp"
#include "test_safety_property_impl.hpp"

namespace dz {
namespace {

using dz_safety_prop::Obs;

void fill(ObstacleSet<double>& set, const Obs* o, int n, const bool* keep) {
  for (int j = 0; j < n; ++j) {
    if (!keep[j]) continue;
    if (o[j].kind == 0) { ASSERT_EQ(set.add_point(o[j].a, o[j].margin), Status::Ok); }
    if (o[j].kind == 1) { ASSERT_EQ(set.add_sphere(o[j].a, o[j].r, o[j].margin), Status::Ok); }
    if (o[j].kind == 2) {
      ASSERT_EQ(set.add_capsule(o[j].a, o[j].b, o[j].r, o[j].margin), Status::Ok);
    }
  }
}

TEST(Monotonicity, ShrinkingObstaclesNeverLowersDelta) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int decreases = 0, increases = 0, constrained = 0, cf_decreases = 0;
  int method_constrained[3] = {0, 0, 0};  // per ZoneMethod: every method is exercised
  const int kTrials = 1500;
  for (int t = 0; t < kTrials; ++t) {
    DhChain<double, kMaxJoints> c = dz_safety_prop::random_chain(rng);
    JointVector<double, kMaxJoints> q, qd;
    q.setZero();
    qd.setZero();
    for (std::size_t i = 0; i < c.n_joints; ++i) {
      const double lo = std::fmax(c.q_min[i], -3.0), hi = std::fmin(c.q_max[i], 3.0);
      q[Eigen::Index(i)] = lo + (hi - lo) * U(rng);
      qd[Eigen::Index(i)] = c.qd_max[i] * (2 * U(rng) - 1);
    }
    WireModel<double, kMaxJoints> w;
    ASSERT_EQ(wire_model(c, q, qd, w), Status::Ok);
    LinkState<double> links[kMaxJoints + 1];
    std::size_t nl = 0;
    ASSERT_EQ(link_states(w, links, nl), Status::Ok);
    const int n = 1 + int(rng() % 10);
    Obs o[10], small[10];
    bool all[10], some[10];
    for (int j = 0; j < n; ++j) {
      o[j].kind = int(rng() % 3);
      o[j].a = bf::near_point(rng, links[rng() % nl], 1.0);
      o[j].b = o[j].kind == 2 ? Vec3<double>(o[j].a + bf::rand_vec(rng, 0.4)) : o[j].a;
      o[j].r = o[j].kind == 0 ? 0.0 : 0.2 * U(rng);
      o[j].margin = U(rng) < 0.5 ? 0.0 : 0.05 * U(rng);
      const double f = U(rng);
      small[j] = o[j];
      small[j].r *= f;
      small[j].margin *= f;
      const Vec3<double> mid = 0.5 * (o[j].a + o[j].b);
      small[j].a = mid + f * (o[j].a - mid);
      small[j].b = mid + f * (o[j].b - mid);
      all[j] = true;
      some[j] = U(rng) < 0.8;
    }
    SearchConfig<double> cfg;
    const double m = U(rng);
    cfg.method = m < 0.6 ? ZoneMethod::Analytic : (m < 0.85 ? ZoneMethod::Exact : ZoneMethod::Sampled);
    cfg.compute_separation = false;
    if (U(rng) < 0.5) {
      cfg.braking.mode = BrakingPolicy<double>::Adaptive;
      cfg.braking.Tr = 0.05 * U(rng);
      cfg.braking.n_joints = c.n_joints;
      for (std::size_t i = 0; i < c.n_joints; ++i) cfg.braking.qdd_max[i] = c.qdd_max[i];
    }
    ObstacleSet<double> big_set(gjk_touch_tolerance<double>()), small_set(gjk_touch_tolerance<double>());
    fill(big_set, o, n, all);
    fill(small_set, small, n, some);
    const DeltaResult<double> rb = delta_search(c, q, qd, big_set, cfg);
    const DeltaResult<double> rs = delta_search(c, q, qd, small_set, cfg);
    ASSERT_EQ(rb.status, Status::Ok);
    ASSERT_EQ(rs.status, Status::Ok);
    if (rb.delta < 1) ++constrained;
    if (rb.delta > 0 && rb.delta < 1) ++method_constrained[int(cfg.method)];
    if (rs.delta < rb.delta) {
      ++decreases;
      std::printf("trial %d: delta %.6f -> %.6f after shrinking\n", t, rb.delta, rs.delta);
    }
    if (rs.delta > rb.delta) ++increases;
    // Closed form with the spheres and points (capsules left out), same shrink.
    Vec3<double> pb[10], ps[10];
    Sphere<double> sb[10], ss[10];
    std::size_t npb = 0, nps = 0, nsb = 0, nss = 0;
    for (int j = 0; j < n; ++j) {
      if (o[j].kind == 2) continue;
      const double R = o[j].r + o[j].margin, Rs = small[j].r + small[j].margin;
      if (R == 0) pb[npb++] = o[j].a; else sb[nsb++] = Sphere<double>{o[j].a, R};
      if (!some[j]) continue;
      if (Rs == 0) ps[nps++] = small[j].a; else ss[nss++] = Sphere<double>{small[j].a, Rs};
    }
    BrakingLaw<double> law;
    ASSERT_EQ(make_braking_law(cfg.braking, qd, c.n_joints, law), Status::Ok);
    const ClosedFormResult<double> cb = closed_form_delta(links, nl, c.clearance,
        ClosedFormObstacles<double>{pb, npb, sb, nsb}, law);
    const ClosedFormResult<double> cs = closed_form_delta(links, nl, c.clearance,
        ClosedFormObstacles<double>{ps, nps, ss, nss}, law);
    ASSERT_EQ(cb.status, Status::Ok);
    ASSERT_EQ(cs.status, Status::Ok);
    if (cs.delta < cb.delta - 1e-12) ++cf_decreases;
  }
  std::printf("monotonicity: %d trials, %d constrained, %d increased, %d decreased (search), "
              "%d decreased (closed form)\n", kTrials, constrained, increases, decreases,
              cf_decreases);
  EXPECT_EQ(decreases, 0);
  EXPECT_EQ(cf_decreases, 0);
  EXPECT_GT(constrained, kTrials / 5);
  EXPECT_GT(increases, kTrials / 10);
  std::printf("constrained per method (analytic, sampled, exact): %d %d %d\n",
              method_constrained[0], method_constrained[1], method_constrained[2]);
  for (int m : method_constrained) EXPECT_GT(m, kTrials / 50);
}

}  // namespace
}  // namespace dz
