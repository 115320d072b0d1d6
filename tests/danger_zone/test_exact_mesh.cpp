// Representation (c): topology, containment of the exact zone (winding number of points ON the
// zone against the closed mesh) over >= 10^4 random states, the outward bound of every checked
// vertex, degenerate cases, fail-safe inputs.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <vector>
#include <utility>

#include "dz_test_util.hpp"
#include "safety/danger_zone/exact_mesh.hpp"

namespace {

using dzt::V3;
using Mesh = dz::ExactMeshDefault<double>;

TEST(ExactMesh, SizesAndTopology) {
  EXPECT_EQ(Mesh::kVertices, 2u + 20u * (2u * 6u + 8u));  // N3 (2 N1 + N2) + 2 poles
  EXPECT_EQ(Mesh::kTriangles, 800u);
  const auto& tri = Mesh::triangles();
  std::map<std::pair<int, int>, int> directed;
  for (std::size_t f = 0; f < Mesh::kTriangles; ++f)
    for (int k = 0; k < 3; ++k) directed[{tri[f][k], tri[f][(k + 1) % 3]}]++;
  for (const auto& kv : directed) {
    EXPECT_EQ(kv.second, 1);
    EXPECT_EQ(directed.count({kv.first.second, kv.first.first}), 1u);
  }
}

// Points ON the exact zone: the eq. (13) envelope (the critical, outermost points), the two
// poles, and random points on spheres B(o_s, R_s).
std::vector<V3> points_on_zone(const dzt::Case& c, std::mt19937_64& g, int n_random) {
  std::vector<V3> pts;
  dz::ExactDz<double> e;
  if (dz::make_exact_dz(c.link, c.Tb, c.delta, e) != dz::Status::Ok) return pts;
  const V3 d = e.o_b - e.o_a;
  const V3 n = e.L > 1e-9 ? V3(d / e.L) : V3::UnitZ();
  const dz::LocalFrame<double> f = dz::local_frame<double>(n);
  std::uniform_real_distribution<double> u01(0, 1);
  if (e.envelope_valid() && e.L > 1e-9) {
    for (int k = 0; k < 4; ++k) {
      const double s = u01(g), th = 2 * dz::kPi<double> * u01(g);
      double x, y;
      e.envelope(s, x, y);
      pts.push_back(e.o_a + x * n + y * (std::cos(th) * f.s + std::sin(th) * f.t));
    }
  }
  pts.push_back(dzt::o_s(c, 0) - dzt::R_s(c, 0) * n);
  pts.push_back(dzt::o_s(c, 1) + dzt::R_s(c, 1) * n);
  for (int k = 0; k < n_random; ++k) {
    const double s = u01(g);
    pts.push_back(dzt::o_s(c, s) + dzt::R_s(c, s) * dzt::rand_unit(g));
  }
  return pts;
}

TEST(ExactMesh, ContainsTheExactZoneAndStaysWithinItsBound) {
  std::mt19937_64 g(31);
  Mesh m;
  int n_states = dzt::scaled(10000), wn_points = 0, vertex_checks = 0;
  double worst_wn = 2, worst_ratio = 0, mean_rel_bound = 0;
  int n_rel = 0;
  for (int i = 0; i < n_states; ++i) {
    const dzt::Case c = dzt::random_case(g);
    dz::DangerZone<double> z;
    ASSERT_EQ(dz::make_danger_zone(c.link, c.Tb, c.delta, z), dz::Status::Ok);
    ASSERT_EQ(m.build(z, c.link, c.Tb, c.delta), dz::Status::Ok) << i;
    const double rmax = std::fmax(z.R_a, z.R_b);
    if (rmax == 0.0) continue;  // zero velocity: zero-volume mesh, tested separately
    // (1) every point on the exact zone is inside the closed mesh
    for (const V3& p : points_on_zone(c, g, 6)) {
      const double wn = dzt::winding_number(m, p);
      ASSERT_GT(wn, 0.5) << "state " << i << " kind " << c.kind;
      worst_wn = std::fmin(worst_wn, wn);
      ++wn_points;
    }
    // (2) vertices are at most outward_bound outside the exact zone (both poles + 30 random)
    dz::ExactDz<double> e;
    ASSERT_EQ(dz::make_exact_dz(c.link, c.Tb, c.delta, e), dz::Status::Ok);
    std::uniform_int_distribution<std::size_t> pick(1, Mesh::kVertices - 2);
    for (int k = 0; k < 32; ++k) {
      const std::size_t v = k == 0 ? 0 : k == 1 ? Mesh::kVertices - 1 : pick(g);
      dz::DzDistance<double> d;
      ASSERT_EQ(dz::exact_dz_distance(e, m.vertex[v], d), dz::Status::Ok);
      ASSERT_LE(d.upper, m.outward_bound() + 1e-9) << "state " << i << " vertex " << v;
      ASSERT_LE(e.membership(m.vertex[v]), 1e-12) << "vertex strictly inside the exact zone";
      if (m.outward_bound() > 0) worst_ratio = std::fmax(worst_ratio, d.upper / m.outward_bound());
      ++vertex_checks;
    }
    if (rmax > 0.01) { mean_rel_bound += m.outward_bound() / rmax; ++n_rel; }
  }
  std::printf("  %d points on the zone: min winding number %.6f; %d vertices: max dist/bound %.3f;"
              " mean outward_bound / max(R) = %.4f\n",
              wn_points, worst_wn, vertex_checks, worst_ratio, mean_rel_bound / n_rel);
  EXPECT_GT(worst_ratio, 0.3);  // the documented bound is not vacuous
}

// A containment check that does not trust the mesh's own structure: points slightly OUTSIDE the
// mesh (beyond outward_bound of the zone) must have winding number 0, i.e. the mesh is not huge.
TEST(ExactMesh, FarPointsAreOutside) {
  std::mt19937_64 g(32);
  Mesh m;
  int checked = 0;
  for (int i = 0; i < dzt::scaled(500); ++i) {
    const dzt::Case c = dzt::random_case(g);
    dz::DangerZone<double> z;
    ASSERT_EQ(dz::make_danger_zone(c.link, c.Tb, c.delta, z), dz::Status::Ok);
    ASSERT_EQ(m.build(z, c.link, c.Tb, c.delta), dz::Status::Ok);
    dz::ExactDz<double> e;
    ASSERT_EQ(dz::make_exact_dz(c.link, c.Tb, c.delta, e), dz::Status::Ok);
    for (int k = 0; k < 10; ++k) {
      const V3 p = 0.5 * (z.o_a + z.o_b) + dzt::rand_in_ball(g, 0.5 * e.L + z.R_a + z.R_b + 0.1);
      dz::DzDistance<double> d;
      ASSERT_EQ(dz::exact_dz_distance(e, p, d), dz::Status::Ok);
      if (d.lower > 2 * m.outward_bound() + 1e-6) {
        EXPECT_LT(dzt::winding_number(m, p), 0.5) << i;
        ++checked;
      }
    }
  }
  // The check must fire: the points are drawn in a ball around the zone, most of them outside
  // (measured: 4754 of 5000 in Release); at least half must be checked.
  std::printf("  %d of %d points beyond 2 outward_bound checked\n", checked, 10 * dzt::scaled(500));
  EXPECT_GT(checked, 10 * dzt::scaled(500) / 2);
}

TEST(ExactMesh, ZeroVelocityCollapsesOntoTheSegment) {
  dz::LinkState<double> l;
  l.r_a = V3(0.1, 0.2, 0.3);
  l.r_b = V3(0.7, -0.1, 0.2);
  dz::DangerZone<double> z;
  ASSERT_EQ(dz::make_danger_zone(l, 0.3, 1.0, z), dz::Status::Ok);
  Mesh m;
  ASSERT_EQ(m.build(z, l, 0.3, 1.0), dz::Status::Ok);
  const V3 d = l.r_b - l.r_a;
  for (std::size_t i = 0; i < Mesh::kVertices; ++i) {
    const double t = (m.vertex[i] - l.r_a).dot(d) / d.squaredNorm();
    EXPECT_GE(t, -1e-15);
    EXPECT_LE(t, 1 + 1e-15);
    EXPECT_LT((m.vertex[i] - (l.r_a + t * d)).norm(), 1e-15);
  }
  EXPECT_EQ(m.outward_bound(), 0.0);
}

TEST(ExactMesh, ZeroLengthLinkIsABall) {
  dz::LinkState<double> l;
  l.r_a = l.r_b = V3(0.3, 0.3, 0.3);
  l.v_a = l.v_b = V3(0.5, -1.0, 0.2);
  dz::DangerZone<double> z;
  ASSERT_EQ(dz::make_danger_zone(l, 0.3, 1.0, z), dz::Status::Ok);
  Mesh m;
  ASSERT_EQ(m.build(z, l, 0.3, 1.0), dz::Status::Ok);
  for (std::size_t i = 0; i < Mesh::kVertices; ++i) {
    const double r = (m.vertex[i] - z.o_a).norm();
    EXPECT_GE(r, z.R_a);
    EXPECT_LE(r, z.R_a + m.outward_bound() + 1e-12);
  }
  EXPECT_LT(m.outward_bound(), 0.05 * z.R_a);
  std::mt19937_64 g(3);
  for (int k = 0; k < 200; ++k)
    EXPECT_GT(dzt::winding_number(m, z.o_a + z.R_a * dzt::rand_unit(g)), 0.5);
}

TEST(ExactMesh, OneBallContainingTheOther) {
  dz::LinkState<double> l;  // eq. 13 breaks: |dR/ds| >= L
  l.r_a = V3(0, 0, 0.3);
  l.r_b = V3(0, 0, 0);
  l.v_a = V3(0, 0.1, 0);
  l.v_b = V3(0, 0, 3.0);
  dz::DangerZone<double> z;
  ASSERT_EQ(dz::make_danger_zone(l, 0.4, 1.0, z), dz::Status::Ok);
  ASSERT_TRUE(z.one_ball_contains_other());
  Mesh m;
  ASSERT_EQ(m.build(z, l, 0.4, 1.0), dz::Status::Ok);
  for (std::size_t i = 0; i < Mesh::kVertices; ++i) {
    const double r = (m.vertex[i] - z.o_b).norm();
    EXPECT_GE(r, z.R_b);
    EXPECT_LE(r, z.R_b + m.outward_bound() + 1e-12);
  }
  std::mt19937_64 g(4);
  for (int k = 0; k < 200; ++k)
    EXPECT_GT(dzt::winding_number(m, z.o_b + z.R_b * dzt::rand_unit(g)), 0.5);
}

TEST(ExactMesh, TwoIntersectingBallsWhenEq13Breaks) {
  dzt::Case c;  // zero-length link with different end velocities: C = L^2, DZ = B_a U B_b
  c.link.r_a = c.link.r_b = V3(0, 0, 0);
  c.link.v_a = V3(1, 0, 0);
  c.link.v_b = V3(-1, 0.5, 0);
  c.Tb = 0.4;
  dz::DangerZone<double> z;
  ASSERT_EQ(dz::make_danger_zone(c.link, c.Tb, 1.0, z), dz::Status::Ok);
  Mesh m;
  ASSERT_EQ(m.build(z, c.link, c.Tb, 1.0), dz::Status::Ok);
  std::mt19937_64 g(5);
  for (int k = 0; k < 300; ++k) {
    const double s = (k % 11) / 10.0;
    EXPECT_GT(dzt::winding_number(m, dzt::o_s(c, s) + dzt::R_s(c, s) * dzt::rand_unit(g)), 0.5);
  }
}

TEST(ExactMesh, AxisParallelToX) {
  dz::LinkState<double> l;
  l.r_a = V3(0.1, 0.1, 0.1);
  l.r_b = V3(0.9, 0.1, 0.1);
  l.v_a = l.v_b = V3(0, 1.0, -0.5);  // translation: o_b - o_a parallel to x
  dz::DangerZone<double> z;
  ASSERT_EQ(dz::make_danger_zone(l, 0.3, 1.0, z), dz::Status::Ok);
  Mesh m;
  ASSERT_EQ(m.build(z, l, 0.3, 1.0), dz::Status::Ok);
  for (std::size_t i = 0; i < Mesh::kVertices; ++i) EXPECT_TRUE(dz::is_finite(m.vertex[i]));
  EXPECT_GT(dzt::mesh_volume(m), 0.0);
}

TEST(ExactMesh, NonFiniteAndInconsistentInputsAreErrors) {
  dz::LinkState<double> l;
  l.r_b = V3(1, 0, 0);
  l.v_b = V3(0, 1, 0);
  dz::DangerZone<double> z;
  ASSERT_EQ(dz::make_danger_zone(l, 0.3, 1.0, z), dz::Status::Ok);
  Mesh m;
  ASSERT_EQ(m.build(z, l, 0.3, 1.0), dz::Status::Ok);
  dz::LinkState<double> bad = l;
  bad.r_a.x() = std::nan("");
  EXPECT_EQ(m.build(z, bad, 0.3, 1.0), dz::Status::NonFinite);
  EXPECT_FALSE(m.built());
  EXPECT_EQ(m.build(z, l, HUGE_VAL, 1.0), dz::Status::NonFinite);
  EXPECT_EQ(m.build(z, l, 0.3, 2.0), dz::Status::OutOfRange);
  dz::DangerZone<double> zb = z;
  zb.R_b = std::nan("");
  EXPECT_EQ(m.build(zb, l, 0.3, 1.0), dz::Status::NonFinite);
  EXPECT_EQ(m.build(z, l, 0.2, 1.0), dz::Status::InvalidArgument);  // z is of another Tb
}

TEST(ExactMesh, FloatBuildIsConservative) {
  std::mt19937_64 g(33);
  dz::ExactMeshDefault<float> m;
  for (int i = 0; i < dzt::scaled(800); ++i) {
    const dzt::Case c = dzt::random_case(g);
    dz::LinkState<float> lf;
    lf.r_a = c.link.r_a.cast<float>();
    lf.r_b = c.link.r_b.cast<float>();
    lf.v_a = c.link.v_a.cast<float>();
    lf.v_b = c.link.v_b.cast<float>();
    const float Tb = static_cast<float>(c.Tb), delta = static_cast<float>(c.delta);
    dz::DangerZone<float> z;
    ASSERT_EQ(dz::make_danger_zone(lf, Tb, delta, z), dz::Status::Ok);
    ASSERT_EQ(m.build(z, lf, Tb, delta), dz::Status::Ok);
    if (std::fmax(z.R_a, z.R_b) < 1e-3f) continue;
    // the zone of the float state, evaluated in double
    dzt::Case cf = c;
    cf.link.r_a = lf.r_a.cast<double>();
    cf.link.r_b = lf.r_b.cast<double>();
    cf.link.v_a = lf.v_a.cast<double>();
    cf.link.v_b = lf.v_b.cast<double>();
    cf.Tb = double(Tb);
    cf.delta = double(delta);
    for (const V3& p : points_on_zone(cf, g, 2)) EXPECT_GT(dzt::winding_number(m, p), 0.5) << i;
  }
}

}  // namespace
