// Explicit float (target) and double (host reference) instantiations of the firmware templates,
// compiled with the safety flags (-Werror, -fno-exceptions, -fno-rtti) on the host and for the
// Cortex-M7 (toolchain/target-check.sh builds dz_firmware too).
#include "firmware/channel2/channel2.hpp"

namespace dz::fw {

template Status build_cover<float>(const HumanShape<float>*, std::size_t, float, SphereCover<float>&);
template Status build_cover<double>(const HumanShape<double>*, std::size_t, double, SphereCover<double>&);
template C2Outcome<float> channel2_check<float, kMaxJoints>(
    const DhChain<float, kMaxJoints>&, const JointVector<float, kMaxJoints>&,
    const JointVector<float, kMaxJoints>&, const WireModel<float, kMaxJoints>&,
    const SphereCover<float>&, const SafetyParams<float>&, float, const Channel2Config<float>&,
    SphereCover<float>&);
template C2Outcome<double> channel2_check<double, kMaxJoints>(
    const DhChain<double, kMaxJoints>&, const JointVector<double, kMaxJoints>&,
    const JointVector<double, kMaxJoints>&, const WireModel<double, kMaxJoints>&,
    const SphereCover<double>&, const SafetyParams<double>&, double, const Channel2Config<double>&,
    SphereCover<double>&);

}  // namespace dz::fw

#include "firmware/executive/executive.hpp"
#include "firmware/io/wire_adapter.hpp"

namespace dz::fw {

template FwOutputs<float> step<float>(FwState<float>&, const FwConfig<float>&,
                                      const CycleInputs<float>&, Micros, Micros);
template FwOutputs<double> step<double>(FwState<double>&, const FwConfig<double>&,
                                        const CycleInputs<double>&, Micros, Micros);
template FwConfig<float> default_config<float>();
template FwConfig<double> default_config<double>();
template proto::DiagnosticsPdu diagnostics<float>(const FwState<float>&, const FwConfig<float>&);

}  // namespace dz::fw

namespace dz::fw {

template proto::Reject robot_from_wire<float>(const proto::RobotStatePdu&, std::uint32_t, Micros,
                                              RobotStateIn<float>&);
template proto::Reject vision_from_wire<float>(const proto::HumanFramePdu&, std::uint32_t,
                                               HumanFrameIn<float>&);
template proto::SpeedCommandPdu command_to_wire<float>(const SpeedCommandOut<float>&);

}  // namespace dz::fw
