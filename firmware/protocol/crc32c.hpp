// CRC-32C (Castagnoli): polynomial 0x1EDC6F41 (reflected 0x82F63B78), init 0xFFFFFFFF,
// input and output reflected, final XOR 0xFFFFFFFF. Check value: CRC-32C("123456789") =
// 0xE3069283 (RFC 3720 appendix B.4; docs/protocol.md section 4). Table-driven, one byte per
// step; the 256-entry table is computed at compile time and lives in flash (1 KiB).
#pragma once
#include <cstddef>
#include <cstdint>

namespace dz::proto {

inline constexpr std::uint32_t kCrc32cPolyReflected = 0x82F63B78u;
inline constexpr std::uint32_t kCrc32cInit = 0xFFFFFFFFu;
inline constexpr std::uint32_t kCrc32cXorOut = 0xFFFFFFFFu;
inline constexpr std::uint32_t kCrc32cCheck = 0xE3069283u;  // CRC-32C("123456789")

struct Crc32cTable {
  std::uint32_t v[256];
};

constexpr Crc32cTable make_crc32c_table() {
  Crc32cTable t{};
  for (std::uint32_t i = 0; i < 256u; ++i) {  // bound: 256 table entries
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) {  // bound: 8 bits per byte
      c = (c & 1u) ? (c >> 1) ^ kCrc32cPolyReflected : (c >> 1);
    }
    t.v[i] = c;
  }
  return t;
}

inline constexpr Crc32cTable kCrc32cTable = make_crc32c_table();

// Raw register update (no final XOR): chain calls over several buffers, start from
// kCrc32cInit, finish with crc32c_final.
constexpr std::uint32_t crc32c_update(std::uint32_t reg, const std::uint8_t* data, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {  // bound: n, the caller's buffer length (<= one PDU)
    reg = (reg >> 8) ^ kCrc32cTable.v[(reg ^ data[i]) & 0xFFu];
  }
  return reg;
}

constexpr std::uint32_t crc32c_final(std::uint32_t reg) { return reg ^ kCrc32cXorOut; }

constexpr std::uint32_t crc32c(const std::uint8_t* data, std::size_t n) {
  return crc32c_final(crc32c_update(kCrc32cInit, data, n));
}

}  // namespace dz::proto
