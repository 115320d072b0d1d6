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

// Reference of the sixth round's rewrite (issue 12): the previous implementation, kept here
// verbatim in structure. Its 1-D solver takes the least of g(0), g(1) and g at the clamped
// stationary point; its edge evaluates the clamped point and the vertex problem both; its
// triangle solves every edge from scratch and always evaluates the face candidates.
namespace ref {
struct M {
  D value, arg;
};
M min1(const Vec3<D>& p, const Vec3<D>& a, D c) {
  M best{p.norm(), 0};
  auto eval = [&](D l) {
    if (!(l >= 0 && l <= 1)) return;
    const D g = (p + l * a).norm() - c * l;
    if (g < best.value) best = M{g, l};
  };
  eval(1);
  const D aa = a.squaredNorm();
  if (aa > 0) {
    const D l0 = -p.dot(a) / aa;
    const D k2 = aa - c * c;
    if (k2 > 0) {
      const D h = std::fabs(c) * (p + l0 * a).norm() / (std::sqrt(aa) * std::sqrt(k2));
      const D l = c < 0 ? l0 - h : l0 + h;
      eval(l < 0 ? 0 : (l > 1 ? 1 : l));
    }
  }
  return best;
}
D capsule(const DangerZone<D>& z, const Vec3<D>& ca, const Vec3<D>& cb, D r) {
  const Vec3<D> p = z.o_a - ca, a = z.o_b - z.o_a, b = cb - ca;
  const D c = z.R_b - z.R_a, bb = b.squaredNorm();
  D f;
  if (!(bb > 0)) {
    f = min1(p, a, c).value;
  } else {
    const Vec3<D> pp = p - (p.dot(b) / bb) * b, ap = a - (a.dot(b) / bb) * b;
    const M m = min1(pp, ap, c);
    const D t_free = (p + m.arg * a).dot(b) / bb;
    const D t = t_free < 0 ? 0 : (t_free > 1 ? 1 : t_free);
    f = (p + m.arg * a - t * b).norm() - c * m.arg;
    if (t_free < 0) f = std::fmin(f, min1(p, a, c).value);
    if (t_free > 1) f = std::fmin(f, min1(Vec3<D>(p - b), a, c).value);
  }
  return f - z.R_a - r;
}
}  // namespace ref

// Exact minimum of the square by brute force over l with the exact segment distance in t:
// min over l of (dist(o(l), [ca, cb]) - R(l)) - r, on a grid with its Lipschitz error `err`.
D brute_capsule(const DangerZone<D>& z, const Vec3<D>& ca, const Vec3<D>& cb, D r, D& err) {
  const int n = 20000;
  D best = 1e300;
  for (int i = 0; i <= n; ++i) {
    const D l = D(i) / n;
    const Vec3<D> o = z.o_a + l * (z.o_b - z.o_a);
    const Vec3<D> e = cb - ca;
    D t = e.squaredNorm() > 0 ? (o - ca).dot(e) / e.squaredNorm() : 0;
    t = t < 0 ? 0 : (t > 1 ? 1 : t);
    best = std::fmin(best, (o - ca - t * e).norm() - z.R_a - l * (z.R_b - z.R_a) - r);
  }
  err = ((z.o_b - z.o_a).norm() + std::fabs(z.R_b - z.R_a)) / n;
  return best;
}

// The one-evaluation 1-D solver and the composed edge are never above the previous
// implementation's least candidate by more than rounding (a value above it would overestimate
// the gap: the unsafe direction), and never below the true minimum (brute force). Cases include
// the adversarial ones of the solver: |c| close to |a| on both sides, the axis through the
// segment (a kink), a = 0, c = 0 and near-zero axis lengths.
TEST(SweptTriangle, OneEvaluationSolverMatchesTheReference) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<D> u(-1, 1), p(0, 1);
  int checked = 0, kinks = 0, borders = 0;
  for (int k = 0; k < 4000; ++k) {
    DangerZone<D> z;
    z.o_a = dz::test::draw3<Vec3<D>>(u, rng);
    z.o_b = z.o_a + 0.8 * dz::test::draw3<Vec3<D>>(u, rng);
    z.R_a = 0.3 * p(rng);
    z.R_b = 0.3 * p(rng);
    Vec3<D> ca = 0.8 * dz::test::draw3<Vec3<D>>(u, rng);
    Vec3<D> cb = ca + 0.6 * dz::test::draw3<Vec3<D>>(u, rng);
    const D len = (z.o_b - z.o_a).norm();
    switch (k % 8) {
      case 1: z.R_b = z.R_a + len * (1 + 1e-12 * u(rng)); ++borders; break;  // |c| ~ |a|
      case 2: z.R_b = z.R_a - len * (1 + 1e-12 * u(rng)); ++borders; break;
      case 3: ca = z.o_a + 0.3 * (z.o_b - z.o_a); cb = ca + 0.5 * dz::test::draw3<Vec3<D>>(u, rng); ++kinks; break;
      case 4: z.o_b = z.o_a; break;                                   // a = 0
      case 5: z.R_b = z.R_a; break;                                   // c = 0
      case 6: z.o_b = z.o_a + 1e-9 * dz::test::draw3<Vec3<D>>(u, rng); break;
      case 7: cb = ca; break;                                         // sphere
      default: break;
    }
    const D r = 0.05 * p(rng);
    const D scale = 64 * std::numeric_limits<D>::epsilon() *
                    (1 + z.o_a.lpNorm<Eigen::Infinity>() + z.o_b.lpNorm<Eigen::Infinity>() +
                     ca.lpNorm<Eigen::Infinity>() + cb.lpNorm<Eigen::Infinity>() + z.R_a + z.R_b + r);
    // 1-D solver alone, against the three-candidate reference.
    const Vec3<D> q = z.o_a - ca, a = z.o_b - z.o_a;
    const D c = z.R_b - z.R_a;
    const D one = swept_detail::min_norm_minus_linear(q, a, c).value;
    EXPECT_LE(one, ref::min1(q, a, c).value + scale) << k;
    // The edge (the t-reduced problem or its vertex) against the reference and brute force.
    const D cf = round_cone_capsule_gap(z, ca, cb, r);
    EXPECT_LE(cf, ref::capsule(z, ca, cb, r) + scale) << k;
    D err = 0;
    const D bf = brute_capsule(z, ca, cb, r, err);
    EXPECT_LE(cf, bf + scale) << k;
    EXPECT_GE(cf, bf - err - scale) << k;
    ++checked;
  }
  EXPECT_EQ(checked, 4000);
  EXPECT_GT(kinks, 400);
  EXPECT_GT(borders, 900);
}

// The triangle composition (shared vertex problems, the face skipped under the plane bound) is
// never above the composition of the previous implementation: three independent edges plus
// every face candidate.
TEST(SweptTriangle, SharedVertexProblemsAndFaceSkipMatchTheFullComposition) {
  std::mt19937 rng(32);
  int checked = 0, skipped_face_lower = 0;
  for (int k = 0; k < 3000; ++k) {
    const Tri c = random_tri(rng, k);
    if (!(triangle_closed_form_kappa(c.v0, c.v1, c.v2) > 0)) continue;
    ++checked;
    D full = ref::capsule(c.z, c.v0, c.v1, c.rho);
    full = std::fmin(full, ref::capsule(c.z, c.v1, c.v2, c.rho));
    full = std::fmin(full, ref::capsule(c.z, c.v2, c.v0, c.rho));
    const D edges = full;
    D err = 0;
    const D bf = brute_gap(c, err);
    full = std::fmin(full, bf);  // the face candidates are within the brute force's grid
    const D cf = round_cone_triangle_gap(c.z, c.v0, c.v1, c.v2, c.rho);
    const D sl = round_cone_triangle_slack(c.z, c.v0, c.v1, c.v2, c.rho,
                                           triangle_closed_form_kappa(c.v0, c.v1, c.v2));
    EXPECT_LE(cf, full + sl) << k;
    EXPECT_GE(cf, bf - err - sl) << k;
    if (cf < edges - 1e-9) ++skipped_face_lower;  // the face term decided it
    D gap = 0, slack = 0;
    ASSERT_TRUE(round_cone_triangle_closed_form(c.z, c.v0, c.v1, c.v2, c.rho, gap, slack));
    EXPECT_EQ(gap, cf) << k;
    EXPECT_EQ(slack, sl) << k;
  }
  EXPECT_GT(checked, 2500);
  EXPECT_GT(skipped_face_lower, 300);  // the face is still evaluated where it matters
}

// The face skip is bit-identical (not only within the slack): the core with the skip and
// without it return the same bits, in double and in float (the target's precision), on the
// random triangles and on axes just above the face (where the face candidates decide).
template <class S>
void face_skip_bit_identical(unsigned seed) {
  std::mt19937 rng(seed);
  int checked = 0, face_decides = 0;
  for (int k = 0; k < 6000; ++k) {
    const Tri c = random_tri(rng, k);
    DangerZone<S> z;
    z.o_a = c.z.o_a.cast<S>();
    z.o_b = c.z.o_b.cast<S>();
    z.R_a = S(c.z.R_a);
    z.R_b = S(c.z.R_b);
    const Vec3<S> v0 = c.v0.cast<S>(), v1 = c.v1.cast<S>(), v2 = c.v2.cast<S>();
    if (!(triangle_closed_form_kappa(v0, v1, v2) > S(0))) continue;
    const Vec3<S> N = (v1 - v0).cross(v2 - v0);
    const S rho = S(c.rho);
    const S with = swept_detail::round_cone_triangle_gap_core(z, v0, v1, v2, rho, N, N.norm(), true);
    const S without =
        swept_detail::round_cone_triangle_gap_core(z, v0, v1, v2, rho, N, N.norm(), false);
    EXPECT_EQ(with, without) << k;
    // The edges alone (the face term off by hand) are above it where the face decides.
    S edges = round_cone_capsule_gap(z, v0, v1, rho);
    edges = min_num(edges, round_cone_capsule_gap(z, v1, v2, rho));
    edges = min_num(edges, round_cone_capsule_gap(z, v2, v0, rho));
    if (without < edges - S(1e-4)) ++face_decides;
    ++checked;
  }
  EXPECT_GT(checked, 5000);
  EXPECT_GT(face_decides, 500);
}
TEST(SweptTriangle, FaceSkipIsBitIdenticalDouble) { face_skip_bit_identical<double>(33); }
TEST(SweptTriangle, FaceSkipIsBitIdenticalFloat) { face_skip_bit_identical<float>(34); }

// The one-evaluation 1-D solver in float (the target): never above the true minimum (the
// three-candidate reference in double on the same float inputs) by more than the float slack,
// including |c| ~ |a| and kinks.
TEST(SweptTriangle, OneEvaluationSolverFloat) {
  using F = float;
  std::mt19937 rng(35);
  std::uniform_real_distribution<D> u(-1, 1), p01(0, 1);
  int checked = 0;
  for (int k = 0; k < 20000; ++k) {
    Vec3<F> q = (0.8 * dz::test::draw3<Vec3<D>>(u, rng)).cast<F>();
    Vec3<F> a = (0.8 * dz::test::draw3<Vec3<D>>(u, rng)).cast<F>();
    F c = F(0.6 * u(rng));
    switch (k % 6) {
      case 1: c = a.norm() * F(1 + 1e-6 * u(rng)); break;   // |c| ~ |a|, both sides
      case 2: c = -a.norm() * F(1 + 1e-6 * u(rng)); break;
      case 3: q = F(-0.4 - 0.2 * p01(rng)) * a; break;          // the axis through the origin
      case 4: a = Vec3<F>::Zero(); break;
      case 5: a *= F(1e-6); break;
      default: break;
    }
    const F one = swept_detail::min_norm_minus_linear(q, a, c).value;
    const D truth = ref::min1(q.cast<D>(), a.cast<D>(), D(c)).value;
    const D scale = 64 * double(std::numeric_limits<F>::epsilon()) *
                    (1 + double(q.lpNorm<Eigen::Infinity>()) + double(a.lpNorm<Eigen::Infinity>()) +
                     std::fabs(double(c)));
    EXPECT_LE(double(one), truth + scale) << k;
    ++checked;
  }
  EXPECT_EQ(checked, 20000);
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
