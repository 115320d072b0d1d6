// The broad phase's levels (delta_search.hpp candidate pass, obstacle_set.hpp clusters; issue 12):
// for a set of at least kObstacleClusterMinShapes shapes, a link whose zone clears the sphere of
// the whole set has no candidate, a cluster whose sphere it clears is skipped whole. Checked
// against the definition: with the plain bisection, each link's delta over the whole set is the
// minimum over the shapes of its delta against that shape alone (a set of one shape has no
// levels), and the separation is at most that of each single shape with the same delta.
// The scenes put the human away from the base, so that the links near it clear the whole set
// (counted: the level is used) while the others bisect.
#include <cmath>
#include <memory>
#include <random>

#include "test_delta_search_util.hpp"

using namespace dz;
using namespace dz_test;

namespace {

// AnalyticZone that counts the candidate passes that the whole set's sphere decided.
struct LevelZone : AnalyticZone<double> {
  const BoundingSphere<double>* overall{nullptr};
  mutable int cleared{0};
  double broad_margin(const BoundingSphere<double>& b) const {
    const double m = AnalyticZone<double>::broad_margin(b);
    if (&b == overall && m > 0) ++cleared;
    return m;
  }
  double broad_margin(const ObstacleShape<double>& s) const {
    return AnalyticZone<double>::broad_margin(s);
  }
};

TEST(BroadLevels, WholeSetEqualsTheMinimumOverItsShapes) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto chain = comau<double>();
  int scenes = 0, links = 0, same = 0, cleared = 0, scaled = 0;
  for (int trial = 0; trial < 30; ++trial) {
    JV<double> q = JV<double>::Zero(), qd = JV<double>::Zero();
    for (int j = 0; j < 6; ++j) {
      q[j] = 0.8 * u(rng);
      qd[j] = 0.8 * u(rng) * chain.qd_max[j];
    }
    const std::size_t n = kObstacleClusterMinShapes + 8;  // clustered
    auto whole = std::make_unique<ObstacleSet<double>>();
    Vec3<double> a[n], b[n];
    double r[n];
    const Vec3<double> centre(0.9 + 0.2 * u(rng), 0.3 * u(rng), 0.9 + 0.2 * u(rng));
    for (std::size_t k = 0; k < n; ++k) {
      a[k] = centre + v3<double>(u, rng, 0.35);
      b[k] = k % 3 == 0 ? a[k] : Vec3<double>(a[k] + v3<double>(u, rng, 0.15));
      r[k] = 0.02 + 0.02 * (u(rng) + 1);
      ASSERT_EQ(whole->add_capsule(a[k], b[k], r[k]), Status::Ok);
    }
    SearchConfig<double> cfg = config<double>();
    cfg.certified_steps = false;  // plain bisection: the minimum over the shapes is exact
    SearchWorkspace ws;
    LevelZone z;
    z.closed_form = true;
    z.overall = &whole->overall_bound();
    const auto rw = search_detail::run_search(chain, q, qd, *whole, cfg, z, ws);
    ASSERT_EQ(rw.status, Status::Ok);
    cleared += z.cleared;
    double per_link[kMaxLinks];
    for (std::size_t i = 0; i < rw.n_links; ++i) per_link[i] = 1;
    double sep = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n; ++k) {
      auto one = std::make_unique<ObstacleSet<double>>();
      ASSERT_EQ(one->add_capsule(a[k], b[k], r[k]), Status::Ok);
      const auto r1 = delta_search(chain, q, qd, *one, cfg);
      ASSERT_EQ(r1.status, Status::Ok);
      for (std::size_t i = 0; i < r1.n_links; ++i)
        per_link[i] = std::fmin(per_link[i], r1.per_link_delta[i]);
      if (r1.delta == rw.delta) sep = std::fmin(sep, r1.separation);
    }
    ++scenes;
    for (std::size_t i = 0; i < rw.n_links; ++i) {
      ++links;
      same += rw.per_link_delta[i] == per_link[i] ? 1 : 0;
      scaled += (per_link[i] > 0 && per_link[i] < 1) ? 1 : 0;
    }
    // The separation at the whole set's delta is at most that of each single set with the same
    // delta (the same zones, fewer shapes).
    EXPECT_LE(rw.separation, sep * (1 + 1e-12) + 1e-12) << trial;
  }
  std::printf("broad levels: %d scenes, %d/%d per-link deltas equal, %d scaled, %d candidate "
              "passes decided by the whole set's sphere\n", scenes, same, links, scaled, cleared);
  EXPECT_GE(same, links - 2);
  EXPECT_GT(scaled, scenes);
  EXPECT_GT(cleared, scenes);
}

}  // namespace
