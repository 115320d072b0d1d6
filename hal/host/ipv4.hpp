// IPv4 endpoint "a.b.c.d:port" (host only).
#pragma once
#include <netinet/in.h>

#include <cstdint>
#include <optional>
#include <string>

namespace dz::hal::host {

struct Ipv4Endpoint {
  std::uint32_t addr = 0;  // host byte order; 0x7F000001 = 127.0.0.1
  std::uint16_t port = 0;  // 0 = any / pick a free one (bind), none (peer)
  sockaddr_in to_sockaddr() const;
  static Ipv4Endpoint from_sockaddr(const sockaddr_in& sa);
  std::string to_string() const;
};

// Parses "a.b.c.d:port" (dotted quad, port 0..65535); nullopt on anything else.
std::optional<Ipv4Endpoint> parse_ipv4_endpoint(const std::string& text);
// The local address a socket is bound to (getsockname); port 0 if it is not open.
Ipv4Endpoint local_endpoint(int fd);
inline constexpr std::uint32_t kLoopback = 0x7F000001u;

}  // namespace dz::hal::host
