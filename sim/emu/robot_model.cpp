#include "sim/emu/robot_model.hpp"

#include <cmath>

#include "firmware/protocol/quantize.hpp"
#include "firmware/protocol/reset_request.hpp"
#include "firmware/state/reset_token.hpp"
#include "sim/emu/referee_worker.hpp"

namespace dz::emu {
namespace {
BrakingPolicy<double> emulator_braking(std::size_t n_joints) {
  // The braking of dzfw's configuration for this robot (docs/firmware.md, system tests).
  BrakingPolicy<double> b;
  b.mode = BrakingPolicy<double>::Constant;
  b.Tb = 0.2823;
  b.Tr = 0.01;
  b.n_joints = n_joints;
  return b;
}
bc::LinkConfig command_link(unsigned cell) {
  bc::LinkConfig cc;
  cc.connection_id = static_cast<std::uint16_t>(0x0200 + cell);
  cc.type = proto::PduType::SpeedCommand;
  cc.watchdog_us = 20000;
  cc.max_sequence_gap = 4;
  cc.max_delay_growth_us = 5000;
  cc.clock_drift_ppm = 200;
  return cc;
}
constexpr std::uint64_t kCommandTimeoutUs = 20000;  // the controller's own link watchdog
constexpr std::uint64_t kPeriodUs = 2000;
}  // namespace

void judge(const sim::Referee& referee, RefereeSample& s, RefereeTally& tally) {
  const sim::RefereeVerdict v = referee.check(s.t < 0 ? 0 : s.t, s.q, s.qd_n, s.s);
  ++tally.judged;
  if (v.violation) ++tally.violations;
  if (v.contact) ++tally.contacts;
  tally.min_separation = std::fmin(tally.min_separation, v.separation);
  s.row.separation = v.separation;
  s.row.delta_ref = v.delta_ref;
  s.row.violation = v.violation;
}

void write_trace_header(std::FILE* f) {
  std::fputs("t,rx,delta,stop,category,state,code,s,separation,delta_ref,violation,tau\n", f);
}
void write_trace_row(std::FILE* f, const RobotTraceRow& r) {
  std::fprintf(f, "%.4f,%d,%.5f,%u,%u,%u,%u,%.5f,%.4f,%.5f,%d,%.4f\n", r.t, r.cmd_fresh ? 1 : 0, r.delta,
               r.stop, r.category, r.state, r.code, r.s, r.separation, r.delta_ref, r.violation ? 1 : 0, r.tau);
}

RobotEmu::RobotEmu(const sim::DemoScenario& d, const FaultPlan& faults, unsigned cell, std::uint64_t start_us,
                   PduPort& link, std::FILE* log, const ResetPlan& reset)
    : d_(d),
      faults_(faults),
      plant_(*d.cycle, 0.002),
      referee_(d.chain, *d.track, d.geometry->bones(), d.geometry->radii(), emulator_braking(d.chain.n_joints)),
      cmd_rx_(command_link(cell)),
      tx_{static_cast<std::uint16_t>(0x0100 + cell), static_cast<std::uint16_t>((start_us ^ (start_us >> 20)) % 0xFFFE + 1), 1},
      link_(link),
      sender_(link, faults, static_cast<std::uint16_t>(0x0100 + (cell % 255) + 1),
              static_cast<std::uint16_t>(0x0400 + cell)),
      log_(log),
      start_us_(start_us),
      reset_(reset),
      reset_tx_{static_cast<std::uint16_t>(0x0500 + cell), static_cast<std::uint16_t>((start_us ^ (start_us >> 12)) % 0xFFFE + 1), 1},
      diag_(cell) {}

void RobotEmu::receive_commands(double t, std::uint64_t now) {
  std::size_t n = 0;
  std::uint8_t rx[proto::kDiagnosticsPduBytes + 64];
  for (int k = 0; k < 16 && link_.receive(rx, sizeof rx, n, now); ++k) {  // bound: 16 PDUs per period
    proto::Header h;
    proto::SpeedCommandPdu p;
    if (n > 0 && rx[0] == static_cast<std::uint8_t>(proto::PduType::Diagnostics)) {
      diag_.push(rx, n, now, t, log_);
      continue;
    }
    if (bc::receive(cmd_rx_, rx, n, now, h, p) != proto::Reject::None) continue;
    cmd_ = p;
    have_cmd_ = true;
    cmd_rx_us_ = now;
    last_echo_ = h.sequence;
    ++cmds_;
    const bool stop = p.stop_request != 0;
    if (stop != last_stop_ && log_)
      std::fprintf(log_, "t=%.4f rx %s delta=%.4f category=%u state=%u code=0x%04x\n", t, stop ? "stop" : "run",
                   double(p.delta) / proto::kDeltaOne, p.stop_category, static_cast<unsigned>(p.safety_state),
                   p.diagnostic_code);
    last_stop_ = stop;
  }
}

void RobotEmu::maybe_reset(double t, std::uint64_t now) {
  if (!reset_.wanted || t < reset_.at || reset_attempts_ >= kMaxResetAttempts || !diag_.have() ||
      diag_.last().safety_state != proto::SafetyState::Fault || diag_.last().reset_nonce == 0 ||
      diag_.last().reset_nonce == reset_nonce_sent_)
    return;
  proto::ResetRequestPdu q;
  q.nonce = diag_.last().reset_nonce;
  q.token = fw::reset_token(reset_.crc, q.nonce);
  q.requester_id = reset_.requester;
  std::uint8_t rb[proto::kResetRequestPduBytes];
  const std::size_t len = proto::encode_pdu(reset_tx_.next(static_cast<std::uint32_t>(now)), q, rb, sizeof rb);
  const bool sent = len != 0 && link_.send(rb, len) == hal::Status::Ok;
  reset_nonce_sent_ = q.nonce;
  ++reset_attempts_;
  if (log_)
    std::fprintf(log_, "t=%.4f reset request %d nonce=0x%08x token=0x%08x %s\n", t, reset_attempts_, q.nonce,
                 q.token, sent ? "sent" : "NOT sent");
}

bool RobotEmu::period(double t, std::uint64_t now, std::uint64_t due, RobotTraceRow& row) {
  receive_commands(t, now);
  maybe_reset(t, now);  // authenticated reset (docs/protocol.md 6.2): once per FAULT nonce
  const bool cmd_fresh = have_cmd_ && now - cmd_rx_us_ <= kCommandTimeoutUs;
  double delta = cmd_fresh && cmd_.stop_request == 0 ? double(cmd_.delta) / proto::kDeltaOne : 0.0;
  if (faults_.active(FaultKind::IgnoreDelta, t)) delta = 1.0;
  const bool freeze = faults_.active(FaultKind::Freeze, t) != nullptr;
  // The plant advances one step per elapsed period, so that its model time k * 2 ms, which
  // timestamps q like a controller's sample clock, tracks the emulator's clock.
  std::uint64_t catch_up = 0;
  while (model_steps_ < due && catch_up++ < 50) {  // bound: 50 periods (100 ms) per call
    if (!freeze) plant_.step(delta);
    ++model_steps_;
  }
  const sim::PlantState& st = plant_.state();
  // RobotState out (a frozen controller repeats q and its timestamp; the sequence counts).
  proto::RobotStatePdu p;
  p.joint_count = static_cast<std::uint8_t>(d_.chain.n_joints);
  p.status = proto::ControllerStatus::Running;
  p.applied_delta = proto::delta_to_wire_up(st.s);
  p.echo_command_sequence = last_echo_;
  for (std::size_t i = 0; i < d_.chain.n_joints; ++i) {
    const auto j = static_cast<Eigen::Index>(i);
    if (!proto::angle_to_wire(st.q[j], &p.q_urad[i]) || !proto::speed_to_wire(st.qd_n[j], &p.qd_n_urad_s[i]))
      return false;
  }
  std::uint32_t ts = static_cast<std::uint32_t>(start_us_ + model_steps_ * kPeriodUs);
  if (freeze) {
    if (!was_frozen_) {
      frozen_ = p;
      frozen_q_t_ = double(now);
    }
    p = frozen_;
    ts = static_cast<std::uint32_t>(static_cast<std::uint64_t>(frozen_q_t_));
  }
  was_frozen_ = freeze;
  sender_.send(t, now, tx_.next(ts), [&p](const proto::Header& h, std::uint8_t* b, std::size_t cap) {
    return proto::encode_pdu(h, p, b, cap);
  });
  sender_.pump(now);
  // Referee on the ground truth (scenario time t, the human's true position then), after the
  // RobotState has left, and in the worker when there is one (referee_worker.hpp: inline, its
  // sharp stage made the PDU late enough to trip dzfw's robot watchdog).
  ++steps_;
  RefereeSample smp;
  smp.t = t;
  smp.q = st.q;
  smp.qd_n = st.qd_n;
  smp.s = freeze ? 0.0 : st.s;
  smp.row = RobotTraceRow{t, cmd_fresh, double(cmd_.delta) / proto::kDeltaOne, cmd_.stop_request, cmd_.stop_category,
                          static_cast<unsigned>(cmd_.safety_state), cmd_.diagnostic_code, st.s, 0.0, 0.0, false,
                          st.tau};
  if (worker_ != nullptr) {
    worker_->push(smp);
  } else {
    judge(referee_, smp, tally_);
  }
  row = smp.row;
  return true;
}

}  // namespace dz::emu
