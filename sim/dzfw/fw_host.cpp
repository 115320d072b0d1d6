#include "sim/dzfw/fw_host.hpp"

#include "firmware/black_channel/link_diag.hpp"
#include "firmware/io/wire_adapter.hpp"
#include "firmware/monitors/crc_rate.hpp"
#include "firmware/protocol/diagnostics.hpp"

namespace dz::fwhost {
namespace {
const char* kCauseNames[fw::kStopCauseCount] = {
    "vision_stale", "sensor_blind", "robot_watchdog", "human_in_zone", "robot_disobeys",
    "channels_disagree", "core_error", "joint_limits", "sequence_gap", "actual_zone",
    "controller_fault", "robot_crc_rate", "vision_crc_rate"};
const char* kFaultNames[fw::kFaultCauseCount] = {
    "none", "selftest_config_crc", "selftest_kat", "runtime_config_crc", "cycle_overrun",
    "stop_not_honoured", "time_went_backwards"};

std::string rejects_text(const std::uint32_t* r) {
  std::string s;
  for (std::size_t i = 1; i < fw::kRejectReasonSlots; ++i)
    if (r[i] != 0)
      s += " " + std::string(proto::to_string(static_cast<proto::Reject>(i))) + "=" + std::to_string(r[i]);
  return s.empty() ? " none" : s;
}
bc::LinkConfig link_config(std::uint16_t id, proto::PduType type, fw::Micros watchdog, std::uint32_t gap,
                           std::uint32_t delay) {
  bc::LinkConfig c;
  c.connection_id = id;
  c.type = type;
  c.watchdog_us = static_cast<std::uint32_t>(watchdog);
  c.max_sequence_gap = gap;
  c.max_delay_growth_us = delay;
  c.clock_drift_ppm = 200;
  return c;
}
}  // namespace

const char* state_name(fw::SafetyState s) {
  switch (s) {
    case fw::SafetyState::Boot: return "BOOT";
    case fw::SafetyState::Selftest: return "SELFTEST";
    case fw::SafetyState::WaitInputs: return "WAIT_INPUTS";
    case fw::SafetyState::Run: return "RUN";
    case fw::SafetyState::ProtectiveStop: return "PROTECTIVE_STOP";
    case fw::SafetyState::Fault: return "FAULT";
  }
  return "?";
}

std::string causes_text(std::uint32_t bits) {
  std::string s;
  for (std::size_t i = 0; i < fw::kStopCauseCount; ++i)
    if (bits & (1u << i)) s += (s.empty() ? "" : ",") + std::string(kCauseNames[i]);
  return s.empty() ? "none" : s;
}

FwLinks::FwLinks(const fw::FwConfig<float>& cfg, const FwLinkOptions& o)
    : cfg_(cfg),
      log_(o.log),
      cmd_tx_{static_cast<std::uint16_t>(0x0200 + o.cell), o.session, 1},
      diag_tx_{static_cast<std::uint16_t>(0x0400 + o.cell), o.session, 1},
      frame_(std::make_unique<proto::HumanFramePdu>()),
      rx_(std::make_unique<std::uint8_t[]>(proto::kMaxPduBytes)) {
  const std::uint16_t c16 = static_cast<std::uint16_t>(o.cell);
  // docs/protocol.md 8.1. The receivers' watchdogs are one period longer than the executive's:
  // a black-channel resync (a new session after the watchdog, docs/protocol.md 8.2) always
  // follows a protective stop.
  const bc::LinkConfig rc = link_config(static_cast<std::uint16_t>(0x0100 + c16), proto::PduType::RobotState,
                                        cfg.robot_watchdog_us + cfg.period_us, cfg.max_robot_gap, o.robot_delay_us);
  const bc::LinkConfig vc = link_config(static_cast<std::uint16_t>(0x0300 + c16), proto::PduType::HumanFrame,
                                        cfg.vision_max_age_us + cfg.period_us, cfg.max_vision_gap, o.vision_delay_us);
  robot_rx_ = bc::LinkRx(rc);
  vision_rx_ = bc::LinkRx(vc);
  // ResetRequest (docs/protocol.md 6.2): sporadic, on the robot link.
  reset_rx_ = bc::LinkRx(link_config(static_cast<std::uint16_t>(0x0500 + c16), proto::PduType::ResetRequest,
                                     1000000, 1000, 100000));
}

void FwLinks::poll(emu::PduPort& robot, emu::PduPort& vision, std::uint64_t now, double t, bool in_fault,
                   fw::CycleInputs<float>& in) {
  in.robot = fw::RobotStateIn<float>{};
  in.vision.rx = fw::RxVerdict::None;
  in.reset = fw::ResetRequestIn{};
  std::uint8_t* buf = rx_.get();
  std::size_t n = 0;
  std::uint8_t crc_robot = 0, crc_vision = 0;  // CRC rejects this cycle (docs/protocol.md 8.5)
  for (int k = 0; k < 16 && robot.receive(buf, proto::kMaxPduBytes, n, now); ++k) {  // bound: 16 PDUs
    proto::Header h;
    if (n > 0 && buf[0] == static_cast<std::uint8_t>(proto::PduType::ResetRequest)) {
      proto::ResetRequestPdu q;
      const proto::Reject r = bc::receive(reset_rx_, buf, n, now, h, q);
      if (r == proto::Reject::None) in.reset = fw::reset_from_wire(q);
      if (log_)
        std::fprintf(log_, "t=%.3f reset request requester=%u nonce=0x%08x %s\n", t,
                     r == proto::Reject::None ? q.requester_id : 0u, r == proto::Reject::None ? q.nonce : 0u,
                     r != proto::Reject::None ? proto::to_string(r)
                     : in_fault                ? "to the executive"
                                               : "ignored (not in FAULT)");
      continue;
    }
    proto::RobotStatePdu p;
    robot_rx_.poll(now);
    const bool resync = robot_rx_.state != bc::LinkState::Alive;
    const proto::Reject r = bc::receive(robot_rx_, buf, n, now, h, p);
    fw::RobotStateIn<float> ri;
    if (r == proto::Reject::None) {
      robot_time_ = robot_time_ == 0 ? h.timestamp_us : fw::unwrap_us(robot_time_, h.timestamp_us);
      if (fw::robot_from_wire(p, h.sequence, robot_time_, ri) == proto::Reject::None) {
        ri.resync = resync || in.robot.resync;
        in.robot = ri;
      }
    } else if (in.robot.rx != fw::RxVerdict::Accepted) {
      in.robot.rx = fw::RxVerdict::Rejected;
      in.robot.reject_reason = static_cast<std::uint8_t>(r);
    }
    if (fw::is_crc_reject(static_cast<std::uint8_t>(r)) && crc_robot < 255) ++crc_robot;
  }
  in.robot.crc_rejects = crc_robot;
  for (int k = 0; k < 4 && vision.receive(buf, proto::kMaxPduBytes, n, now); ++k) {  // bound: 4 frames
    proto::Header h;
    vision_rx_.poll(now);
    const bool resync = vision_rx_.state != bc::LinkState::Alive;
    const proto::Reject r = bc::receive(vision_rx_, buf, n, now, h, *frame_);
    const proto::Reject m = r == proto::Reject::None ? fw::vision_from_wire(*frame_, h.sequence, in.vision) : r;
    if (m == proto::Reject::None) in.vision.resync = resync;
    if (m != proto::Reject::None && in.vision.rx != fw::RxVerdict::Accepted) {
      in.vision.rx = fw::RxVerdict::Rejected;
      in.vision.reject_reason = static_cast<std::uint8_t>(m);
    }
    if (fw::is_crc_reject(static_cast<std::uint8_t>(r)) && crc_vision < 255) ++crc_vision;
  }
  in.vision.crc_rejects = crc_vision;
}

void FwLinks::send(emu::PduPort& robot, const fw::FwState<float>& fw, const fw::FwOutputs<float>& out,
                   std::uint64_t now) {
  std::uint8_t buf[proto::kDiagnosticsPduBytes];
  const proto::SpeedCommandPdu cmd = fw::command_to_wire(out.cmd);
  std::size_t len = proto::encode_pdu(cmd_tx_.next(static_cast<std::uint32_t>(now)), cmd, buf, sizeof buf);
  if (len == 0 || robot.send(buf, len) != hal::Status::Ok) ++send_errors_;
  if (out.diag_due) {
    proto::DiagnosticsPdu d = fw::diagnostics(fw, cfg_);
    // Per PDU, not per cycle: the receivers' own counters (the executive sees one verdict per
    // cycle and none in FAULT), including their watchdog expiries.
    bc::fill_link_diag(robot_rx_, d.links[0]);
    bc::fill_link_diag(vision_rx_, d.links[1]);
    len = proto::encode_pdu(diag_tx_.next(static_cast<std::uint32_t>(now)), d, buf, sizeof buf);
    if (len == 0 || robot.send(buf, len) != hal::Status::Ok) ++send_errors_;
  }
}

void FwLinks::log_change(std::FILE* f, const fw::FwOutputs<float>& out, double t) {
  if (out.state == state_ && !(out.state == fw::SafetyState::ProtectiveStop && out.causes != causes_)) return;
  if (f)
    std::fprintf(f, "t=%.3f state %s -> %s causes=%s code=0x%04x fault=%s delta=%.4f\n", t, state_name(state_),
                 state_name(out.state), causes_text(out.causes).c_str(), out.cmd.diag_code,
                 kFaultNames[static_cast<std::size_t>(out.fault) % fw::kFaultCauseCount], double(out.cmd.delta));
  state_ = out.state;
  causes_ = out.causes;
}

void FwLinks::print_summary(std::FILE* f, const fw::FwCounters& c) const {
  std::string ep;
  for (std::size_t i = 0; i < fw::kStopCauseCount; ++i)
    if (c.cause_episodes[i]) ep += " " + std::string(kCauseNames[i]) + "=" + std::to_string(c.cause_episodes[i]);
  std::fprintf(f, "dzfw: summary cause_episodes:%s\n", ep.empty() ? " none" : ep.c_str());
  // Every PDU's verdict, from the black-channel receivers (the executive counts one per cycle).
  std::fprintf(f, "dzfw: summary robot accepted=%u lost=%u watchdog_expiries=%u rejects:%s\n",
               robot_rx_.counters.n[0], robot_rx_.lost, robot_rx_.watchdog_expiries,
               rejects_text(robot_rx_.counters.n).c_str());
  std::fprintf(f, "dzfw: summary vision accepted=%u lost=%u watchdog_expiries=%u rejects:%s\n",
               vision_rx_.counters.n[0], vision_rx_.lost, vision_rx_.watchdog_expiries,
               rejects_text(vision_rx_.counters.n).c_str());
  std::fprintf(f, "dzfw: summary reset accepted_pdus=%u rejects:%s resets accepted=%u refused=%u\n",
               reset_rx_.counters.n[0], rejects_text(reset_rx_.counters.n).c_str(), c.resets_accepted,
               c.resets_refused);
  std::fprintf(f, "dzfw: summary channel2 confirmed=%u limited=%u disagree=%u fault=%u\n", c.c2_verdicts[0],
               c.c2_verdicts[1], c.c2_verdicts[2], c.c2_verdicts[3]);
}

}  // namespace dz::fwhost
