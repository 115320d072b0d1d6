// Closed-form round cone vs inflated triangle (swept_triangle.hpp, issue 12): against brute force
// over the zone's axis and the triangle, against GJK on the same inflated shape, the face term's
// necessity, the conditioning guard, and inside the delta-search (deltas of the GJK narrow phase
// on random triangle clouds, double and float).
#include <cmath>
#include <memory>
#include <random>

#include "safety/search/swept_triangle.hpp"
#include "test_delta_search_util.hpp"
#include "tests/search/draw3.hpp"

using namespace dz;
using namespace dz_test;

namespace {

using D = double;

struct Tri {
  DangerZone<D> z;
  Vec3<D> v0, v1, v2;
  D rho;
};

Tri random_tri(std::mt19937& rng, int kind) {
  std::uniform_real_distribution<D> u(-1, 1), p(0, 1);
  Tri c;
  c.z.o_a = dz::test::draw3<Vec3<D>>(u, rng);
  c.z.o_b = c.z.o_a + 0.8 * dz::test::draw3<Vec3<D>>(u, rng);
  c.z.R_a = 0.3 * p(rng);
  c.z.R_b = 0.3 * p(rng);
  c.v0 = 0.8 * dz::test::draw3<Vec3<D>>(u, rng);
  c.v1 = c.v0 + 0.6 * dz::test::draw3<Vec3<D>>(u, rng);
  c.v2 = c.v0 + 0.6 * dz::test::draw3<Vec3<D>>(u, rng);
  c.rho = 0.05 * p(rng);
  const Vec3<D> ctr = (c.v0 + c.v1 + c.v2) / 3.0;
  const Vec3<D> n = (c.v1 - c.v0).cross(c.v2 - c.v0).normalized();
  switch (kind % 6) {
    case 1: c.z.o_a = ctr + 0.3 * n; c.z.o_b = ctr + 0.6 * n; break;  // above the face
    case 2: c.z.o_a = ctr + 0.4 * n; c.z.o_b = ctr - 0.4 * n; break;  // axis pierces the face
    case 3: c.z.o_b = c.z.o_a; break;                                  // single ball
    case 4: c.z.R_a = 0; break;                                        // apex
    case 5: c.z.o_a = ctr + 0.2 * n + 0.5 * (c.v1 - c.v0); c.z.o_b = c.z.o_a + 0.3 * n; break;
    default: break;
  }
  return c;
}

// min over the axis parameter l (fine grid) of dist(o(l), T) - R(l) - rho, with an exact
// point-triangle distance, and the grid's Lipschitz error.
D point_triangle(const Vec3<D>& x, const Vec3<D>& a, const Vec3<D>& b, const Vec3<D>& c) {
  const Vec3<D> n = (b - a).cross(c - a).normalized();
  const Vec3<D> q = x - n.dot(x - a) * n;
  const Vec3<D> N = (b - a).cross(c - a);
  if (N.dot((b - a).cross(q - a)) >= 0 && N.dot((c - b).cross(q - b)) >= 0 &&
      N.dot((a - c).cross(q - c)) >= 0)
    return std::fabs(n.dot(x - a));
  auto seg = [&](const Vec3<D>& p0, const Vec3<D>& p1) {
    const Vec3<D> e = p1 - p0;
    D t = (x - p0).dot(e) / e.squaredNorm();
    t = t < 0 ? 0 : (t > 1 ? 1 : t);
    return (x - p0 - t * e).norm();
  };
  return std::fmin(seg(a, b), std::fmin(seg(b, c), seg(c, a)));
}
D brute_gap(const Tri& c, D& err) {
  const int n = 4000;
  D best = 1e300;
  for (int i = 0; i <= n; ++i) {
    const D l = D(i) / n;
    const Vec3<D> o = c.z.o_a + l * (c.z.o_b - c.z.o_a);
    best = std::fmin(best, point_triangle(o, c.v0, c.v1, c.v2) - c.z.R_a - l * (c.z.R_b - c.z.R_a) - c.rho);
  }
  err = ((c.z.o_b - c.z.o_a).norm() + std::fabs(c.z.R_b - c.z.R_a)) / n;
  return best;
}

TEST(SweptTriangle, MatchesBruteForceAlongTheAxis) {
  std::mt19937 rng(11);
  int checked = 0, face_wins = 0;
  for (int k = 0; k < 600; ++k) {
    const Tri c = random_tri(rng, k);
    if (!(triangle_closed_form_kappa(c.v0, c.v1, c.v2) > 0)) continue;
    ++checked;
    D err = 0;
    const D bf = brute_gap(c, err);
    const D cf = round_cone_triangle_gap(c.z, c.v0, c.v1, c.v2, c.rho);
    EXPECT_LE(cf, bf + 1e-12) << k;        // never above a feasible value (never misses overlap)
    EXPECT_GE(cf, bf - err - 1e-12) << k;  // within the grid error of the true minimum
    // Edges only (the face term dropped) would be above the true gap here: the face matters.
    D edges = round_cone_capsule_gap(c.z, c.v0, c.v1, c.rho);
    edges = std::fmin(edges, round_cone_capsule_gap(c.z, c.v1, c.v2, c.rho));
    edges = std::fmin(edges, round_cone_capsule_gap(c.z, c.v2, c.v0, c.rho));
    if (edges > bf + 1e-6) ++face_wins;
  }
  EXPECT_GT(checked, 500);
  EXPECT_GT(face_wins, 100);  // the brute force and the test can tell a missing face term
}

TEST(SweptTriangle, AgreesWithGjkOnTheInflatedTriangle) {
  std::mt19937 rng(12);
  int separated = 0, colliding = 0;
  for (int k = 0; k < 3000; ++k) {
    const Tri c = random_tri(rng, k);
    ObstacleSet<D> set;
    ASSERT_EQ(set.add_triangle(c.v0, c.v1, c.v2, c.rho), Status::Ok);
    const ObstacleShape<D>& s = set.shape(0);
    const D kappa = triangle_closed_form_kappa(s.a, s.b, s.c);
    if (!(kappa > 0)) continue;
    const D cf = round_cone_triangle_gap(c.z, s.a, s.b, s.c, s.inflate);
    const D sl = round_cone_triangle_slack(c.z, s.a, s.b, s.c, s.inflate, kappa);
    const auto g = gjk_distance<D>(c.z, ObstacleView<D>{&set, 0});
    if (g.status == GjkStatus::Separated) {
      ++separated;
      EXPECT_GE(cf + sl, g.lower_bound - 1e-9) << k;
      EXPECT_LE(cf - sl, g.distance + 1e-9) << k;
    } else {
      ++colliding;
      EXPECT_LE(cf, 1e-6) << k;  // GJK's touch band
    }
  }
  EXPECT_GT(separated, 500);
  EXPECT_GT(colliding, 500);
}

TEST(SweptTriangle, ThinTrianglesKeepGjk) {
  const Vec3<D> a(0, 0, 0), b(1, 0, 0), c(0.5, 0.01, 0);  // sin at a ~ 0.02 < kTriangleMinSine
  EXPECT_EQ(triangle_closed_form_kappa(a, b, c), 0.0);
  EXPECT_EQ(triangle_closed_form_kappa(a, b, b), 0.0);  // degenerate
  const Vec3<D> d(0, 1, 0);
  EXPECT_NEAR(triangle_closed_form_kappa(a, b, d), 2.0, 1e-12);  // right angle: 1 + 1/sin
}

TEST(SweptTriangle, NonFiniteIsCollision) {
  Tri c;
  c.z.o_a = Vec3<D>(0, 0, 1);
  c.z.o_b = Vec3<D>(0, 0, 2);
  c.z.R_a = std::nan("");
  c.z.R_b = 0.1;
  EXPECT_EQ(round_cone_triangle_gap(c.z, Vec3<D>(0, 0, 0), Vec3<D>(1, 0, 0), Vec3<D>(0, 1, 0), 0.0),
            -std::numeric_limits<D>::infinity());
}

}  // namespace

namespace {

// In the delta-search: random triangle clouds around the robot; the closed form (default) and
// the GJK narrow phase give deltas within two bisection cells in double (the two decide the touch
// band differently), per link too, and equal on most scenes. In float the closed form's slack
// (64 eps scale kappa, swept_triangle.hpp) exceeds GJK's 3e-5 m touch tolerance, so its delta
// may be lower by several cells (conservative) but never higher than two cells above GJK's.
template <class S>
void same_delta_as_gjk(unsigned seed, double below_cells) {
  const Chain<S> chain = comau<S>();
  JV<S> q, qd;
  nominal_state(q, qd);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  int equal = 0, scaled = 0;
  for (int k = 0; k < 200; ++k) {
    auto set = std::make_unique<ObstacleSet<S>>();
    const Vec3<double> ctr(0.9 + 0.3 * u(rng), 0.4 * u(rng), 0.8 + 0.4 * u(rng));
    for (int t = 0; t < 40; ++t) {
      const Vec3<double> a = ctr + 0.3 * dz::test::draw3<Vec3<double>>(u, rng);
      const Vec3<double> b = a + 0.1 * dz::test::draw3<Vec3<double>>(u, rng);
      const Vec3<double> c = a + 0.1 * dz::test::draw3<Vec3<double>>(u, rng);
      ASSERT_EQ(set->add_triangle(a.cast<S>(), b.cast<S>(), c.cast<S>(), S(0.02)), Status::Ok);
    }
    SearchConfig<S> cf = config<S>();
    SearchConfig<S> gj = cf;
    gj.narrow = NarrowPhase::Gjk;
    const DeltaResult<S> r1 = delta_search(chain, q, qd, *set, cf);
    const DeltaResult<S> r2 = delta_search(chain, q, qd, *set, gj);
    ASSERT_EQ(r1.status, Status::Ok);
    ASSERT_EQ(r2.status, Status::Ok);
    const double cell = double(cf.tolerance);
    EXPECT_LE(double(r1.delta), double(r2.delta) + 2.0 * cell) << k;
    EXPECT_GE(double(r1.delta), double(r2.delta) - below_cells * cell) << k;
    if (r1.delta == r2.delta) ++equal;
    if (r1.delta > S(0) && r1.delta < S(1)) ++scaled;
    for (std::size_t i = 0; i < r1.n_links; ++i) {  // bound: links
      EXPECT_LE(double(r1.per_link_delta[i]), double(r2.per_link_delta[i]) + 2.0 * cell) << k;
      EXPECT_GE(double(r1.per_link_delta[i]), double(r2.per_link_delta[i]) - below_cells * cell)
          << k << " link " << i;
    }
  }
  EXPECT_GT(scaled, 30);
  EXPECT_GT(equal, 100);
}

TEST(SweptTriangle, DeltaSearchAgreesWithGjkDouble) { same_delta_as_gjk<double>(21, 2.0); }
TEST(SweptTriangle, DeltaSearchAgreesWithGjkFloat) { same_delta_as_gjk<float>(22, 16.0); }

}  // namespace
