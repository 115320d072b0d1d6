// The firmware's link side on a host, without a clock: steps 1-2 (poll the links, decode, the
// black-channel receivers, the wire adapter) and 7 (encode and send the SpeedCommand and the
// Diagnostics) of the cycle around fw::step(), the state-change log line and the summary lines.
// Shared by `dzfw` (wall clock, host transports) and `dz fw-sim` (virtual time, in-memory
// transports), so that both run the same firmware path. docs/firmware.md "dzfw". Host only.
#pragma once
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "firmware/black_channel/receiver.hpp"
#include "firmware/executive/executive.hpp"
#include "firmware/protocol/human_frame.hpp"
#include "sim/emu/pdu_port.hpp"

namespace dz::fwhost {

const char* state_name(fw::SafetyState s);
std::string causes_text(std::uint32_t bits);

struct FwLinkOptions {
  unsigned cell{1};
  std::uint32_t robot_delay_us{1000}, vision_delay_us{20000};  // docs/protocol.md 8.1
  std::uint16_t session{1};  // this firmware's session ID on its output connections
  std::FILE* log{stdout};     // reset-request lines (nullptr: none)
};

class FwLinks {
 public:
  FwLinks(const fw::FwConfig<float>& cfg, const FwLinkOptions& o);
  // Steps 1-2: every PDU waiting on both links through the black channel into `in` (RobotState,
  // ResetRequest on the robot link, HumanFrame; the CRC rejects of the cycle per link). `t`: the
  // log time (s); `in_fault`: the executive is in FAULT (for the reset-request line).
  void poll(emu::PduPort& robot, emu::PduPort& vision, std::uint64_t now, double t, bool in_fault,
            fw::CycleInputs<float>& in);
  // Step 7: the SpeedCommand (and the Diagnostics when due) out on the robot link.
  void send(emu::PduPort& robot, const fw::FwState<float>& fw, const fw::FwOutputs<float>& out,
            std::uint64_t now);
  // One line per state change, and per change of the active causes in PROTECTIVE_STOP:
  // "t=2.021 state RUN -> PROTECTIVE_STOP causes=robot_watchdog code=0x0502 fault=none delta=0.0000".
  void log_change(std::FILE* f, const fw::FwOutputs<float>& out, double t);
  // The summary lines after dzfw's first (cause episodes, receivers, channel 2).
  void print_summary(std::FILE* f, const fw::FwCounters& c) const;
  fw::SafetyState state() const { return state_; }
  std::uint64_t send_errors() const { return send_errors_; }

 private:
  const fw::FwConfig<float>& cfg_;
  std::FILE* log_;
  bc::LinkRx robot_rx_, vision_rx_, reset_rx_;
  bc::LinkTx cmd_tx_, diag_tx_;
  fw::Micros robot_time_{0};
  fw::SafetyState state_{fw::SafetyState::Boot};
  std::uint32_t causes_{0};
  std::uint64_t send_errors_{0};
  std::unique_ptr<proto::HumanFramePdu> frame_;  // ~40 kB
  std::unique_ptr<std::uint8_t[]> rx_;            // kMaxPduBytes
};

}  // namespace dz::fwhost
