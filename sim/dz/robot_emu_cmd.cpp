// dz robot-emu: the robot controller model speaking the robot link (docs/firmware.md
// "Emulators"): RobotState out every 2 ms, SpeedCommand in, the Comau Smart SiX of `dz demo`
// following the bridge cycle through sim/plant's scaled-time controller at the delta received.
// It keeps the ground truth (its own q, the scripted human at the same scenario time) and runs
// the referee (sim/referee) inline; every change of the received command is logged with its time.
#include <cmath>
#include <cstdio>
#include <memory>

#include "firmware/black_channel/receiver.hpp"
#include "firmware/protocol/quantize.hpp"
#include "firmware/protocol/reset_request.hpp"
#include "firmware/protocol/robot_link.hpp"
#include "firmware/state/reset_token.hpp"
#include "sim/dz/commands.hpp"
#include "sim/emu/diag_monitor.hpp"
#include "sim/emu/emu_common.hpp"
#include "sim/plant/controller.hpp"
#include "sim/referee/referee.hpp"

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
  const bool reset_wanted = a.has("reset-at");
  const double reset_at = std::strtod(a.get("reset-at", "0").c_str(), nullptr);
  char* crc_end = nullptr;
  const std::string crc_text = a.get("reset-crc", "");
  const unsigned long reset_crc = std::strtoul(crc_text.c_str(), &crc_end, 16);
  const long requester = std::strtol(a.get("requester", "1").c_str(), nullptr, 10);
  if (reset_wanted && (!(reset_at >= 0) || crc_text.empty() || *crc_end != '\0' || reset_crc > 0xFFFFFFFFul))
    throw UsageError("--reset-at S needs --reset-crc HEX (the configuration CRC, dzfw --check-config)");
  if (requester < 1 || requester > 0xFFFF) throw UsageError("--requester: 1..65535");
  emu::PduLink link;
  std::string err;
  if (!link.open(a.get("link", ""), err)) throw UsageError(err);
  std::FILE* trace = nullptr;
  if (a.has("trace")) {
    trace = std::fopen(a.get("trace", "").c_str(), "w");
    if (!trace) throw UsageError("cannot write '" + a.get("trace", "") + "'");
    std::fputs("t,rx,delta,stop,category,state,code,s,separation,delta_ref,violation\n", trace);
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const sim::DemoScenario d = emu::load_scenario(c);
  sim::ScaledTimeController plant(*d.cycle, 0.002);
  // The braking of dzfw's configuration for this robot (docs/firmware.md, system tests).
  BrakingPolicy<double> braking;
  braking.mode = BrakingPolicy<double>::Constant;
  braking.Tb = 0.2823;
  braking.Tr = 0.01;
  braking.n_joints = d.chain.n_joints;
  const sim::Referee referee(d.chain, *d.track, d.geometry->bones(), d.geometry->radii(), braking);

  const std::uint16_t cell = static_cast<std::uint16_t>(c.cell);
  bc::LinkConfig cc;
  cc.connection_id = static_cast<std::uint16_t>(0x0200 + cell);
  cc.type = proto::PduType::SpeedCommand;
  cc.watchdog_us = 20000;
  cc.max_sequence_gap = 4;
  cc.max_delay_growth_us = 5000;
  cc.clock_drift_ppm = 200;
  bc::LinkRx cmd_rx(cc);
  const std::uint64_t start = emu::mono_us();
  bc::LinkTx tx{static_cast<std::uint16_t>(0x0100 + cell),
                static_cast<std::uint16_t>((start ^ (start >> 20)) % 0xFFFE + 1), 1};
  emu::FaultySender sender(link, c.faults, static_cast<std::uint16_t>(0x0100 + (cell % 255) + 1),
                           static_cast<std::uint16_t>(0x0400 + cell));
  bc::LinkTx reset_tx{static_cast<std::uint16_t>(0x0500 + cell),
                      static_cast<std::uint16_t>((start ^ (start >> 12)) % 0xFFFE + 1), 1};
  emu::DiagMonitor diag(c.cell);
  constexpr int kMaxResetAttempts = 3;
  int reset_attempts = 0;
  std::uint32_t reset_nonce_sent = 0;
  emu::install_stop_handlers();
  std::printf("robot-emu: start link=%s epoch_us=%llu faults=%zu\n", a.get("link", "").c_str(),
              static_cast<unsigned long long>(c.epoch_us), c.faults.windows.size());

  proto::SpeedCommandPdu cmd;  // last accepted; none yet: stop
  std::uint64_t model_steps = 0;  // plant steps taken (model time = start + 2 ms each)
  std::uint64_t cmd_rx_us = 0, steps = 0, violations = 0, contacts = 0, cmds = 0;
  bool have_cmd = false, last_stop = true;
  double min_sep = 1e9, frozen_q_t = 0;
  std::uint32_t last_echo = 0;
  proto::RobotStatePdu frozen{};
  bool was_frozen = false;
  const emu::FaultWindow* last_fault = nullptr;
  std::uint64_t deadline = start;
  std::uint8_t buf[proto::kDiagnosticsPduBytes + 64];
  const std::uint64_t end = c.max_seconds > 0 ? start + static_cast<std::uint64_t>(c.max_seconds * 1e6) : 0;
  while (!emu::g_emu_stop) {
    const std::uint64_t now = emu::mono_us();
    if (end != 0 && now >= end) break;
    const double t = (double(now) - double(c.epoch_us)) * 1e-6;
    emu::log_fault_edges(c.faults, t, last_fault);
    // SpeedCommand(s) in.
    std::size_t n = 0;
    std::uint8_t rx[proto::kDiagnosticsPduBytes + 64];
    for (int k = 0; k < 16 && link.receive(rx, sizeof rx, n, now); ++k) {
      proto::Header h;
      proto::SpeedCommandPdu p;
      if (n > 0 && rx[0] == static_cast<std::uint8_t>(proto::PduType::Diagnostics)) {
        diag.push(rx, n, now, t);
        continue;
      }
      if (bc::receive(cmd_rx, rx, n, now, h, p) != proto::Reject::None) continue;
      cmd = p;
      have_cmd = true;
      cmd_rx_us = now;
      last_echo = h.sequence;
      ++cmds;
      const bool stop = p.stop_request != 0;
      if (stop != last_stop)
        std::printf("t=%.4f rx %s delta=%.4f category=%u state=%u code=0x%04x\n", t, stop ? "stop" : "run",
                    double(p.delta) / proto::kDeltaOne, p.stop_category,
                    static_cast<unsigned>(p.safety_state), p.diagnostic_code);
      last_stop = stop;
    }
    // Authenticated reset (docs/protocol.md 6.2): answer the nonce of a FAULT once per nonce.
    if (reset_wanted && t >= reset_at && reset_attempts < kMaxResetAttempts && diag.have() &&
        diag.last().safety_state == proto::SafetyState::Fault && diag.last().reset_nonce != 0 &&
        diag.last().reset_nonce != reset_nonce_sent) {
      proto::ResetRequestPdu q;
      q.nonce = diag.last().reset_nonce;
      q.token = fw::reset_token(static_cast<std::uint32_t>(reset_crc), q.nonce);
      q.requester_id = static_cast<std::uint16_t>(requester);
      std::uint8_t rb[proto::kResetRequestPduBytes];
      const std::size_t len = proto::encode_pdu(reset_tx.next(static_cast<std::uint32_t>(now)), q, rb, sizeof rb);
      const bool sent = len != 0 && link.send(rb, len) == hal::Status::Ok;
      reset_nonce_sent = q.nonce;
      ++reset_attempts;
      std::printf("t=%.4f reset request %d nonce=0x%08x token=0x%08x %s\n", t, reset_attempts, q.nonce,
                  q.token, sent ? "sent" : "NOT sent");
    }
    // The controller's own link watchdog: no valid command for 20 ms -> delta 0.
    const bool cmd_fresh = have_cmd && now - cmd_rx_us <= 20000;
    double delta = cmd_fresh && cmd.stop_request == 0 ? double(cmd.delta) / proto::kDeltaOne : 0.0;
    if (c.faults.active(emu::FaultKind::IgnoreDelta, t)) delta = 1.0;
    const bool freeze = c.faults.active(emu::FaultKind::Freeze, t) != nullptr;
    // The plant advances one step per elapsed period (a late wake-up catches up), so that its
    // model time k * 2 ms, which timestamps q like a controller's sample clock, tracks real time.
    const std::uint64_t due = (now - start) / 2000 + 1;
    std::uint64_t catch_up = 0;
    while (model_steps < due && catch_up++ < 50) {  // bound: 50 periods (100 ms) per wake-up
      if (!freeze) plant.step(delta);
      ++model_steps;
    }
    const sim::PlantState& st = plant.state();
    // Referee on the ground truth (scenario time t, the human's true position then).
    const double tt = t < 0 ? 0 : t;
    const sim::RefereeVerdict v = referee.check(tt, st.q, st.qd_n, freeze ? 0.0 : st.s);
    ++steps;
    if (v.violation) ++violations;
    if (v.contact) ++contacts;
    min_sep = std::fmin(min_sep, v.separation);
    if (trace)
      std::fprintf(trace, "%.4f,%d,%.5f,%u,%u,%u,%u,%.5f,%.4f,%.5f,%d\n", t, cmd_fresh ? 1 : 0,
                   double(cmd.delta) / proto::kDeltaOne, cmd.stop_request, cmd.stop_category,
                   static_cast<unsigned>(cmd.safety_state), cmd.diagnostic_code, st.s, v.separation,
                   v.delta_ref, v.violation ? 1 : 0);
    // RobotState out (a frozen controller repeats q and its timestamp; the sequence counts).
    proto::RobotStatePdu p;
    p.joint_count = static_cast<std::uint8_t>(d.chain.n_joints);
    p.status = proto::ControllerStatus::Running;
    p.applied_delta = proto::delta_to_wire_up(st.s);
    p.echo_command_sequence = last_echo;
    for (std::size_t i = 0; i < d.chain.n_joints; ++i) {
      const auto j = static_cast<Eigen::Index>(i);
      if (!proto::angle_to_wire(st.q[j], &p.q_urad[i]) || !proto::speed_to_wire(st.qd_n[j], &p.qd_n_urad_s[i])) {
        std::fprintf(stderr, "robot-emu: joint %zu not representable on the wire\n", i);
        return kExitFailure;
      }
    }
    std::uint32_t ts = static_cast<std::uint32_t>(start + model_steps * 2000);
    if (freeze) {
      if (!was_frozen) { frozen = p; frozen_q_t = double(now); }
      p = frozen;
      ts = static_cast<std::uint32_t>(static_cast<std::uint64_t>(frozen_q_t));
    }
    was_frozen = freeze;
    sender.send(t, now, tx.next(ts), [&p](const proto::Header& h, std::uint8_t* b, std::size_t cap) {
      return proto::encode_pdu(h, p, b, cap);
    });
    sender.pump(now);
    (void)buf;
    emu::wait_next_period(deadline, 2000);
  }
  if (trace) std::fclose(trace);
  std::printf("robot-emu: summary steps=%llu commands=%llu violations=%llu contacts=%llu "
              "min_separation=%.4f tau=%.3f sent=%llu altered=%llu\n",
              static_cast<unsigned long long>(steps), static_cast<unsigned long long>(cmds),
              static_cast<unsigned long long>(violations), static_cast<unsigned long long>(contacts), min_sep,
              plant.state().tau, static_cast<unsigned long long>(sender.sent()),
              static_cast<unsigned long long>(sender.altered()));
  std::printf("robot-emu: summary %s reset_requests=%d\n", diag.summary().c_str(), reset_attempts);
  return kExitOk;
}

}  // namespace dz::cli
