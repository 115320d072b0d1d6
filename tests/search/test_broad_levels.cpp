// The broad phase's levels (delta_search.hpp candidate pass, obstacle_set.hpp clusters; issue 12):
// for a set of at least kObstacleClusterMinShapes shapes, a link whose zone clears the sphere of
// the whole set has no candidate, and a group or a cluster whose sphere it clears is skipped
// whole. Checked against the definition: with the plain bisection, each link's delta over the
// whole set is the minimum over the shapes of its delta against that shape alone (a set of one
// shape has no levels), and the separation is at most that of each single shape with the same
// delta. The scenes put the human's two groups apart and away from the base, so that the links
// near the base clear the whole set and a group clears the links near the other one (both
// counted: the levels are used) while the others bisect. Corrupted level spheres are refused by
// validate() and by the search.
#include <cmath>
#include <memory>
#include <random>

#include "test_delta_search_util.hpp"

using namespace dz;
using namespace dz_test;

namespace {

// AnalyticZone that counts the spheres of the whole set and of the groups that cleared a zone.
struct LevelZone : AnalyticZone<double> {
  const ObstacleSet<double>* set{nullptr};
  mutable int cleared{0}, groups_cleared{0};
  double broad_margin(const BoundingSphere<double>& b) const {
    const double m = AnalyticZone<double>::broad_margin(b);
    if (&b == &set->overall_bound() && m > 0) ++cleared;
    for (std::size_t h = 0; h < set->group_count(); ++h)
      if (&b == &set->group_bound(h) && m > 0) ++groups_cleared;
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
  int scenes = 0, links = 0, same = 0, cleared = 0, groups_cleared = 0, scaled = 0;
  for (int trial = 0; trial < 30; ++trial) {
    JV<double> q = JV<double>::Zero(), qd = JV<double>::Zero();
    for (int j = 0; j < 6; ++j) {
      q[j] = 0.8 * u(rng);
      qd[j] = 0.8 * u(rng) * chain.qd_max[j];
    }
    // Clustered, two groups (the second one partial).
    const std::size_t n = kObstacleClusterSize * kObstacleGroupClusters + 3 * kObstacleClusterSize;
    auto whole = std::make_unique<ObstacleSet<double>>();
    Vec3<double> a[n], b[n];
    double r[n];
    // The two groups in two places (a group then clears the links near the other one).
    const Vec3<double> centre(0.9 + 0.2 * u(rng), 0.3 * u(rng), 0.9 + 0.2 * u(rng));
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3<double> side(0, k < kObstacleClusterSize * kObstacleGroupClusters ? -0.3 : 0.3, 0);
      a[k] = centre + side + v3<double>(u, rng, 0.25);
      b[k] = k % 3 == 0 ? a[k] : Vec3<double>(a[k] + v3<double>(u, rng, 0.15));
      r[k] = 0.02 + 0.02 * (u(rng) + 1);
      ASSERT_EQ(whole->add_capsule(a[k], b[k], r[k]), Status::Ok);
    }
    SearchConfig<double> cfg = config<double>();
    cfg.certified_steps = false;  // plain bisection: the minimum over the shapes is exact
    SearchWorkspace ws;
    LevelZone z;
    z.closed_form = true;
    z.set = whole.get();
    const auto rw = search_detail::run_search(chain, q, qd, *whole, cfg, z, ws);
    ASSERT_EQ(rw.status, Status::Ok);
    cleared += z.cleared;
    groups_cleared += z.groups_cleared;
    ASSERT_EQ(whole->group_count(), 2u);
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
              "passes decided by the whole set's sphere, %d groups cleared\n", scenes, same, links,
              scaled, cleared, groups_cleared);
  EXPECT_GE(same, links - 2);
  EXPECT_GT(scaled, scenes);
  EXPECT_GT(cleared, scenes);
  EXPECT_GT(groups_cleared, scenes);
}

// Corrupted level spheres (through the storage, as tests/search/test_review_regressions.cpp
// does for shapes): a NaN centre component or radius is NonFinite, a negative radius OutOfRange,
// for the whole set's sphere, a group's and a cluster's; the search answers the status with
// delta = 0.
template <class S>
void corrupted_levels() {
  const S nan = std::numeric_limits<S>::quiet_NaN();
  int cases = 0;
  for (int level = 0; level < 3; ++level) {
    for (int what = 0; what < 5; ++what) {
      auto set = std::make_unique<ObstacleSet<S>>();
      for (std::size_t k = 0; k < kObstacleClusterMinShapes + 1; ++k)
        ASSERT_EQ(set->add_sphere(Vec3<S>(S(1), S(0.01) * S(k), S(1)), S(0.02)), Status::Ok);
      ASSERT_EQ(set->validate(), Status::Ok);
      const BoundingSphere<S>& b =
          level == 0 ? set->overall_bound() : (level == 1 ? set->group_bound(0) : set->cluster_bound(1));
      auto& w = const_cast<BoundingSphere<S>&>(b);
      if (what < 3) w.c[what] = nan;
      if (what == 3) w.r = nan;
      if (what == 4) w.r = S(-0.5);
      const Status want = what == 4 ? Status::OutOfRange : Status::NonFinite;
      EXPECT_EQ(set->validate(), want) << level << " " << what;
      Chain<S> chain;
      ASSERT_EQ(make_preset(Preset::ComauSmartSix, chain), Status::Ok);
      JV<S> q = JV<S>::Zero(), qd = JV<S>::Zero();
      qd[0] = S(1);
      const DeltaResult<S> r = delta_search(chain, q, qd, *set, config<S>());
      EXPECT_EQ(r.status, want);
      EXPECT_EQ(r.delta, S(0));
      ++cases;
    }
  }
  EXPECT_EQ(cases, 15);
}
TEST(BroadLevels, CorruptedLevelSpheresAreFoundDouble) { corrupted_levels<double>(); }
TEST(BroadLevels, CorruptedLevelSpheresAreFoundFloat) { corrupted_levels<float>(); }

}  // namespace
