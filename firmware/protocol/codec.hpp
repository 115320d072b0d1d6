// Generic PDU encode/decode over the black-channel frame (pdu.hpp). Each PDU type T provides
// (in its own header):
//   static constexpr PduType kType;
//   std::size_t payload_size(const T&);           // bytes the payload will take
//   void write_payload(WireWriter&, const T&);
//   Reject read_payload(WireReader&, T&);          // structure only, bounded by the reader
//   Reject validate(const T&);                     // every field range and consistency rule
// encode_pdu refuses (returns 0) a PDU that validate() rejects or that does not fit `cap`, so
// nothing out of range is ever sent. decode_pdu is total over any bytes.
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/pdu.hpp"

namespace dz::proto {

template <class T>
std::size_t encode_pdu(const Header& h, const T& pdu, std::uint8_t* out, std::size_t cap) {
  if (out == nullptr || validate(pdu) != Reject::None) return 0;
  const std::size_t len = payload_size(pdu);
  if (!payload_length_ok(T::kType, len) || cap < kFrameOverhead + len) return 0;
  Header hh = h;
  hh.type = T::kType;
  hh.version = kProtocolVersion;
  hh.payload_length = static_cast<std::uint16_t>(len);
  if (hh.connection_id == 0 || hh.session_id == 0) return 0;
  WireWriter w{out, cap};
  write_header(w, hh);
  write_payload(w, pdu);
  if (!w.ok || w.pos != kHeaderBytes + len) return 0;
  return seal_frame(out, cap, len);
}

// Payload decode (after the frame checks): structure, then ranges. Trailing bytes reject.
template <class T>
Reject decode_payload(const std::uint8_t* payload, std::size_t len, T& out) {
  WireReader r{payload, len};
  const Reject s = read_payload(r, out);
  if (s != Reject::None) return s;
  if (!r.ok || r.remaining() != 0) return Reject::LengthMismatch;
  return validate(out);
}

template <class T>
Reject decode_pdu(const std::uint8_t* bytes, std::size_t n, Header& h, T& out) {
  const FrameView f = parse_frame(bytes, n);
  if (f.reason != Reject::None) return f.reason;
  if (f.header.type != T::kType) return Reject::WrongType;
  h = f.header;
  return decode_payload(f.payload, f.payload_length, out);
}

}  // namespace dz::proto
