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

#include "firmware/black_channel/link_diag.hpp"
#include "firmware/black_channel/receiver.hpp"
#include "firmware/executive/executive.hpp"
#include "firmware/io/wire_adapter.hpp"
#include "firmware/protocol/diagnostics.hpp"
#include "firmware/protocol/human_frame.hpp"
#include "hal/host/posix_clock.hpp"
#include "sim/dzfw/config_file.hpp"
#include "sim/dzfw/replay_io.hpp"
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

const char* state_name(dz::fw::SafetyState s) {
  switch (s) {
    case dz::fw::SafetyState::Boot: return "BOOT";
    case dz::fw::SafetyState::Selftest: return "SELFTEST";
    case dz::fw::SafetyState::WaitInputs: return "WAIT_INPUTS";
    case dz::fw::SafetyState::Run: return "RUN";
    case dz::fw::SafetyState::ProtectiveStop: return "PROTECTIVE_STOP";
    case dz::fw::SafetyState::Fault: return "FAULT";
  }
  return "?";
}
const char* kCauseNames[dz::fw::kStopCauseCount] = {
    "vision_stale", "sensor_blind", "robot_watchdog", "human_in_zone", "robot_disobeys",
    "channels_disagree", "core_error", "joint_limits", "sequence_gap", "actual_zone",
    "controller_fault", "robot_crc_rate", "vision_crc_rate"};
const char* kFaultNames[dz::fw::kFaultCauseCount] = {
    "none", "selftest_config_crc", "selftest_kat", "runtime_config_crc", "cycle_overrun",
    "stop_not_honoured", "time_went_backwards"};

std::string causes_text(std::uint32_t bits) {
  std::string s;
  for (std::size_t i = 0; i < dz::fw::kStopCauseCount; ++i)
    if (bits & (1u << i)) s += (s.empty() ? "" : ",") + std::string(kCauseNames[i]);
  return s.empty() ? "none" : s;
}

std::string rejects_text(const std::uint32_t* r) {
  std::string s;
  for (std::size_t i = 1; i < dz::fw::kRejectReasonSlots; ++i)
    if (r[i] != 0)
      s += " " + std::string(dz::proto::to_string(static_cast<dz::proto::Reject>(i))) + "=" +
           std::to_string(r[i]);
  return s.empty() ? " none" : s;
}

// Static storage, as on the target (FwState ~70 kB, a HumanFrame PDU ~40 kB).
dz::fw::FwState<float> g_fw;
dz::fw::FwState<float> g_pre;  // g_fw before the cycle's step() (re-measurement, below)
dz::fw::CycleInputs<float> g_in;
dz::proto::HumanFramePdu g_frame;
std::uint8_t g_rx[dz::proto::kMaxPduBytes];

std::uint64_t thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000u + static_cast<std::uint64_t>(ts.tv_nsec) / 1000u;
}

}  // namespace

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
    else if (a == "--max-seconds") max_seconds = std::atof(val().c_str());
    else if (a == "--robot-delay-us") robot_delay_us = static_cast<std::uint32_t>(std::atol(val().c_str()));
    else if (a == "--vision-delay-us") vision_delay_us = static_cast<std::uint32_t>(std::atol(val().c_str()));
    else if (a == "--epoch-us") epoch_us = std::strtoull(val().c_str(), nullptr, 10);
    else if (a == "--cell") cell = static_cast<unsigned>(std::atoi(val().c_str()));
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

  const std::uint16_t c16 = static_cast<std::uint16_t>(cell);
  bc::LinkConfig rc;  // docs/protocol.md 8.1
  rc.connection_id = static_cast<std::uint16_t>(0x0100 + c16);
  rc.type = proto::PduType::RobotState;
  // The receivers' watchdogs are one period longer than the executive's: a black-channel resync
  // (a new session after the watchdog, docs/protocol.md 8.2) always follows a protective stop.
  rc.watchdog_us = static_cast<std::uint32_t>(cfg.robot_watchdog_us + cfg.period_us);
  rc.max_sequence_gap = cfg.max_robot_gap;
  rc.max_delay_growth_us = robot_delay_us;
  rc.clock_drift_ppm = 200;
  bc::LinkConfig vc;
  vc.connection_id = static_cast<std::uint16_t>(0x0300 + c16);
  vc.type = proto::PduType::HumanFrame;
  vc.watchdog_us = static_cast<std::uint32_t>(cfg.vision_max_age_us + cfg.period_us);
  vc.max_sequence_gap = cfg.max_vision_gap;
  vc.max_delay_growth_us = vision_delay_us;
  vc.clock_drift_ppm = 200;
  bc::LinkConfig qc;  // ResetRequest (docs/protocol.md 6.2): sporadic, on the robot link
  qc.connection_id = static_cast<std::uint16_t>(0x0500 + c16);
  qc.type = proto::PduType::ResetRequest;
  qc.watchdog_us = 1000000;
  qc.max_sequence_gap = 1000;
  qc.max_delay_growth_us = 100000;
  qc.clock_drift_ppm = 200;
  bc::LinkRx robot_rx(rc), vision_rx(vc), reset_rx(qc);

  hal::host::PosixMonotonicClock clock;
  hal::MonotonicTime t;
  if (clock.now(t) != hal::Status::Ok) return 1;
  const std::uint64_t t0 = t.us;
  const double tlog0 = epoch_us != 0 ? double(epoch_us) : double(t0);
  const std::uint16_t session = static_cast<std::uint16_t>((t0 ^ (t0 >> 16)) % 0xFFFE + 1);
  bc::LinkTx cmd_tx{static_cast<std::uint16_t>(0x0200 + c16), session, 1};
  bc::LinkTx diag_tx{static_cast<std::uint16_t>(0x0400 + c16), session, 1};
  std::printf("dzfw: start robot=%s vision=%s config=%s crc=0x%08x period_us=%llu budget_us=%llu mlock=%d\n",
              robot_spec.c_str(), vision_spec.c_str(), config_path.empty() ? "(default)" : config_path.c_str(),
              cfg.crc, static_cast<unsigned long long>(cfg.period_us),
              static_cast<unsigned long long>(cfg.cycle_budget_us), locked ? 1 : 0);

  fw::Micros last_cycle_us = 0, robot_time = 0;
  std::uint64_t deadline = t0, late = 0, worst_wake_late = 0, send_errors = 0;
  std::uint64_t remeasured = 0, worst_raw_cycle = 0;  // cycles over budget at the first measurement
  fw::SafetyState state = fw::SafetyState::Boot;
  std::uint32_t causes = 0;
  std::uint64_t cycles = 0;
  const std::uint64_t end_us = max_seconds > 0 ? t0 + static_cast<std::uint64_t>(max_seconds * 1e6) : 0;
  while (!g_stop) {
    if (clock.now(t) != hal::Status::Ok) { std::fprintf(stderr, "dzfw: clock fault\n"); return 1; }
    const std::uint64_t now = t.us;
    if (end_us != 0 && now >= end_us) break;
    if (now > deadline) worst_wake_late = std::max<std::uint64_t>(worst_wake_late, now - deadline);
    // 1-2: poll and decode the links through the black channel.
    g_in.robot = fw::RobotStateIn<float>{};
    g_in.vision.rx = fw::RxVerdict::None;
    g_in.reset = fw::ResetRequestIn{};
    std::size_t n = 0;
    std::uint8_t crc_robot = 0, crc_vision = 0;  // CRC rejects this cycle (docs/protocol.md 8.5)
    for (int k = 0; k < 16 && robot.receive(g_rx, sizeof g_rx, n, now); ++k) {  // bound: 16 PDUs
      proto::Header h;
      if (n > 0 && g_rx[0] == static_cast<std::uint8_t>(proto::PduType::ResetRequest)) {
        proto::ResetRequestPdu q;
        const proto::Reject r = bc::receive(reset_rx, g_rx, n, now, h, q);
        if (r == proto::Reject::None) g_in.reset = fw::reset_from_wire(q);
        std::printf("t=%.3f reset request requester=%u nonce=0x%08x %s\n", (double(now) - tlog0) * 1e-6,
                    r == proto::Reject::None ? q.requester_id : 0u, r == proto::Reject::None ? q.nonce : 0u,
                    r != proto::Reject::None ? proto::to_string(r)
                    : g_fw.state == fw::SafetyState::Fault ? "to the executive" : "ignored (not in FAULT)");
        continue;
      }
      proto::RobotStatePdu p;
      robot_rx.poll(now);
      const bool resync = robot_rx.state != bc::LinkState::Alive;
      const proto::Reject r = bc::receive(robot_rx, g_rx, n, now, h, p);
      fw::RobotStateIn<float> ri;
      if (r == proto::Reject::None) {
        robot_time = robot_time == 0 ? h.timestamp_us : fw::unwrap_us(robot_time, h.timestamp_us);
        if (fw::robot_from_wire(p, h.sequence, robot_time, ri) == proto::Reject::None) {
          ri.resync = resync || g_in.robot.resync;
          g_in.robot = ri;
        }
      } else if (g_in.robot.rx != fw::RxVerdict::Accepted) {
        g_in.robot.rx = fw::RxVerdict::Rejected;
        g_in.robot.reject_reason = static_cast<std::uint8_t>(r);
      }
      if (fw::is_crc_reject(static_cast<std::uint8_t>(r)) && crc_robot < 255) ++crc_robot;
    }
    g_in.robot.crc_rejects = crc_robot;
    for (int k = 0; k < 4 && vision.receive(g_rx, sizeof g_rx, n, now); ++k) {  // bound: 4 frames
      proto::Header h;
      vision_rx.poll(now);
      const bool resync = vision_rx.state != bc::LinkState::Alive;
      const proto::Reject r = bc::receive(vision_rx, g_rx, n, now, h, g_frame);
      const proto::Reject m = r == proto::Reject::None ? fw::vision_from_wire(g_frame, h.sequence, g_in.vision) : r;
      if (m == proto::Reject::None) g_in.vision.resync = resync;
      if (m != proto::Reject::None && g_in.vision.rx != fw::RxVerdict::Accepted) {
        g_in.vision.rx = fw::RxVerdict::Rejected;
        g_in.vision.reject_reason = static_cast<std::uint8_t>(m);
      }
      if (fw::is_crc_reject(static_cast<std::uint8_t>(r)) && crc_vision < 255) ++crc_vision;
    }
    g_in.vision.crc_rejects = crc_vision;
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
    std::uint8_t buf[proto::kDiagnosticsPduBytes];
    const proto::SpeedCommandPdu cmd = fw::command_to_wire(out.cmd);
    std::size_t len = proto::encode_pdu(cmd_tx.next(static_cast<std::uint32_t>(now)), cmd, buf, sizeof buf);
    if (len == 0 || robot.send(buf, len) != hal::Status::Ok) ++send_errors;
    if (out.diag_due) {
      proto::DiagnosticsPdu d = fw::diagnostics(g_fw, cfg);
      // Per PDU, not per cycle: the receivers' own counters (the executive sees one verdict per
      // cycle and none in FAULT), including their watchdog expiries.
      bc::fill_link_diag(robot_rx, d.links[0]);
      bc::fill_link_diag(vision_rx, d.links[1]);
      len = proto::encode_pdu(diag_tx.next(static_cast<std::uint32_t>(now)), d, buf, sizeof buf);
      if (len == 0 || robot.send(buf, len) != hal::Status::Ok) ++send_errors;
    }
    if (out.state != state || (out.state == fw::SafetyState::ProtectiveStop && out.causes != causes)) {
      std::printf("t=%.3f state %s -> %s causes=%s code=0x%04x fault=%s delta=%.4f\n",
                  (double(now) - tlog0) * 1e-6, state_name(state), state_name(out.state),
                  causes_text(out.causes).c_str(), out.cmd.diag_code,
                  kFaultNames[static_cast<std::size_t>(out.fault) % fw::kFaultCauseCount],
                  double(out.cmd.delta));
      state = out.state;
      causes = out.causes;
    }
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
              static_cast<unsigned long long>(cycles), state_name(state), c.state_changes,
              c.monitor_trips, c.overruns, static_cast<unsigned long long>(late),
              static_cast<unsigned long long>(worst_wake_late),
              static_cast<unsigned long long>(c.cycle_worst_us),
              c.cycle_samples ? double(c.cycle_sum_us) / c.cycle_samples : 0.0,
              static_cast<unsigned long long>(send_errors), g_fw.diag_code,
              static_cast<unsigned long long>(remeasured), static_cast<unsigned long long>(worst_raw_cycle));
  std::string ep;
  for (std::size_t i = 0; i < fw::kStopCauseCount; ++i)
    if (c.cause_episodes[i]) ep += " " + std::string(kCauseNames[i]) + "=" + std::to_string(c.cause_episodes[i]);
  std::printf("dzfw: summary cause_episodes:%s\n", ep.empty() ? " none" : ep.c_str());
  // Every PDU's verdict, from the black-channel receivers (the executive counts one per cycle).
  std::printf("dzfw: summary robot accepted=%u lost=%u watchdog_expiries=%u rejects:%s\n",
              robot_rx.counters.n[0], robot_rx.lost, robot_rx.watchdog_expiries,
              rejects_text(robot_rx.counters.n).c_str());
  std::printf("dzfw: summary vision accepted=%u lost=%u watchdog_expiries=%u rejects:%s\n",
              vision_rx.counters.n[0], vision_rx.lost, vision_rx.watchdog_expiries,
              rejects_text(vision_rx.counters.n).c_str());
  if (recorder.is_open()) {
    const std::uint32_t recorded = recorder.count();
    const bool closed = recorder.close();
    std::printf("dzfw: summary record %s cycles=%u errors=%llu%s\n", record_path.c_str(), recorded,
                static_cast<unsigned long long>(record_errors), closed ? "" : " (cannot finish the file)");
  }
  std::printf("dzfw: summary reset accepted_pdus=%u rejects:%s resets accepted=%u refused=%u\n",
              reset_rx.counters.n[0], rejects_text(reset_rx.counters.n).c_str(), c.resets_accepted,
              c.resets_refused);
  std::printf("dzfw: summary channel2 confirmed=%u limited=%u disagree=%u fault=%u\n", c.c2_verdicts[0],
              c.c2_verdicts[1], c.c2_verdicts[2], c.c2_verdicts[3]);
  return 0;
}
