#include "hal/host/udp_socket.hpp"

#include <sys/socket.h>

#include <cerrno>

namespace dz::hal::host {

Status UdpSocket::open(const Ipv4Endpoint& local, const std::optional<Ipv4Endpoint>& peer) {
  fd_.reset(::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  connected_ = false;
  if (!fd_.valid()) {
    error_ = errno_message("socket(AF_INET, SOCK_DGRAM)");
    return Status::IoError;
  }
  const sockaddr_in la = local.to_sockaddr();
  if (::bind(fd_.get(), reinterpret_cast<const sockaddr*>(&la), sizeof la) != 0) {
    error_ = errno_message(("bind " + local.to_string()).c_str());
    fd_.reset();
    return Status::IoError;
  }
  error_.clear();
  if (peer && connect(*peer) != Status::Ok) {
    fd_.reset();
    return Status::IoError;
  }
  return Status::Ok;
}

Status UdpSocket::connect(const Ipv4Endpoint& peer) {
  if (!fd_.valid()) return Status::Closed;
  const sockaddr_in pa = peer.to_sockaddr();
  if (::connect(fd_.get(), reinterpret_cast<const sockaddr*>(&pa), sizeof pa) != 0) {
    error_ = errno_message(("connect " + peer.to_string()).c_str());
    return Status::IoError;
  }
  connected_ = true;
  return Status::Ok;
}

Status UdpSocket::send(const std::uint8_t* data, std::size_t len) {
  if (!fd_.valid()) return Status::Closed;
  if (!connected_ || (data == nullptr && len != 0)) return Status::InvalidArgument;
  if (len > kMaxDatagramBytes) return Status::TooLarge;
  const ssize_t n = ::send(fd_.get(), data, len, MSG_DONTWAIT | MSG_NOSIGNAL);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS) return Status::Full;
    error_ = errno_message("send");
    return Status::IoError;
  }
  if (static_cast<std::size_t>(n) != len) {  // UDP never sends part of a datagram
    error_ = "send: short datagram";
    return Status::IoError;
  }
  return Status::Ok;
}

Status UdpSocket::receive(std::uint8_t* buf, std::size_t cap, std::size_t& len) {
  len = 0;
  if (!fd_.valid()) return Status::Closed;
  if (buf == nullptr && cap != 0) return Status::InvalidArgument;
  const ssize_t n = ::recv(fd_.get(), buf, cap, MSG_DONTWAIT | MSG_TRUNC);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK) return Status::Empty;
    error_ = errno_message("recv");
    return Status::IoError;
  }
  if (static_cast<std::size_t>(n) > cap) return Status::TooLarge;  // MSG_TRUNC: real length
  len = static_cast<std::size_t>(n);
  return Status::Ok;
}

}  // namespace dz::hal::host
