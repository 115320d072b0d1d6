// Triangle meshes of the host tools and their ASCII PLY / OBJ writers (and readers, used by the
// tests and by anyone post-processing `dz zone` output). Only the subset we write is read back.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace dz::sim {

struct Mesh {
  std::string name;                                   // object name (OBJ "o", PLY comment)
  std::vector<std::array<double, 3>> vertices;        // m, base frame
  std::vector<std::array<std::uint32_t, 3>> triangles;  // 0-based vertex indices
};

enum class MeshFormat { Ply, Obj };

// "ply" / "obj"; false for anything else.
bool mesh_format_from_name(const std::string& s, MeshFormat& out);
const char* mesh_format_extension(MeshFormat f);

// Throws std::invalid_argument if a triangle index is out of range or a coordinate non-finite.
void write_ply(std::ostream& out, const Mesh& m);
void write_obj(std::ostream& out, const Mesh& m);
// Throws std::runtime_error if the file cannot be written.
void write_mesh_file(const std::string& path, const Mesh& m, MeshFormat f);

// All meshes in one (indices offset); name = `name`.
Mesh merge_meshes(const std::vector<Mesh>& parts, const std::string& name);

// Readers of the files written above; throw std::runtime_error on malformed input.
Mesh read_ply(std::istream& in);
Mesh read_obj(std::istream& in);
Mesh read_mesh_file(const std::string& path, MeshFormat f);

struct MeshTopology {
  bool indices_in_range{false};
  bool closed{false};               // every undirected edge is shared by exactly two triangles
  bool consistently_oriented{false};  // every directed edge appears once (closed and orientable)
  std::size_t degenerate_triangles{0};  // triangles repeating a vertex index
};
MeshTopology check_topology(const Mesh& m);

// Signed volume (divergence theorem); > 0 for a closed mesh with outward-facing triangles.
double signed_volume(const Mesh& m);
// Reverse every triangle's winding.
void flip_winding(Mesh& m);

}  // namespace dz::sim
