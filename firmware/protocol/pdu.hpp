// The black-channel frame shared by every PDU (docs/protocol.md section 3):
//   header (16 bytes) | payload (payload_length bytes) | CRC-32C (4 bytes)
// The CRC covers the header (which carries the connection identity: connection ID, session ID,
// PDU type and version) and the payload; a CRC that computes to 0 is sent as 1, so a CRC field
// of 0 never occurs. parse_frame() is total over any bytes: it checks, in this order, length,
// all-zero, CRC field zero, CRC, version, type, payload length (each with its own Reject), and
// never reads outside [0, n).
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/crc32c.hpp"
#include "firmware/protocol/reject.hpp"
#include "firmware/protocol/wire.hpp"
#include "safety/core/capacities.hpp"

namespace dz::proto {

inline constexpr std::uint8_t kProtocolVersion = 1;

enum class PduType : std::uint8_t {
  RobotState = 1,    // robot controller -> safety, every 2 ms
  SpeedCommand = 2,  // safety -> robot controller, every 2 ms
  HumanFrame = 3,    // vision unit -> safety, 30 Hz
  Diagnostics = 4,   // safety -> robot controller or maintenance peer, periodic
  ResetRequest = 5,  // requester -> safety, sporadic: authenticated reset of a latched FAULT
};

inline constexpr std::size_t kHeaderBytes = 16;
inline constexpr std::size_t kCrcBytes = 4;
inline constexpr std::size_t kFrameOverhead = kHeaderBytes + kCrcBytes;

// Payload sizes. RobotState, SpeedCommand, Diagnostics and ResetRequest are fixed; HumanFrame varies.
inline constexpr std::size_t kRobotStatePayload = 64;
inline constexpr std::size_t kSpeedCommandPayload = 12;
inline constexpr std::size_t kDiagnosticsPayload = 300;
inline constexpr std::size_t kResetRequestPayload = 12;
inline constexpr std::size_t kHumanFrameFixedPayload = 8;
inline constexpr std::size_t kShapeRecordBytes = 8;  // before its points
inline constexpr std::size_t kPointBytes = 12;
// Points a HumanFrame may carry: every polytope vertex of the shared pool plus two points
// (capsule ends) for every other shape; an upper bound of the exact worst case (3040).
inline constexpr std::size_t kMaxHumanFramePoints = kMaxObstacleVertices + 2 * kMaxShapes;
inline constexpr std::size_t kHumanFrameMaxPayload =
    kHumanFrameFixedPayload + kShapeRecordBytes * kMaxShapes + kPointBytes * kMaxHumanFramePoints;

inline constexpr std::size_t kRobotStatePduBytes = kFrameOverhead + kRobotStatePayload;      // 84
inline constexpr std::size_t kSpeedCommandPduBytes = kFrameOverhead + kSpeedCommandPayload;  // 32
inline constexpr std::size_t kDiagnosticsPduBytes = kFrameOverhead + kDiagnosticsPayload;    // 320
inline constexpr std::size_t kResetRequestPduBytes = kFrameOverhead + kResetRequestPayload;  // 32
inline constexpr std::size_t kHumanFrameMinPduBytes = kFrameOverhead + kHumanFrameFixedPayload;
inline constexpr std::size_t kHumanFrameMaxPduBytes = kFrameOverhead + kHumanFrameMaxPayload;
// The size cap of every PDU on every link: the largest HumanFrame (40 988 bytes). It fits one
// UDP datagram over IPv4 (65 507 bytes of payload), so no PDU is ever fragmented above UDP.
inline constexpr std::size_t kMaxPduBytes = kHumanFrameMaxPduBytes;
static_assert(kMaxPduBytes <= 65507, "every PDU fits one UDP datagram");

struct Header {
  PduType type = PduType::RobotState;
  std::uint8_t version = kProtocolVersion;
  std::uint16_t connection_id = 0;  // non-zero; one per link direction (section 3.2)
  std::uint32_t sequence = 0;       // +1 per PDU sent on the connection, wraps modulo 2^32
  std::uint32_t timestamp_us = 0;   // sender's monotonic clock, microseconds, wraps
  std::uint16_t session_id = 0;     // non-zero, drawn anew at every sender start-up
  std::uint16_t payload_length = 0;
};

constexpr bool valid_type(std::uint8_t t) { return t >= 1 && t <= 5; }

// Payload length rule of each type: exact for the fixed ones, a range for HumanFrame.
constexpr bool payload_length_ok(PduType t, std::size_t len) {
  switch (t) {
    case PduType::RobotState: return len == kRobotStatePayload;
    case PduType::SpeedCommand: return len == kSpeedCommandPayload;
    case PduType::Diagnostics: return len == kDiagnosticsPayload;
    case PduType::ResetRequest: return len == kResetRequestPayload;
    case PduType::HumanFrame:
      return len >= kHumanFrameFixedPayload && len <= kHumanFrameMaxPayload;
  }
  return false;
}

// Largest frame of a type: a receiver that expects one type refuses longer input before
// computing any CRC, so its cost per PDU is bounded by its own type's size (WCET).
constexpr std::size_t max_frame_bytes(PduType t) {
  switch (t) {
    case PduType::RobotState: return kRobotStatePduBytes;
    case PduType::SpeedCommand: return kSpeedCommandPduBytes;
    case PduType::Diagnostics: return kDiagnosticsPduBytes;
    case PduType::ResetRequest: return kResetRequestPduBytes;
    case PduType::HumanFrame: return kHumanFrameMaxPduBytes;
  }
  return kMaxPduBytes;
}

// CRC of a frame: CRC-32C over bytes [0, n) with 0 replaced by 1.
inline std::uint32_t frame_crc(const std::uint8_t* bytes, std::size_t n) {
  const std::uint32_t c = crc32c(bytes, n);
  return c == 0 ? 1u : c;
}

inline void write_header(WireWriter& w, const Header& h) {
  w.u8(static_cast<std::uint8_t>(h.type));
  w.u8(h.version);
  w.u16(h.connection_id);
  w.u32(h.sequence);
  w.u32(h.timestamp_us);
  w.u16(h.session_id);
  w.u16(h.payload_length);
}

// Completes a frame whose header and payload are already in out[0, kHeaderBytes + len):
// appends the CRC. Returns the frame size, 0 if cap is too small.
inline std::size_t seal_frame(std::uint8_t* out, std::size_t cap, std::size_t payload_len) {
  const std::size_t body = kHeaderBytes + payload_len;
  if (cap < body + kCrcBytes) return 0;
  put_u32_le(out + body, frame_crc(out, body));
  return body + kCrcBytes;
}

struct FrameView {
  Reject reason = Reject::TooShort;
  Header header;
  const std::uint8_t* payload = nullptr;
  std::size_t payload_length = 0;
};

inline FrameView parse_frame(const std::uint8_t* bytes, std::size_t n) {
  FrameView f;
  if (bytes == nullptr || n < kFrameOverhead) return f;  // TooShort
  if (n > kMaxPduBytes) {
    f.reason = Reject::TooLong;
    return f;
  }
  bool all_zero = true;
  for (std::size_t i = 0; i < n && all_zero; ++i) all_zero = bytes[i] == 0;  // bound: n
  if (all_zero) {
    f.reason = Reject::AllZero;
    return f;
  }
  const std::uint32_t crc = get_u32_le(bytes + n - kCrcBytes);
  if (crc == 0) {
    f.reason = Reject::CrcZero;
    return f;
  }
  if (crc != frame_crc(bytes, n - kCrcBytes)) {
    f.reason = Reject::CrcMismatch;
    return f;
  }
  WireReader r{bytes, n - kCrcBytes};
  const std::uint8_t type = r.u8();
  f.header.version = r.u8();
  f.header.connection_id = r.u16();
  f.header.sequence = r.u32();
  f.header.timestamp_us = r.u32();
  f.header.session_id = r.u16();
  f.header.payload_length = r.u16();
  if (f.header.version != kProtocolVersion) {
    f.reason = Reject::BadVersion;
    return f;
  }
  if (!valid_type(type)) {
    f.reason = Reject::UnknownType;
    return f;
  }
  f.header.type = static_cast<PduType>(type);
  const std::size_t len = n - kFrameOverhead;
  if (f.header.payload_length != len || !payload_length_ok(f.header.type, len)) {
    f.reason = Reject::LengthMismatch;
    return f;
  }
  if (f.header.connection_id == 0 || f.header.session_id == 0) {
    f.reason = Reject::FieldRange;
    return f;
  }
  f.payload = bytes + kHeaderBytes;
  f.payload_length = len;
  f.reason = Reject::None;
  return f;
}

}  // namespace dz::proto
