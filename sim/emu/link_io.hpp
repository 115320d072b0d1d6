// One black-channel link on a host transport spec (hal/host/transport_spec.hpp): whole PDUs in
// and out over `udp:L>P` (one PDU per datagram) or `cannelloni:L>P` (the robot link's CAN FD
// fragmentation of docs/protocol.md section 7.1). Used by dzfw and the emulators. Host only.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "firmware/protocol/can_fd.hpp"
#include "hal/host/transport_spec.hpp"
#include "sim/emu/pdu_port.hpp"

namespace dz::emu {

class PduLink final : public PduPort {
 public:
  // Opens `spec`; false with `error` set to one line.
  bool open(const std::string& spec, std::string& error) {
    auto s = hal::host::parse_transport_spec(spec, error);
    if (!s) return false;
    can_ = s->kind == hal::host::TransportSpec::Kind::Cannelloni ||
           s->kind == hal::host::TransportSpec::Kind::SocketCan;
    if (!can_ && s->kind != hal::host::TransportSpec::Kind::Udp) {
      error = "link '" + spec + "': only udp: and cannelloni:/socketcan: carry PDUs here";
      return false;
    }
    const hal::Status st = can_ ? canl_.open(*s, error) : udp_.open(*s, error);
    return st == hal::Status::Ok;
  }
  // Sends one sealed PDU: Ok or the transport's status.
  hal::Status send(const std::uint8_t* pdu, std::size_t n) override {
    if (!can_) return udp_.transport().send(pdu, n);
    proto::CanFdFrame fr[proto::kCanMaxFragments];
    const std::size_t k = proto::can_fragment(pdu, n, proto::kCanDefaultBaseId, fr, proto::kCanMaxFragments);
    if (k == 0) return hal::Status::InvalidArgument;
    for (std::size_t i = 0; i < k; ++i) {
      hal::CanFrame c;
      c.id = fr[i].id;
      c.flags = hal::kCanFlagFd;
      c.len = fr[i].len;
      for (std::size_t j = 0; j < fr[i].len; ++j) c.data[j] = fr[i].data[j];
      const hal::Status st = canl_.transport().send(c);
      if (st != hal::Status::Ok) return st;
    }
    return canl_.transport().flush();
  }
  // Takes the next whole PDU received: true with buf[0, n), false if none now.
  bool receive(std::uint8_t* buf, std::size_t cap, std::size_t& n, std::uint64_t now_us) override {
    n = 0;
    if (!can_) return DatagramPduPort(udp_.transport()).receive(buf, cap, n, now_us);
    for (int i = 0; i < 256; ++i) {  // bound: 256 CAN frames per call
      hal::CanFrame c;
      if (canl_.transport().receive(c) != hal::Status::Ok) return false;
      proto::CanFdFrame f;
      f.id = c.id;
      f.len = c.len;
      for (std::size_t j = 0; j < c.len && j < proto::kCanFdFrameBytes; ++j) f.data[j] = c.data[j];
      bool complete = false;
      if (reasm_.push(f, now_us, &complete) == proto::Reject::None && complete &&
          reasm_.pdu_size() <= cap) {
        for (std::size_t j = 0; j < reasm_.pdu_size(); ++j) buf[j] = reasm_.pdu()[j];
        n = reasm_.pdu_size();
        return true;
      }
    }
    return false;
  }
  bool is_can() const { return can_; }
  const proto::RejectCounters& can_rejects() const { return reasm_.counters(); }

 private:
  bool can_ = false;
  hal::host::HostDatagramLink udp_;
  hal::host::HostCanLink canl_;
  proto::CanReassembler reasm_;
};

}  // namespace dz::emu
