// dz robot-emu: the robot controller model speaking the robot link (docs/firmware.md
// "Emulators"): RobotState out every 2 ms, SpeedCommand in, the Comau Smart SiX of `dz demo`
// following the bridge cycle through sim/plant's scaled-time controller at the delta received.
// It keeps the ground truth (its own q, the scripted human at the same scenario time) and runs
// the referee (sim/referee) in a worker thread off the real-time loop
// (sim/emu/referee_worker.hpp); every change of the received command is logged with its time.
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <memory>

#include "sim/dz/commands.hpp"
#include "sim/emu/emu_common.hpp"
#include "sim/emu/link_io.hpp"
#include "sim/emu/referee_worker.hpp"
#include "sim/emu/robot_model.hpp"

namespace dz::cli {

const char* robot_emu_usage() {
  return "usage: dz robot-emu --link SPEC [--max-seconds S] [--epoch-us T] [--cell N]\n"
         "                    [--trace FILE] [--bvh FILE] [--fault KIND --fault-at S --fault-for S]...\n"
         "                    [--reset-at S --reset-crc HEX [--requester N]]\n"
         "  robot controller emulator on the robot link (udp:L>P or cannelloni:L>P); KIND: crc,\n"
         "  repeat, reorder, loss, delay, foreign, masquerade, misaddress, ignore-delta, freeze.\n"
         "  Decodes the Diagnostics it receives (a line per change of state/code/nonce). From\n"
         "  --reset-at S on, while the Diagnostics report FAULT, sends a ResetRequest for the\n"
         "  published nonce with the token of configuration CRC HEX (`dzfw --check-config`), at\n"
         "  most 3 attempts (docs/protocol.md 6.2)\n";
}

int run_robot_emu(const std::vector<std::string>& argv) {
  std::vector<std::string> valued = emu::common_valued();
  valued.push_back("link");
  valued.push_back("trace");
  valued.push_back("reset-at");
  valued.push_back("reset-crc");
  valued.push_back("requester");
  const Args a = parse_args(argv, valued, {"help"});
  if (a.has("help")) {
    std::fputs(robot_emu_usage(), stdout);
    return kExitOk;
  }
  emu::EmuCommon c;
  emu::parse_common(a, c, [](emu::FaultKind k) {
    return emu::is_comm_fault(k) || k == emu::FaultKind::IgnoreDelta || k == emu::FaultKind::Freeze;
  });
  if (!a.has("link")) throw UsageError("--link SPEC is required");
  emu::ResetPlan reset;
  reset.wanted = a.has("reset-at");
  reset.at = emu::number_option(a, "reset-at", 0, 0, 86400);
  char* crc_end = nullptr;
  const std::string crc_text = a.get("reset-crc", "");
  const unsigned long reset_crc = std::strtoul(crc_text.c_str(), &crc_end, 16);
  const std::uint64_t requester = emu::integer_option(a, "requester", 1, 1, 0xFFFF);
  if (reset.wanted && (crc_text.empty() || *crc_end != '\0' || reset_crc > 0xFFFFFFFFul))
    throw UsageError("--reset-at S needs --reset-crc HEX (the configuration CRC, dzfw --check-config)");
  reset.crc = static_cast<std::uint32_t>(reset_crc);
  reset.requester = static_cast<std::uint16_t>(requester);
  emu::PduLink link;
  std::string err;
  if (!link.open(a.get("link", ""), err)) throw UsageError(err);
  std::FILE* trace = nullptr;
  if (a.has("trace")) {
    trace = std::fopen(a.get("trace", "").c_str(), "w");
    if (!trace) throw UsageError("cannot write '" + a.get("trace", "") + "'");
    emu::write_trace_header(trace);
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const sim::DemoScenario d = emu::load_scenario(c);
  const std::uint64_t start = emu::mono_us();
  emu::RobotEmu robot(d, c.faults, c.cell, start, link, stdout, reset);
  emu::RefereeWorker referee(robot.referee(), trace);
  robot.set_referee_worker(&referee);
  emu::install_stop_handlers();
  std::printf("robot-emu: start link=%s epoch_us=%llu faults=%zu\n", a.get("link", "").c_str(),
              static_cast<unsigned long long>(c.epoch_us), c.faults.windows.size());
  const emu::FaultWindow* last_fault = nullptr;
  std::uint64_t deadline = start;
  const std::uint64_t end = c.max_seconds > 0 ? start + static_cast<std::uint64_t>(c.max_seconds * 1e6) : 0;
  while (!emu::g_emu_stop) {
    const std::uint64_t now = emu::mono_us();
    if (end != 0 && now >= end) break;
    const double t = (double(now) - double(c.epoch_us)) * 1e-6;
    emu::log_fault_edges(c.faults, t, last_fault);
    emu::RobotTraceRow row;
    // One plant step per elapsed period (a late wake-up catches up).
    if (!robot.period(t, now, (now - start) / 2000 + 1, row)) {
      std::fprintf(stderr, "robot-emu: a joint is not representable on the wire\n");
      return kExitFailure;
    }
    emu::wait_next_period(deadline, 2000);
  }
  referee.finish();  // judges what is still queued (the trace rows are the worker's)
  if (trace) std::fclose(trace);
  const emu::RefereeTally& tally = referee.tally();
  std::printf("robot-emu: summary steps=%llu commands=%llu violations=%llu contacts=%llu "
              "min_separation=%.4f tau=%.3f sent=%llu altered=%llu judged=%llu referee_max_backlog=%zu\n",
              static_cast<unsigned long long>(robot.steps()), static_cast<unsigned long long>(robot.commands()),
              static_cast<unsigned long long>(tally.violations),
              static_cast<unsigned long long>(tally.contacts), tally.min_separation,
              robot.plant_state().tau, static_cast<unsigned long long>(robot.sender().sent()),
              static_cast<unsigned long long>(robot.sender().altered()),
              static_cast<unsigned long long>(tally.judged), referee.max_backlog());
  std::printf("robot-emu: summary %s reset_requests=%d\n", robot.diag().summary().c_str(), robot.reset_attempts());
  return kExitOk;
}

}  // namespace dz::cli
