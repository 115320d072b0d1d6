// SocketCAN raw CAN FD socket (CAN_RAW_FD_FRAMES) as a CanTransport (host, Linux only).
#pragma once
#include <linux/can.h>

#include <cstddef>
#include <string>

#include "hal/api/can.hpp"
#include "hal/host/fd.hpp"

namespace dz::hal::host {

// CanFrame -> struct canfd_frame and the write size (CAN_MTU for classic, CANFD_MTU for FD).
// InvalidArgument if the frame fails can_frame_check.
Status to_linux_frame(const CanFrame& in, canfd_frame& out, std::size_t& mtu);
// struct canfd_frame as read(2) returned it (`n` bytes) -> CanFrame. Malformed for a size other
// than CAN_MTU / CANFD_MTU, an error frame, or an invalid length.
Status from_linux_frame(const canfd_frame& in, std::size_t n, CanFrame& out);

class SocketCan final : public CanTransport {
 public:
  // Setup: socket(PF_CAN, SOCK_RAW, CAN_RAW), CAN_RAW_FD_FRAMES on, bound to `ifname`
  // (e.g. "can0", "vcan0"), non-blocking. IoError with error() naming the failing call and
  // errno (EAFNOSUPPORT: the kernel has no SocketCAN).
  Status open(const std::string& ifname);
  void close() { fd_.reset(); }
  const std::string& error() const { return error_; }

  // One write(2): Ok; Full (EAGAIN/ENOBUFS: the interface queue is full); IoError; Closed.
  Status send(const CanFrame& frame) override;
  Status flush() override { return Status::Ok; }
  // One read(2): Ok; Empty; Malformed (unexpected size or an error frame); IoError; Closed.
  Status receive(CanFrame& frame) override;

 private:
  Fd fd_;
  std::string error_;
};

}  // namespace dz::hal::host
