// Datagram transport (UDP on the host, an Ethernet/IP stack on a target) (docs/hal.md).
#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/api/status.hpp"

namespace dz::hal {

// Largest datagram payload any HAL datagram transport carries: 1500-byte Ethernet MTU minus the
// 20-byte IPv4 and 8-byte UDP headers, so no datagram is ever IP-fragmented.
inline constexpr std::size_t kMaxDatagramBytes = 1472;

// A connectionless, message-preserving endpoint bound to one configured peer. Every call does at
// most one OS/driver transfer and never waits.
class DatagramTransport {
 public:
  DatagramTransport() = default;
  DatagramTransport(const DatagramTransport&) = delete;
  DatagramTransport& operator=(const DatagramTransport&) = delete;

  // Sends `len` bytes as one datagram: Ok, or Full / TooLarge / IoError / InvalidArgument /
  // Closed with nothing sent (never a part of it).
  virtual Status send(const std::uint8_t* data, std::size_t len) = 0;
  // Takes one datagram into buf[0, cap): Ok with `len` set, Empty, TooLarge (the datagram was
  // longer than `cap`: dropped whole, len = 0), IoError / Closed.
  virtual Status receive(std::uint8_t* buf, std::size_t cap, std::size_t& len) = 0;

 protected:
  ~DatagramTransport() = default;
};

}  // namespace dz::hal
