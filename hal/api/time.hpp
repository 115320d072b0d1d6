// Monotonic time. The cycle reads it once per cycle through this interface and passes the value
// explicitly into every receiver and watchdog; nothing below the cycle reads a clock.
#pragma once
#include <cstdint>

#include "hal/api/status.hpp"

namespace dz::hal {

// Microseconds since an arbitrary origin fixed at start-up; never decreases.
// 2^64 us is about 584,000 years, so it never wraps in service.
struct MonotonicTime {
  std::uint64_t us = 0;
};

class MonotonicClock {
 public:
  MonotonicClock() = default;
  MonotonicClock(const MonotonicClock&) = delete;
  MonotonicClock& operator=(const MonotonicClock&) = delete;

  // Ok with `out` set, or ClockFault (the source failed or went backwards: the caller must treat
  // time as unknown, i.e. fail safe) with `out` untouched. Constant time.
  virtual Status now(MonotonicTime& out) = 0;

 protected:
  ~MonotonicClock() = default;
};

// Guards a raw tick source against going backwards: returns ClockFault (sticky) once a reading
// is below the previous one. Used by every MonotonicClock implementation.
class MonotonicGuard {
 public:
  Status accept(std::uint64_t raw_us, MonotonicTime& out) {
    if (faulted_ || (seen_ && raw_us < last_us_)) {
      faulted_ = true;
      return Status::ClockFault;
    }
    seen_ = true;
    last_us_ = raw_us;
    out.us = raw_us;
    return Status::Ok;
  }
  bool faulted() const { return faulted_; }

 private:
  std::uint64_t last_us_ = 0;
  bool seen_ = false;
  bool faulted_ = false;
};

// A clock the test (or a replay) sets by hand.
class ManualClock final : public MonotonicClock {
 public:
  void set(std::uint64_t us) { raw_us_ = us; }
  void advance(std::uint64_t us) { raw_us_ += us; }
  Status now(MonotonicTime& out) override { return guard_.accept(raw_us_, out); }

 private:
  std::uint64_t raw_us_ = 0;
  MonotonicGuard guard_;
};

}  // namespace dz::hal
