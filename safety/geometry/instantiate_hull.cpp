// Explicit instantiations of the hull topology, the climbing polytope and GJK on it, in float and
// double, compiled with the safety flags (they are not linked into the firmware images).
#include "safety/danger_zone/danger_zone.hpp"
#include "safety/geometry/hull_polytope.hpp"
#include "safety/gjk/gjk.hpp"

namespace dz {
template class HullPolytope<float>;
template class HullPolytope<double>;
template Status build_hull_topology<float, kMaxPolytopeVertices>(
    const Vec3<float>*, std::size_t, HullBuildWorkspace<kMaxPolytopeVertices>&,
    HullTopology<kMaxPolytopeVertices>&);
template Status build_hull_topology<double, kMaxPolytopeVertices>(
    const Vec3<double>*, std::size_t, HullBuildWorkspace<kMaxPolytopeVertices>&,
    HullTopology<kMaxPolytopeVertices>&);
template GjkResult<float> gjk_intersect<float>(const DangerZone<float>&, const HullPolytope<float>&);
template GjkResult<double> gjk_intersect<double>(const DangerZone<double>&, const HullPolytope<double>&);
template GjkResult<float> gjk_distance<float>(const DangerZone<float>&, const HullPolytope<float>&);
template GjkResult<double> gjk_distance<double>(const DangerZone<double>&, const HullPolytope<double>&);
}  // namespace dz
