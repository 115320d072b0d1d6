#include "hal/host/socketcan.hpp"

#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace dz::hal::host {

Status to_linux_frame(const CanFrame& in, canfd_frame& out, std::size_t& mtu) {
  if (can_frame_check(in) != Status::Ok) return Status::InvalidArgument;
  std::memset(&out, 0, sizeof out);
  out.can_id = in.id;
  if ((in.flags & kCanFlagExtended) != 0) out.can_id |= CAN_EFF_FLAG;
  if ((in.flags & kCanFlagRtr) != 0) out.can_id |= CAN_RTR_FLAG;
  out.len = in.len;
  const bool fd = (in.flags & kCanFlagFd) != 0;
  if (fd) {
    if ((in.flags & kCanFlagBrs) != 0) out.flags |= CANFD_BRS;
    if ((in.flags & kCanFlagEsi) != 0) out.flags |= CANFD_ESI;
  }
  if ((in.flags & kCanFlagRtr) == 0) std::memcpy(out.data, in.data, in.len);
  mtu = fd ? CANFD_MTU : CAN_MTU;
  return Status::Ok;
}

Status from_linux_frame(const canfd_frame& in, std::size_t n, CanFrame& out) {
  if (n != CAN_MTU && n != CANFD_MTU) return Status::Malformed;
  if ((in.can_id & CAN_ERR_FLAG) != 0) return Status::Malformed;
  CanFrame f;
  const bool eff = (in.can_id & CAN_EFF_FLAG) != 0;
  f.id = in.can_id & (eff ? CAN_EFF_MASK : CAN_SFF_MASK);
  f.flags = static_cast<std::uint8_t>((eff ? kCanFlagExtended : 0u) |
                                      ((in.can_id & CAN_RTR_FLAG) != 0 ? kCanFlagRtr : 0u));
  f.len = in.len;
  if (n == CANFD_MTU) {
    f.flags = static_cast<std::uint8_t>(f.flags | kCanFlagFd |
                                        ((in.flags & CANFD_BRS) != 0 ? kCanFlagBrs : 0u) |
                                        ((in.flags & CANFD_ESI) != 0 ? kCanFlagEsi : 0u));
  }
  if (can_frame_check(f) != Status::Ok) return Status::Malformed;
  if ((f.flags & kCanFlagRtr) == 0) std::memcpy(f.data, in.data, f.len);
  out = f;
  return Status::Ok;
}

Status SocketCan::open(const std::string& ifname) {
  fd_.reset(::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW));
  if (!fd_.valid()) {
    error_ = errno_message("socket(PF_CAN, SOCK_RAW, CAN_RAW)");
    return Status::IoError;
  }
  const int on = 1;
  if (::setsockopt(fd_.get(), SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) != 0) {
    error_ = errno_message("setsockopt(CAN_RAW_FD_FRAMES)");
    fd_.reset();
    return Status::IoError;
  }
  const unsigned index = ::if_nametoindex(ifname.c_str());
  if (index == 0) {
    error_ = errno_message(("if_nametoindex " + ifname).c_str());
    fd_.reset();
    return Status::IoError;
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (::bind(fd_.get(), reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    error_ = errno_message(("bind " + ifname).c_str());
    fd_.reset();
    return Status::IoError;
  }
  error_.clear();
  return Status::Ok;
}

Status SocketCan::send(const CanFrame& frame) {
  if (!fd_.valid()) return Status::Closed;
  canfd_frame lf;
  std::size_t mtu = 0;
  if (to_linux_frame(frame, lf, mtu) != Status::Ok) return Status::InvalidArgument;
  const ssize_t n = ::write(fd_.get(), &lf, mtu);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS) return Status::Full;
    error_ = errno_message("write (CAN)");
    return Status::IoError;
  }
  return static_cast<std::size_t>(n) == mtu ? Status::Ok : Status::IoError;
}

Status SocketCan::receive(CanFrame& frame) {
  if (!fd_.valid()) return Status::Closed;
  canfd_frame lf;
  const ssize_t n = ::read(fd_.get(), &lf, sizeof lf);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK) return Status::Empty;
    error_ = errno_message("read (CAN)");
    return Status::IoError;
  }
  return from_linux_frame(lf, static_cast<std::size_t>(n), frame);
}

}  // namespace dz::hal::host
