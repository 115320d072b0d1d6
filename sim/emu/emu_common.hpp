// Shared by `dz robot-emu` and `dz vision-emu` (docs/firmware.md "Emulators"): the scenario clock
// (CLOCK_MONOTONIC minus a common epoch, so that both emulators and the test agree on scenario
// time), the period loop with absolute deadlines, the options every emulator takes. Host only.
#pragma once
#include <csignal>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/dz/commands.hpp"
#include "sim/emu/faults.hpp"
#include "sim/loop/demo_scenario.hpp"

namespace dz::emu {

struct EmuCommon {
  double max_seconds{0};   // 0: until SIGINT/SIGTERM
  std::uint64_t epoch_us{0};  // CLOCK_MONOTONIC us of scenario time 0
  unsigned cell{1};
  FaultPlan faults;
  std::string bvh;
};

// The number of option --k in [lo, hi] (fallback if absent); UsageError otherwise.
double number_option(const cli::Args& a, const std::string& k, double fallback, double lo, double hi);
// The whole number of option --k in [lo, hi] (fallback if absent): number_option whose value has
// no fraction; UsageError otherwise (lo, hi <= 2^53, so every admitted value is exact).
std::uint64_t integer_option(const cli::Args& a, const std::string& k, std::uint64_t fallback,
                             std::uint64_t lo, std::uint64_t hi);
// Valued options every emulator accepts.
std::vector<std::string> common_valued();
// Fills `c` from `a` (UsageError on a bad value); `allowed` filters the fault kinds.
void parse_common(const cli::Args& a, EmuCommon& c, const std::function<bool(FaultKind)>& allowed);
// The demo scenario (Comau Smart SiX on the bridge, the CMU walk-in) of `dz demo`.
sim::DemoScenario load_scenario(const EmuCommon& c);

std::uint64_t mono_us();
// Sleeps to the next period boundary (absolute deadlines; missed boundaries are skipped).
void wait_next_period(std::uint64_t& deadline, std::uint64_t period_us);
void sleep_until_us(std::uint64_t t);
extern volatile std::sig_atomic_t g_emu_stop;
void install_stop_handlers();

}  // namespace dz::emu
