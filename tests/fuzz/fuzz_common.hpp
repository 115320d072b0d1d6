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
template <class T>
void decode_and_reencode(const std::uint8_t* data, std::size_t size) {
  static auto pdu = std::make_unique<T>();  // HumanFramePdu is ~43 KiB: not on the stack
  static auto out = std::make_unique<std::uint8_t[]>(proto::kMaxPduBytes);
  proto::Header h;
  const proto::Reject r = proto::decode_pdu(data, size, h, *pdu);
  require(static_cast<std::size_t>(r) < proto::kRejectCount);
  if (r != proto::Reject::None) return;
  const std::size_t n = proto::encode_pdu(h, *pdu, out.get(), proto::kMaxPduBytes);
  require(n == size && std::memcmp(out.get(), data, size) == 0);
}

}  // namespace dz::fuzz
