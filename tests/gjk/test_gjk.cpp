// Basic behaviour of the project's GJK: closed-form distances, witness points, the touch
// tolerance contract, fail-safe answers (NaN, cap, degenerate shapes), float and double.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "safety/danger_zone/danger_zone.hpp"
#include "safety/geometry/shapes.hpp"
#include "safety/gjk/gjk.hpp"
#include "tests/gjk/reference.hpp"

namespace {

using dz::Capsule;
using dz::ConvexPolytope;
using dz::DangerZone;
using dz::GjkStatus;
using dz::Point;
using dz::Sphere;
using dz::Triangle;
using V = dz::Vec3<double>;
using Vf = dz::Vec3<float>;

constexpr double kT = dz::gjk_touch_tolerance<double>();
constexpr float kTf = dz::gjk_touch_tolerance<float>();
// Documented accuracy of a converged distance d: T + rel d.
double dtol(double d) { return kT + dz::gjk_rel_tolerance<double>() * d; }

// Three draws in a fixed order. V(d(rng), d(rng), d(rng)) leaves the order of the three calls
// unspecified (gcc evaluates them right to left, clang left to right), so the two compilers
// would test different random scenes (docs/numerics.md). This is clang's former order.
template <class Dist>
V draw3(Dist& d, std::mt19937& rng) {
  const double x = d(rng);
  const double y = d(rng);
  const double z = d(rng);
  return V(x, y, z);
}

ConvexPolytope<double> box(const V& c, const V& h) {
  ConvexPolytope<double> p;
  for (int i = 0; i < 8; ++i) {
    const V s((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    EXPECT_EQ(p.push(c + s.cwiseProduct(h)), dz::Status::Ok);
  }
  return p;
}

// Witness points are consistent: |w_a - w_b| == distance and each lies in its shape
// (checked through the support function: d.w <= h(d) for many d).
template <class A, class B>
void expect_witnesses(const A& a, const B& b, const dz::GjkResult<double>& r) {
  ASSERT_EQ(r.status, GjkStatus::Separated);
  EXPECT_NEAR((r.witness_a - r.witness_b).norm(), r.distance, 1e-12);
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const V d = draw3(n, rng);
    EXPECT_LE(d.dot(r.witness_a), d.dot(a.support(d)) + 1e-12);
    EXPECT_LE(d.dot(r.witness_b), d.dot(b.support(d)) + 1e-12);
  }
}

TEST(Gjk, SphereSphereDistanceAndWitnesses) {
  const Sphere<double> a{V(0, 0, 0), 0.5};
  const Sphere<double> b{V(2, 1, -1), 0.25};
  const auto r = dz::gjk_distance<double>(a, b);
  EXPECT_NEAR(r.distance, std::sqrt(6.0) - 0.75, dtol(std::sqrt(6.0) - 0.75));
  expect_witnesses(a, b, r);
  EXPECT_EQ(r.support_calls, 2 * r.iterations);
  EXPECT_GT(r.support_calls, 0u);
}

TEST(Gjk, CapsuleCapsuleMatchesSegmentDistance) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const Capsule<double> a{draw3(u, rng), draw3(u, rng), 0.1 + 0.1 * u(rng)};
    const Capsule<double> b{draw3(u, rng) + V(1.5, 0, 0), draw3(u, rng) + V(1.5, 0, 0),
                            0.1 + 0.1 * u(rng)};
    const double sd = ref::signed_dist(ref::ssv(a), ref::ssv(b));
    const auto r = dz::gjk_distance<double>(a, b);
    if (sd > kT) {
      ASSERT_EQ(r.status, GjkStatus::Separated) << i;
      EXPECT_NEAR(r.distance, sd, dtol(sd)) << i;
      EXPECT_LE(r.lower_bound, sd + 1e-12) << i;
      EXPECT_GE(r.distance, sd - 1e-12) << i;
      EXPECT_NEAR((r.witness_a - r.witness_b).norm(), r.distance, 1e-12);
    } else if (sd < -kT) {
      EXPECT_TRUE(r.collides()) << i;
      EXPECT_EQ(r.distance, 0.0);
    }
  }
}

TEST(Gjk, BoxBoxDistanceFaceEdgeVertex) {
  const auto a = box(V(0, 0, 0), V(0.5, 0.5, 0.5));
  // face-face: gap 0.3 along x
  auto r = dz::gjk_distance<double>(a, box(V(1.3, 0.2, 0.1), V(0.5, 0.5, 0.5)));
  EXPECT_NEAR(r.distance, 0.3, dtol(0.3));
  // vertex-vertex: gap (0.1, 0.2, 0.2) -> 0.3
  const auto b = box(V(1.1, 1.2, 1.2), V(0.5, 0.5, 0.5));
  r = dz::gjk_distance<double>(a, b);
  EXPECT_NEAR(r.distance, 0.3, dtol(0.3));
  expect_witnesses(a, b, r);
  // overlapping by 0.1
  r = dz::gjk_intersect<double>(a, box(V(0.9, 0, 0), V(0.5, 0.5, 0.5)));
  EXPECT_EQ(r.status, GjkStatus::Intersecting);
}

TEST(Gjk, DangerZoneVsPointAndCapsule) {
  DangerZone<double> z;
  z.o_a = V(0, 0, 0);
  z.o_b = V(1, 0, 0);
  z.R_a = 0.1;
  z.R_b = 0.3;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 2.0);
  int sep = 0, col = 0;
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const Capsule<double> c{draw3(u, rng), draw3(u, rng), 0.05};
    const double sd = ref::signed_dist(z, ref::ssv(c));
    const auto r = dz::gjk_distance<double>(z, c);
    if (sd > 1e-7) {
      ASSERT_EQ(r.status, GjkStatus::Separated) << i;
      // docs/gjk.md contract: distance - lower_bound <= T/2 + rel distance (rel = 1e-7), and
      // lower_bound <= sd <= distance; 1e-12: the reference's own golden-section precision.
      const double band = 0.5 * kT + dz::gjk_rel_tolerance<double>() * r.distance + 1e-12;
      EXPECT_LE(r.lower_bound, sd + 1e-12) << i;
      EXPECT_GE(r.distance, sd - 1e-12) << i;
      EXPECT_LE(r.distance - r.lower_bound, band) << i;
      worst = std::fmax(worst, std::fabs(r.distance - sd));
      ++sep;
    } else if (sd < -kT) {
      EXPECT_TRUE(r.collides()) << i;
      ++col;
    }
  }
  std::printf("zone vs capsule: worst |distance - exact| = %.3g m over %d separated pairs\n", worst, sep);
  EXPECT_GT(sep, 200);
  EXPECT_GT(col, 200);
}

TEST(Gjk, TouchToleranceContract) {
  // Spheres whose gap is g: g > T reads Separated, overlap > T reads collision.
  for (double g : {1e-3, 1e-6, 10 * kT, 2 * kT}) {
    const Sphere<double> a{V(0, 0, 0), 1.0};
    const Sphere<double> b{V(2.0 + g, 0, 0), 1.0};
    EXPECT_FALSE(dz::gjk_distance<double>(a, b).collides()) << g;
    EXPECT_FALSE(dz::gjk_intersect<double>(a, b).collides()) << g;
    const Sphere<double> c{V(2.0 - g, 0, 0), 1.0};
    EXPECT_TRUE(dz::gjk_distance<double>(a, c).collides()) << g;
    EXPECT_TRUE(dz::gjk_intersect<double>(a, c).collides()) << g;
  }
  for (float g : {1e-2f, 1e-3f, 10 * kTf, 3 * kTf}) {
    const Sphere<float> a{Vf(0.3f, -0.2f, 0.7f), 0.4f};
    const Sphere<float> b{Vf(0.3f + 0.8f + g, -0.2f, 0.7f), 0.4f};
    EXPECT_FALSE(dz::gjk_distance<float>(a, b).collides()) << g;
    EXPECT_FALSE(dz::gjk_intersect<float>(a, b).collides()) << g;
    const Sphere<float> c{Vf(0.3f + 0.8f - g, -0.2f, 0.7f), 0.4f};
    EXPECT_TRUE(dz::gjk_distance<float>(a, c).collides()) << g;
    EXPECT_TRUE(dz::gjk_intersect<float>(a, c).collides()) << g;
  }
}

TEST(Gjk, IntersectReportsLowerBound) {
  const Sphere<double> a{V(0, 0, 0), 0.5};
  const Sphere<double> b{V(3, 0, 0), 0.5};
  const auto r = dz::gjk_intersect<double>(a, b);
  ASSERT_EQ(r.status, GjkStatus::Separated);
  EXPECT_GT(r.distance, 0.0);
  EXPECT_LE(r.distance, 2.0 + kT);
  EXPECT_LE(r.iterations, dz::gjk_distance<double>(a, b).iterations);
}

TEST(Gjk, NanAndInfInputCollide) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Sphere<double> far{V(10, 0, 0), 0.1};
  for (double bad : {nan, inf, -inf}) {
    EXPECT_TRUE(dz::gjk_distance<double>(Sphere<double>{V(bad, 0, 0), 0.1}, far).collides());
    EXPECT_TRUE(dz::gjk_intersect<double>(Sphere<double>{V(0, 0, 0), bad}, far).collides());
    auto p = box(V(0, 0, 0), V(0.1, 0.1, 0.1));
    p.v[5].y() = bad;  // a vertex support never picks: caught through center()
    EXPECT_TRUE(dz::gjk_intersect<double>(p, far).collides());
    DangerZone<double> z;
    z.o_b = V(0.5, 0, 0);
    z.R_b = bad;
    // -inf radius never reaches a support point (the other ball wins): such a zone is
    // rejected upstream by validate() / make_danger_zone(); NaN and +inf reach GJK and collide.
    EXPECT_NE(z.validate(), dz::Status::Ok);
    if (!(bad < 0.0)) {
      EXPECT_TRUE(dz::gjk_intersect<double>(z, far).collides());
    }
    EXPECT_TRUE(dz::gjk_distance<float>(Point<float>{Vf(0, 0, float(bad))}, Sphere<float>{Vf(5, 0, 0), 1}).collides());
  }
}

TEST(Gjk, CapReachedAnswersCollision) {
  // Far-apart curved shapes need a few iterations; a cap of 1 cannot certify them.
  const Capsule<double> a{V(0, 0, 0), V(1, 0.3, 0), 0.2};
  const auto b = box(V(0.5, 2.0, 0.1), V(0.3, 0.2, 0.4));
  const auto capped = dz::gjk_distance_capped<double, 1>(a, b);
  EXPECT_EQ(capped.status, GjkStatus::CapReached);
  EXPECT_TRUE(capped.collides());
  EXPECT_EQ(capped.iterations, 1u);
  EXPECT_EQ(capped.support_calls, 2u);
  const Sphere<float> s1{Vf(0, 0, 0), 1.f};
  const Sphere<float> s2{Vf(1.5f, 0, 0), 1.f};  // overlapping: 1 iteration cannot enclose 0
  const auto cf = dz::gjk_intersect_capped<float, 1>(s1, s2);
  EXPECT_EQ(cf.status, GjkStatus::CapReached);
  const auto full = dz::gjk_distance<double>(a, b);
  EXPECT_EQ(full.status, GjkStatus::Separated);
  EXPECT_LE(full.iterations, dz::kGjkMaxIterations);
}

TEST(Gjk, DegenerateShapes) {
  // coincident points: touching (distance 0) -> Intersecting
  EXPECT_TRUE(dz::gjk_distance<double>(Point<double>{V(1, 2, 3)}, Point<double>{V(1, 2, 3)}).collides());
  // distinct points
  auto r = dz::gjk_distance<double>(Point<double>{V(1, 2, 3)}, Point<double>{V(1, 2, 4)});
  ASSERT_EQ(r.status, GjkStatus::Separated);
  EXPECT_NEAR(r.distance, 1.0, dtol(1.0));
  // zero-radius sphere == point, zero-length capsule == sphere
  r = dz::gjk_distance<double>(Sphere<double>{V(0, 0, 0), 0.0}, Capsule<double>{V(2, 0, 0), V(2, 0, 0), 0.5});
  ASSERT_EQ(r.status, GjkStatus::Separated);
  EXPECT_NEAR(r.distance, 1.5, dtol(1.5));
  // flat polytope (a square) vs a point above and in its plane
  ConvexPolytope<double> sq;
  for (const V& p : {V(0, 0, 0), V(1, 0, 0), V(1, 1, 0), V(0, 1, 0)}) ASSERT_EQ(sq.push(p), dz::Status::Ok);
  r = dz::gjk_distance<double>(sq, Point<double>{V(0.3, 0.6, 0.25)});
  ASSERT_EQ(r.status, GjkStatus::Separated);
  EXPECT_NEAR(r.distance, 0.25, dtol(0.25));
  EXPECT_TRUE(dz::gjk_distance<double>(sq, Point<double>{V(0.3, 0.6, 0.0)}).collides());
  r = dz::gjk_distance<double>(sq, Point<double>{V(1.5, 0.5, 0.0)});
  ASSERT_EQ(r.status, GjkStatus::Separated);
  EXPECT_NEAR(r.distance, 0.5, dtol(0.5));
  // degenerate triangle (collinear) vs sphere
  const Triangle<double> t{{V(0, 0, 0), V(1, 0, 0), V(2, 0, 0)}};
  r = dz::gjk_distance<double>(t, Sphere<double>{V(1.5, 1.0, 0), 0.5});
  ASSERT_EQ(r.status, GjkStatus::Separated);
  EXPECT_NEAR(r.distance, 0.5, dtol(0.5));
  // DZ with zero radii is a segment; one ball containing the other is a sphere
  DangerZone<double> z;
  z.o_b = V(1, 0, 0);
  r = dz::gjk_distance<double>(z, Point<double>{V(0.5, 0.2, 0)});
  ASSERT_EQ(r.status, GjkStatus::Separated);
  EXPECT_NEAR(r.distance, 0.2, dtol(0.2));
  z.R_a = 2.0;
  r = dz::gjk_distance<double>(z, Point<double>{V(0, 2.5, 0)});
  ASSERT_EQ(r.status, GjkStatus::Separated);
  EXPECT_NEAR(r.distance, 0.5, dtol(0.5));
}

// The packed vertex-list scan GJK uses is checked in tests/gjk/test_packed_support.cpp.

TEST(Gjk, FloatMatchesDouble) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  constexpr double kConv = 1e-6, kL = 2.6, kRoundings = 8.0;
  const double band = std::sqrt(kRoundings * double(std::numeric_limits<float>::epsilon())) * kL;
  int checked = 0, colliding = 0, false_alarms = 0;
  double worst_alarm = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const V a0 = draw3(u, rng), a1 = draw3(u, rng);
    const V bc = draw3(u, rng) * 1.5;
    const Capsule<double> a{a0, a1, 0.2};
    const Sphere<double> b{bc, 0.3};
    const Capsule<float> af{a.a.cast<float>(), a.b.cast<float>(), 0.2f};
    const Sphere<float> bf{b.c.cast<float>(), 0.3f};
    const double sd = ref::signed_dist(ref::ssv(a), ref::ssv(b));
    const auto rf = dz::gjk_distance<float>(af, bf);
    if (sd < -(double(kTf) + kConv)) {  // overlap beyond the touch tolerance
      ASSERT_TRUE(rf.collides()) << i << " sd " << sd;
      ++colliding;
    } else if (!rf.collides()) {
      EXPECT_LE(double(rf.lower_bound), std::fmax(sd, 0.0) + kConv) << i;  // lb >= 0 (clamped)
      if (sd > double(kTf) + kConv) {
        EXPECT_NEAR(double(rf.distance), sd, double(kTf) + 1e-5 * sd + kConv) << i;
        ++checked;
      }
    } else if (sd > double(kTf) + kConv) {  // separated but read as a collision (false alarm)
      EXPECT_EQ(rf.status, GjkStatus::Degenerate) << i << " sd " << sd;
      EXPECT_LE(sd, band) << i << " status " << int(rf.status) << " it " << rf.iterations;
      ++false_alarms;
      worst_alarm = std::fmax(worst_alarm, sd);
    }
  }
  std::printf("float vs double: %d separated checked, %d colliding, %d false alarms (Degenerate, "
              "largest gap %.3g m, band %.3g m)\n", checked, colliding, false_alarms, worst_alarm,
              band);
  EXPECT_GT(checked, 300);
  EXPECT_GT(colliding, 100);  // the safety branch is exercised (186 measured)
  EXPECT_LE(false_alarms, 3000 / 200);  // rare: the band is thin compared with the scene
}

}  // namespace
