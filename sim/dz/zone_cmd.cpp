// `dz zone STATE.json --out DIR [--repr R] [--format F]` (docs/cli.md).
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "sim/dz/commands.hpp"
#include "sim/lib/mesh_io.hpp"
#include "sim/lib/state_io.hpp"
#include "sim/lib/zone_build.hpp"

namespace dz::cli {

const char* zone_usage() {
  return "usage: dz zone STATE.json --out DIR [--repr analytic|sampled|exact] [--format ply|obj]\n"
         "  writes DIR/link_<i>.<ext> per link and DIR/zones.<ext> (all links merged);\n"
         "  danger zones at delta = 1 (eqs. 10-12), metres, robot base frame.\n"
         "  --repr    analytic (default; round cone drawn as a fine circumscribed hull),\n"
         "            sampled (the paper's ~200-vertex hull), exact (non-convex boundary mesh)\n"
         "  --format  ply (default, ASCII) or obj\n"
         "  STATE.json: docs/state-format.md\n";
}

int run_zone(const std::vector<std::string>& argv) {
  const Args a = parse_args(argv, {"out", "repr", "format"}, {"help"});
  if (a.has("help")) {
    std::fputs(zone_usage(), stdout);
    return kExitOk;
  }
  if (a.positional.size() != 1)
    throw UsageError("zone takes exactly one STATE.json, got " + std::to_string(a.positional.size()));
  if (!a.has("out")) throw UsageError("zone needs --out DIR");
  const std::string out_dir = a.get("out", "");
  if (out_dir.empty()) throw UsageError("--out needs a directory");
  sim::ZoneRepr repr{};
  const std::string repr_name = a.get("repr", "analytic");
  if (!sim::zone_repr_from_name(repr_name, repr))
    throw UsageError("--repr must be analytic, sampled or exact, got '" + repr_name + "'");
  sim::MeshFormat fmt{};
  const std::string fmt_name = a.get("format", "ply");
  if (!sim::mesh_format_from_name(fmt_name, fmt))
    throw UsageError("--format must be ply or obj, got '" + fmt_name + "'");

  const sim::StateSpec state = sim::load_state_file(a.positional[0]);  // InputError -> exit 2
  const std::vector<sim::LinkZone> zones = sim::build_zones(state, repr);

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error("cannot create '" + out_dir + "': " + ec.message());
  const std::string ext = sim::mesh_format_extension(fmt);
  std::vector<sim::Mesh> parts;
  for (const sim::LinkZone& z : zones) {
    const std::string path =
        (std::filesystem::path(out_dir) / ("link_" + std::to_string(z.link) + "." + ext)).string();
    sim::write_mesh_file(path, z.mesh, fmt);
    std::printf("link %zu: %zu vertices, %zu triangles, R_a = %.6f m, R_b = %.6f m", z.link,
                z.mesh.vertices.size(), z.mesh.triangles.size(), z.zone.R_a, z.zone.R_b);
    if (repr == sim::ZoneRepr::Exact) std::printf(", outward bound %.3g m", z.outward_bound);
    std::printf(" -> %s\n", path.c_str());
    parts.push_back(z.mesh);
  }
  const std::string merged_path = (std::filesystem::path(out_dir) / ("zones." + ext)).string();
  const sim::Mesh merged = sim::merge_meshes(
      parts, std::string("dz zones (") + sim::zone_repr_name(repr) + ", robot " + state.robot.name + ")");
  sim::write_mesh_file(merged_path, merged, fmt);
  std::printf("all %zu links: %zu vertices, %zu triangles -> %s\n", zones.size(),
              merged.vertices.size(), merged.triangles.size(), merged_path.c_str());
  return kExitOk;
}

}  // namespace dz::cli
