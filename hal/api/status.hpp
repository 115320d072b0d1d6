// HAL status codes: every HAL call answers one of these; none throws, none blocks (docs/hal.md).
#pragma once
#include <cstdint>

namespace dz::hal {

enum class Status : std::uint8_t {
  Ok = 0,
  Empty,            // receive/read: nothing available now (not an error; try next cycle)
  Full,             // send/write: the transport cannot take the whole unit now; nothing was sent
  TooLarge,         // the unit exceeds the transport's limit (or the caller's buffer); dropped
  Malformed,        // received bytes violate the link format; the whole unit was dropped
  InvalidArgument,  // the caller passed an invalid frame/length/pointer; nothing was done
  IoError,          // the OS/driver reported a failure; nothing was sent or received
  Closed,           // the peer closed the stream / the transport is not open
  ClockFault,       // the monotonic clock failed or went backwards
};

// Stable, human-readable name of a status (diagnostics, logs).
constexpr const char* to_string(Status s) {
  switch (s) {
    case Status::Ok:
      return "ok";
    case Status::Empty:
      return "empty";
    case Status::Full:
      return "full";
    case Status::TooLarge:
      return "too_large";
    case Status::Malformed:
      return "malformed";
    case Status::InvalidArgument:
      return "invalid_argument";
    case Status::IoError:
      return "io_error";
    case Status::Closed:
      return "closed";
    case Status::ClockFault:
      return "clock_fault";
  }
  return "unknown";
}

}  // namespace dz::hal
