// Conservative output filter on delta (docs/firmware.md "Output filter"). The delta that leaves
// may only be LOWER than the verified one (channel 1 confirmed by channel 2): it follows every
// fall at once, and a rise waits `hold_us` after the last fall and then climbs at most
// `rise_rate` per second. The zones are nested in delta (DZ(delta') within DZ(delta) for
// delta' <= delta, docs/braking-and-margins.md), so every output of the filter is as safe as the
// verified delta; the filter only trades availability for a calmer command.
#pragma once
#include <cstdint>

#include "firmware/io/inputs.hpp"

namespace dz::fw {

template <class S>
struct DeltaFilterConfig {
  S rise_rate{S(5)};     // 1/s: largest rise of the output per second (>= 1 / period: no limit)
  Micros hold_us{0};     // no rise for this long after a fall
};

// Ranges of validate_config: rise_rate in (0, kMaxRiseRate], hold_us <= kMaxFilterHoldUs.
inline constexpr double kMaxRiseRate = 10000.0;
inline constexpr Micros kMaxFilterHoldUs = 2000000;

template <class S>
struct DeltaFilter {
  S y{0};                 // last output
  Micros last_fall_us{0};
  Micros last_us{0};
  void reset() { *this = DeltaFilter{}; }
  // The output for the verified delta `v` at time `now` (NaN or v <= 0: 0). Never above v.
  S apply(S v, Micros now, const DeltaFilterConfig<S>& c) {
    const S in = v > S(0) ? (v < S(1) ? v : S(1)) : S(0);
    const Micros dt = now > last_us ? now - last_us : 0;
    last_us = now;
    if (in < y) {           // a fall: at once
      y = in;
      last_fall_us = now;
    } else if (now - last_fall_us >= c.hold_us) {  // a rise after the hold: rate-limited
      const S up = y + c.rise_rate * S(dt) * S(1e-6);
      y = up < in ? up : in;
    }
    return y;               // y <= in in every branch
  }
};

}  // namespace dz::fw
