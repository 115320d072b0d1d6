// Reject reasons of every decoder and receiver of the protocol (docs/protocol.md section 8).
// Each has its own counter (RejectCounters); the numeric values are on the wire in the
// Diagnostics PDU (one u32 counter slot per value), so they never change meaning: new reasons
// take new numbers below kRejectSlots.
#pragma once
#include <cstddef>
#include <cstdint>

namespace dz::proto {

enum class Reject : std::uint8_t {
  None = 0,            // accepted
  // Black-channel frame checks (header + CRC), in the order they are applied.
  TooShort = 1,        // fewer bytes than header + CRC
  TooLong = 2,         // more bytes than the largest PDU of any type
  AllZero = 3,         // every byte is 0x00
  CrcZero = 4,         // CRC field is 0 (a sender never sends 0)
  CrcMismatch = 5,     // CRC-32C over header + payload differs
  BadVersion = 6,      // protocol version != kProtocolVersion
  UnknownType = 7,     // PDU type not defined
  LengthMismatch = 8,  // payload_length disagrees with the bytes present or the type's size
  // Payload checks.
  FieldRange = 9,      // a field outside its documented range
  Inconsistent = 10,   // fields contradict each other (stop with delta > 0, non-zero reserved)
  BadShape = 11,       // unknown shape kind or a vertex count the kind does not allow
  Capacity = 12,       // more shapes or vertices than the capacities allow
  // Receiver (per connection) checks.
  WrongConnection = 13,  // connection ID not configured on this receiver (addressing)
  WrongType = 14,        // PDU type not the one this connection carries (masquerade)
  SessionChange = 15,    // another session ID while the link is still alive
  Repeated = 16,         // sequence == last accepted (unintended repetition)
  OutOfOrder = 17,       // sequence older than the last accepted (incorrect sequence)
  SequenceJump = 18,     // sequence too far ahead (insertion / lost synchronisation)
  TimestampBackwards = 19,  // sender timestamp older than the last accepted one
  Delay = 20,            // transit delay grew beyond the link's bound (unacceptable delay)
  // Stream framing (COBS) and CAN FD fragmentation.
  CobsEmpty = 21,
  CobsZeroByte = 22,
  CobsTruncated = 23,
  CobsOverflow = 24,
  FragmentBad = 25,      // fragment header invalid (index >= count, wrong CAN ID, short frame)
  FragmentMixed = 26,    // fragment of another cycle while one is being reassembled
  FragmentDuplicate = 27,  // same fragment twice in one cycle
  FragmentStale = 28,      // a partial PDU older than the reassembly timeout was discarded
};

inline constexpr std::size_t kRejectCount = 29;  // values 0..28
inline constexpr std::size_t kRejectSlots = 32;  // counter slots on the wire (Diagnostics)
static_assert(kRejectCount <= kRejectSlots, "Diagnostics carries one slot per reason");

constexpr const char* to_string(Reject r) {
  switch (r) {
    case Reject::None: return "none";
    case Reject::TooShort: return "too_short";
    case Reject::TooLong: return "too_long";
    case Reject::AllZero: return "all_zero";
    case Reject::CrcZero: return "crc_zero";
    case Reject::CrcMismatch: return "crc_mismatch";
    case Reject::BadVersion: return "bad_version";
    case Reject::UnknownType: return "unknown_type";
    case Reject::LengthMismatch: return "length_mismatch";
    case Reject::FieldRange: return "field_range";
    case Reject::Inconsistent: return "inconsistent";
    case Reject::BadShape: return "bad_shape";
    case Reject::Capacity: return "capacity";
    case Reject::WrongConnection: return "wrong_connection";
    case Reject::WrongType: return "wrong_type";
    case Reject::SessionChange: return "session_change";
    case Reject::Repeated: return "repeated";
    case Reject::OutOfOrder: return "out_of_order";
    case Reject::SequenceJump: return "sequence_jump";
    case Reject::TimestampBackwards: return "timestamp_backwards";
    case Reject::Delay: return "delay";
    case Reject::CobsEmpty: return "cobs_empty";
    case Reject::CobsZeroByte: return "cobs_zero_byte";
    case Reject::CobsTruncated: return "cobs_truncated";
    case Reject::CobsOverflow: return "cobs_overflow";
    case Reject::FragmentBad: return "fragment_bad";
    case Reject::FragmentMixed: return "fragment_mixed";
    case Reject::FragmentDuplicate: return "fragment_duplicate";
    case Reject::FragmentStale: return "fragment_stale";
  }
  return "unknown";
}

// One saturating counter per reason (index = numeric value; slot 0 counts accepted PDUs).
struct RejectCounters {
  std::uint32_t n[kRejectSlots] = {};
  void count(Reject r) {
    const std::size_t i = static_cast<std::size_t>(r);
    if (i < kRejectSlots && n[i] != 0xFFFFFFFFu) ++n[i];
  }
  std::uint32_t operator[](Reject r) const { return n[static_cast<std::size_t>(r)]; }
};

}  // namespace dz::proto
