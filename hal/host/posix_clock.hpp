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
