// The work bound of docs/wcet.md: measured GJK support calls never exceed max_support_calls()
// (adversarial and random inputs, every zone method, thick links, capped bisection).
#include <cmath>
#include <memory>

#include "test_delta_search_util.hpp"
#include "tests/search/draw3.hpp"

using namespace dz;
using namespace dz_test;

namespace {

using D = double;

bool any_thick(const Chain<D>& c) {
  for (std::size_t i = 0; i < c.n_links(); ++i)
    if (c.clearance[i] > 0) return true;
  return false;
}

void expect_within_bound(const Chain<D>& chain, const ObstacleSet<D>& set, const SearchConfig<D>& cfg,
                         const DeltaResult<D>& r, std::uint64_t& worst_ratio_num, std::uint64_t& worst_ratio_den) {
  ASSERT_EQ(r.status, Status::Ok);
  const std::uint32_t steps = bisection_steps(cfg.tolerance);
  const std::uint64_t bound =
      max_support_calls(r.n_links, set.size(), steps, cfg.method, any_thick(chain), cfg.compute_separation);
  EXPECT_LE(std::uint64_t(r.support_calls), bound);
  EXPECT_LE(r.iterations, std::uint32_t(r.n_links) * steps);
  EXPECT_LE(std::uint64_t(r.support_calls), kMaxSupportCallsExact);
  if (cfg.method != ZoneMethod::Exact) {
    EXPECT_LE(std::uint64_t(r.support_calls), kMaxSupportCallsAnalytic);
  }
  if (std::uint64_t(r.support_calls) * worst_ratio_den > worst_ratio_num * bound) {
    worst_ratio_num = r.support_calls;
    worst_ratio_den = bound;
  }
}

TEST(DeltaSearchWcet, StepCountFormula) {
  EXPECT_EQ(bisection_steps(0.5), 1u);
  EXPECT_EQ(bisection_steps(1e-3), 10u);
  EXPECT_EQ(bisection_steps(0.0009765625), 10u);  // 2^-10 exactly
  EXPECT_EQ(bisection_steps(1e-6), 20u);
  EXPECT_EQ(bisection_steps(1e-30), kBisectionMaxSteps);  // capped
  EXPECT_EQ(max_support_calls(6, 15, 10, ZoneMethod::Analytic, false, true), 6u * 15u * 128u * 12u);
  EXPECT_EQ(max_support_calls(1, 1, 0, ZoneMethod::Exact, true, false), 128u * (1u + 32u));
}

TEST(DeltaSearchWcet, AdversarialCrowdAroundEveryLink) {
  // Many obstacles hugging every link (all links collide at delta = 1), thick links, capped
  // bisection (tolerance 1e-30 -> kBisectionMaxSteps), degenerate shapes (coincident points,
  // flat triangles, polytopes with duplicated vertices).
  Chain<D> chain = comau<D>();
  for (std::size_t i = 0; i < chain.n_links(); ++i) chain.clearance[i] = 0.01;
  JV<D> q, qd;
  nominal_state(q, qd);
  LinkState<D> links[kMaxJoints + 1];
  const std::size_t n = links_of(chain, q, qd, links);
  auto set = std::make_unique<ObstacleSet<D>>(gjk_touch_tolerance<D>());
  std::mt19937 rng(11);
  std::uniform_real_distribution<D> u(-1, 1);
  for (int k = 0; k < 120; ++k) {
    const LinkState<D>& l = links[std::size_t(k) % n];
    const D s = 0.5 * (u(rng) + 1);
    const Vec3<D> e = dz::test::draw3<Vec3<D>>(u, rng);
    const Vec3<D> c = l.r(s) + 0.2 * e + 0.1 * l.v_b;
    switch (k % 5) {
      case 0: ASSERT_EQ(set->add_point(c), Status::Ok); break;
      case 1: ASSERT_EQ(set->add_sphere(c, 0.02), Status::Ok); break;
      case 2: ASSERT_EQ(set->add_capsule(c, c, 0.0), Status::Ok); break;  // degenerate capsule
      case 3: ASSERT_EQ(set->add_triangle(c, c + Vec3<D>(1e-9, 0, 0), c + Vec3<D>(2e-9, 0, 0)), Status::Ok); break;
      default: {
        constexpr std::size_t kV = 64;  // 24 polytopes x 64 vertices fit the pool
        Vec3<D> v[kV];
        for (std::size_t i = 0; i < kV; ++i)
          v[i] = c + 0.03 * Vec3<D>(std::cos(D(i)), std::sin(D(i)), D(i % 3) - 1);
        v[5] = v[4];  // duplicated vertex
        ASSERT_EQ(set->add_convex(v, kV), Status::Ok);
      }
    }
  }
  std::uint64_t num = 0, den = 1;
  for (ZoneMethod m : {ZoneMethod::Analytic, ZoneMethod::Sampled, ZoneMethod::Exact}) {
    for (D tol : {1e-3, 1e-30}) {
      auto cfg = config<D>(m, tol);
      const auto r = delta_search(chain, q, qd, *set, cfg);
      expect_within_bound(chain, *set, cfg, r, num, den);
      EXPECT_GT(r.support_calls, 0u);
      // the thin version too
      Chain<D> thin = chain;
      for (std::size_t i = 0; i < thin.n_links(); ++i) thin.clearance[i] = 0;
      expect_within_bound(thin, *set, cfg, delta_search(thin, q, qd, *set, cfg), num, den);
    }
  }
  std::printf("adversarial: worst measured/bound = %llu/%llu\n", (unsigned long long)num,
              (unsigned long long)den);
}

TEST(DeltaSearchWcet, AdversarialShellAheadOfEveryLink) {
  // Spheres in front of every link end at Tb-fractions of its velocity: every link collides at
  // delta = 1 and runs the full bisection, and every free step scans all candidates.
  const Chain<D> chain = comau<D>();
  JV<D> q, qd;
  nominal_state(q, qd);
  LinkState<D> links[kMaxJoints + 1];
  const std::size_t n = links_of(chain, q, qd, links);
  auto set = std::make_unique<ObstacleSet<D>>(gjk_touch_tolerance<D>());
  std::mt19937 rng(13);
  std::uniform_real_distribution<D> u(0, 1);
  for (int k = 0; set->size() < 240 && k < 100000; ++k) {
    const LinkState<D>& l = links[std::size_t(k) % n];
    const D s = u(rng);
    if (l.v(s).norm() < 0.5) continue;  // keep off the link segment itself (delta > 0)
    const D t = 0.2 + 0.8 * u(rng);
    const Vec3<D> e = dz::test::draw3<Vec3<D>>(u, rng) - Vec3<D>(0.5, 0.5, 0.5);
    const Vec3<D> c = l.r(s) + t * 0.2823 * l.v(s) + 0.002 * e;
    ASSERT_EQ(set->add_sphere(c, 0.002 + 0.003 * u(rng)), Status::Ok);
  }
  ASSERT_EQ(set->size(), 240u);
  std::uint64_t num = 0, den = 1;
  for (ZoneMethod m : {ZoneMethod::Analytic, ZoneMethod::Sampled, ZoneMethod::Exact}) {
    for (D tol : {1e-3, 1e-30}) {
      const auto cfg = config<D>(m, tol);
      const auto r = delta_search(chain, q, qd, *set, cfg);
      expect_within_bound(chain, *set, cfg, r, num, den);
      EXPECT_GT(r.delta, 0.0);
      EXPECT_LT(r.delta, 1.0);
    }
  }
  std::printf("shell: worst measured/bound = %llu/%llu\n", (unsigned long long)num,
              (unsigned long long)den);
}

TEST(DeltaSearchWcet, RandomScenesNeverExceedTheBound) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<D> u(-1, 1);
  std::uint64_t num = 0, den = 1;
  for (int trial = 0; trial < 120; ++trial) {
    Chain<D> chain = comau<D>();
    if (trial % 3 == 0)
      for (std::size_t i = 0; i < chain.n_links(); ++i) chain.clearance[i] = 0.05 * (u(rng) + 1);
    JV<D> q, qd;
    q.setZero();
    qd.setZero();
    for (int j = 0; j < 6; ++j) {
      q[j] = std::clamp(1.5 * u(rng), chain.q_min[j], chain.q_max[j]);  // inside the limits
      qd[j] = u(rng) * chain.qd_max[j];
    }
    auto set = std::make_unique<ObstacleSet<D>>(gjk_touch_tolerance<D>());
    const int m = 1 + int(rng() % 30);
    for (int k = 0; k < m; ++k) {
      const Vec3<D> c0 = dz::test::draw3<Vec3<D>>(u, rng);
      const Vec3<D> c(c0.x(), c0.y(), 0.8 + 0.7 * c0.z());
      if (k % 2) {
        const Vec3<D> e = dz::test::draw3<Vec3<D>>(u, rng);
        const D r = 0.05 + 0.05 * (u(rng) + 1);
        ASSERT_EQ(set->add_capsule(c, c + 0.3 * e, r, 0.01), Status::Ok);
      } else {
        const Vec3<D> e1 = dz::test::draw3<Vec3<D>>(u, rng);
        const Vec3<D> e2 = dz::test::draw3<Vec3<D>>(u, rng);
        ASSERT_EQ(set->add_triangle(c, c + 0.1 * e1, c + 0.1 * e2), Status::Ok);
      }
    }
    const ZoneMethod methods[3] = {ZoneMethod::Analytic, ZoneMethod::Sampled, ZoneMethod::Exact};
    auto cfg = (trial % 2) ? config<D>(methods[trial % 3], trial % 5 == 0 ? 1e-6 : 1e-3)
                           : adaptive_config<D>(chain);
    if (!(trial % 2)) cfg.method = methods[trial % 3];
    cfg.exact_per_link = trial % 4 != 1;
    cfg.compute_separation = trial % 7 != 3;
    expect_within_bound(chain, *set, cfg, delta_search(chain, q, qd, *set, cfg), num, den);
  }
  std::printf("random: worst measured/bound = %llu/%llu\n", (unsigned long long)num,
              (unsigned long long)den);
}

}  // namespace
