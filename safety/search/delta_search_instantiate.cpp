// Explicit instantiations of the delta-search in float and double under the safety flags.
#include "safety/search/delta_search.hpp"
#include "safety/search/validated_search.hpp"

namespace dz {
template class ObstacleSet<float>;
template class ObstacleSet<double>;
template DeltaResult<float> delta_search<float, kMaxJoints>(
    const DhChain<float, kMaxJoints>&, const JointVector<float, kMaxJoints>&,
    const JointVector<float, kMaxJoints>&, const ObstacleSet<float>&, const SearchConfig<float>&);
template DeltaResult<double> delta_search<double, kMaxJoints>(
    const DhChain<double, kMaxJoints>&, const JointVector<double, kMaxJoints>&,
    const JointVector<double, kMaxJoints>&, const ObstacleSet<double>&, const SearchConfig<double>&);
// The product entries (validated parameter set), float on the target, double as the reference.
template DeltaResult<float> delta_search<float, kMaxJoints>(
    const DhChain<float, kMaxJoints>&, const JointVector<float, kMaxJoints>&,
    const JointVector<float, kMaxJoints>&, const ObstacleSet<float>&, const SafetyParams<float>&,
    const SearchConfig<float>&);
template DeltaResult<double> delta_search<double, kMaxJoints>(
    const DhChain<double, kMaxJoints>&, const JointVector<double, kMaxJoints>&,
    const JointVector<double, kMaxJoints>&, const ObstacleSet<double>&, const SafetyParams<double>&,
    const SearchConfig<double>&);
// With the caller's workspace (the target's entries: no per-shape table on the stack).
template DeltaResult<float> delta_search<float, kMaxJoints>(
    const DhChain<float, kMaxJoints>&, const JointVector<float, kMaxJoints>&,
    const JointVector<float, kMaxJoints>&, const ObstacleSet<float>&, const SearchConfig<float>&,
    SearchWorkspace&);
template DeltaResult<double> delta_search<double, kMaxJoints>(
    const DhChain<double, kMaxJoints>&, const JointVector<double, kMaxJoints>&,
    const JointVector<double, kMaxJoints>&, const ObstacleSet<double>&,
    const SearchConfig<double>&, SearchWorkspace&);
template DeltaResult<float> delta_search<float, kMaxJoints>(
    const DhChain<float, kMaxJoints>&, const JointVector<float, kMaxJoints>&,
    const JointVector<float, kMaxJoints>&, const ObstacleSet<float>&, const SafetyParams<float>&,
    const SearchConfig<float>&, SearchWorkspace&);
template DeltaResult<double> delta_search<double, kMaxJoints>(
    const DhChain<double, kMaxJoints>&, const JointVector<double, kMaxJoints>&,
    const JointVector<double, kMaxJoints>&, const ObstacleSet<double>&, const SafetyParams<double>&,
    const SearchConfig<double>&, SearchWorkspace&);
template std::uint32_t bisection_steps<float>(float);
template std::uint32_t bisection_steps<double>(double);
}  // namespace dz
