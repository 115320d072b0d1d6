// Explicit instantiations of the danger-zone representations in float and double, compiled
// under the safety flags (-Werror -Wconversion -Wdouble-promotion -fno-exceptions -fno-rtti).
#include "safety/danger_zone/dz_exact.hpp"
#include "safety/danger_zone/exact_mesh.hpp"
#include "safety/danger_zone/sampled_hull.hpp"

namespace dz {
template struct SampledHull<float, 5, 20>;
template struct SampledHull<double, 5, 20>;
template struct SampledHull<float, 8, 27>;
template struct SampledHull<double, 8, 27>;
template LocalFrame<float> local_frame<float>(const Vec3<float>&);
template LocalFrame<double> local_frame<double>(const Vec3<double>&);
template struct ExactDz<float>;
template struct ExactDz<double>;
template Status make_exact_dz<float>(const LinkState<float>&, float, float, ExactDz<float>&);
template Status make_exact_dz<double>(const LinkState<double>&, double, double, ExactDz<double>&);
template Status exact_dz_distance<float>(const ExactDz<float>&, const Vec3<float>&, DzDistance<float>&);
template Status exact_dz_distance<double>(const ExactDz<double>&, const Vec3<double>&,
                                          DzDistance<double>&);
template Status exact_dz_distance<float>(const LinkState<float>&, float, float, const Vec3<float>&,
                                         DzDistance<float>&);
template Status exact_dz_distance<double>(const LinkState<double>&, double, double,
                                          const Vec3<double>&, DzDistance<double>&);
template struct ExactMesh<float, 6, 8, 20>;
template struct ExactMesh<double, 6, 8, 20>;
}  // namespace dz
