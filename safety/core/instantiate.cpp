// Explicit instantiations: compile the templates of safety/ in float and double under the
// safety flags (-Werror -Wconversion -Wdouble-promotion -fno-exceptions -fno-rtti).
#include "safety/danger_zone/danger_zone.hpp"
#include "safety/geometry/shapes.hpp"

namespace dz {
template struct DangerZone<float>;
template struct DangerZone<double>;
template struct ConvexPolytope<float>;
template struct ConvexPolytope<double>;
template struct Capsule<float>;
template struct Capsule<double>;
template struct Sphere<float>;
template struct Triangle<float>;
template Status make_danger_zone<float>(const LinkState<float>&, float, float, DangerZone<float>&);
template Status make_danger_zone<double>(const LinkState<double>&, double, double, DangerZone<double>&);
}  // namespace dz
