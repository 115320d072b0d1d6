#include "hal/host/ipv4.hpp"

#include <arpa/inet.h>
#include <sys/socket.h>

#include <cstring>

namespace dz::hal::host {

sockaddr_in Ipv4Endpoint::to_sockaddr() const {
  sockaddr_in sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sin_family = AF_INET;
  sa.sin_addr.s_addr = htonl(addr);
  sa.sin_port = htons(port);
  return sa;
}

Ipv4Endpoint Ipv4Endpoint::from_sockaddr(const sockaddr_in& sa) {
  return Ipv4Endpoint{ntohl(sa.sin_addr.s_addr), ntohs(sa.sin_port)};
}

std::string Ipv4Endpoint::to_string() const {
  return std::to_string(addr >> 24) + "." + std::to_string((addr >> 16) & 0xFF) + "." +
         std::to_string((addr >> 8) & 0xFF) + "." + std::to_string(addr & 0xFF) + ":" +
         std::to_string(port);
}

Ipv4Endpoint local_endpoint(int fd) {
  sockaddr_in sa{};
  socklen_t n = sizeof sa;
  if (fd < 0 || ::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &n) != 0) return {};
  return Ipv4Endpoint::from_sockaddr(sa);
}

std::optional<Ipv4Endpoint> parse_ipv4_endpoint(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon + 1 >= text.size() || text.size() - colon > 6)
    return std::nullopt;
  in_addr a;
  if (::inet_pton(AF_INET, text.substr(0, colon).c_str(), &a) != 1) return std::nullopt;
  unsigned long port = 0;
  for (std::size_t i = colon + 1; i < text.size(); ++i) {
    if (text[i] < '0' || text[i] > '9') return std::nullopt;
    port = port * 10 + static_cast<unsigned long>(text[i] - '0');
  }
  if (port > 65535) return std::nullopt;
  return Ipv4Endpoint{ntohl(a.s_addr), static_cast<std::uint16_t>(port)};
}

}  // namespace dz::hal::host
