// PDUs over a ByteStream: each PDU is COBS-encoded and followed by one 0x00 delimiter
// (docs/protocol.md, stream framing; firmware/protocol/cobs.hpp). Target-safe: fixed buffers.
//  - send_pdu() queues the whole encoded frame in a bounded transmit ring, or nothing (Full):
//    a PDU is never put on the stream in part because the ring is short.
//  - pump() hands queued bytes to the stream (one write). A stream that takes part of them
//    keeps the rest queued for the next pump(); bytes are never reordered or lost there.
//  - receive_pdu() feeds received bytes to the deframer (bounded buffer, resynchronises on
//    every 0x00, drops oversize frames whole, counts every reason) and returns one whole PDU.
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/cobs.hpp"
#include "firmware/protocol/reject.hpp"
#include "hal/api/byte_stream.hpp"
#include "hal/api/ring.hpp"
#include "hal/api/status.hpp"

namespace dz::hal {

struct CobsLinkCounters {
  std::uint32_t frames_tx = 0;
  std::uint32_t tx_full = 0;        // send_pdu refused: the ring had no room for the whole frame
  std::uint32_t frames_rx = 0;      // whole PDUs returned by receive_pdu
  std::uint32_t oversize_rx = 0;    // frames longer than the bound, dropped whole
  std::uint32_t decode_errors = 0;  // malformed COBS (reasons in `rejects`)
  std::uint32_t stream_errors = 0;  // IoError / Closed from the stream
  proto::RejectCounters rejects;    // CobsZeroByte / CobsTruncated / CobsOverflow, per reason
};

// kMaxPdu: largest PDU carried. kTxFrames: whole worst-case frames the transmit ring holds.
template <std::size_t kMaxPdu, std::size_t kTxFrames = 2>
class CobsLink {
 public:
  static constexpr std::size_t kMaxFrame = proto::cobs_max_encoded_size(kMaxPdu) + 1;  // + 0x00
  static constexpr std::size_t kTxBytes = kMaxFrame * kTxFrames;
  // Bytes read from the stream per read() call (and processed per receive_pdu call at most).
  static constexpr std::size_t kRxChunk = 256;

  explicit CobsLink(ByteStream& stream) : stream_(stream) {}

  // Queues one PDU: Ok, Full (nothing queued), TooLarge (n > kMaxPdu), InvalidArgument.
  Status send_pdu(const std::uint8_t* pdu, std::size_t n) {
    if (pdu == nullptr && n != 0) return Status::InvalidArgument;
    if (n > kMaxPdu) return Status::TooLarge;
    const proto::CobsResult r = proto::cobs_encode(pdu, n, scratch_, sizeof scratch_ - 1);
    if (r.reason != proto::Reject::None) return Status::InvalidArgument;  // cannot happen
    scratch_[r.size] = 0;
    const std::size_t frame = r.size + 1;
    if (frame > tx_.room()) {
      ++counters_.tx_full;
      return Status::Full;
    }
    for (std::size_t i = 0; i < frame; ++i) tx_.push(scratch_[i]);  // bound: kMaxFrame
    ++counters_.frames_tx;
    return Status::Ok;
  }

  // One stream write of the queued bytes (up to kMaxFrame of them): Ok (also when nothing is
  // queued or the stream took only part), Full (the stream took nothing), IoError / Closed.
  Status pump() {
    if (tx_.empty()) return Status::Ok;
    std::size_t n = tx_.size() < kMaxFrame ? tx_.size() : kMaxFrame;
    for (std::size_t i = 0; i < n; ++i) scratch_[i] = tx_.at(i);  // bound: kMaxFrame
    std::size_t written = 0;
    const Status s = stream_.write(scratch_, n, written);
    if (s == Status::IoError || s == Status::Closed) ++counters_.stream_errors;
    if (s != Status::Ok) return s;
    for (std::size_t i = 0; i < written && i < n; ++i) tx_.pop();  // bound: kMaxFrame
    return Status::Ok;
  }
  std::size_t tx_pending() const { return tx_.size(); }

  // One whole PDU into out[0, cap): Ok (len set), Empty (no complete frame yet), Malformed (a
  // frame was dropped: oversize or bad COBS; call again), TooLarge (a PDU longer than cap,
  // dropped), IoError / Closed. At most one stream read and kRxChunk bytes per call.
  Status receive_pdu(std::uint8_t* out, std::size_t cap, std::size_t& len) {
    len = 0;
    if (out == nullptr && cap != 0) return Status::InvalidArgument;
    if (rx_pos_ == rx_len_) {
      rx_pos_ = rx_len_ = 0;
      std::size_t got = 0;
      const Status s = stream_.read(rx_, sizeof rx_, got);
      if (s == Status::IoError || s == Status::Closed) ++counters_.stream_errors;
      if (s != Status::Ok) return s;
      rx_len_ = got;
    }
    while (rx_pos_ < rx_len_) {  // bound: kRxChunk bytes
      const auto ev = deframer_.push(rx_[rx_pos_++]);
      if (ev == Deframer::Event::None) continue;
      if (ev == Deframer::Event::Error) {
        const proto::Reject r = deframer_.last_error();
        counters_.rejects.count(r);
        if (r == proto::Reject::CobsOverflow) {
          ++counters_.oversize_rx;
        } else {
          ++counters_.decode_errors;
        }
        return Status::Malformed;
      }
      const std::size_t n = deframer_.frame_size();
      if (n > kMaxPdu || n > cap) {
        ++counters_.oversize_rx;
        return Status::TooLarge;
      }
      for (std::size_t i = 0; i < n; ++i) out[i] = deframer_.frame()[i];  // bound: kMaxPdu
      len = n;
      ++counters_.frames_rx;
      return Status::Ok;
    }
    return Status::Empty;
  }

  const CobsLinkCounters& counters() const { return counters_; }

 private:
  using Deframer = proto::CobsDeframer<kMaxFrame - 1>;
  ByteStream& stream_;
  Ring<std::uint8_t, kTxBytes> tx_;
  std::uint8_t scratch_[kMaxFrame] = {};
  std::uint8_t rx_[kRxChunk] = {};
  std::size_t rx_pos_ = 0;
  std::size_t rx_len_ = 0;
  Deframer deframer_;
  CobsLinkCounters counters_;
};

}  // namespace dz::hal
