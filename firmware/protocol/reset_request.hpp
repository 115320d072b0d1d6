// ResetRequest PDU (docs/protocol.md section 6.2): requester (the robot controller's HMI or a
// maintenance peer) -> safety, on the robot link, sporadic. It carries the authenticated reset of
// a latched FAULT: the nonce the safety unit publishes in its Diagnostics while in FAULT and
//   token = CRC-32C("DZRESET1" || config_crc (u32 LE) || nonce (u32 LE))
// (firmware/state/reset_token.hpp). The codec checks structure and ranges only; whether the
// nonce and token match is the executive's decision.
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/codec.hpp"

namespace dz::proto {

struct ResetRequestPdu {
  static constexpr PduType kType = PduType::ResetRequest;
  std::uint32_t nonce = 0;         // Diagnostics.reset_nonce the request answers; != 0
  std::uint32_t token = 0;         // CRC-32C over "DZRESET1", config CRC, nonce
  std::uint16_t requester_id = 0;  // != 0: which HMI / operator station asks (logged, opaque)
  std::uint16_t reserved = 0;
};

inline std::size_t payload_size(const ResetRequestPdu&) { return kResetRequestPayload; }
inline void write_payload(WireWriter& w, const ResetRequestPdu& p) {
  w.u32(p.nonce);
  w.u32(p.token);
  w.u16(p.requester_id);
  w.u16(p.reserved);
}
inline Reject read_payload(WireReader& r, ResetRequestPdu& p) {
  p.nonce = r.u32();
  p.token = r.u32();
  p.requester_id = r.u16();
  p.reserved = r.u16();
  return Reject::None;
}
inline Reject validate(const ResetRequestPdu& p) {
  if (p.nonce == 0 || p.requester_id == 0) return Reject::FieldRange;
  if (p.reserved != 0) return Reject::Inconsistent;
  return Reject::None;
}
static_assert(kResetRequestPayload == 12, "layout");

}  // namespace dz::proto
