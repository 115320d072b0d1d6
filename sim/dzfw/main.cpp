// dzfw: the firmware (firmware/executive) as a Linux process on the host HAL (docs/firmware.md
// "dzfw"). Robot link and vision link from transport specs, the configuration from a file, the
// 2 ms period kept with absolute deadlines on CLOCK_MONOTONIC, one log line per state change,
// a final diagnostics summary on SIGINT/SIGTERM or at --max-seconds. Host only.
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "firmware/executive/executive.hpp"
#include "hal/host/posix_clock.hpp"
#include "sim/dzfw/config_file.hpp"
#include "sim/dzfw/fw_host.hpp"
#include "sim/dzfw/replay_io.hpp"
#include "sim/emu/parse_number.hpp"
#include "sim/emu/link_io.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

const char* kUsage =
    "usage: dzfw --robot SPEC --vision SPEC [--config FILE] [--max-seconds S] [--cell N]\n"
    "  --robot SPEC    robot link: RobotState and ResetRequest in, SpeedCommand + Diagnostics out\n"
    "                  (udp:LOCAL>PEER or cannelloni:LOCAL>PEER, docs/hal.md)\n"
    "  --vision SPEC   vision link: HumanFrame in (udp:LOCAL or udp:LOCAL>PEER)\n"
    "  --config FILE   key = value configuration (docs/firmware.md); default: the shipped table\n"
    "  --max-seconds S stop after S seconds (default 0 = until SIGINT/SIGTERM)\n"
    "  --cell N        connection IDs of cell N (docs/protocol.md 3.2), default 1\n"
    "  --epoch-us T    log times relative to CLOCK_MONOTONIC T us (the emulators' scenario time)\n"
    "  --check-config  load and validate the configuration, print its CRC, exit (0 ok, 2 refused)\n"
    "  --robot-delay-us U, --vision-delay-us U\n"
    "                  black-channel delay-growth bounds (docs/protocol.md 8.1: 1000, 20000)\n"
    "  --record FILE   record every cycle's step() inputs and outputs (docs/firmware-replay.md)\n"
    "exit: 0 clean stop, 1 runtime failure, 2 usage or configuration error\n";

// Static storage, as on the target (FwState ~70 kB).
dz::fw::FwState<float> g_fw;
dz::fw::FwState<float> g_pre;  // g_fw before the cycle's step() (re-measurement, below)
dz::fw::CycleInputs<float> g_in;

std::uint64_t thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000u + static_cast<std::uint64_t>(ts.tv_nsec) / 1000u;
}

}  // namespace

// The number `text` of option `name` in [lo, hi], whole if `whole` (emu::parse_number); exits 2
// with the usage otherwise (an integrator's typo must not start the firmware with a default or a
// wrapped value).
static double option_number(const char* name, const std::string& text, double lo, double hi, bool whole) {
  double x = 0;
  if (!dz::emu::parse_number(text, lo, hi, whole, x)) {
    std::fprintf(stderr, "dzfw: %s: expected a %s in [%.17g, %.17g], got '%s'\n%s", name,
                 whole ? "whole number" : "number", lo, hi, text.c_str(), kUsage);
    std::exit(2);
  }
  return x;
}

int main(int argc, char** argv) {
  using namespace dz;
  std::string robot_spec, vision_spec, config_path, record_path;
  double max_seconds = 0;
  unsigned cell = 1;
  std::uint64_t epoch_us = 0;  // log time base (CLOCK_MONOTONIC us); 0: dzfw's start
  std::uint32_t robot_delay_us = 1000, vision_delay_us = 20000;
  bool check_config = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto val = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "dzfw: %s needs a value\n%s", a.c_str(), kUsage);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--robot") robot_spec = val();
    else if (a == "--vision") vision_spec = val();
    else if (a == "--config") config_path = val();
    else if (a == "--record") record_path = val();
    else if (a == "--max-seconds") max_seconds = option_number("--max-seconds", val(), 0, 86400, false);
    else if (a == "--robot-delay-us") robot_delay_us = static_cast<std::uint32_t>(option_number("--robot-delay-us", val(), 0, 1e6, true));
    else if (a == "--vision-delay-us") vision_delay_us = static_cast<std::uint32_t>(option_number("--vision-delay-us", val(), 0, 1e6, true));
    else if (a == "--epoch-us") epoch_us = static_cast<std::uint64_t>(option_number("--epoch-us", val(), 0, 9007199254740992.0, true));
    else if (a == "--cell") cell = static_cast<unsigned>(option_number("--cell", val(), 1, 255, true));
    else if (a == "--check-config") check_config = true;
    else if (a == "--help" || a == "-h") { std::fputs(kUsage, stdout); return 0; }
    else { std::fprintf(stderr, "dzfw: unknown option '%s'\n%s", a.c_str(), kUsage); return 2; }
  }
  if (check_config) {  // the integrator's check of a file, and the CRC a reset requester needs
    fwhost::Cfg c = fw::default_config<float>();
    std::string e;
    if (!config_path.empty() && !fwhost::load_config_file(config_path, c, e)) {
      std::fprintf(stderr, "dzfw: %s\n", e.c_str());
      return 2;
    }
    std::printf("dzfw: config %s ok crc=0x%08x\n", config_path.empty() ? "(default)" : config_path.c_str(), c.crc);
    return 0;
  }
  if (robot_spec.empty() || vision_spec.empty() || cell < 1 || cell > 255 || max_seconds < 0) {
    std::fprintf(stderr, "dzfw: --robot and --vision are required (cell 1..255)\n%s", kUsage);
    return 2;
  }
  fwhost::Cfg cfg = fw::default_config<float>();
  std::string err;
  if (!config_path.empty() && !fwhost::load_config_file(config_path, cfg, err)) {
    std::fprintf(stderr, "dzfw: %s\n", err.c_str());
    return 2;
  }
  fwhost::ReplayRecorder recorder;  // --record: the replay of this run (docs/firmware-replay.md)
  if (!record_path.empty() && !recorder.open(record_path, cfg, err)) {
    std::fprintf(stderr, "dzfw: %s\n", err.c_str());
    return 2;
  }
  std::uint64_t record_errors = 0;
  emu::PduLink robot, vision;
  if (!robot.open(robot_spec, err) || !vision.open(vision_spec, err)) {
    std::fprintf(stderr, "dzfw: %s\n", err.c_str());
    return 2;
  }
  // No page faults inside the cycle once running (best effort: needs RLIMIT_MEMLOCK).
  const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);

  hal::host::PosixMonotonicClock clock;
  hal::MonotonicTime t;
  if (clock.now(t) != hal::Status::Ok) return 1;
  const std::uint64_t t0 = t.us;
  const double tlog0 = epoch_us != 0 ? double(epoch_us) : double(t0);
  const std::uint16_t session = static_cast<std::uint16_t>((t0 ^ (t0 >> 16)) % 0xFFFE + 1);
  fwhost::FwLinks links(cfg, fwhost::FwLinkOptions{cell, robot_delay_us, vision_delay_us, session, stdout});
  std::printf("dzfw: start robot=%s vision=%s config=%s crc=0x%08x period_us=%llu budget_us=%llu mlock=%d\n",
              robot_spec.c_str(), vision_spec.c_str(), config_path.empty() ? "(default)" : config_path.c_str(),
              cfg.crc, static_cast<unsigned long long>(cfg.period_us),
              static_cast<unsigned long long>(cfg.cycle_budget_us), locked ? 1 : 0);

  fw::Micros last_cycle_us = 0;
  std::uint64_t deadline = t0, late = 0, worst_wake_late = 0;
  std::uint64_t remeasured = 0, worst_raw_cycle = 0;  // cycles over budget at the first measurement
  std::uint64_t cycles = 0;
  const std::uint64_t end_us = max_seconds > 0 ? t0 + static_cast<std::uint64_t>(max_seconds * 1e6) : 0;
  while (!g_stop) {
    if (clock.now(t) != hal::Status::Ok) { std::fprintf(stderr, "dzfw: clock fault\n"); return 1; }
    const std::uint64_t now = t.us;
    if (end_us != 0 && now >= end_us) break;
    if (now > deadline) worst_wake_late = std::max<std::uint64_t>(worst_wake_late, now - deadline);
    // 1-2: poll and decode the links through the black channel.
    links.poll(robot, vision, now, (double(now) - tlog0) * 1e-6, g_fw.state == fw::SafetyState::Fault, g_in);
    // 3-6: the executive.
    const fw::Micros passed_last_cycle_us = last_cycle_us;  // for --record
    g_pre = g_fw;  // the state before step(), to re-measure a cycle that looks over budget
    const std::uint64_t cpu0 = thread_cpu_us();
    const fw::FwOutputs<float> out = fw::step(g_fw, cfg, g_in, now, last_cycle_us);
    // step()'s duration, judged by the next step() against the budget: its CPU time, because on
    // a shared host the wall time also holds other processes' time slices that the target's
    // dedicated core does not have; the wall-clock lateness is reported apart (missed_periods,
    // worst_wake_late_us). The thread's CPU time still holds interrupt and softirq work the
    // kernel ran on this thread (the loopback network's receive path, measured: 0.8-3.4 ms in one
    // step() whose re-run took 19-56 us). So a cycle over budget is run a second time on the
    // saved state with the same inputs (step() is a pure function of them) and the smaller of the
    // two CPU times is judged: a computation that is really over budget is over budget twice.
    std::uint64_t cycle_cpu = thread_cpu_us() - cpu0;
    if (cycle_cpu > cfg.cycle_budget_us) {
      ++remeasured;
      worst_raw_cycle = std::max(worst_raw_cycle, cycle_cpu);
      const std::uint64_t cpu1 = thread_cpu_us();
      (void)fw::step(g_pre, cfg, g_in, now, last_cycle_us);
      cycle_cpu = std::min(cycle_cpu, thread_cpu_us() - cpu1);
    }
    last_cycle_us = cycle_cpu;
    if (g_in.reset.present && out.previous == fw::SafetyState::Fault)
      std::printf("t=%.3f reset %s (resets accepted=%u refused=%u)\n", (double(now) - tlog0) * 1e-6,
                  out.state == fw::SafetyState::Fault ? "refused" : "accepted", g_fw.counters.resets_accepted,
                  g_fw.counters.resets_refused);
    ++cycles;
    if (recorder.is_open() && !recorder.add(g_in, now, passed_last_cycle_us, out, g_fw)) ++record_errors;
    // 7: encode and send.
    links.send(robot, g_fw, out, now);
    links.log_change(stdout, out, (double(now) - tlog0) * 1e-6);
    if (clock.now(t) != hal::Status::Ok) return 1;
    // Absolute deadlines: the next period boundary; missed boundaries are counted, not queued.
    deadline += cfg.period_us;
    if (t.us > deadline) {
      const std::uint64_t missed = (t.us - deadline) / cfg.period_us + 1;
      late += missed;
      deadline += missed * cfg.period_us;
    }
    if (hal::host::sleep_until(hal::MonotonicTime{deadline}) != hal::Status::Ok) return 1;
  }
  const fw::FwCounters& c = g_fw.counters;
  std::printf("dzfw: summary cycles=%llu state=%s state_changes=%u monitor_trips=%u overruns=%u "
              "missed_periods=%llu worst_wake_late_us=%llu worst_cycle_us=%llu mean_cycle_us=%.1f "
              "send_errors=%llu last_code=0x%04x remeasured_cycles=%llu worst_raw_cycle_us=%llu\n",
              static_cast<unsigned long long>(cycles), fwhost::state_name(links.state()), c.state_changes,
              c.monitor_trips, c.overruns, static_cast<unsigned long long>(late),
              static_cast<unsigned long long>(worst_wake_late),
              static_cast<unsigned long long>(c.cycle_worst_us),
              c.cycle_samples ? double(c.cycle_sum_us) / c.cycle_samples : 0.0,
              static_cast<unsigned long long>(links.send_errors()), g_fw.diag_code,
              static_cast<unsigned long long>(remeasured), static_cast<unsigned long long>(worst_raw_cycle));
  links.print_summary(stdout, c);
  if (recorder.is_open()) {
    const std::uint32_t recorded = recorder.count();
    const bool closed = recorder.close();
    std::printf("dzfw: summary record %s cycles=%u errors=%llu%s\n", record_path.c_str(), recorded,
                static_cast<unsigned long long>(record_errors), closed ? "" : " (cannot finish the file)");
  }
  return 0;
}
