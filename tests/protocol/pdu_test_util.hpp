// Helpers shared by the protocol tests: encode to a vector, re-seal a modified frame.
#pragma once
#include <cstdint>
#include <vector>

#include "firmware/protocol/codec.hpp"

namespace dz::proto::testing {

inline Header test_header(PduType t, std::uint32_t seq = 1, std::uint32_t ts = 0,
                          std::uint16_t conn = 0x0101, std::uint16_t session = 0x1234) {
  Header h;
  h.type = t;
  h.connection_id = conn;
  h.sequence = seq;
  h.timestamp_us = ts;
  h.session_id = session;
  return h;
}

template <class T>
std::vector<std::uint8_t> encode(const Header& h, const T& p) {
  std::vector<std::uint8_t> b(kMaxPduBytes);
  b.resize(encode_pdu(h, p, b.data(), b.size()));
  return b;
}

// Recomputes the CRC after a deliberate edit, so that a payload check is what rejects.
inline void reseal(std::vector<std::uint8_t>& b) {
  const std::size_t body = b.size() - kCrcBytes;
  put_u32_le(b.data() + body, frame_crc(b.data(), body));
}

}  // namespace dz::proto::testing
