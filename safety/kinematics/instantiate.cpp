// Explicit instantiations of the kinematics templates in float and double under the safety flags.
#include "safety/kinematics/dh_chain.hpp"
#include "safety/kinematics/presets.hpp"
#include "safety/kinematics/wire_model.hpp"

namespace dz {
template struct DhChain<float, kMaxJoints>;
template struct DhChain<double, kMaxJoints>;
template struct WireModel<float, kMaxJoints>;
template struct WireModel<double, kMaxJoints>;
template Status wire_model<float, kMaxJoints>(const DhChain<float, kMaxJoints>&,
                                              const JointVector<float, kMaxJoints>&,
                                              const JointVector<float, kMaxJoints>&,
                                              WireModel<float, kMaxJoints>&);
template Status wire_model<double, kMaxJoints>(const DhChain<double, kMaxJoints>&,
                                               const JointVector<double, kMaxJoints>&,
                                               const JointVector<double, kMaxJoints>&,
                                               WireModel<double, kMaxJoints>&);
template Status link_states<float, kMaxJoints>(const WireModel<float, kMaxJoints>&,
                                               LinkState<float> (&)[kMaxJoints + 1], std::size_t&);
template Status link_states<double, kMaxJoints>(const WireModel<double, kMaxJoints>&,
                                                LinkState<double> (&)[kMaxJoints + 1],
                                                std::size_t&);
template Status check_joint_limits<float, kMaxJoints>(const DhChain<float, kMaxJoints>&,
                                                      const JointVector<float, kMaxJoints>&,
                                                      const JointVector<float, kMaxJoints>&);
template Status check_joint_limits<double, kMaxJoints>(const DhChain<double, kMaxJoints>&,
                                                       const JointVector<double, kMaxJoints>&,
                                                       const JointVector<double, kMaxJoints>&);
template Status make_preset<float>(Preset, DhChain<float, kMaxJoints>&);
template Status make_preset<double>(Preset, DhChain<double, kMaxJoints>&);
}  // namespace dz
