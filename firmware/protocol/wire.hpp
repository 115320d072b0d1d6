// Little-endian field access on a bounded byte buffer (docs/protocol.md section 2: every
// multi-byte field of every PDU is little-endian). The reader and writer never access
// outside [0, size): an access that would, sets the sticky `ok = false` and reads zero /
// writes nothing, so a codec can check once at the end.
#pragma once
#include <cstddef>
#include <cstdint>

namespace dz::proto {

struct WireReader {
  const std::uint8_t* p;
  std::size_t size;
  std::size_t pos = 0;
  bool ok = true;

  bool need(std::size_t n) {
    if (!ok || n > size - pos) {
      ok = false;
      return false;
    }
    return true;
  }
  std::uint8_t u8() {
    if (!need(1)) return 0;
    return p[pos++];
  }
  std::uint16_t u16() {
    if (!need(2)) return 0;
    const std::uint16_t v = static_cast<std::uint16_t>(p[pos] | (p[pos + 1] << 8));
    pos += 2;
    return v;
  }
  std::uint32_t u32() {
    if (!need(4)) return 0;
    const std::uint32_t v = static_cast<std::uint32_t>(p[pos]) |
                            (static_cast<std::uint32_t>(p[pos + 1]) << 8) |
                            (static_cast<std::uint32_t>(p[pos + 2]) << 16) |
                            (static_cast<std::uint32_t>(p[pos + 3]) << 24);
    pos += 4;
    return v;
  }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }  // two's complement
  std::size_t remaining() const { return size - pos; }
};

struct WireWriter {
  std::uint8_t* p;
  std::size_t cap;
  std::size_t pos = 0;
  bool ok = true;

  bool need(std::size_t n) {
    if (!ok || n > cap - pos) {
      ok = false;
      return false;
    }
    return true;
  }
  void u8(std::uint8_t v) {
    if (need(1)) p[pos++] = v;
  }
  void u16(std::uint16_t v) {
    if (!need(2)) return;
    p[pos++] = static_cast<std::uint8_t>(v & 0xFFu);
    p[pos++] = static_cast<std::uint8_t>(v >> 8);
  }
  void u32(std::uint32_t v) {
    if (!need(4)) return;
    for (int k = 0; k < 4; ++k) {  // bound: 4 bytes
      p[pos++] = static_cast<std::uint8_t>((v >> (8 * k)) & 0xFFu);
    }
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
};

inline void put_u32_le(std::uint8_t* p, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) p[k] = static_cast<std::uint8_t>((v >> (8 * k)) & 0xFFu);  // bound: 4
}
inline std::uint32_t get_u32_le(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

}  // namespace dz::proto
