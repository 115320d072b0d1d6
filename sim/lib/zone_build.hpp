// Danger zones of every link of a StateSpec at delta = 1 (eqs. 10-12), as triangle meshes for
// `dz zone`. Representations: analytic round cone (drawn as a fine circumscribed SampledHull),
// the paper's sampled hull (SampledHull200) and the exact non-convex boundary
// (ExactMeshDefault). All three are circumscribed: each mesh contains its zone.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "safety/danger_zone/danger_zone.hpp"
#include "safety/danger_zone/link_state.hpp"
#include "sim/lib/mesh_io.hpp"
#include "sim/lib/state_io.hpp"

namespace dz::sim {

// Resolution of the analytic round-cone drawing (rings x sectors of the SampledHull).
inline constexpr std::size_t kAnalyticDrawRings = 24;
inline constexpr std::size_t kAnalyticDrawSectors = 48;

enum class ZoneRepr { Analytic, Sampled, Exact };
bool zone_repr_from_name(const std::string& s, ZoneRepr& out);
const char* zone_repr_name(ZoneRepr r);

struct LinkZone {
  std::size_t link{0};             // 0-based: segment O_link -> O_link+1
  LinkState<double> state;         // endpoints and velocities (base frame)
  DangerZone<double> zone;         // o_a, o_b, R_a, R_b at delta = 1
  Mesh mesh;                       // closed triangle mesh of the chosen representation
  double outward_bound{0};         // ExactMesh: how far the mesh may lie outside the exact DZ (m)
};

// Throws std::runtime_error naming the link and the Status if a safety/ call fails.
std::vector<LinkZone> build_zones(const StateSpec& s, ZoneRepr repr);

}  // namespace dz::sim
