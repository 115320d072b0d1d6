#include "hal/host/posix_clock.hpp"

#include <time.h>

#include <cerrno>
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

namespace dz::hal::host {
Status sleep_until(MonotonicTime deadline) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline.us / 1000000u);
  ts.tv_nsec = static_cast<long>((deadline.us % 1000000u) * 1000u);
  int r = 0;
  for (int i = 0; i < 1000; ++i) {  // bound: 1000 signal interruptions
    r = ::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    if (r != EINTR) break;
  }
  return r == 0 ? Status::Ok : Status::ClockFault;
}
}  // namespace dz::hal::host
