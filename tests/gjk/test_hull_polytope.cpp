// Precomputed hull topology and the climbing support (safety/geometry/orient3d.hpp,
// hull_topology.hpp, hull_polytope.hpp):
//  * orient3d_sign is never wrong where it answers (exact integer determinants);
//  * the builder accepts point sets in strictly general position (interior points allowed) and
//    refuses coplanar, duplicate, collinear and non-finite ones;
//  * the climb returns the exact maximiser or the scan's vertex, bit-identical to the scan at
//    near ties (face normals, edge-perpendicular directions) and for NaN directions;
//  * GJK through the climbing support gives the same verdicts as through ConvexPolytope.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>

#include "safety/danger_zone/danger_zone.hpp"
#include "safety/geometry/hull_polytope.hpp"
#include "safety/geometry/orient3d.hpp"
#include "safety/geometry/shapes.hpp"
#include "safety/gjk/gjk.hpp"

namespace {

template <class S>
using V = dz::Vec3<S>;
using Ws = dz::HullBuildWorkspace<dz::kMaxPolytopeVertices>;

V<double> gauss3(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  const double x = g(rng);
  const double y = g(rng);
  const double z = g(rng);
  return V<double>(x, y, z);
}

// n points on a random ellipsoid (all extreme), as in tests/bench/bench_gjk.cpp.
template <class S>
dz::ConvexPolytope<S> ellipsoid(std::size_t n, std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const V<double> ax = gauss3(rng).normalized(), ay = ax.unitOrthogonal(), az = ax.cross(ay);
  const double ex = 0.05 + 0.2 * u(rng);
  const double ey = 0.05 + 0.2 * u(rng);
  const double ez = 0.05 + 0.2 * u(rng);
  const double cx = 4.0 * u(rng) - 2.0;
  const double cy = 4.0 * u(rng) - 2.0;
  const double cz = 4.0 * u(rng) - 2.0;
  const V<double> c(cx, cy, cz);
  dz::ConvexPolytope<S> p;
  for (std::size_t i = 0; i < n; ++i) {
    const V<double> e = gauss3(rng).normalized();
    const V<double> x = c + scale * (ex * e.x() * ax + ey * e.y() * ay + ez * e.z() * az);
    EXPECT_EQ(p.push(x.cast<S>()), dz::Status::Ok);
  }
  return p;
}

std::int64_t det_exact_sign(const std::int64_t* a, const std::int64_t* b, const std::int64_t* c,
                            const std::int64_t* p) {
  using W = __int128;
  const W ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const W vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  const W wx = p[0] - a[0], wy = p[1] - a[1], wz = p[2] - a[2];
  const W d = (uy * vz - uz * vy) * wx + (uz * vx - ux * vz) * wy + (ux * vy - uy * vx) * wz;
  return d > 0 ? 1 : (d < 0 ? -1 : 0);
}

TEST(Orient3d, NeverWrongOnNearDegenerateIntegerPoints) {
  std::mt19937 rng(7u);
  std::uniform_int_distribution<std::int64_t> big(-(std::int64_t(1) << 26), std::int64_t(1) << 26);
  std::uniform_int_distribution<int> small(-2, 2);
  int answered = 0, zero_exact = 0;
  for (int k = 0; k < 200000; ++k) {
    std::int64_t q[4][3];
    for (auto& r : q)
      for (auto& x : r) x = big(rng);
    // p = a + s (b - a) + t (c - a) + a tiny offset: coplanar or one unit off the plane
    const std::int64_t s = small(rng), t = small(rng);
    for (int i = 0; i < 3; ++i) q[3][i] = q[0][i] + s * (q[1][i] - q[0][i]) + t * (q[2][i] - q[0][i]) + small(rng) * (k % 3 == 0);
    const std::int64_t want = det_exact_sign(q[0], q[1], q[2], q[3]);
    auto dv = [&](int i) { return V<double>(double(q[i][0]), double(q[i][1]), double(q[i][2])); };
    const int got = dz::orient3d_sign(dv(0), dv(1), dv(2), dv(3));
    zero_exact += want == 0 ? 1 : 0;
    if (got != 0) {
      ++answered;
      ASSERT_EQ(got, want) << "k=" << k;
    }
  }
  EXPECT_GT(zero_exact, 10000);  // the set really holds coplanar cases
  EXPECT_GT(answered, 50000);    // and the filter answers the clear ones
  // orientation convention: +1 on the side of (b - a) x (c - a)
  EXPECT_EQ(dz::orient3d_sign(V<double>(0, 0, 0), V<double>(1, 0, 0), V<double>(0, 1, 0), V<double>(0, 0, 1)), 1);
  EXPECT_EQ(dz::orient3d_sign(V<double>(0, 0, 0), V<double>(1, 0, 0), V<double>(0, 1, 0), V<double>(0, 0, -1)), -1);
  const double q = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(dz::orient3d_sign(V<double>(0, 0, 0), V<double>(1, 0, 0), V<double>(0, 1, 0), V<double>(q, 0, 1)), 0);
}

TEST(HullTopology, EllipsoidIsAClosedSurfaceWithSymmetricAdjacency) {
  std::mt19937 rng(11u);
  auto ws = std::make_unique<Ws>();
  for (int k = 0; k < 50; ++k) {
    const auto p = ellipsoid<double>(100, rng);
    dz::HullTopology<dz::kMaxPolytopeVertices> t;
    ASSERT_EQ(dz::build_hull_topology(p.v, p.n, *ws, t), dz::Status::Ok);
    ASSERT_TRUE(t.valid);
    std::size_t arcs = 0;
    for (std::size_t i = 0; i < p.n; ++i) {
      const std::size_t deg = std::size_t(t.first[i + 1] - t.first[i]);
      EXPECT_GE(deg, 3u);  // every point of an ellipsoid is a hull vertex
      arcs += deg;
      for (std::size_t a = t.first[i]; a < t.first[i + 1]; ++a) {
        const std::size_t j = t.nbr[a];
        bool back = false;
        for (std::size_t b = t.first[j]; b < t.first[j + 1]; ++b) back = back || t.nbr[b] == i;
        EXPECT_TRUE(back) << i << "->" << j;
      }
    }
    EXPECT_EQ(arcs, 6 * p.n - 12);  // simplicial sphere: E = 3V - 6
  }
}

TEST(HullTopology, RefusesDegenerateSetsAndKeepsInteriorPointsOffTheGraph) {
  auto ws = std::make_unique<Ws>();
  dz::HullTopology<dz::kMaxPolytopeVertices> t;
  dz::ConvexPolytope<double> cube;
  for (int i = 0; i < 8; ++i) (void)cube.push(V<double>(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  EXPECT_EQ(dz::build_hull_topology(cube.v, cube.n, *ws, t), dz::Status::Degenerate);
  EXPECT_FALSE(t.valid);
  dz::ConvexPolytope<double> flat;
  for (int i = 0; i < 10; ++i) (void)flat.push(V<double>(std::cos(i), std::sin(i), 0.5));
  EXPECT_EQ(dz::build_hull_topology(flat.v, flat.n, *ws, t), dz::Status::Degenerate);
  dz::ConvexPolytope<double> line;
  for (int i = 0; i < 6; ++i) (void)line.push(V<double>(i, 2.0 * i, 0.0));
  EXPECT_EQ(dz::build_hull_topology(line.v, line.n, *ws, t), dz::Status::Degenerate);
  std::mt19937 rng(3u);
  auto dup = ellipsoid<double>(40, rng);
  (void)dup.push(dup.v[17]);
  EXPECT_EQ(dz::build_hull_topology(dup.v, dup.n, *ws, t), dz::Status::Degenerate);
  auto bad = ellipsoid<double>(40, rng);
  bad.v[5].y() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(dz::build_hull_topology(bad.v, bad.n, *ws, t), dz::Status::NonFinite);
  EXPECT_EQ(dz::build_hull_topology(cube.v, 3, *ws, t), dz::Status::InvalidArgument);
  EXPECT_FALSE(t.valid);
  // 60 hull points and 40 strictly interior ones (the same ellipsoid shrunk to 0.5)
  auto mixed = ellipsoid<double>(60, rng);
  const V<double> c = mixed.center();
  for (std::size_t i = 0; i < 40; ++i) (void)mixed.push(c + 0.5 * (mixed.v[i] - c));
  ASSERT_EQ(dz::build_hull_topology(mixed.v, mixed.n, *ws, t), dz::Status::Ok);
  for (std::size_t i = 60; i < 100; ++i) EXPECT_EQ(t.first[i + 1], t.first[i]) << i;
  EXPECT_LT(t.start, 60u);
}

template <class S>
std::size_t scan_index(const dz::HullPolytope<S>& h, const V<S>& d) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < h.size(); ++i)
    if (dz::dot3(d, h.vertex(i)) > dz::dot3(d, h.vertex(best))) best = i;
  return best;
}

template <class S>
void climb_matches_scan() {
  std::mt19937 rng(sizeof(S) == 4 ? 21u : 22u);
  auto ws = std::make_unique<Ws>();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::size_t same = 0, total = 0;
  for (int k = 0; k < 40; ++k) {
    dz::HullPolytope<S> h;
    const auto p = ellipsoid<S>(20 + std::size_t(k) * 2, rng, k % 5 == 0 ? 1e-3 : 1.0);
    ASSERT_EQ(h.build(p, *ws), dz::Status::Ok);
    ASSERT_TRUE(h.climbing());
    std::size_t hint = h.start_vertex();
    for (int q = 0; q < 2000; ++q) {
      const double mag = std::pow(10.0, 6.0 * u(rng));
      const V<S> d = (mag * gauss3(rng)).cast<S>();
      const std::size_t want = scan_index(h, d);
      const V<S> got = h.support_from(d, hint);
      ASSERT_EQ(got, h.vertex(hint));
      // never below the scan's value beyond the rounding of two dot products
      const S l1 = std::fabs(d.x()) + std::fabs(d.y()) + std::fabs(d.z());
      S m = 0;
      for (std::size_t i = 0; i < h.size(); ++i) m = std::max(m, h.vertex(i).template lpNorm<Eigen::Infinity>());
      ASSERT_GE(dz::dot3(d, got), dz::dot3(d, h.vertex(want)) - S(4) * dz::eps<S>() * l1 * m);
      same += hint == want ? 1u : 0u;
      ++total;
    }
    // Near ties: the normals of faces and directions perpendicular to edges at the top. The
    // climb must not stop at a tied vertex the scan does not pick: bit-identical to the scan.
    const auto& t = h.topology();
    for (std::size_t i = 0; i < h.size(); ++i)
      for (std::size_t a = t.first[i]; a < t.first[i + 1]; ++a) {
        const std::size_t j = t.nbr[a];
        const std::size_t l = t.nbr[a + 1 < t.first[i + 1] ? a + 1 : t.first[i]];
        const V<S> n = (h.vertex(j) - h.vertex(i)).cross(h.vertex(l) - h.vertex(i));
        for (const V<S>& d : {n, V<S>(-n)}) {
          std::size_t hh = i;
          (void)h.support_from(d, hh);
          const std::size_t want = scan_index(h, d);
          if (dz::dot3(d, h.vertex(hh)) == dz::dot3(d, h.vertex(want))) continue;  // either is the scan's value
          ASSERT_EQ(hh, want) << "vertex " << i << " edge " << j;
        }
      }
  }
  EXPECT_GT(double(same) / double(total), 0.999);
  // NaN direction: vertex 0, as the scan
  dz::HullPolytope<S> h;
  ASSERT_EQ(h.build(ellipsoid<S>(30, rng), *ws), dz::Status::Ok);
  const S q = std::numeric_limits<S>::quiet_NaN();
  EXPECT_EQ(h.support(V<S>(q, 1, 0)), h.vertex(0));
}

TEST(HullPolytope, ClimbIsTheExactMaximiserOrTheScanDouble) { climb_matches_scan<double>(); }
TEST(HullPolytope, ClimbIsTheExactMaximiserOrTheScanFloat) { climb_matches_scan<float>(); }

// Float vertices with twins a few ulps away along the surface, queried along the normal at the
// pair: the rounded d.x of a pair can be misordered. The climb's answer must then be the scan's
// vertex or the exact maximiser (products of floats are exact in double), never a third vertex.
TEST(HullPolytope, NearTwinsGiveTheScanOrTheExactMaximiser) {
  std::mt19937 rng(41u);
  auto ws = std::make_unique<Ws>();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int twins = 0, misordered = 0;
  for (int k = 0; k < 200; ++k) {
    const double r = 0.2 + 0.1 * (u(rng) + 1.0);
    const V<double> c(2.0 * u(rng), 2.0 * u(rng), 2.0 * u(rng));
    dz::ConvexPolytope<float> p;
    for (int i = 0; i < 30; ++i) {
      const V<double> e = gauss3(rng).normalized();
      const V<float> x = (c + r * e).cast<float>();
      (void)p.push(x);
      if (i >= 5) continue;  // twins for the first five: vertices (0, 1) .. (8, 9)
      const V<double> t = e.unitOrthogonal();
      const double ulps = double(1 + i % 4) * 1.2e-7 * (c.lpNorm<Eigen::Infinity>() + r);
      (void)p.push((x.cast<double>() + ulps * t).cast<float>());
    }
    dz::HullPolytope<float> h;
    if (h.build(p, *ws) != dz::Status::Ok) continue;  // a twin may be uncertifiable: skipped
    ++twins;
    for (std::size_t i = 0; i < 10; i += 2) {
      const V<double> n = (h.vertex(i).cast<double>() - c).normalized();
      for (int q = 0; q < 20; ++q) {
        const V<float> d = (n + 1e-6 * gauss3(rng)).cast<float>();
        auto exact = [&](std::size_t j) {
          const V<double> w = h.vertex(j).cast<double>();
          return (double(d.x()) * w.x() + double(d.y()) * w.y()) + double(d.z()) * w.z();
        };
        std::size_t hint = (i + 2) % h.size();
        (void)h.support_from(d, hint);
        const std::size_t scan = scan_index(h, d);
        double top = exact(0);
        for (std::size_t j = 1; j < h.size(); ++j) top = std::max(top, exact(j));
        misordered += exact(scan) < top ? 1 : 0;
        if (hint == scan) continue;
        ASSERT_GE(exact(hint), top - 1e-15) << "k=" << k << " i=" << i;
      }
    }
  }
  EXPECT_GT(twins, 20);
  EXPECT_GT(misordered, 10);  // the scan itself is misordered in some queries: the test bites
}

TEST(HullPolytope, DegenerateSetsKeepTheScanAndInvalidOnesCollide) {
  auto ws = std::make_unique<Ws>();
  dz::ConvexPolytope<double> cube;
  for (int i = 0; i < 8; ++i) (void)cube.push(V<double>(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  dz::HullPolytope<double> h;
  EXPECT_EQ(h.build(cube, *ws), dz::Status::Degenerate);
  EXPECT_TRUE(h.valid());
  EXPECT_FALSE(h.climbing());
  std::mt19937 rng(5u);
  for (int k = 0; k < 1000; ++k) {
    const V<double> d = gauss3(rng);
    EXPECT_EQ(h.support(d), cube.support(d));
  }
  EXPECT_EQ(h.center(), cube.center());
  dz::ConvexPolytope<double> empty;
  dz::HullPolytope<double> e;
  EXPECT_EQ(e.build(empty, *ws), dz::Status::InvalidArgument);
  EXPECT_FALSE(e.valid());
  dz::DangerZone<double> z;
  z.o_a = V<double>(100, 0, 0);
  z.o_b = V<double>(101, 0, 0);
  z.R_a = z.R_b = 0.1;
  EXPECT_TRUE(dz::gjk_intersect<double>(z, e).collides());  // NaN support: collision
  dz::HullPolytope<double> unbuilt;
  EXPECT_TRUE(dz::gjk_intersect<double>(z, unbuilt).collides());
}

// The bench's scenarios: a random zone and a 100-vertex ellipsoid placed near it.
template <class S>
void gjk_verdicts_match() {
  std::mt19937 rng(sizeof(S) == 4 ? 31u : 32u);
  auto ws = std::make_unique<Ws>();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int hits = 0, n = 0;
  for (int k = 0; k < 400; ++k) {
    const auto p = ellipsoid<S>(100, rng);
    dz::HullPolytope<S> h;
    ASSERT_EQ(h.build(p, *ws), dz::Status::Ok);
    const V<double> c = p.center().template cast<double>();
    dz::DangerZone<S> z;
    const V<double> dir = gauss3(rng).normalized();
    const double r = 0.02 + 0.2 * u(rng);
    const double gap = 0.25 * u(rng) - 0.1;
    const V<double> oa = c + dir * (0.12 + r + gap);
    z.o_a = oa.cast<S>();
    z.o_b = (oa + gauss3(rng).normalized() * (0.2 + 0.5 * u(rng))).cast<S>();
    z.R_a = S(r);
    z.R_b = S(0.02 + 0.2 * u(rng));
    const auto a = dz::gjk_intersect<S>(z, p);
    const auto b = dz::gjk_intersect<S>(z, h);
    ASSERT_EQ(a.collides(), b.collides()) << k;
    const auto da = dz::gjk_distance<S>(z, p);
    const auto db = dz::gjk_distance<S>(z, h);
    ASSERT_EQ(da.collides(), db.collides()) << k;
    if (!da.collides()) {
      const S tol = dz::gjk_touch_tolerance<S>() + S(10) * dz::gjk_rel_tolerance<S>() * da.distance;
      EXPECT_NEAR(double(da.distance), double(db.distance), double(tol)) << k;
      EXPECT_LE(db.lower_bound, da.distance + tol);
    }
    hits += a.collides() ? 1 : 0;
    ++n;
  }
  EXPECT_GT(hits, n / 5);  // both verdicts really occur
  EXPECT_LT(hits, 4 * n / 5);
}

TEST(HullPolytope, GjkVerdictsEqualTheScanDouble) { gjk_verdicts_match<double>(); }
TEST(HullPolytope, GjkVerdictsEqualTheScanFloat) { gjk_verdicts_match<float>(); }

}  // namespace
