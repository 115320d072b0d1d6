#include "hal/host/posix_clock.hpp"

#include <time.h>

#include <cstdint>

namespace dz::hal::host {

Status PosixMonotonicClock::now(MonotonicTime& out) {
  timespec ts{};
  if (::clock_gettime(CLOCK_MONOTONIC, &ts) != 0 || ts.tv_sec < 0) return Status::ClockFault;
  const std::uint64_t us = static_cast<std::uint64_t>(ts.tv_sec) * 1000000u +
                           static_cast<std::uint64_t>(ts.tv_nsec) / 1000u;
  return guard_.accept(us, out);
}

}  // namespace dz::hal::host
