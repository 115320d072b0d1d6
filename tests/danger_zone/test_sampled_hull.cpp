// Representation (b): topology, conservativeness (contains the round cone and every point of the
// exact zone) over >= 10^4 random link states, tightness, degenerate cases, fail-safe inputs.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <utility>

#include "dz_test_util.hpp"
#include "safety/danger_zone/sampled_hull.hpp"

namespace {

using dzt::V3;

template <class Hull>
void check_topology() {
  const auto& tri = Hull::triangles();
  std::map<std::pair<int, int>, int> directed;
  for (std::size_t f = 0; f < Hull::kTriangles; ++f) {
    for (int e = 0; e < 3; ++e) {
      const int a = tri[f][e], b = tri[f][(e + 1) % 3];
      ASSERT_LT(static_cast<std::size_t>(a), Hull::kVertices);
      ASSERT_NE(a, b);
      directed[{a, b}]++;
    }
  }
  // Closed and consistently oriented: every directed edge once, its reverse once.
  for (const auto& kv : directed) {
    EXPECT_EQ(kv.second, 1);
    EXPECT_EQ(directed.count({kv.first.second, kv.first.first}), 1u);
  }
  const long V = static_cast<long>(Hull::kVertices), F = static_cast<long>(Hull::kTriangles);
  const long E = static_cast<long>(directed.size()) / 2;
  EXPECT_EQ(V - E + F, 2);  // sphere
}

TEST(SampledHull, SizesMatchThePaper) {
  EXPECT_EQ(dz::SampledHull200<double>::kVertices, 202u);
  EXPECT_EQ(dz::SampledHull200<double>::kTriangles, 400u);
  EXPECT_EQ(dz::SampledHull435<double>::kVertices, 434u);
  EXPECT_EQ(dz::SampledHull435<double>::kTriangles, 864u);
}

TEST(SampledHull, TopologyIsClosedOrientedSphere) {
  check_topology<dz::SampledHull200<double>>();
  check_topology<dz::SampledHull435<double>>();
  check_topology<dz::SampledHull<double, 2, 6>>();
}

TEST(SampledHull, OutwardOrientation) {
  dz::DangerZone<double> z;
  z.o_a = V3(0.1, 0.2, 0.3);
  z.o_b = V3(0.9, -0.2, 0.5);
  z.R_a = 0.2;
  z.R_b = 0.35;
  dz::SampledHull200<double> h;
  ASSERT_EQ(h.build(z), dz::Status::Ok);
  EXPECT_GT(dzt::mesh_volume(h), 0.0);
}

// Containment property for one hull type over many states. Returns the largest relative
// excess (h_V - h_cone) / outward_bound seen, to show the bound is tight but respected.
template <class Hull>
void containment_study(int n_states, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  Hull h;
  double worst_deficit = 1, worst_excess_ratio = 0;
  int kinds[dzt::kKinds] = {};
  for (int i = 0; i < n_states; ++i) {
    const dzt::Case c = dzt::random_case(g);
    kinds[c.kind]++;
    dz::DangerZone<double> z;
    ASSERT_EQ(dz::make_danger_zone(c.link, c.Tb, c.delta, z), dz::Status::Ok);
    ASSERT_EQ(h.build(z), dz::Status::Ok);
    const double scale = z.o_a.norm() + z.o_b.norm() + z.R_a + z.R_b;
    const double tol = 1e-12 * scale;
    // (1) support functions: h_V >= h_cone everywhere (P contains the round cone) and
    //     h_V <= h_cone + outward_bound (tightness).
    for (int k = 0; k < 96; ++k) {
      const V3 u = dzt::rand_unit(g);
      const double hv = dzt::support_value(h, u), hc = dzt::h_round_cone(z, u);
      ASSERT_GE(hv, hc - tol) << "state " << i << " kind " << c.kind;
      ASSERT_LE(hv, hc + h.outward_bound() + tol) << "state " << i;
      if (std::fmax(z.R_a, z.R_b) > 0.01) {
        worst_excess_ratio = std::fmax(worst_excess_ratio, (hv - hc) / h.outward_bound());
        worst_deficit = std::fmin(worst_deficit, (hv - hc) / h.outward_bound());
      }
    }
    // (2) points ON the exact zone (spheres B(o_s, R_s)) are inside (a) and (b): tested along
    //     their own outward normal w and along random directions.
    for (int k = 0; k < 12; ++k) {
      const double s = k / 11.0;
      const V3 os = dzt::o_s(c, s);
      const double rs = dzt::R_s(c, s);
      for (int m = 0; m < 6; ++m) {
        const V3 w = dzt::rand_unit(g);
        const V3 x = os + rs * w;
        const V3 d = m < 3 ? w : dzt::rand_unit(g);
        ASSERT_LE(d.dot(x), dzt::h_round_cone(z, d) + tol) << "(a) state " << i;
        ASSERT_LE(d.dot(x), dzt::support_value(h, d) + tol) << "(b) state " << i;
      }
    }
    // (3) every 10th state: the triangle list is the facet list of a CONVEX polytope (all
    //     vertices behind every face plane), and points on the exact zone pass the half-space
    //     test against every face plane.
    if (i % 10 == 0) {
      V3 on_zone[16];
      for (int k = 0; k < 16; ++k) {
        const double sk = k / 15.0;
        on_zone[k] = dzt::o_s(c, sk) + dzt::R_s(c, sk) * dzt::rand_unit(g);
      }
      const auto& tri = Hull::triangles();
      for (std::size_t f = 0; f < Hull::kTriangles; ++f) {
        const V3 a = h.vertex[tri[f][0]], b = h.vertex[tri[f][1]], e = h.vertex[tri[f][2]];
        V3 nf = (b - a).cross(e - a);
        const double nl = nf.norm();
        if (nl <= 1e-14 * scale * scale) continue;  // collapsed (R = 0) face
        nf /= nl;
        for (std::size_t v = 0; v < Hull::kVertices; ++v)
          ASSERT_LE(nf.dot(h.vertex[v] - a), 1e-9 * scale) << "reflex edge, state " << i;
        for (const V3& x : on_zone) ASSERT_LE(nf.dot(x - a), tol) << "half-space, state " << i;
      }
    }
    // (4) bounding sphere and centre.
    const auto bs = h.bounding_sphere();
    for (std::size_t v = 0; v < Hull::kVertices; ++v)
      ASSERT_LE((h.vertex[v] - bs.c).norm(), bs.r + tol);
    ASSERT_LE(dzt::support_value(h, V3::UnitX()), bs.c.x() + bs.r + tol);
  }
  for (int k = 0; k < dzt::kKinds; ++k) EXPECT_GT(kinds[k], 0) << "kind " << k << " untested";
  std::printf("  %d states, V=%zu: (h_V - h_cone)/bound in [%.2e, %.4f]\n",
              n_states, Hull::kVertices, worst_deficit, worst_excess_ratio);
  EXPECT_GT(worst_excess_ratio, 0.3);  // the bound is not grossly loose
  EXPECT_GE(worst_deficit, 0.0);
}

TEST(SampledHull, ContainsRoundConeAndExactZone200) {
  containment_study<dz::SampledHull200<double>>(dzt::scaled(12000), 11);
}
TEST(SampledHull, ContainsRoundConeAndExactZone435) {
  containment_study<dz::SampledHull435<double>>(dzt::scaled(10000), 12);
}
TEST(SampledHull, ContainsRoundConeCoarse) {  // the bound must hold at any resolution
  containment_study<dz::SampledHull<double, 2, 6>>(dzt::scaled(10000), 13);
}

TEST(SampledHull, CircumscriptionFactorValues) {
  dz::DangerZone<double> z;
  z.o_b = V3(1, 0, 0);
  z.R_a = z.R_b = 0.2;  // phi = 0: dlat = 18 deg, dlon = 18 deg
  dz::SampledHull200<double> h;
  ASSERT_EQ(h.build(z), dz::Status::Ok);
  const double expect = 1.0 / (2.0 * std::cos(9.0 * dz::kPi<double> / 180.0) - 1.0);
  EXPECT_NEAR(h.rho_a(), expect, 1e-12);
  EXPECT_NEAR(h.rho_b(), expect, 1e-12);
  EXPECT_GE(dz::SampledHull200<double>::worst_case_rho(), h.rho_a());
  std::printf("  rho(phi=0): 200 -> %.5f, 435 -> %.5f; worst case 200 -> %.5f\n", h.rho_a(),
              [&] { dz::SampledHull435<double> k; (void)k.build(z); return k.rho_a(); }(),
              dz::SampledHull200<double>::worst_case_rho());
}

// Tangency latitude: with R_a > R_b the hull touches ball a beyond its equator (latitude phi,
// sin(phi) = 0.7 here), and cap a must reach the tangency circle: a sweep of all latitudes,
// in particular those between the equator and phi (which hemispherical caps miss).
TEST(SampledHull, CapsExtendToTheTangencyCircle) {
  dz::DangerZone<double> z;
  z.o_b = V3(0, 0, 1);
  z.R_a = 0.8;
  z.R_b = 0.1;
  dz::SampledHull200<double> h;
  ASSERT_EQ(h.build(z), dz::Status::Ok);
  for (int i = -90; i <= 90; ++i) {
    const double lat = i * dz::kPi<double> / 180.0;
    for (int j = 0; j < 360; j += 3) {
      const double th = j * dz::kPi<double> / 180.0;
      const V3 u(std::cos(lat) * std::cos(th), std::cos(lat) * std::sin(th), std::sin(lat));
      ASSERT_GE(dzt::support_value(h, u), dzt::h_round_cone(z, u) - 1e-14) << i << " " << j;
    }
  }
}

TEST(SampledHull, ZeroVelocityCollapsesToTheSegment) {
  dz::LinkState<double> l;
  l.r_a = V3(0.1, 0.2, 0.3);
  l.r_b = V3(-0.4, 0.5, 0.9);
  dz::DangerZone<double> z;
  ASSERT_EQ(dz::make_danger_zone(l, 0.3, 1.0, z), dz::Status::Ok);
  dz::SampledHull200<double> h;
  ASSERT_EQ(h.build(z), dz::Status::Ok);
  for (std::size_t i = 0; i < h.kVertices; ++i) {
    const bool at_a = h.vertex[i] == l.r_a, at_b = h.vertex[i] == l.r_b;
    EXPECT_TRUE(at_a || at_b) << i;
  }
  EXPECT_EQ(h.vertex[0], l.r_a);
  EXPECT_EQ(h.vertex[h.kVertices - 1], l.r_b);
  EXPECT_EQ(h.outward_bound(), 0.0);
}

TEST(SampledHull, ZeroLengthLinkIsOneBall) {
  dz::LinkState<double> l;
  l.r_a = l.r_b = V3(0.3, -0.2, 0.7);
  l.v_a = l.v_b = V3(1.0, 0.5, -0.2);
  dz::DangerZone<double> z;
  ASSERT_EQ(dz::make_danger_zone(l, 0.3, 1.0, z), dz::Status::Ok);
  dz::SampledHull200<double> h;
  ASSERT_EQ(h.build(z), dz::Status::Ok);
  for (std::size_t i = 0; i < h.kVertices; ++i) {
    const double r = (h.vertex[i] - z.o_a).norm();
    EXPECT_GE(r, z.R_a);
    EXPECT_LE(r, z.R_a * h.rho_a() * (1 + 1e-12) + 1e-12);
  }
  // zero-length AND zero velocity: every vertex is the point itself
  l.v_a = l.v_b = V3::Zero();
  ASSERT_EQ(dz::make_danger_zone(l, 0.3, 1.0, z), dz::Status::Ok);
  ASSERT_EQ(h.build(z), dz::Status::Ok);
  for (std::size_t i = 0; i < h.kVertices; ++i) EXPECT_EQ(h.vertex[i], l.r_a);
}

TEST(SampledHull, OneBallContainingTheOtherSamplesTheBigBall) {
  dz::DangerZone<double> z;
  z.o_a = V3(0, 0, 0);
  z.o_b = V3(0.05, 0.02, 0);
  z.R_a = 0.01;
  z.R_b = 0.5;  // B_b contains B_a
  dz::SampledHull200<double> h;
  ASSERT_EQ(h.build(z), dz::Status::Ok);
  for (std::size_t i = 0; i < h.kVertices; ++i) {
    const double r = (h.vertex[i] - z.o_b).norm();
    EXPECT_GE(r, z.R_b);
    EXPECT_LE(r, z.R_b * 1.05);
  }
  for (int k = 0; k < 500; ++k) {
    std::mt19937_64 g(static_cast<std::uint64_t>(k));
    const V3 u = dzt::rand_unit(g);
    EXPECT_GE(dzt::support_value(h, u), dzt::h_round_cone(z, u) - 1e-14);
  }
}

TEST(SampledHull, AxisParallelToX) {
  for (double sign : {1.0, -1.0}) {
    dz::DangerZone<double> z;
    z.o_a = V3(0.2, 0.1, 0.1);
    z.o_b = z.o_a + V3(sign * 0.7, 0, 0);
    z.R_a = 0.1;
    z.R_b = 0.25;
    const dz::LocalFrame<double> f = dz::local_frame<double>(V3(sign, 0, 0));
    EXPECT_NEAR(f.s.norm(), 1.0, 1e-15);
    EXPECT_NEAR(f.s.dot(f.n), 0.0, 1e-15);
    EXPECT_NEAR(f.t.dot(f.s), 0.0, 1e-15);
    EXPECT_NEAR(f.s.y(), 1.0, 1e-15);  // line 10: fell back to e_y
    dz::SampledHull200<double> h;
    ASSERT_EQ(h.build(z), dz::Status::Ok);
    for (std::size_t i = 0; i < h.kVertices; ++i) EXPECT_TRUE(dz::is_finite(h.vertex[i]));
    std::mt19937_64 g(5);
    for (int k = 0; k < 500; ++k) {
      const V3 u = dzt::rand_unit(g);
      EXPECT_GE(dzt::support_value(h, u), dzt::h_round_cone(z, u) - 1e-14);
    }
    EXPECT_GT(dzt::mesh_volume(h), 0.0);
  }
}

TEST(SampledHull, NonFiniteInputIsAnError) {
  dz::SampledHull200<double> h;
  dz::DangerZone<double> z;
  z.o_b = V3(1, 0, 0);
  z.R_a = 0.1;
  z.R_b = 0.1;
  ASSERT_EQ(h.build(z), dz::Status::Ok);
  EXPECT_TRUE(h.built());
  for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    dz::DangerZone<double> b = z;
    b.o_a.y() = bad;
    EXPECT_EQ(h.build(b), dz::Status::NonFinite);
    EXPECT_FALSE(h.built());
    b = z;
    b.R_b = bad;
    EXPECT_NE(h.build(b), dz::Status::Ok);
    dz::LinkState<double> l;
    l.v_b.x() = bad;
    dz::DangerZone<double> out;
    EXPECT_EQ(dz::make_danger_zone(l, 0.2, 1.0, out), dz::Status::NonFinite);
  }
  dz::DangerZone<double> neg = z;
  neg.R_a = -0.1;
  EXPECT_EQ(h.build(neg), dz::Status::OutOfRange);
  dz::DangerZone<double> huge = z;  // finite but the norm overflows
  huge.o_a = V3(1e308, 1e308, 0);
  huge.o_b = V3(-1e308, -1e308, 0);
  EXPECT_EQ(h.build(huge), dz::Status::NonFinite);
}

// The float instantiation is conservative too (within float rounding of the input itself).
TEST(SampledHull, FloatIsConservative) {
  std::mt19937_64 g(99);
  dz::SampledHull200<float> h;
  for (int i = 0; i < dzt::scaled(3000); ++i) {
    const dzt::Case c = dzt::random_case(g);
    dz::DangerZone<double> zd;
    ASSERT_EQ(dz::make_danger_zone(c.link, c.Tb, c.delta, zd), dz::Status::Ok);
    dz::DangerZone<float> zf;
    zf.o_a = zd.o_a.cast<float>();
    zf.o_b = zd.o_b.cast<float>();
    zf.R_a = static_cast<float>(zd.R_a);
    zf.R_b = static_cast<float>(zd.R_b);
    ASSERT_EQ(h.build(zf), dz::Status::Ok);
    // the float zone itself differs from the double one by ~1 ulp of its coordinates
    const double tol = 4e-7 * (zd.o_a.norm() + zd.o_b.norm() + zd.R_a + zd.R_b);
    for (int k = 0; k < 64; ++k) {
      const V3 u = dzt::rand_unit(g);
      ASSERT_GE(dzt::support_value(h, u), dzt::h_round_cone(zd, u) - tol) << i;
    }
  }
}

}  // namespace
