// build_zones (sim/lib/zone_build, behind `dz zone`): one closed mesh per link, and the meshes
// are conservative pictures: the analytic drawing and the sampled hull contain the round cone
// (their support is >= the cone's exact support h(d) in every sampled direction), and the exact
// mesh stays inside the round cone up to its documented outward bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim/lib/mesh_io.hpp"
#include "sim/lib/zone_build.hpp"

namespace {

using dz::sim::ZoneRepr;

dz::sim::StateSpec comau() {
  return dz::sim::load_state_file(std::string(DZ_EXAMPLES_DIR) + "/comau_default.json");
}

// 400 near-uniform unit directions (Fibonacci sphere).
std::vector<dz::Vec3<double>> directions() {
  std::vector<dz::Vec3<double>> d;
  const int n = 400;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z), t = golden * i;
    d.emplace_back(r * std::cos(t), r * std::sin(t), z);
  }
  return d;
}

double mesh_support(const dz::sim::Mesh& m, const dz::Vec3<double>& d) {
  double best = -1e300;
  for (const auto& v : m.vertices) best = std::max(best, d.x() * v[0] + d.y() * v[1] + d.z() * v[2]);
  return best;
}

double cone_support(const dz::DangerZone<double>& z, const dz::Vec3<double>& d) {
  return std::max(z.o_a.dot(d) + z.R_a, z.o_b.dot(d) + z.R_b);  // |d| = 1
}

TEST(ZoneBuild, OneClosedMeshPerLink) {
  for (ZoneRepr r : {ZoneRepr::Analytic, ZoneRepr::Sampled, ZoneRepr::Exact}) {
    const auto zones = dz::sim::build_zones(comau(), r);
    ASSERT_EQ(zones.size(), 6u);
    for (std::size_t i = 0; i < zones.size(); ++i) {
      EXPECT_EQ(zones[i].link, i);
      const auto t = dz::sim::check_topology(zones[i].mesh);
      EXPECT_TRUE(t.indices_in_range && t.closed && t.consistently_oriented)
          << dz::sim::zone_repr_name(r) << " link " << i;
    }
  }
}

TEST(ZoneBuild, ZonesFollowEquations10To12) {
  const dz::sim::StateSpec s = comau();
  for (const auto& z : dz::sim::build_zones(s, ZoneRepr::Sampled)) {
    const double k = 0.5 * s.Tb;
    EXPECT_NEAR((z.zone.o_a - (z.state.r_a + k * z.state.v_a)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((z.zone.o_b - (z.state.r_b + k * z.state.v_b)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(z.zone.R_a, k * z.state.v_a.norm(), 1e-12);
    EXPECT_NEAR(z.zone.R_b, k * z.state.v_b.norm(), 1e-12);
  }
}

TEST(ZoneBuild, HullMeshesContainTheRoundCone) {
  const auto dirs = directions();
  for (ZoneRepr r : {ZoneRepr::Analytic, ZoneRepr::Sampled}) {
    for (const auto& z : dz::sim::build_zones(comau(), r)) {
      for (const auto& d : dirs)
        EXPECT_GE(mesh_support(z.mesh, d), cone_support(z.zone, d) - 1e-12)
            << dz::sim::zone_repr_name(r) << " link " << z.link;
    }
  }
}

TEST(ZoneBuild, ExactMeshIsInsideTheConeUpToItsBound) {
  const auto dirs = directions();
  for (const auto& z : dz::sim::build_zones(comau(), ZoneRepr::Exact)) {
    EXPECT_GE(z.outward_bound, 0.0);
    for (const auto& d : dirs)
      EXPECT_LE(mesh_support(z.mesh, d), cone_support(z.zone, d) + z.outward_bound + 1e-12)
          << "link " << z.link;
  }
}

TEST(ZoneBuild, ReprNames) {
  ZoneRepr r{};
  EXPECT_TRUE(dz::sim::zone_repr_from_name("exact", r));
  EXPECT_EQ(r, ZoneRepr::Exact);
  EXPECT_FALSE(dz::sim::zone_repr_from_name("convex", r));
  EXPECT_STREQ(dz::sim::zone_repr_name(ZoneRepr::Analytic), "analytic");
}

}  // namespace
