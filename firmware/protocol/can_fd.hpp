// Robot link over CAN FD (docs/protocol.md section 7.1). A PDU is cut into fragments of
// kCanFragmentData bytes; every fragment travels in one 64-byte CAN FD frame:
//   data[0] = (index << 4) | (count - 1)     index 0..count-1, count 1..16
//   data[1] = sequence & 0xFF                 cycle tag: low byte of the PDU's sequence
//   data[2..63] = PDU bytes [62*index, 62*index + 62), the last fragment zero-padded
// CAN ID (11-bit, base configurable) = base + type offset + index. The reassembler keeps one
// slot per PDU type, never combines fragments of different cycle tags ("mixed cycles"), and
// delivers the PDU only when all fragments of one tag are present; the PDU's own CRC and
// sequence checks follow (black channel). Fragments may arrive in any order (cannelloni -s).
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/pdu.hpp"

namespace dz::proto {

inline constexpr std::size_t kCanFdFrameBytes = 64;
inline constexpr std::size_t kCanFragmentData = kCanFdFrameBytes - 2;  // 62
inline constexpr std::size_t kCanMaxFragments = 16;
inline constexpr std::size_t kCanMaxPduBytes = kCanFragmentData * kCanMaxFragments;  // 992
inline constexpr std::uint32_t kCanDefaultBaseId = 0x100;

constexpr std::size_t can_fragment_count(std::size_t pdu_bytes) {
  return (pdu_bytes + kCanFragmentData - 1) / kCanFragmentData;
}
// Offset of a type's first CAN ID above the base (SpeedCommand: highest priority).
constexpr std::uint32_t can_id_offset(PduType t) {
  switch (t) {
    case PduType::SpeedCommand: return 0x00;
    case PduType::RobotState: return 0x10;
    case PduType::Diagnostics: return 0x20;
    case PduType::HumanFrame: return 0x30;  // not carried over CAN (too large); reserved
    case PduType::ResetRequest: return 0x40;
  }
  return 0x30;
}
// Fixed fragment count of the fixed-size PDUs carried over CAN (0: not carried).
constexpr std::size_t can_fragments_of(PduType t) {
  switch (t) {
    case PduType::SpeedCommand: return can_fragment_count(kSpeedCommandPduBytes);  // 1
    case PduType::RobotState: return can_fragment_count(kRobotStatePduBytes);      // 2
    case PduType::Diagnostics: return can_fragment_count(kDiagnosticsPduBytes);    // 6
    case PduType::ResetRequest: return can_fragment_count(kResetRequestPduBytes);  // 1
    case PduType::HumanFrame: return 0;
  }
  return 0;
}

struct CanFdFrame {
  std::uint32_t id = 0;  // 11-bit identifier (no flags)
  std::uint8_t len = kCanFdFrameBytes;
  std::uint8_t data[kCanFdFrameBytes] = {};
};

// Splits a PDU (a sealed frame of pdu_bytes bytes) into out[0, count). Returns the count, 0 if
// the PDU is not a CAN type, has not that type's size, or max_frames is too small.
inline std::size_t can_fragment(const std::uint8_t* pdu, std::size_t pdu_bytes,
                                std::uint32_t base_id, CanFdFrame* out, std::size_t max_frames) {
  if (pdu == nullptr || out == nullptr || pdu_bytes < kFrameOverhead) return 0;
  if (!valid_type(pdu[0])) return 0;
  const auto type = static_cast<PduType>(pdu[0]);
  const std::size_t count = can_fragment_count(pdu_bytes);
  if (count == 0 || count != can_fragments_of(type) || count > max_frames) return 0;
  const std::uint8_t tag = pdu[4];  // sequence is little-endian at offset 4: its low byte
  for (std::size_t k = 0; k < count; ++k) {  // bound: kCanMaxFragments
    CanFdFrame& f = out[k];
    f.id = base_id + can_id_offset(type) + static_cast<std::uint32_t>(k);
    f.len = kCanFdFrameBytes;
    f.data[0] = static_cast<std::uint8_t>((k << 4) | (count - 1));
    f.data[1] = tag;
    for (std::size_t i = 0; i < kCanFragmentData; ++i) {  // bound: kCanFragmentData
      const std::size_t src = k * kCanFragmentData + i;
      f.data[2 + i] = src < pdu_bytes ? pdu[src] : 0;
    }
  }
  return count;
}

// One reassembly slot per CAN-carried type. push() returns Reject::None with *complete = true
// and the PDU in pdu()/pdu_size() when a cycle is whole; otherwise the reason a fragment (or a
// partial PDU) was discarded, or None with *complete = false while a cycle is still partial.
class CanReassembler {
 public:
  explicit CanReassembler(std::uint32_t base_id = kCanDefaultBaseId,
                          std::uint64_t timeout_us = 2000)
      : base_id_(base_id), timeout_us_(timeout_us) {}

  const std::uint8_t* pdu() const { return out_; }
  std::size_t pdu_size() const { return out_size_; }
  const RejectCounters& counters() const { return counters_; }

  Reject push(const CanFdFrame& f, std::uint64_t now_us, bool* complete) {
    *complete = false;
    const Reject r = push_impl(f, now_us, complete);
    if (r != Reject::None) counters_.count(r);
    return r;
  }

 private:
  struct Slot {
    bool active = false;
    std::uint8_t tag = 0;
    std::uint16_t have = 0;  // bit k: fragment k present
    std::uint64_t started_us = 0;
    std::uint8_t bytes[kCanFragmentData * 6] = {};  // largest CAN PDU: Diagnostics, 6 fragments
  };
  static constexpr std::size_t kSlotBytes = kCanFragmentData * 6;
  static_assert(kSlotBytes >= kDiagnosticsPduBytes && kSlotBytes >= kRobotStatePduBytes, "slot");

  static int slot_of(PduType t) {
    switch (t) {
      case PduType::SpeedCommand: return 0;
      case PduType::RobotState: return 1;
      case PduType::Diagnostics: return 2;
      case PduType::ResetRequest: return 3;
      case PduType::HumanFrame: return -1;
    }
    return -1;
  }
  static std::size_t pdu_bytes_of(PduType t) {
    switch (t) {
      case PduType::SpeedCommand: return kSpeedCommandPduBytes;
      case PduType::RobotState: return kRobotStatePduBytes;
      case PduType::Diagnostics: return kDiagnosticsPduBytes;
      case PduType::ResetRequest: return kResetRequestPduBytes;
      case PduType::HumanFrame: return 0;
    }
    return 0;
  }

  Reject push_impl(const CanFdFrame& f, std::uint64_t now_us, bool* complete) {
    if (f.len != kCanFdFrameBytes || f.id < base_id_) return Reject::FragmentBad;
    const std::uint32_t rel = f.id - base_id_;
    const auto type_code = static_cast<std::uint8_t>(rel >> 4);  // 0 SC, 1 RS, 2 Diag, 4 Reset
    const PduType types[5] = {PduType::SpeedCommand, PduType::RobotState, PduType::Diagnostics,
                              PduType::HumanFrame, PduType::ResetRequest};
    if (type_code > 4 || type_code == 3) return Reject::FragmentBad;  // 3: HumanFrame, not on CAN
    const PduType type = types[type_code];
    const std::size_t index = f.data[0] >> 4;
    const std::size_t count = static_cast<std::size_t>(f.data[0] & 0x0Fu) + 1u;
    if (count != can_fragments_of(type) || index >= count || (rel & 0x0Fu) != index) {
      return Reject::FragmentBad;
    }
    Slot& s = slots_[slot_of(type)];
    Reject verdict = Reject::None;
    if (s.active && now_us - s.started_us > timeout_us_) {
      s.active = false;
      verdict = Reject::FragmentStale;  // counted; this fragment still starts the next cycle
    }
    if (s.active && s.tag != f.data[1]) {
      s.active = false;  // refuse the mixed cycle: the older partial PDU is dropped
      verdict = Reject::FragmentMixed;
    }
    if (s.active && (s.have & (1u << index))) {
      s.active = false;
      return Reject::FragmentDuplicate;
    }
    if (!s.active) {
      s.active = true;
      s.tag = f.data[1];
      s.have = 0;
      s.started_us = now_us;
    }
    s.have = static_cast<std::uint16_t>(s.have | (1u << index));
    for (std::size_t i = 0; i < kCanFragmentData; ++i) {  // bound: kCanFragmentData
      s.bytes[index * kCanFragmentData + i] = f.data[2 + i];
    }
    if (s.have != (1u << count) - 1u) return verdict;
    s.active = false;
    const std::size_t n = pdu_bytes_of(type);
    for (std::size_t i = n; i < count * kCanFragmentData; ++i) {  // bound: kSlotBytes
      if (s.bytes[i] != 0) return Reject::FragmentBad;  // padding must be zero
    }
    if (s.bytes[0] != static_cast<std::uint8_t>(type) || s.bytes[4] != s.tag) {
      return Reject::FragmentMixed;  // header disagrees with the CAN ID or the cycle tag
    }
    for (std::size_t i = 0; i < n; ++i) out_[i] = s.bytes[i];  // bound: kSlotBytes
    out_size_ = n;
    *complete = true;
    return verdict;
  }

  std::uint32_t base_id_;
  std::uint64_t timeout_us_;
  Slot slots_[4];
  std::uint8_t out_[kSlotBytes] = {};
  std::size_t out_size_ = 0;
  RejectCounters counters_;
};

}  // namespace dz::proto
