// CAN frame transport (classic CAN and CAN FD): the frame type and the interface (docs/hal.md).
#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/api/status.hpp"

namespace dz::hal {

inline constexpr std::size_t kCanClassicMaxLen = 8;
inline constexpr std::size_t kCanFdMaxLen = 64;
inline constexpr std::uint32_t kCanStdIdMask = 0x7FFu;       // 11-bit identifier
inline constexpr std::uint32_t kCanExtIdMask = 0x1FFFFFFFu;  // 29-bit identifier

// CanFrame::flags bits.
inline constexpr std::uint8_t kCanFlagExtended = 0x01;  // 29-bit identifier (else 11-bit)
inline constexpr std::uint8_t kCanFlagFd = 0x02;        // CAN FD frame (else classic)
inline constexpr std::uint8_t kCanFlagBrs = 0x04;       // FD bit-rate switch
inline constexpr std::uint8_t kCanFlagEsi = 0x08;       // FD error-state indicator (receive only)
inline constexpr std::uint8_t kCanFlagRtr = 0x10;       // classic remote request (no data)
inline constexpr std::uint8_t kCanFlagsKnown = 0x1F;

// One CAN or CAN FD data frame. `id` carries the bare identifier (no flag bits).
struct CanFrame {
  std::uint32_t id = 0;
  std::uint8_t flags = 0;
  std::uint8_t len = 0;  // payload bytes: 0..8 classic; FD: 0..8, 12, 16, 20, 24, 32, 48, 64
  std::uint8_t data[kCanFdMaxLen] = {};
};

// True if `len` is a payload length a CAN FD data length code can express (ISO 11898-1).
constexpr bool can_fd_len_valid(std::size_t len) {
  return len <= 8 || len == 12 || len == 16 || len == 20 || len == 24 || len == 32 || len == 48 ||
         len == 64;
}

// Ok if the frame is well formed: known flags only, the identifier fits its width, the length
// is valid for its kind, BRS/ESI only on FD, RTR only on classic frames. InvalidArgument else.
constexpr Status can_frame_check(const CanFrame& f) {
  if ((f.flags & ~kCanFlagsKnown) != 0) return Status::InvalidArgument;
  const std::uint32_t mask = (f.flags & kCanFlagExtended) != 0 ? kCanExtIdMask : kCanStdIdMask;
  if ((f.id & ~mask) != 0) return Status::InvalidArgument;
  if ((f.flags & kCanFlagFd) != 0) {
    if ((f.flags & kCanFlagRtr) != 0 || !can_fd_len_valid(f.len)) return Status::InvalidArgument;
  } else {
    if ((f.flags & (kCanFlagBrs | kCanFlagEsi)) != 0 || f.len > kCanClassicMaxLen)
      return Status::InvalidArgument;
  }
  return Status::Ok;
}

// A CAN (FD) bus endpoint. Every call does a bounded amount of work (at most one driver/OS
// transfer) and never waits.
class CanTransport {
 public:
  CanTransport() = default;
  CanTransport(const CanTransport&) = delete;
  CanTransport& operator=(const CanTransport&) = delete;

  // Queues one whole frame for transmission. Ok, or Full / IoError / InvalidArgument / Closed
  // with nothing of the frame sent. A transport that batches frames (CAN over UDP) may transmit
  // an earlier batch inside this call; flush() transmits the rest.
  virtual Status send(const CanFrame& frame) = 0;
  // Transmits frames queued by send() (no-op for transports that send immediately).
  virtual Status flush() = 0;
  // Takes one received frame: Ok (frame written), Empty, or an error with `frame` untouched.
  virtual Status receive(CanFrame& frame) = 0;

 protected:
  ~CanTransport() = default;  // not owned through the interface (no heap, no delete)
};

}  // namespace dz::hal
