// cannelloni UDP format version 2 (CAN frames in a datagram), encoder and whole-datagram
// validating decoder. Big-endian throughout. Byte layout (docs/hal.md, "cannelloni v2"):
//   header : version u8 (= 2) | op_code u8 (0 DATA, 1 ACK, 2 NACK) | seq_no u8 | count u16
//   frame  : can_id u32 (Linux flags EFF 0x80000000, RTR 0x40000000, ERR 0x20000000)
//            | len u8 (bit 0x80: CAN FD, then one flags byte: BRS 0x01, ESI 0x02, FDF 0x04)
//            | data[len] (absent on RTR frames)
#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/api/can.hpp"
#include "hal/api/datagram.hpp"
#include "hal/api/status.hpp"

namespace dz::hal {

inline constexpr std::uint8_t kCannelloniVersion = 2;
inline constexpr std::uint8_t kCannelloniOpData = 0;
inline constexpr std::uint8_t kCannelloniOpAck = 1;
inline constexpr std::uint8_t kCannelloniOpNack = 2;
inline constexpr std::size_t kCannelloniHeaderBytes = 5;
inline constexpr std::size_t kCannelloniMinFrameBytes = 5;  // can_id + len, no data
inline constexpr std::uint16_t kCannelloniDefaultPort = 20000;
inline constexpr std::uint32_t kLinuxCanEffFlag = 0x80000000u;
inline constexpr std::uint32_t kLinuxCanRtrFlag = 0x40000000u;
inline constexpr std::uint32_t kLinuxCanErrFlag = 0x20000000u;
inline constexpr std::uint8_t kCannelloniFdLenBit = 0x80;
inline constexpr std::uint8_t kLinuxCanFdBrs = 0x01;
inline constexpr std::uint8_t kLinuxCanFdEsi = 0x02;
inline constexpr std::uint8_t kLinuxCanFdFdf = 0x04;
// Datagram size we build and accept: one unfragmented Ethernet frame, the size a cannelloni peer
// on a 1500-byte MTU link fills its datagrams to. A longer one is dropped and counted.
inline constexpr std::size_t kCannelloniMaxDatagramBytes = kEthernetDatagramBytes;
// Most frames one such datagram can hold (every frame takes at least 5 bytes).
inline constexpr std::size_t kCannelloniMaxFrames =
    (kCannelloniMaxDatagramBytes - kCannelloniHeaderBytes) / kCannelloniMinFrameBytes;

// Bytes `f` takes inside a datagram.
constexpr std::size_t cannelloni_frame_bytes(const CanFrame& f) {
  const bool fd = (f.flags & kCanFlagFd) != 0;
  const bool rtr = (f.flags & kCanFlagRtr) != 0;
  return 4u + 1u + (fd ? 1u : 0u) + (rtr ? 0u : f.len);
}

namespace detail {
inline void put_be32(std::uint8_t* p, std::uint32_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 24);
  p[1] = static_cast<std::uint8_t>(v >> 16);
  p[2] = static_cast<std::uint8_t>(v >> 8);
  p[3] = static_cast<std::uint8_t>(v);
}
inline std::uint32_t get_be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}
}  // namespace detail

// Builds one DATA datagram in a fixed buffer of kCannelloniMaxDatagramBytes.
class CannelloniWriter {
 public:
  // Starts a new datagram with sequence number `seq_no` and no frames.
  void begin(std::uint8_t seq_no) {
    buf_[0] = kCannelloniVersion;
    buf_[1] = kCannelloniOpData;
    buf_[2] = seq_no;
    count_ = 0;
    size_ = kCannelloniHeaderBytes;
    store_count();
  }
  // Appends a whole frame: Ok, InvalidArgument (can_frame_check), or Full (does not fit; the
  // datagram is unchanged).
  Status append(const CanFrame& f) {
    if (can_frame_check(f) != Status::Ok) return Status::InvalidArgument;
    const std::size_t need = cannelloni_frame_bytes(f);
    if (size_ + need > kCannelloniMaxDatagramBytes || count_ >= kCannelloniMaxFrames) return Status::Full;
    std::uint8_t* p = buf_ + size_;
    std::uint32_t id = f.id;
    if ((f.flags & kCanFlagExtended) != 0) id |= kLinuxCanEffFlag;
    if ((f.flags & kCanFlagRtr) != 0) id |= kLinuxCanRtrFlag;
    detail::put_be32(p, id);
    p += 4;
    const bool fd = (f.flags & kCanFlagFd) != 0;
    *p++ = static_cast<std::uint8_t>(f.len | (fd ? kCannelloniFdLenBit : 0u));
    if (fd) {
      *p++ = static_cast<std::uint8_t>(((f.flags & kCanFlagBrs) != 0 ? kLinuxCanFdBrs : 0u) |
                                       ((f.flags & kCanFlagEsi) != 0 ? kLinuxCanFdEsi : 0u));
    }
    if ((f.flags & kCanFlagRtr) == 0) {
      for (std::size_t i = 0; i < f.len; ++i) p[i] = f.data[i];  // bound: kCanFdMaxLen
    }
    size_ += need;
    ++count_;
    store_count();
    return Status::Ok;
  }
  std::size_t count() const { return count_; }
  std::size_t size() const { return size_; }
  const std::uint8_t* data() const { return buf_; }

 private:
  void store_count() {
    buf_[3] = static_cast<std::uint8_t>(count_ >> 8);
    buf_[4] = static_cast<std::uint8_t>(count_);
  }
  std::uint8_t buf_[kCannelloniMaxDatagramBytes] = {};
  std::size_t count_ = 0;
  std::size_t size_ = kCannelloniHeaderBytes;
};

// Why a datagram was dropped whole (one counter each in CanOverDatagramCounters).
enum class CannelloniReject : std::uint8_t {
  None = 0,
  TooShort,       // fewer bytes than the header
  BadVersion,     // version != 2
  NotData,        // ACK / NACK / unknown op_code: carries no frames for us
  BadFrame,       // a frame's id, length or flags is invalid
  Truncated,      // the bytes end inside a frame, or before `count` frames
  TrailingBytes,  // bytes left after `count` frames
};

struct CannelloniHeader {
  std::uint8_t version = 0;
  std::uint8_t op_code = 0;
  std::uint8_t seq_no = 0;
  std::uint16_t count = 0;
};

// Decodes the frame at d[pos, n): on success writes `out`, sets `is_error_frame`, advances pos.
inline CannelloniReject cannelloni_decode_frame(const std::uint8_t* d, std::size_t n,
                                                std::size_t& pos, CanFrame& out,
                                                bool& is_error_frame) {
  if (n - pos < kCannelloniMinFrameBytes) return CannelloniReject::Truncated;
  const std::uint32_t raw_id = detail::get_be32(d + pos);
  const std::uint8_t len_byte = d[pos + 4];
  std::size_t p = pos + 5;
  CanFrame f;
  const bool eff = (raw_id & kLinuxCanEffFlag) != 0;
  const bool rtr = (raw_id & kLinuxCanRtrFlag) != 0;
  is_error_frame = (raw_id & kLinuxCanErrFlag) != 0;
  f.id = raw_id & kCanExtIdMask;
  f.flags = static_cast<std::uint8_t>((eff ? kCanFlagExtended : 0u) | (rtr ? kCanFlagRtr : 0u));
  f.len = static_cast<std::uint8_t>(len_byte & 0x7Fu);
  if ((len_byte & kCannelloniFdLenBit) != 0) {
    if (n - p < 1) return CannelloniReject::Truncated;
    const std::uint8_t fd_flags = d[p++];
    if ((fd_flags & ~(kLinuxCanFdBrs | kLinuxCanFdEsi | kLinuxCanFdFdf)) != 0)
      return CannelloniReject::BadFrame;
    f.flags = static_cast<std::uint8_t>(f.flags | kCanFlagFd |
                                        ((fd_flags & kLinuxCanFdBrs) != 0 ? kCanFlagBrs : 0u) |
                                        ((fd_flags & kLinuxCanFdEsi) != 0 ? kCanFlagEsi : 0u));
  }
  if (!is_error_frame && can_frame_check(f) != Status::Ok) return CannelloniReject::BadFrame;
  if (is_error_frame && f.len > kCanClassicMaxLen) return CannelloniReject::BadFrame;
  if (!rtr) {
    if (n - p < f.len) return CannelloniReject::Truncated;
    for (std::size_t i = 0; i < f.len; ++i) f.data[i] = d[p + i];  // bound: kCanFdMaxLen
    p += f.len;
  }
  pos = p;
  out = f;
  return CannelloniReject::None;
}

// Checks a whole datagram: header, every one of `count` frames, no trailing bytes. Only a
// datagram that passes is ever read frame by frame (CannelloniReader), so a malformed datagram
// never yields some of its frames. Cost: O(n), at most kCannelloniMaxFrames frames.
inline CannelloniReject cannelloni_validate(const std::uint8_t* d, std::size_t n,
                                            CannelloniHeader& h) {
  if (n < kCannelloniHeaderBytes) return CannelloniReject::TooShort;
  h.version = d[0];
  h.op_code = d[1];
  h.seq_no = d[2];
  h.count = static_cast<std::uint16_t>((d[3] << 8) | d[4]);
  if (h.version != kCannelloniVersion) return CannelloniReject::BadVersion;
  if (h.op_code != kCannelloniOpData) return CannelloniReject::NotData;
  if (h.count > (n - kCannelloniHeaderBytes) / kCannelloniMinFrameBytes)
    return CannelloniReject::Truncated;  // also bounds the loop below by kCannelloniMaxFrames
  std::size_t pos = kCannelloniHeaderBytes;
  for (std::size_t i = 0; i < h.count; ++i) {  // bound: kCannelloniMaxFrames (checked above)
    CanFrame f;
    bool err = false;
    const CannelloniReject r = cannelloni_decode_frame(d, n, pos, f, err);
    if (r != CannelloniReject::None) return r;
  }
  return pos == n ? CannelloniReject::None : CannelloniReject::TrailingBytes;
}

}  // namespace dz::hal
