// Closed-form round cone vs capsule narrow phase (swept_distance.hpp): against brute force over
// the (l, t) square, against GJK, and inside the delta-search (same delta, verified by GJK).
#include <cmath>
#include <memory>

#include "safety/search/swept_distance.hpp"
#include "test_delta_search_util.hpp"
#include "tests/search/draw3.hpp"

using namespace dz;
using namespace dz_test;

namespace {

using D = double;

// f(l,t) - R_a - r on a grid, and the Lipschitz-based grid error.
D brute_gap(const DangerZone<D>& z, const Vec3<D>& ca, const Vec3<D>& cb, D r, D& grid_err) {
  const int n = 150;
  const Vec3<D> a = z.o_b - z.o_a, b = cb - ca;
  D best = 1e300;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const D l = D(i) / n, t = D(j) / n;
      best = std::fmin(best, (z.o_a + l * a - ca - t * b).norm() - z.R_a - l * (z.R_b - z.R_a) - r);
    }
  grid_err = (a.norm() + b.norm() + std::fabs(z.R_b - z.R_a)) / n;
  return best;
}

struct Case {
  DangerZone<D> z;
  Vec3<D> ca, cb;
  D r;
};

Case random_case(std::mt19937& rng, int kind) {
  std::uniform_real_distribution<D> u(-1, 1), p(0, 1);
  Case c;
  c.z.o_a = dz::test::draw3<Vec3<D>>(u, rng);
  c.z.o_b = c.z.o_a + 0.8 * dz::test::draw3<Vec3<D>>(u, rng);
  c.z.R_a = 0.3 * p(rng);
  c.z.R_b = 0.3 * p(rng);
  c.ca = dz::test::draw3<Vec3<D>>(u, rng);
  c.cb = c.ca + 0.6 * dz::test::draw3<Vec3<D>>(u, rng);
  c.r = 0.2 * p(rng);
  switch (kind % 8) {
    case 1: c.cb = c.ca; break;                      // sphere / point obstacle
    case 2: c.z.o_b = c.z.o_a; break;                // zero-length zone (single ball)
    case 3: c.z.R_b = c.z.R_a + 2.0 * (c.z.o_b - c.z.o_a).norm(); break;  // b contains a
    case 4: c.cb = c.ca + 0.5 * (c.z.o_b - c.z.o_a); break;  // parallel axes
    case 5: c.z.R_a = 0; break;                      // apex (link end at rest)
    case 6: c.r = 0; c.cb = c.ca; break;             // point
    case 7: c.ca = c.z.o_a + 0.3 * (c.z.o_b - c.z.o_a); c.cb = c.ca + Vec3<D>(0.2, 0, 0); break;  // crossing axis
    default: break;
  }
  return c;
}

TEST(SweptDistance, MatchesBruteForceOverTheSquare) {
  std::mt19937 rng(1);
  for (int k = 0; k < 240; ++k) {  // 240 x 151^2 evaluations: a few seconds in Debug
    const Case c = random_case(rng, k);
    D err = 0;
    const D bf = brute_gap(c.z, c.ca, c.cb, c.r, err);
    const D cf = round_cone_capsule_gap(c.z, c.ca, c.cb, c.r);
    EXPECT_LE(cf, bf + 1e-12) << k;        // never above a feasible value (never misses overlap)
    EXPECT_GE(cf, bf - err - 1e-12) << k;  // and within the grid error of the true minimum
  }
}

TEST(SweptDistance, AgreesWithGjk) {
  std::mt19937 rng(2);
  int separated = 0, colliding = 0;
  for (int k = 0; k < 2000; ++k) {
    const Case c = random_case(rng, k);
    const Capsule<D> cap{c.ca, c.cb, c.r};
    const auto g = gjk_distance<D>(c.z, cap);
    const D cf = round_cone_capsule_gap(c.z, c.ca, c.cb, c.r);
    if (cf > 1e-7) {
      EXPECT_EQ(g.status, GjkStatus::Separated) << k;
      EXPECT_NEAR(cf, g.distance, 1e-6 + 1e-6 * cf) << k;
      ++separated;
    } else if (cf < -1e-7) {
      EXPECT_TRUE(gjk_intersect<D>(c.z, cap).collides()) << k;
      ++colliding;
    }
  }
  EXPECT_GT(separated, 300);
  EXPECT_GT(colliding, 300);
}

TEST(SweptDistance, NanIsCollision) {
  DangerZone<D> z;
  z.o_a = Vec3<D>(std::nan(""), 0, 0);
  const Vec3<D> o = Vec3<D>::Zero();
  EXPECT_TRUE(std::isinf(round_cone_capsule_gap(z, o, o, 0.1)));
  EXPECT_LT(round_cone_capsule_gap(z, o, o, 0.1), 0.0);
}

TEST(SweptDistance, DeltaSearchClosedFormMatchesGjkAndIsVerified) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<D> u(-1, 1);
  const auto chain = comau<D>();
  int scaled = 0;
  for (int trial = 0; trial < 150; ++trial) {
    JV<D> q = JV<D>::Zero(), qd = JV<D>::Zero();
    for (int j = 0; j < 6; ++j) {
      q[j] = 1.2 * u(rng);
      qd[j] = 0.8 * u(rng) * chain.qd_max[j];
    }
    auto set = std::make_unique<ObstacleSet<D>>(gjk_touch_tolerance<D>());
    for (int k = 0; k < 6; ++k) {
      const Vec3<D> e = dz::test::draw3<Vec3<D>>(u, rng);
      const Vec3<D> c(0.9 * e.x(), 0.9 * e.y(), 0.8 + 0.6 * e.z());
      if (k % 3 == 0) ASSERT_EQ(set->add_point(c, 0.02), Status::Ok);
      else if (k % 3 == 1) ASSERT_EQ(set->add_sphere(c, 0.08, 0.02), Status::Ok);
      else ASSERT_EQ(set->add_capsule(c, c + 0.3 * dz::test::draw3<Vec3<D>>(u, rng), 0.06, 0.02), Status::Ok);
    }
    for (ZoneMethod m : {ZoneMethod::Analytic, ZoneMethod::Exact}) {
      auto cg = config<D>(m);
      if (trial % 2) cg = adaptive_config<D>(chain), cg.method = m;
      cg.narrow = NarrowPhase::Gjk;  // the GJK side (the library default is the closed form)
      auto cc = cg;
      cc.narrow = NarrowPhase::ClosedForm;
      const auto rg = delta_search(chain, q, qd, *set, cg);
      const auto rc = delta_search(chain, q, qd, *set, cc);
      ASSERT_EQ(rc.status, Status::Ok);
      EXPECT_NEAR(rc.delta, rg.delta, cg.tolerance) << trial;
      EXPECT_LE(rc.delta, rg.delta + 1e-12 + cg.tolerance);
      if (m == ZoneMethod::Analytic && rc.delta > 0) {
        EXPECT_TRUE(ref_free_at(chain, q, qd, *set, cg, rc.delta)) << trial;  // reference re-check
      }
      if (rc.delta > 0 && rc.delta < 1) ++scaled;
      EXPECT_NEAR(rc.separation, rg.separation, 1e-5) << trial;
      const std::uint64_t bound = max_support_calls(rc.n_links, set->size(), bisection_steps(cc.tolerance), m, false, true);
      EXPECT_LE(std::uint64_t(rc.support_calls), bound);
    }
  }
  EXPECT_GT(scaled, 30);
}

}  // namespace
