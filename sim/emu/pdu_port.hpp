// One black-channel link as seen by dzfw, the emulators and `dz fw-sim`: whole PDUs in and out.
// PduLink (link_io.hpp) carries them over a host transport spec (UDP, CAN over UDP);
// DatagramPduPort over any hal::DatagramTransport, in particular the in-memory transports of
// hal/api/memory_transports.hpp that `dz fw-sim` wires its three parties with. Host only.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <deque>
#include <vector>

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

// A port whose received PDUs are handed on only `lag_us` after they were first seen (the
// transport and scheduling delay of a real link: `dz fw-sim --command-lag`). lag 0: pass through.
class LaggedPduPort final : public PduPort {
 public:
  LaggedPduPort(PduPort& inner, std::uint64_t lag_us) : inner_(inner), lag_us_(lag_us) {}
  hal::Status send(const std::uint8_t* pdu, std::size_t n) override { return inner_.send(pdu, n); }
  bool receive(std::uint8_t* buf, std::size_t cap, std::size_t& n, std::uint64_t now_us) override {
    n = 0;
    if (lag_us_ == 0) return inner_.receive(buf, cap, n, now_us);
    std::uint8_t tmp[1024];
    std::size_t m = 0;
    for (int i = 0; i < 64 && inner_.receive(tmp, sizeof tmp, m, now_us); ++i)  // bound: 64 per call
      q_.push_back(Held{now_us, std::vector<std::uint8_t>(tmp, tmp + m)});
    if (q_.empty() || now_us - q_.front().seen_us < lag_us_ || q_.front().pdu.size() > cap) return false;
    n = q_.front().pdu.size();
    std::memcpy(buf, q_.front().pdu.data(), n);
    q_.pop_front();
    return true;
  }

 private:
  struct Held {
    std::uint64_t seen_us;
    std::vector<std::uint8_t> pdu;
  };
  PduPort& inner_;
  std::uint64_t lag_us_;
  std::deque<Held> q_;
};

}  // namespace dz::emu
