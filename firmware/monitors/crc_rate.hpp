// CRC reject-rate monitor (docs/protocol.md 8.5, docs/firmware.md "Monitors"): the detected-error
// ("SIL") monitor that the residual error rate of the black channel relies on. CRC-32C lets a
// corrupted PDU through with probability ~2^-32; the rate of undetected ones is bounded only if
// the number of corrupted PDUs a running unit is exposed to is bounded. So: more than `limit`
// CRC rejects (crc_mismatch, crc_zero) on one link within the sliding window `window_us` is a
// stop cause (robot link 0x0103, vision link 0x0104), present until the window no longer holds
// more than `limit` of them. Bounded (a ring of at most kMaxCrcRejectLimit + 1 times), no heap,
// time passed in.
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/io/inputs.hpp"
#include "firmware/protocol/reject.hpp"

namespace dz::fw {

inline constexpr std::size_t kMaxCrcRejectLimit = 8;  // largest configurable limit (ring size - 1)

// A CRC verdict of the frame checks (docs/protocol.md 3.4 step 3).
constexpr bool is_crc_reject(std::uint8_t reason) {
  return reason == static_cast<std::uint8_t>(proto::Reject::CrcMismatch) ||
         reason == static_cast<std::uint8_t>(proto::Reject::CrcZero);
}

// CRC rejects of one link in this cycle: the receiver's count (crc_rejects, every PDU drained this
// cycle) or, when the caller reports only the cycle's verdict, one for a CRC reject verdict.
constexpr std::uint32_t crc_rejects_this_cycle(RxVerdict rx, std::uint8_t reason, std::uint8_t counted) {
  if (counted > 0) return counted;
  return rx == RxVerdict::Rejected && is_crc_reject(reason) ? 1u : 0u;
}

struct CrcRateMonitor {
  Micros at[kMaxCrcRejectLimit + 1]{};  // reception times of the newest rejects (ring)
  std::uint32_t filled{0};              // entries of the ring in use (<= limit + 1)
  std::uint32_t next{0};                // ring position written next (= the oldest when full)
  std::uint32_t total{0};               // CRC rejects since the last reset (saturating)

  void reset() { *this = CrcRateMonitor{}; }

  // Records `count` CRC rejects received at `now`; true while more than `limit` of the recorded
  // rejects lie within (now - window_us, now]. A limit above kMaxCrcRejectLimit (refused by
  // validate_config) is treated as 0: every CRC reject trips (fail safe).
  bool update(std::uint32_t count, Micros now, std::uint32_t limit, Micros window_us) {
    const std::uint32_t lim = limit <= kMaxCrcRejectLimit ? limit : 0u;
    const std::uint32_t ring = lim + 1u;
    if (next >= ring || filled > ring) reset();  // a corrupted index: start afresh, then judge
    const std::uint32_t n = count < ring ? count : ring;
    for (std::uint32_t k = 0; k < n; ++k) {  // bound: kMaxCrcRejectLimit + 1
      at[next] = now;
      next = next + 1u < ring ? next + 1u : 0u;
      if (filled < ring) ++filled;
    }
    total = total + count >= total ? total + count : 0xFFFFFFFFu;
    // Full ring: `next` is the oldest of the newest lim + 1 rejects.
    return filled == ring && now - at[next] < window_us;
  }
};

}  // namespace dz::fw
