// Diagnostics PDU (docs/protocol.md section 6): safety -> robot controller or a maintenance
// peer, periodic (default every 500 cycles = 1 s). Counters are saturating u32. Slot r of a
// link's counters counts PDUs rejected with Reject value r; slot 0 counts accepted PDUs.
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/robot_link.hpp"

namespace dz::proto {

inline constexpr std::size_t kDiagLinks = 2;  // 0: robot link receiver, 1: vision link receiver

// Diagnostic codes (SpeedCommand.diagnostic_code, Diagnostics.last_diagnostic_code). High byte:
// area; low byte: detail. The firmware (docs/protocol.md section 6.1) may add codes in an area.
enum class DiagCode : std::uint16_t {
  None = 0x0000,
  RobotLinkTimeout = 0x0101,   // robot link watchdog expired
  VisionLinkTimeout = 0x0102,  // vision link watchdog expired
  RobotLinkErrors = 0x0103,    // robot link reject rate above its threshold
  VisionLinkErrors = 0x0104,   // vision link reject rate above its threshold
  EchoStale = 0x0105,          // RobotState echoes a SpeedCommand too old (loop delay)
  VisionBlind = 0x0201,        // sensor reported blind
  VisionDegraded = 0x0202,     // sensor reported degraded
  InputOutOfRange = 0x0301,    // decoded input outside the core's domain
  CoreRefused = 0x0302,        // the delta search returned a non-Ok status
  InternalMismatch = 0x0401,   // a redundant computation disagreed
  CycleOverrun = 0x0402,       // the cycle exceeded its time budget
};

struct LinkDiag {
  std::uint32_t lost = 0;               // PDUs missing in accepted sequence gaps
  std::uint32_t watchdog_expiries = 0;  // Alive -> Expired transitions
  std::uint32_t counters[kRejectSlots] = {};  // [0] accepted, [r] rejected with reason r
};

struct DiagnosticsPdu {
  static constexpr PduType kType = PduType::Diagnostics;
  SafetyState safety_state = SafetyState::Startup;
  std::uint8_t reserved = 0;
  std::uint16_t last_diagnostic_code = 0;
  std::uint32_t cycles = 0;                 // cycles executed since start-up (wraps)
  std::uint32_t state_changes = 0;          // safety-state transitions since start-up
  std::uint32_t monitor_trips = 0;          // monitor activations since start-up
  std::uint32_t cycle_time_worst_ns = 0;    // longest cycle since start-up
  std::uint32_t cycle_time_typical_ns = 0;  // typical (median of the last window) cycle
  LinkDiag links[kDiagLinks];
  std::uint32_t reset_nonce = 0;  // in FAULT: the nonce a ResetRequest must answer; else 0
};

inline std::size_t payload_size(const DiagnosticsPdu&) { return kDiagnosticsPayload; }
inline void write_payload(WireWriter& w, const DiagnosticsPdu& p) {
  w.u8(static_cast<std::uint8_t>(p.safety_state));
  w.u8(p.reserved);
  w.u16(p.last_diagnostic_code);
  w.u32(p.cycles);
  w.u32(p.state_changes);
  w.u32(p.monitor_trips);
  w.u32(p.cycle_time_worst_ns);
  w.u32(p.cycle_time_typical_ns);
  for (std::size_t l = 0; l < kDiagLinks; ++l) {  // bound: kDiagLinks
    w.u32(p.links[l].lost);
    w.u32(p.links[l].watchdog_expiries);
    for (std::size_t i = 0; i < kRejectSlots; ++i) w.u32(p.links[l].counters[i]);  // bound: kRejectSlots
  }
  w.u32(p.reset_nonce);
}
inline Reject read_payload(WireReader& r, DiagnosticsPdu& p) {
  const std::uint8_t st = r.u8();
  if (!valid_safety_state(st)) return Reject::FieldRange;
  p.safety_state = static_cast<SafetyState>(st);
  p.reserved = r.u8();
  p.last_diagnostic_code = r.u16();
  p.cycles = r.u32();
  p.state_changes = r.u32();
  p.monitor_trips = r.u32();
  p.cycle_time_worst_ns = r.u32();
  p.cycle_time_typical_ns = r.u32();
  for (std::size_t l = 0; l < kDiagLinks; ++l) {  // bound: kDiagLinks
    p.links[l].lost = r.u32();
    p.links[l].watchdog_expiries = r.u32();
    for (std::size_t i = 0; i < kRejectSlots; ++i) p.links[l].counters[i] = r.u32();  // bound: kRejectSlots
  }
  p.reset_nonce = r.u32();
  return Reject::None;
}
inline Reject validate(const DiagnosticsPdu& p) {
  if (!valid_safety_state(static_cast<std::uint8_t>(p.safety_state))) return Reject::FieldRange;
  if (p.reserved != 0) return Reject::Inconsistent;
  // A reset nonce is published only in FAULT (docs/protocol.md 6.2).
  if (p.reset_nonce != 0 && p.safety_state != SafetyState::Fault) return Reject::Inconsistent;
  return Reject::None;
}
static_assert(kDiagnosticsPayload == 24 + kDiagLinks * (8 + 4 * kRejectSlots) + 4, "layout");

}  // namespace dz::proto
