// Authentication of the FAULT reset request (docs/firmware.md, "Reset"). The firmware publishes
// a nonce in its Diagnostics while in FAULT; a reset request is accepted only with
//   token = CRC-32C( "DZRESET1" || config_crc (4 bytes LE) || nonce (4 bytes LE) ).
// The requester proves it addresses THIS configuration and THIS fault episode: a reset for another
// unit/configuration, a replayed request (the nonce changes after every attempt, valid or not)
// or a corrupted one is refused. It is protection against accidental and stale resets, not
// against a malicious peer (CRC-32C is not a MAC); a deployment facing one keys it with a secret.
#pragma once
#include <cstdint>

#include "firmware/protocol/crc32c.hpp"

namespace dz::fw {

inline constexpr std::uint8_t kResetDomain[8] = {'D', 'Z', 'R', 'E', 'S', 'E', 'T', '1'};

constexpr std::uint32_t reset_token(std::uint32_t config_crc, std::uint32_t nonce) {
  std::uint8_t b[16]{};
  for (int i = 0; i < 8; ++i) b[i] = kResetDomain[i];  // bound: 8 domain bytes
  for (int i = 0; i < 4; ++i) {                         // bound: 4 bytes each
    b[8 + i] = static_cast<std::uint8_t>(config_crc >> (8 * i));
    b[12 + i] = static_cast<std::uint8_t>(nonce >> (8 * i));
  }
  return proto::crc32c(b, 16);
}

// Next nonce: a 32-bit xorshift step of the previous one mixed with the cycle count (never 0).
constexpr std::uint32_t next_nonce(std::uint32_t prev, std::uint32_t cycle) {
  std::uint32_t x = prev ^ (cycle * 0x9E3779B9u) ^ 0xA5A5A5A5u;
  x ^= x << 13;
  x ^= x >> 17;
  x ^= x << 5;
  return x == 0 ? 0x1u : x;
}

}  // namespace dz::fw
