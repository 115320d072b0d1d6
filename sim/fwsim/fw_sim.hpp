// `dz fw-sim`: the firmware in a deterministic closed loop, in virtual time (docs/firmware.md
// "fw-sim"). One process, no sockets, no clock: the real fw::step() with the real codecs and
// black-channel receivers (sim/dzfw/fw_host, the code dzfw runs) over the in-memory transports
// of hal/api/memory_transports.hpp, against the robot-controller and perception models of
// `dz robot-emu` / `dz vision-emu` (sim/emu/robot_model, vision_model) on the scenario of
// `dz demo`. Time advances by the 2 ms period; every tick runs, in this order, the vision
// emulator, the robot emulator (it takes the commands the firmware sent in the previous tick)
// and the firmware (it takes this tick's RobotState and any frame delivered). Two runs with the
// same inputs give byte-identical outputs. Host only.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>

#include "firmware/config/config.hpp"
#include "sim/emu/faults.hpp"

namespace dz::fwsim {

struct FwSimOptions {
  fw::FwConfig<float> cfg{fw::default_config<float>()};
  std::string bvh;          // the mocap clip of the demo
  double seconds{28.0};     // scenario time simulated (from t = 0)
  double lead_in{0.4};      // s the three parties run before scenario time 0 (as the system test)
  double latency{0.02};     // s, perception capture -> delivery
  double command_lag{0};    // s, SpeedCommand -> robot emulator (0: the next period)
  unsigned cell{1};
  emu::FaultPlan robot_faults, vision_faults;
};

// Figures of one run (also printed as the "fw-sim: summary" line).
struct FwSimSummary {
  std::uint64_t cycles{0};          // firmware cycles from scenario time 0
  std::uint64_t violations{0}, contacts{0};
  double min_separation{0};         // m
  double tau{0};                    // s of nominal trajectory time reached
  std::uint64_t zero_cycles{0};     // cycles (t >= 0) whose sent delta is 0
  std::uint64_t transitions{0};     // sent delta 0 <-> > 0 changes
  double total_variation{0};        // sum |delta_k - delta_{k-1}| of the sent delta
  std::uint64_t filter_lowered{0};  // cycles in which the output filter sent less than computed
  std::uint64_t raw_exceeded{0};    // cycles whose sent delta exceeds channel 1/2's (must be 0)
  double first_stop{-1};            // s, first stop request after 4 s (-1: none)
  std::uint32_t c2_verdicts[4]{};
  std::uint32_t state_changes{0};
};

// Output streams (any may be nullptr): `fw_log` gets dzfw's log lines (state changes and the
// summary), `cycles_csv` one row per firmware cycle, `robot_csv` the robot emulator's trace
// (the format of `dz robot-emu --trace`), `robot_log` the emulator's "rx stop|run" lines.
struct FwSimOutputs {
  std::FILE* fw_log{nullptr};
  std::FILE* cycles_csv{nullptr};
  std::FILE* robot_csv{nullptr};
  std::FILE* robot_log{nullptr};
};

// Runs the closed loop. Throws sim::InputError (the clip) or std::runtime_error (a value not
// representable on the wire).
FwSimSummary run_fw_sim(const FwSimOptions& o, const FwSimOutputs& out);

}  // namespace dz::fwsim
