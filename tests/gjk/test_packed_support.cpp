// GJK's packed support for vertex-list shapes (safety/gjk/packed_polytope.hpp, support.hpp):
// the vector and the scalar lane code return exactly the vertex argmax_dot returns (the shapes'
// own support) on tie-rich, degenerate and multi-scale clouds in float and double; GJK gives
// bit-identical answers through the packed path and through the shape's own support; empty,
// over-full and unbuilt shapes answer collision.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "safety/danger_zone/danger_zone.hpp"
#include "safety/danger_zone/sampled_hull.hpp"
#include "safety/geometry/shapes.hpp"
#include "safety/gjk/gjk.hpp"
#include "safety/gjk/support.hpp"

namespace {

template <class S>
using V = dz::Vec3<S>;

enum class Cloud { Ellipsoid, Box, Lattice, Coplanar, Collinear, Duplicates };
constexpr Cloud kClouds[] = {Cloud::Ellipsoid, Cloud::Box,      Cloud::Lattice,
                             Cloud::Coplanar,  Cloud::Collinear, Cloud::Duplicates};

template <class S>
V<S> gauss3(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  const double x = g(rng);
  const double y = g(rng);
  const double z = g(rng);
  return V<double>(x, y, z).cast<S>();
}

// n vertices of a given kind around a random centre within the 8 m coordinate domain.
template <class S>
dz::ConvexPolytope<S> make_cloud(Cloud kind, std::size_t n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double scale = std::pow(10.0, -3.0 + 3.5 * (0.5 + 0.5 * u(rng)));  // 1 mm .. 3 m
  // Every draw is its own statement: argument evaluation order is unspecified (docs/numerics.md),
  // and both compilers must build the same clouds.
  auto u3 = [&] {
    const double a = u(rng);
    const double b = u(rng);
    const double c = u(rng);
    return V<double>(a, b, c);
  };
  const V<double> c0 = 6.0 * u3();
  dz::ConvexPolytope<S> p;
  for (std::size_t i = 0; i < n; ++i) {
    V<double> x = V<double>::Zero();
    switch (kind) {
      case Cloud::Ellipsoid: x = gauss3<double>(rng).normalized().cwiseProduct(V<double>(1.0, 0.6, 0.3)); break;
      case Cloud::Box: x = u3(); break;
      case Cloud::Lattice: {  // integer lattice: many exact ties in axis directions
        const double a = std::floor(3.0 * u(rng));
        const double b = std::floor(3.0 * u(rng));
        const double c = std::floor(3.0 * u(rng));
        x = V<double>(a, b, c) / 3.0;
        break;
      }
      case Cloud::Coplanar: x = u3().cwiseProduct(V<double>(1.0, 1.0, 0.0)); break;
      case Cloud::Collinear: x = V<double>(u(rng), 0.0, 0.0); break;
      case Cloud::Duplicates: x = u3(); break;  // 2 of 3 repeated below
    }
    const V<S> xs = (c0 + scale * x).cast<S>();
    EXPECT_EQ(p.push(kind == Cloud::Duplicates && i > 0 && i % 3 != 0 ? p.v[i - 1] : xs), dz::Status::Ok);
  }
  return p;
}

// Query directions: Gaussian, axis-aligned (ties), tiny, huge and zero.
template <class S>
V<S> direction(std::size_t k, std::mt19937& rng) {
  switch (k % 6) {
    case 0: return V<S>(S(1), S(0), S(0));
    case 1: return V<S>(S(0), S(0), S(-1));
    case 2: return S(1e-9) * gauss3<S>(rng);
    case 3: return S(1e3) * gauss3<S>(rng);
    case 4: return k % 60 == 4 ? V<S>(V<S>::Zero()) : gauss3<S>(rng);
    default: return gauss3<S>(rng);
  }
}

template <class S>
std::size_t plain_index(const dz::ConvexPolytope<S>& p, const V<S>& d) {
  return dz::argmax_dot(p.v, p.n, d);
}

template <class S>
void exactness(std::size_t trials, std::size_t dirs) {
  std::mt19937 rng(20261214u);
  std::uniform_int_distribution<std::size_t> un(1, dz::kMaxPolytopeVertices);
  std::size_t queries = 0, vec_mismatch = 0, scalar_mismatch = 0;
  for (std::size_t t = 0; t < trials; ++t) {
    const Cloud kind = kClouds[t % 6];
    const std::size_t n = t < 40 ? t + 1 : (t % 7 == 0 ? dz::kMaxPolytopeVertices : un(rng));
    const dz::ConvexPolytope<S> p = make_cloud<S>(kind, n, rng);
    const dz::gjk_detail::PackedVertices<S, dz::kMaxPolytopeVertices> pk(p.v, p.n, p.center());
    for (std::size_t k = 0; k < dirs; ++k) {
      const V<S> d = k == dirs - 1 ? p.v[n - 1] : direction<S>(k, rng);  // also a vertex direction
      const V<S> want = p.v[plain_index(p, d)];
      ++queries;
      if (!(pk.support(d) == want)) ++vec_mismatch;
      if (!(pk.support_scalar(d) == want)) ++scalar_mismatch;
    }
  }
  std::printf("[packed %s] %zu queries: %zu vector / %zu scalar mismatches\n",
              sizeof(S) == 4 ? "float" : "double", queries, vec_mismatch, scalar_mismatch);
  EXPECT_EQ(vec_mismatch, 0u);
  EXPECT_EQ(scalar_mismatch, 0u);
}

TEST(PackedSupport, EqualsShapeSupportDouble) { exactness<double>(3000, 100); }
TEST(PackedSupport, EqualsShapeSupportFloat) { exactness<float>(3000, 100); }

// The padding repeats vertex 0: when vertex 0 attains the maximum, index 0 must win even though
// padding lanes (later in the array) hold the same value.
TEST(PackedSupport, PaddingNeverBeatsVertexZero) {
  for (std::size_t n = 1; n <= 40; ++n) {
    dz::ConvexPolytope<double> p;
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(p.push(V<double>(i == 0 ? 1.0 : 0.5, double(i), 0.0)), dz::Status::Ok);
    const dz::gjk_detail::PackedVertices<double, dz::kMaxPolytopeVertices> pk(p.v, p.n, p.center());
    EXPECT_EQ(pk.support(V<double>(1, 0, 0)), p.v[0]) << n;
    EXPECT_EQ(pk.support(V<double>(0, 1, 0)), p.v[n - 1]) << n;
    EXPECT_EQ(pk.support(V<double>(0, 0, 1)), p.v[0]) << n;  // all tie: lowest index
  }
}

TEST(PackedSupport, NonFiniteDirectionGivesVertexZero) {
  dz::ConvexPolytope<float> p;
  for (int i = 0; i < 20; ++i) ASSERT_EQ(p.push(dz::Vec3<float>(float(i), 0.0f, 0.0f)), dz::Status::Ok);
  const dz::gjk_detail::PackedVertices<float, dz::kMaxPolytopeVertices> pk(p.v, p.n, p.center());
  const float q = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(pk.support(dz::Vec3<float>(q, 0.0f, 0.0f)), p.support(dz::Vec3<float>(q, 0.0f, 0.0f)));
  EXPECT_EQ(pk.support(dz::Vec3<float>(q, 0.0f, 0.0f)), p.v[0]);
}

// The same polytope behind an interface without hull_vertices(): GJK then calls the shape's own
// support, so comparing the two runs isolates the packed path.
template <class Shape>
struct OwnSupportOnly {
  const Shape* p;
  auto support(const decltype(p->center())& d) const { return p->support(d); }
  auto center() const { return p->center(); }
};
static_assert(dz::gjk_detail::is_vertex_list<double, dz::ConvexPolytope<double>>::value, "packed path");
static_assert(dz::gjk_detail::is_vertex_list<double, dz::SampledHull200<double>>::value, "packed path");
static_assert(!dz::gjk_detail::is_vertex_list<double, OwnSupportOnly<dz::ConvexPolytope<double>>>::value, "own path");
static_assert(!dz::gjk_detail::is_vertex_list<double, dz::ConvexPolytope<float>>::value, "scalar mismatch");

// Two GJK runs that must be the same iteration: same answer, work, bounds, witnesses and axis.
template <class R>
void expect_same_run(const R& a, const R& b) {
  ASSERT_EQ(a.status, b.status);
  ASSERT_EQ(a.iterations, b.iterations);
  ASSERT_EQ(a.support_calls, b.support_calls);
  ASSERT_EQ(a.lower_bound, b.lower_bound);
  ASSERT_EQ(a.distance, b.distance);
  ASSERT_EQ(a.witness_a, b.witness_a);
  ASSERT_EQ(a.witness_b, b.witness_b);
  ASSERT_EQ(a.axis, b.axis);
}

template <class S>
void gjk_identical() {
  std::mt19937 rng(13u);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::size_t collide = 0, sampled_collide = 0;
  const std::size_t trials = 4000;
  for (std::size_t t = 0; t < trials; ++t) {
    const dz::ConvexPolytope<S> p = make_cloud<S>(kClouds[t % 2], 20 + t % 100, rng);
    const OwnSupportOnly<dz::ConvexPolytope<S>> q{&p};
    dz::DangerZone<S> z;
    const V<double> c = p.center().template cast<double>();
    const V<double> oa = c + 0.6 * gauss3<double>(rng);
    z.o_a = oa.cast<S>();
    z.o_b = (oa + 0.4 * gauss3<double>(rng)).cast<S>();
    z.R_a = static_cast<S>(0.01 + 0.3 * u(rng));
    z.R_b = static_cast<S>(0.01 + 0.3 * u(rng));
    const auto a = dz::gjk_intersect<S>(z, p);
    const auto b = dz::gjk_intersect<S>(z, q);
    expect_same_run(a, b);
    const auto e = dz::gjk_distance<S>(z, p);
    const auto f = dz::gjk_distance<S>(z, q);
    expect_same_run(e, f);
    collide += a.collides() ? 1u : 0u;
    // Sampled hull as the vertex-list shape on the other side.
    dz::SampledHull200<S> h;
    ASSERT_EQ(h.build(z), dz::Status::Ok);
    const OwnSupportOnly<dz::SampledHull200<S>> ho{&h};
    const auto g = dz::gjk_intersect<S>(h, p);
    const auto k = dz::gjk_intersect<S>(ho, q);
    expect_same_run(g, k);
    sampled_collide += g.collides() ? 1u : 0u;
  }
  std::printf("[packed gjk %s] %zu pairs: %zu / %zu (sampled) colliding, all identical\n",
              sizeof(S) == 4 ? "float" : "double", trials, collide, sampled_collide);
  // Both outcomes must be exercised for the comparison to mean anything.
  EXPECT_GT(collide, trials / 10);
  EXPECT_LT(collide, trials - trials / 10);
  EXPECT_GT(sampled_collide, trials / 10);
  EXPECT_LT(sampled_collide, trials - trials / 10);
}

TEST(PackedSupport, GjkIdenticalToOwnSupportDouble) { gjk_identical<double>(); }
TEST(PackedSupport, GjkIdenticalToOwnSupportFloat) { gjk_identical<float>(); }

TEST(PackedSupport, EmptyOrUnbuiltShapesCollide) {
  dz::DangerZone<double> z;
  z.o_a = V<double>(5, 5, 5);  // far from everything: a valid shape would be Separated
  z.o_b = V<double>(5, 5, 6);
  z.R_a = z.R_b = 0.1;
  dz::ConvexPolytope<double> p;  // n = 0
  EXPECT_TRUE(dz::gjk_intersect<double>(z, p).collides());
  EXPECT_TRUE(dz::gjk_distance<double>(z, p).collides());
  ASSERT_EQ(p.push(V<double>(0, 0, 0)), dz::Status::Ok);
  EXPECT_FALSE(dz::gjk_intersect<double>(z, p).collides());
  p.n = dz::kMaxPolytopeVertices + 1;  // corrupted count
  EXPECT_TRUE(dz::gjk_intersect<double>(z, p).collides());
  dz::SampledHull200<double> h;  // never built
  dz::Sphere<double> far{V<double>(-5, -5, -5), 0.1};
  EXPECT_TRUE(dz::gjk_intersect<double>(h, far).collides());
  dz::DangerZone<double> bad = z;
  bad.R_a = std::nan("");
  EXPECT_NE(h.build(bad), dz::Status::Ok);  // a failed build leaves it unbuilt
  EXPECT_TRUE(dz::gjk_intersect<double>(h, far).collides());
  ASSERT_EQ(h.build(z), dz::Status::Ok);
  EXPECT_FALSE(dz::gjk_intersect<double>(h, far).collides());
}

}  // namespace
