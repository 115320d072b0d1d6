// Datagram transport (UDP on the host, an Ethernet/IP stack on a target) (docs/hal.md).
#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/api/status.hpp"

namespace dz::hal {

// Largest datagram payload any HAL datagram transport carries: the UDP/IPv4 maximum (65 535 -
// 20 IPv4 header - 8 UDP header). The largest PDU of docs/protocol.md (a full HumanFrame,
// 40 988 bytes) fits; above the 1472 bytes of one Ethernet frame the IP layer fragments it, and a
// lost fragment loses the whole datagram (a loss the black channel detects).
inline constexpr std::size_t kMaxDatagramBytes = 65507;
// Largest datagram that is never IP-fragmented on Ethernet: 1500-byte MTU - 20 - 8.
inline constexpr std::size_t kEthernetDatagramBytes = 1472;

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
