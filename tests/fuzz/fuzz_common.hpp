// Shared by the libFuzzer targets: a property violation aborts (libFuzzer reports it with the
// input), and the canonical-encoding property of every PDU decoder.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "firmware/protocol/codec.hpp"

namespace dz::fuzz {

inline void require(bool ok) {
  if (!ok) std::abort();
}

// Decodes `data` as a T; if it is accepted, re-encoding the decoded values must give back
// exactly the same bytes (the wire format is canonical: one encoding per value).
// A copy of `data` with its last 4 bytes replaced by the frame CRC of the rest, so that the
// fuzzer's mutations also reach the header and payload checks behind the CRC.
inline const std::uint8_t* with_valid_crc(const std::uint8_t* data, std::size_t size) {
  static auto buf = std::make_unique<std::uint8_t[]>(proto::kMaxPduBytes);
  if (size < proto::kCrcBytes || size > proto::kMaxPduBytes) return data;
  std::memcpy(buf.get(), data, size);
  proto::put_u32_le(buf.get() + size - proto::kCrcBytes,
                    proto::frame_crc(buf.get(), size - proto::kCrcBytes));
  return buf.get();
}

template <class T>
void decode_once(const std::uint8_t* data, std::size_t size) {
  static auto pdu = std::make_unique<T>();  // HumanFramePdu is ~43 KiB: not on the stack
  static auto out = std::make_unique<std::uint8_t[]>(proto::kMaxPduBytes);
  proto::Header h;
  const proto::Reject r = proto::decode_pdu(data, size, h, *pdu);
  require(static_cast<std::size_t>(r) < proto::kRejectCount);
  if (r != proto::Reject::None) return;
  const std::size_t n = proto::encode_pdu(h, *pdu, out.get(), proto::kMaxPduBytes);
  require(n == size && std::memcmp(out.get(), data, size) == 0);
}

// The input as it is (mostly stopped by the CRC), then with its CRC made valid.
template <class T>
void decode_and_reencode(const std::uint8_t* data, std::size_t size) {
  decode_once<T>(data, size);
  decode_once<T>(with_valid_crc(data, size), size);
}

}  // namespace dz::fuzz
