// COBS (Consistent Overhead Byte Stuffing; Cheshire and Baker, IEEE/ACM Trans. Networking 7(2),
// 1999) for byte-stream links: a frame is the COBS encoding of one PDU followed by one 0x00
// delimiter (docs/protocol.md section 6.2). Encoding is minimal: a block of 254 non-zero bytes
// (code 0xFF) that ends the data is not followed by an extra code byte, so the encoded size
// is at most n + ceil(n/254) (1 for n = 0). Every function is total and bounded: it never reads
// beyond n nor writes beyond the capacity it is given, and it reports failure instead.
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/reject.hpp"

namespace dz::proto {

// Worst-case encoded size of n bytes, without the delimiter.
constexpr std::size_t cobs_max_encoded_size(std::size_t n) {
  return n == 0 ? 1 : n + (n + 253u) / 254u;
}

struct CobsResult {
  Reject reason;     // Reject::None on success
  std::size_t size;  // bytes written (0 on failure)
};

// Encodes in[0, n) into out[0, cap). No delimiter is written. Fails with CobsOverflow (and
// size 0) if cap < the encoded size; out may then hold a partial encoding, never beyond cap.
inline CobsResult cobs_encode(const std::uint8_t* in, std::size_t n, std::uint8_t* out,
                              std::size_t cap) {
  if (cap == 0) return {Reject::CobsOverflow, 0};
  std::size_t code_at = 0;  // index of the pending code byte
  std::size_t o = 1;        // next output index
  std::uint8_t code = 1;    // 1 + number of data bytes in the current block
  for (std::size_t i = 0; i < n; ++i) {  // bound: n input bytes
    if (in[i] == 0) {
      out[code_at] = code;
      if (o >= cap) return {Reject::CobsOverflow, 0};
      code_at = o++;
      code = 1;
      continue;
    }
    if (o >= cap) return {Reject::CobsOverflow, 0};
    out[o++] = in[i];
    ++code;
    if (code == 0xFF) {
      out[code_at] = code;
      code = 1;
      if (i + 1 == n) return {Reject::None, o};  // minimal: no code byte after a final 0xFF block
      if (o >= cap) return {Reject::CobsOverflow, 0};
      code_at = o++;
    }
  }
  out[code_at] = code;
  return {Reject::None, o};
}

// Decodes one frame in[0, n) (delimiter already removed) into out[0, cap). Rejects: an empty
// frame (CobsEmpty), a 0x00 inside the frame (CobsZeroByte), a code byte announcing more bytes
// than remain (CobsTruncated), decoded data longer than cap (CobsOverflow).
inline CobsResult cobs_decode(const std::uint8_t* in, std::size_t n, std::uint8_t* out,
                              std::size_t cap) {
  if (n == 0) return {Reject::CobsEmpty, 0};
  std::size_t i = 0;
  std::size_t o = 0;
  while (i < n) {  // bound: n input bytes (i strictly increases every pass)
    const std::uint8_t code = in[i++];
    if (code == 0) return {Reject::CobsZeroByte, 0};
    const std::size_t run = static_cast<std::size_t>(code) - 1u;
    if (run > n - i) return {Reject::CobsTruncated, 0};
    for (std::size_t k = 0; k < run; ++k) {  // bound: run <= 254
      const std::uint8_t b = in[i++];
      if (b == 0) return {Reject::CobsZeroByte, 0};
      if (o >= cap) return {Reject::CobsOverflow, 0};
      out[o++] = b;
    }
    if (code != 0xFF && i < n) {  // an implicit zero between blocks, never after the last one
      if (o >= cap) return {Reject::CobsOverflow, 0};
      out[o++] = 0;
    }
  }
  return {Reject::None, o};
}

// Byte-stream deframer: feed bytes one at a time; it collects one encoded frame (up to
// kMaxEncoded bytes) until a 0x00 delimiter, then decodes it. A frame longer than kMaxEncoded
// is dropped whole (CobsOverflow) and the deframer resynchronises at the next delimiter; an
// empty frame (two delimiters in a row) is ignored, not an error (idle fill).
template <std::size_t kMaxEncoded>
class CobsDeframer {
 public:
  enum class Event : std::uint8_t { None, Frame, Error };

  // Decoded frame after Event::Frame; valid until the next push().
  const std::uint8_t* frame() const { return decoded_; }
  std::size_t frame_size() const { return decoded_size_; }
  Reject last_error() const { return last_error_; }

  // out_cap bounds the decoded size; decoded_ holds kMaxEncoded bytes (decoded <= encoded).
  Event push(std::uint8_t b) {
    if (b != 0) {
      if (len_ < kMaxEncoded) {
        buf_[len_++] = b;
      } else {
        overflow_ = true;  // keep discarding until the delimiter
      }
      return Event::None;
    }
    const std::size_t len = len_;
    const bool overflow = overflow_;
    len_ = 0;
    overflow_ = false;
    decoded_size_ = 0;
    if (overflow) return error(Reject::CobsOverflow);
    if (len == 0) return Event::None;
    const CobsResult r = cobs_decode(buf_, len, decoded_, kMaxEncoded);
    if (r.reason != Reject::None) return error(r.reason);
    decoded_size_ = r.size;
    return Event::Frame;
  }

 private:
  Event error(Reject r) {
    last_error_ = r;
    return Event::Error;
  }
  std::uint8_t buf_[kMaxEncoded] = {};
  std::uint8_t decoded_[kMaxEncoded] = {};
  std::size_t len_ = 0;
  std::size_t decoded_size_ = 0;
  bool overflow_ = false;
  Reject last_error_ = Reject::None;
};

}  // namespace dz::proto
