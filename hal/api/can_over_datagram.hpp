// CAN over UDP: a CanTransport that carries frames in cannelloni v2 datagrams over any
// DatagramTransport, so that a real cannelloni peer bridging a SocketCAN bus interoperates
// (docs/hal.md gives its command line). Target-safe: fixed buffers, no heap.
#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/api/can.hpp"
#include "hal/api/cannelloni.hpp"
#include "hal/api/datagram.hpp"
#include "hal/api/status.hpp"

namespace dz::hal {

// One counter per outcome, never reset (diagnostics).
struct CanOverDatagramCounters {
  std::uint32_t datagrams_rx = 0;     // datagrams accepted whole
  std::uint32_t frames_rx = 0;        // frames handed to the caller
  std::uint32_t error_frames_rx = 0;  // Linux error frames (ERR flag) skipped
  std::uint32_t too_short = 0;        // CannelloniReject::TooShort
  std::uint32_t bad_version = 0;
  std::uint32_t not_data = 0;
  std::uint32_t bad_frame = 0;
  std::uint32_t truncated = 0;
  std::uint32_t trailing_bytes = 0;
  std::uint32_t oversize_rx = 0;  // datagram longer than kCannelloniMaxDatagramBytes
  std::uint32_t rx_seq_gaps = 0;  // seq_no not previous + 1 (cannelloni itself never checks)
  std::uint32_t datagrams_tx = 0;
  std::uint32_t frames_tx = 0;
  std::uint32_t tx_failed = 0;  // a datagram the datagram transport refused (frames lost)
};

class CanOverDatagram final : public CanTransport {
 public:
  explicit CanOverDatagram(DatagramTransport& link) : link_(link) { writer_.begin(tx_seq_); }

  // Appends the frame to the pending datagram. If it does not fit, the pending datagram is sent
  // first (one datagram send); if that send fails, its frames are dropped (counted in
  // tx_failed), the error is returned and `frame` is not queued.
  Status send(const CanFrame& frame) override {
    if (can_frame_check(frame) != Status::Ok) return Status::InvalidArgument;
    Status s = writer_.append(frame);
    if (s == Status::Full) {
      s = flush();
      if (s != Status::Ok) return s;
      s = writer_.append(frame);
    }
    return s;
  }

  // Sends the pending datagram, if it holds any frame (one datagram send).
  Status flush() override {
    if (writer_.count() == 0) return Status::Ok;
    const std::size_t frames = writer_.count();
    const Status s = link_.send(writer_.data(), writer_.size());
    ++tx_seq_;
    writer_.begin(tx_seq_);
    if (s != Status::Ok) {
      ++counters_.tx_failed;
      return s;
    }
    ++counters_.datagrams_tx;
    counters_.frames_tx += static_cast<std::uint32_t>(frames);
    return Status::Ok;
  }

  // One frame of the current datagram; when it is used up, takes the next datagram (at most one
  // datagram receive per call). A malformed datagram is dropped whole and reported as Malformed.
  Status receive(CanFrame& frame) override {
    bool took = false;
    for (std::size_t attempt = 0; attempt < kCanOverDatagramFramesPerCall; ++attempt) {
      // bound: kCanOverDatagramFramesPerCall (skips at most that many error frames)
      if (rx_left_ == 0) {
        if (took) return Status::Empty;  // one datagram receive per call at most
        took = true;
        const Status s = take_datagram();
        if (s != Status::Ok) return s;
        if (rx_left_ == 0) return Status::Empty;  // a valid datagram of zero frames
      }
      CanFrame f;
      bool err = false;
      // The datagram was validated whole: decoding cannot fail here.
      if (cannelloni_decode_frame(rx_buf_, rx_len_, rx_pos_, f, err) != CannelloniReject::None) {
        rx_left_ = 0;
        return Status::Malformed;
      }
      --rx_left_;
      if (err) {
        ++counters_.error_frames_rx;
        continue;
      }
      ++counters_.frames_rx;
      frame = f;
      return Status::Ok;
    }
    return Status::Empty;
  }

  const CanOverDatagramCounters& counters() const { return counters_; }

  // Frames read per receive() call at most (error frames skipped included).
  static constexpr std::size_t kCanOverDatagramFramesPerCall = 8;

 private:
  Status take_datagram() {
    std::size_t n = 0;
    const Status s = link_.receive(rx_buf_, sizeof rx_buf_, n);
    if (s == Status::TooLarge) ++counters_.oversize_rx;
    if (s != Status::Ok) return s;
    CannelloniHeader h;
    const CannelloniReject r = cannelloni_validate(rx_buf_, n, h);
    if (r != CannelloniReject::None) {
      count_reject(r);
      return Status::Malformed;
    }
    if (rx_seen_ && h.seq_no != static_cast<std::uint8_t>(rx_last_seq_ + 1u))
      ++counters_.rx_seq_gaps;
    rx_seen_ = true;
    rx_last_seq_ = h.seq_no;
    ++counters_.datagrams_rx;
    rx_len_ = n;
    rx_pos_ = kCannelloniHeaderBytes;
    rx_left_ = h.count;
    return Status::Ok;
  }
  void count_reject(CannelloniReject r) {
    switch (r) {
      case CannelloniReject::TooShort:
        ++counters_.too_short;
        break;
      case CannelloniReject::BadVersion:
        ++counters_.bad_version;
        break;
      case CannelloniReject::NotData:
        ++counters_.not_data;
        break;
      case CannelloniReject::BadFrame:
        ++counters_.bad_frame;
        break;
      case CannelloniReject::Truncated:
        ++counters_.truncated;
        break;
      case CannelloniReject::TrailingBytes:
        ++counters_.trailing_bytes;
        break;
      case CannelloniReject::None:
        break;
    }
  }

  DatagramTransport& link_;
  CannelloniWriter writer_;
  std::uint8_t tx_seq_ = 0;
  std::uint8_t rx_buf_[kCannelloniMaxDatagramBytes] = {};
  std::size_t rx_len_ = 0;
  std::size_t rx_pos_ = 0;
  std::size_t rx_left_ = 0;
  std::uint8_t rx_last_seq_ = 0;
  bool rx_seen_ = false;
  CanOverDatagramCounters counters_;
};

}  // namespace dz::hal
