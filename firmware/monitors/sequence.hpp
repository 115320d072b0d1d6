// Continuity of the accepted input streams (docs/firmware.md, "Monitors"): the black-channel
// receiver refuses repeated and out-of-order PDUs; this monitor checks the ACCEPTED stream. A gap
// of more than max_gap sequence numbers between two accepted PDUs is a discontinuity (lost
// PDUs beyond what the watchdog tolerates); a non-increasing number is a receiver defect.
#pragma once
#include <cstdint>

namespace dz::fw {

enum class SeqVerdict : std::uint8_t { First = 0, Ok = 1, Gap = 2, NotIncreasing = 3 };

struct SequenceMonitor {
  bool have{false};
  std::uint32_t last{0};
  std::uint32_t lost{0};  // sum of the gaps (PDUs never accepted)

  void reset() { *this = SequenceMonitor{}; }

  // Wrap-around arithmetic modulo 2^32: the forward distance last -> seq.
  SeqVerdict accept(std::uint32_t seq, std::uint32_t max_gap) {
    if (!have) {
      have = true;
      last = seq;
      return SeqVerdict::First;
    }
    const std::uint32_t d = seq - last;
    if (d == 0 || d > 0x80000000u) return SeqVerdict::NotIncreasing;  // last kept
    last = seq;
    lost += d - 1u;
    return d - 1u > max_gap ? SeqVerdict::Gap : SeqVerdict::Ok;
  }
};

}  // namespace dz::fw
