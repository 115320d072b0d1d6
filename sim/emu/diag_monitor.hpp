// The robot emulator's view of dzfw's Diagnostics PDUs (docs/protocol.md section 6, docs/firmware.md
// "Emulators"): each PDU through its own black-channel receiver and the codec, one log line when
// the safety state, the last diagnostic code or the published reset nonce changes, and a summary
// of the newest one (state, code, counters, every non-zero reject counter per link). Host only.
#pragma once
#include <cstdint>
#include <string>

#include "firmware/black_channel/receiver.hpp"
#include "firmware/protocol/diagnostics.hpp"

namespace dz::emu {

class DiagMonitor {
 public:
  explicit DiagMonitor(unsigned cell);
  // One received PDU of type Diagnostics at receiver time now_us, scenario time t (s).
  void push(const std::uint8_t* p, std::size_t n, std::uint64_t now_us, double t);
  bool have() const { return accepted_ > 0; }
  const proto::DiagnosticsPdu& last() const { return last_; }
  // "diagnostics=N rejected=M state=S code=0x.... cycles=... robot_link[...] vision_link[...]".
  std::string summary() const;

 private:
  bc::LinkRx rx_;
  proto::DiagnosticsPdu last_{};
  std::uint64_t accepted_{0}, rejected_{0};
};

// "state=2 code=0x0502 cycles=.. state_changes=.. monitor_trips=.. nonce=0x.." of one PDU.
std::string diag_fields(const proto::DiagnosticsPdu& d);
// "accepted=.. lost=.. watchdog_expiries=.. crc_mismatch=.. ..." of one link block.
std::string link_fields(const proto::LinkDiag& l);

}  // namespace dz::emu
