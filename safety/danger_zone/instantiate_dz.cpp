// Explicit instantiations of the danger-zone representations in float and double, compiled
// under the safety flags (-Werror -Wconversion -Wdouble-promotion -fno-exceptions -fno-rtti).
#include "safety/danger_zone/sampled_hull.hpp"

namespace dz {
template struct SampledHull<float, 5, 20>;
template struct SampledHull<double, 5, 20>;
template struct SampledHull<float, 8, 27>;
template struct SampledHull<double, 8, 27>;
template LocalFrame<float> local_frame<float>(const Vec3<float>&);
template LocalFrame<double> local_frame<double>(const Vec3<double>&);
}  // namespace dz
