// One black-channel link as seen by dzfw, the emulators and `dz fw-sim`: whole PDUs in and out.
// PduLink (link_io.hpp) carries them over a host transport spec (UDP, CAN over UDP);
// DatagramPduPort over any hal::DatagramTransport, in particular the in-memory transports of
// hal/api/memory_transports.hpp that `dz fw-sim` wires its three parties with. Host only.
#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/api/datagram.hpp"
#include "hal/api/status.hpp"

namespace dz::emu {

class PduPort {
 public:
  virtual ~PduPort() = default;
  // Sends one sealed PDU: Ok or the transport's status.
  virtual hal::Status send(const std::uint8_t* pdu, std::size_t n) = 0;
  // Takes the next whole PDU received: true with buf[0, n), false if none now.
  virtual bool receive(std::uint8_t* buf, std::size_t cap, std::size_t& n, std::uint64_t now_us) = 0;
};

// One PDU per datagram over a HAL datagram transport.
class DatagramPduPort final : public PduPort {
 public:
  explicit DatagramPduPort(hal::DatagramTransport& t) : t_(t) {}
  hal::Status send(const std::uint8_t* pdu, std::size_t n) override { return t_.send(pdu, n); }
  bool receive(std::uint8_t* buf, std::size_t cap, std::size_t& n, std::uint64_t) override {
    n = 0;
    for (int i = 0; i < 64; ++i) {  // bound: 64 datagrams per call (the rest next cycle)
      const hal::Status st = t_.receive(buf, cap, n);
      if (st == hal::Status::Ok) return true;
      if (st == hal::Status::Empty) return false;
    }
    return false;
  }

 private:
  hal::DatagramTransport& t_;
};

}  // namespace dz::emu
