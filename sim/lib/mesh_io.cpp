#include "sim/lib/mesh_io.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <istream>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace dz::sim {

namespace {

void validate_mesh(const Mesh& m) {
  for (const auto& v : m.vertices)
    for (double x : v)
      if (!std::isfinite(x)) throw std::invalid_argument("mesh '" + m.name + "': non-finite vertex");
  for (const auto& t : m.triangles)
    for (std::uint32_t i : t)
      if (i >= m.vertices.size())
        throw std::invalid_argument("mesh '" + m.name + "': triangle index out of range");
}

// %.9g round-trips a float and keeps 1 nm at metre scale.
std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

bool mesh_format_from_name(const std::string& s, MeshFormat& out) {
  if (s == "ply") { out = MeshFormat::Ply; return true; }
  if (s == "obj") { out = MeshFormat::Obj; return true; }
  return false;
}

const char* mesh_format_extension(MeshFormat f) { return f == MeshFormat::Ply ? "ply" : "obj"; }

void write_ply(std::ostream& out, const Mesh& m) {
  validate_mesh(m);
  out << "ply\nformat ascii 1.0\n";
  if (!m.name.empty()) out << "comment " << one_line(m.name) << "\n";
  out << "comment units: metres, robot base frame\n";
  out << "element vertex " << m.vertices.size() << "\n";
  out << "property float x\nproperty float y\nproperty float z\n";
  out << "element face " << m.triangles.size() << "\n";
  out << "property list uchar int vertex_indices\nend_header\n";
  for (const auto& v : m.vertices) out << num(v[0]) << ' ' << num(v[1]) << ' ' << num(v[2]) << '\n';
  for (const auto& t : m.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
}

void write_obj(std::ostream& out, const Mesh& m) {
  validate_mesh(m);
  out << "# dz danger-zone mesh, metres, robot base frame\n";
  if (!m.name.empty()) out << "o " << one_line(m.name) << "\n";
  for (const auto& v : m.vertices)
    out << "v " << num(v[0]) << ' ' << num(v[1]) << ' ' << num(v[2]) << '\n';
  for (const auto& t : m.triangles)
    out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';  // OBJ is 1-based
}

void write_mesh_file(const std::string& path, const Mesh& m, MeshFormat f) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  if (f == MeshFormat::Ply) write_ply(out, m); else write_obj(out, m);
  out.flush();
  if (!out) throw std::runtime_error("write failed for '" + path + "'");
}

Mesh merge_meshes(const std::vector<Mesh>& parts, const std::string& name) {
  Mesh all;
  all.name = name;
  for (const Mesh& p : parts) {
    const auto base = static_cast<std::uint32_t>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), p.vertices.begin(), p.vertices.end());
    for (const auto& t : p.triangles) all.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  return all;
}

Mesh read_ply(std::istream& in) {
  std::string line;
  if (!std::getline(in, line) || line != "ply") throw std::runtime_error("PLY: missing magic");
  if (!std::getline(in, line) || line != "format ascii 1.0")
    throw std::runtime_error("PLY: not ascii 1.0");
  Mesh m;
  long long nv = -1, nf = -1;
  int props = 0;
  bool face_list = false, in_face = false;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string kw;
    ls >> kw;
    if (kw == "comment") {
      if (m.name.empty() && line.size() > 8 && line.compare(8, 5, "units") != 0) m.name = line.substr(8);
    } else if (kw == "element") {
      std::string what;
      long long n = -1;
      ls >> what >> n;
      if (n < 0) throw std::runtime_error("PLY: bad element count");
      if (what == "vertex") { nv = n; in_face = false; }
      else if (what == "face") { nf = n; in_face = true; }
      else throw std::runtime_error("PLY: unexpected element " + what);
    } else if (kw == "property") {
      if (in_face) {
        std::string list, ct, it, nm;
        ls >> list >> ct >> it >> nm;
        face_list = list == "list" && nm == "vertex_indices";
      } else {
        ++props;
      }
    } else if (kw == "end_header") {
      break;
    } else {
      throw std::runtime_error("PLY: unexpected header line '" + line + "'");
    }
  }
  if (nv < 0 || nf < 0 || props != 3 || !face_list) throw std::runtime_error("PLY: bad header");
  for (long long i = 0; i < nv; ++i) {
    std::array<double, 3> v{};
    if (!(in >> v[0] >> v[1] >> v[2])) throw std::runtime_error("PLY: short vertex list");
    m.vertices.push_back(v);
  }
  for (long long i = 0; i < nf; ++i) {
    int k = 0;
    long long a = -1, b = -1, c = -1;
    if (!(in >> k >> a >> b >> c) || k != 3) throw std::runtime_error("PLY: bad face");
    if (a < 0 || b < 0 || c < 0 || a >= nv || b >= nv || c >= nv)
      throw std::runtime_error("PLY: face index out of range");
    m.triangles.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b),
                           static_cast<std::uint32_t>(c)});
  }
  std::string rest;
  if (in >> rest) throw std::runtime_error("PLY: trailing data");
  return m;
}

Mesh read_obj(std::istream& in) {
  Mesh m;
  std::string line;
  std::vector<std::array<long long, 3>> faces;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string kw;
    if (!(ls >> kw) || kw[0] == '#') continue;
    if (kw == "o") {
      if (m.name.empty()) m.name = line.substr(2);
    } else if (kw == "v") {
      std::array<double, 3> v{};
      if (!(ls >> v[0] >> v[1] >> v[2])) throw std::runtime_error("OBJ: bad vertex");
      m.vertices.push_back(v);
    } else if (kw == "f") {
      std::array<long long, 3> f{};
      std::string extra;
      if (!(ls >> f[0] >> f[1] >> f[2]) || (ls >> extra)) throw std::runtime_error("OBJ: bad face");
      faces.push_back(f);
    } else {
      throw std::runtime_error("OBJ: unexpected line '" + line + "'");
    }
  }
  const auto nv = static_cast<long long>(m.vertices.size());
  for (const auto& f : faces) {
    std::array<std::uint32_t, 3> t{};
    for (std::size_t k = 0; k < 3; ++k) {
      if (f[k] < 1 || f[k] > nv) throw std::runtime_error("OBJ: face index out of range");
      t[k] = static_cast<std::uint32_t>(f[k] - 1);
    }
    m.triangles.push_back(t);
  }
  return m;
}

Mesh read_mesh_file(const std::string& path, MeshFormat f) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  return f == MeshFormat::Ply ? read_ply(in) : read_obj(in);
}

MeshTopology check_topology(const Mesh& m) {
  MeshTopology t;
  t.indices_in_range = true;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& tri : m.triangles) {
    for (std::uint32_t i : tri) t.indices_in_range = t.indices_in_range && i < m.vertices.size();
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) ++t.degenerate_triangles;
    for (std::size_t k = 0; k < 3; ++k) ++directed[{tri[k], tri[(k + 1) % 3]}];
  }
  bool closed = !m.triangles.empty(), oriented = closed;
  for (const auto& [e, n] : directed) {
    const auto rev = directed.find({e.second, e.first});
    const int back = rev == directed.end() ? 0 : rev->second;
    if (n + back != 2) closed = false;
    if (n != 1 || back != 1) oriented = false;
  }
  t.closed = closed;
  t.consistently_oriented = oriented;
  return t;
}

double signed_volume(const Mesh& m) {
  double v6 = 0.0;
  for (const auto& t : m.triangles) {
    const auto& a = m.vertices[t[0]];
    const auto& b = m.vertices[t[1]];
    const auto& c = m.vertices[t[2]];
    v6 += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
          a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v6 / 6.0;
}

void flip_winding(Mesh& m) {
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
}

}  // namespace dz::sim
