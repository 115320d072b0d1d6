// Non-blocking UDP socket as a DatagramTransport (host only).
#pragma once
#include <optional>
#include <string>

#include "hal/api/datagram.hpp"
#include "hal/host/fd.hpp"
#include "hal/host/ipv4.hpp"

namespace dz::hal::host {

class UdpSocket final : public DatagramTransport {
 public:
  // Setup (outside the cycle): binds `local` (port 0: the kernel picks a free one) and, if
  // `peer` is given, connects to it, so that send() goes there and receive() takes only the
  // peer's datagrams (the kernel drops every other source). Ok or IoError (see error()).
  Status open(const Ipv4Endpoint& local, const std::optional<Ipv4Endpoint>& peer);
  // Setup: (re)connects an open socket to `peer` (same effect as passing it to open()).
  Status connect(const Ipv4Endpoint& peer);
  void close() { fd_.reset(); }
  int fd() const { return fd_.get(); }
  bool is_open() const { return fd_.valid(); }
  // The bound local endpoint (after open).
  Ipv4Endpoint local() const { return local_endpoint(fd_.get()); }
  const std::string& error() const { return error_; }

  // One send(2) with MSG_DONTWAIT: Ok; Full (EAGAIN/ENOBUFS); TooLarge (> kMaxDatagramBytes);
  // InvalidArgument (no peer); Closed (not open); IoError (anything else, e.g. ECONNREFUSED
  // after an ICMP port-unreachable). UDP sends a datagram whole or not at all.
  Status send(const std::uint8_t* data, std::size_t len) override;
  // One recv(2) with MSG_DONTWAIT | MSG_TRUNC: Ok; Empty (EAGAIN); TooLarge (longer than cap:
  // dropped whole); Closed; IoError.
  Status receive(std::uint8_t* buf, std::size_t cap, std::size_t& len) override;

 private:
  Fd fd_;
  bool connected_ = false;
  std::string error_;
};

}  // namespace dz::hal::host
