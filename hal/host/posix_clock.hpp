// CLOCK_MONOTONIC as a MonotonicClock (host only).
#pragma once
#include "hal/api/time.hpp"

namespace dz::hal::host {

class PosixMonotonicClock final : public MonotonicClock {
 public:
  // One clock_gettime(CLOCK_MONOTONIC): Ok, or ClockFault (call failed or time went backwards).
  Status now(MonotonicTime& out) override;

 private:
  MonotonicGuard guard_;
};

}  // namespace dz::hal::host

namespace dz::hal::host {
// Sleeps until the absolute CLOCK_MONOTONIC time `deadline` (clock_nanosleep TIMER_ABSTIME; the
// host cycle keeps its period with absolute deadlines). Ok, or ClockFault if the call failed.
// Returns at once for a deadline in the past. Only for the host's cycle loop, never inside it.
Status sleep_until(MonotonicTime deadline);
}  // namespace dz::hal::host
