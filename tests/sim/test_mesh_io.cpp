// PLY/OBJ writers (sim/lib/mesh_io): files parse back with the same counts and coordinates,
// indices stay in range, closed meshes stay closed, and the topology checker itself can fail.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/lib/mesh_io.hpp"

namespace {

using dz::sim::Mesh;
using dz::sim::MeshFormat;

// Unit cube, 8 vertices, 12 outward-facing triangles.
Mesh cube(double s = 1.0, double off = 0.0) {
  Mesh m;
  m.name = "cube";
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back({off + s * (i & 1), off + s * ((i >> 1) & 1), off + s * ((i >> 2) & 1)});
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

Mesh round_trip(const Mesh& m, MeshFormat f) {
  std::stringstream ss;
  if (f == MeshFormat::Ply) dz::sim::write_ply(ss, m); else dz::sim::write_obj(ss, m);
  return f == MeshFormat::Ply ? dz::sim::read_ply(ss) : dz::sim::read_obj(ss);
}

TEST(MeshIo, CubeIsClosedOrientedWithUnitVolume) {
  const Mesh m = cube();
  const auto t = dz::sim::check_topology(m);
  EXPECT_TRUE(t.indices_in_range);
  EXPECT_TRUE(t.closed);
  EXPECT_TRUE(t.consistently_oriented);
  EXPECT_EQ(t.degenerate_triangles, 0u);
  EXPECT_NEAR(dz::sim::signed_volume(m), 1.0, 1e-12);
  Mesh f = m;
  dz::sim::flip_winding(f);
  EXPECT_NEAR(dz::sim::signed_volume(f), -1.0, 1e-12);
}

TEST(MeshIo, TopologyCheckDetectsOpenAndMisorientedMeshes) {
  Mesh open = cube();
  open.triangles.pop_back();
  EXPECT_FALSE(dz::sim::check_topology(open).closed);
  Mesh mis = cube();
  std::swap(mis.triangles[0][1], mis.triangles[0][2]);
  const auto t = dz::sim::check_topology(mis);
  EXPECT_TRUE(t.closed);
  EXPECT_FALSE(t.consistently_oriented);
  Mesh bad = cube();
  bad.triangles[3][0] = 8;
  EXPECT_FALSE(dz::sim::check_topology(bad).indices_in_range);
}

TEST(MeshIo, PlyAndObjRoundTrip) {
  const Mesh m = cube(0.123456789, -0.5);
  for (MeshFormat f : {MeshFormat::Ply, MeshFormat::Obj}) {
    const Mesh r = round_trip(m, f);
    ASSERT_EQ(r.vertices.size(), m.vertices.size());
    ASSERT_EQ(r.triangles.size(), m.triangles.size());
    for (std::size_t i = 0; i < m.vertices.size(); ++i)
      for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(r.vertices[i][k], m.vertices[i][k], 1e-8);
    EXPECT_EQ(r.triangles, m.triangles);
    EXPECT_EQ(r.name, "cube");
    EXPECT_TRUE(dz::sim::check_topology(r).closed);
  }
}

TEST(MeshIo, PlyHeaderIsTheStandardAsciiForm) {
  std::stringstream ss;
  dz::sim::write_ply(ss, cube());
  const std::string s = ss.str();
  EXPECT_EQ(s.rfind("ply\nformat ascii 1.0\n", 0), 0u);
  EXPECT_NE(s.find("element vertex 8\n"), std::string::npos);
  EXPECT_NE(s.find("element face 12\n"), std::string::npos);
  EXPECT_NE(s.find("property list uchar int vertex_indices\nend_header\n"), std::string::npos);
}

TEST(MeshIo, ObjIndicesAreOneBased) {
  std::stringstream ss;
  dz::sim::write_obj(ss, cube());
  EXPECT_NE(ss.str().find("\nf 1 3 2\n"), std::string::npos);
  EXPECT_EQ(ss.str().find("f 0 "), std::string::npos);
}

TEST(MeshIo, MergeOffsetsIndices) {
  const Mesh all = dz::sim::merge_meshes({cube(), cube(1.0, 3.0)}, "two");
  EXPECT_EQ(all.vertices.size(), 16u);
  EXPECT_EQ(all.triangles.size(), 24u);
  EXPECT_EQ(all.triangles[12][0], 8u);
  const auto t = dz::sim::check_topology(all);
  EXPECT_TRUE(t.closed && t.consistently_oriented && t.indices_in_range);
  EXPECT_NEAR(dz::sim::signed_volume(all), 2.0, 1e-12);
}

TEST(MeshIo, WritersRejectBadMeshes) {
  Mesh m = cube();
  m.triangles[0][2] = 99;
  std::stringstream ss;
  EXPECT_THROW(dz::sim::write_ply(ss, m), std::invalid_argument);
  EXPECT_THROW(dz::sim::write_obj(ss, m), std::invalid_argument);
  m = cube();
  m.vertices[0][1] = std::nan("");
  EXPECT_THROW(dz::sim::write_ply(ss, m), std::invalid_argument);
}

TEST(MeshIo, ReadersRejectMalformedFiles) {
  std::stringstream a("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                      "end_header\n0 0 0\n3 0 0 1\n");
  EXPECT_THROW(dz::sim::read_ply(a), std::runtime_error);  // index 1 out of range
  std::stringstream b("v 0 0 0\nf 1 2 3\n");
  EXPECT_THROW(dz::sim::read_obj(b), std::runtime_error);
  std::stringstream c("plyx\n");
  EXPECT_THROW(dz::sim::read_ply(c), std::runtime_error);
}

TEST(MeshIo, FormatNames) {
  MeshFormat f{};
  EXPECT_TRUE(dz::sim::mesh_format_from_name("obj", f));
  EXPECT_EQ(f, MeshFormat::Obj);
  EXPECT_TRUE(dz::sim::mesh_format_from_name("ply", f));
  EXPECT_EQ(f, MeshFormat::Ply);
  EXPECT_FALSE(dz::sim::mesh_format_from_name("stl", f));
}

}  // namespace
