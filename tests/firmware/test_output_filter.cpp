// The conservative output filter on delta (firmware/executive/output_filter.hpp): the output is
// never above its input, follows a fall at once, rises at most rise_rate per second and not
// within hold_us of a fall; in the closed loop (fw_harness.hpp) the delta sent never exceeds
// channel 1's nor channel 2's in any cycle, for the default and for slow filters; the
// configuration refuses filter values outside their ranges and its CRC covers them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "fw_harness.hpp"

namespace dz::fw {
namespace {

struct Lcg {  // deterministic inputs
  std::uint64_t x{12345};
  double next() {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    return double(x >> 11) * (1.0 / 9007199254740992.0);
  }
};

template <class S>
void check_filter_law(const DeltaFilterConfig<S>& c) {
  DeltaFilter<S> f;
  Lcg r;
  Micros now = 1000000, last_fall = 0;
  S prev = S(0);
  for (int k = 0; k < 20000; ++k) {
    now += 2000;
    // Chatter (0 <-> ~0.7 every cycle), slow ramps and steps.
    const double u = r.next();
    const S in = k % 3000 < 1000 ? S((k & 1) ? 0.7 * u : 0.0) : k % 3000 < 2000 ? S(u) : S(0.5 + 0.5 * std::sin(k * 1e-3));
    const S out = f.apply(in, now, c);
    ASSERT_LE(out, in) << k;                 // never above the verified delta
    ASSERT_GE(out, S(0));
    if (in < prev) {
      ASSERT_EQ(out, in) << k;               // falls at once
      last_fall = now;
    }
    if (out > prev) {
      ASSERT_LE(double(out - prev), double(c.rise_rate) * 0.002 + 1e-6) << k;  // rate-limited
      ASSERT_GE(now - last_fall, c.hold_us) << k;                              // after the hold
    }
    prev = out;
  }
}

TEST(FwOutputFilter, NeverAboveItsInputFallsAtOnceRisesRateLimitedAfterTheHold) {
  check_filter_law(DeltaFilterConfig<float>{});
  check_filter_law(DeltaFilterConfig<float>{1.0f, 100000});
  check_filter_law(DeltaFilterConfig<double>{2.0, 50000});
  check_filter_law(DeltaFilterConfig<double>{10000.0, 0});
}

TEST(FwOutputFilter, NaNAndOutOfRangeInputsGiveZeroOrOne) {
  DeltaFilter<float> f;
  const DeltaFilterConfig<float> off{10000.0f, 0};
  EXPECT_EQ(f.apply(std::numeric_limits<float>::quiet_NaN(), 2000, off), 0.0f);
  EXPECT_EQ(f.apply(-1.0f, 4000, off), 0.0f);
  EXPECT_EQ(f.apply(3.0f, 6000, off), 1.0f);
  EXPECT_EQ(f.apply(std::numeric_limits<float>::quiet_NaN(), 8000, off), 0.0f);
}

TEST(FwOutputFilter, WithoutRateLimitAndHoldItIsTheIdentity) {
  DeltaFilter<float> f;
  const DeltaFilterConfig<float> off{10000.0f, 0};  // >= 1 / period: no limit
  Lcg r;
  for (int k = 0; k < 5000; ++k) {
    const float in = float(r.next());
    EXPECT_EQ(f.apply(in, Micros(2000) * Micros(k + 1), off), in);
  }
}

// Closed loop: every cycle, delta sent <= this cycle's verified delta = channel 2's output
// <= channel 1's delta; 0 outside RUN. Counts the cycles the filter lowered (the slow filter must
// lower some, or the check would not exercise it).
void closed_loop(const DeltaFilterConfig<float>& fc, bool expect_lowered) {
  test::Harness<float> h;
  h.cfg.delta_filter = fc;
  seal_config(h.cfg);
  ASSERT_GT(h.start(), 0);
  int lowered = 0, run = 0;
  double tv_sent = 0, tv_verified = 0, sum_sent = 0, prev_sent = 0, prev_verified = 0;
  for (int k = 0; k < 15000; ++k) {
    h.cycle();
    const float sent = h.out.cmd.delta;
    tv_sent += std::fabs(double(sent) - prev_sent);
    tv_verified += std::fabs(double(h.fw.delta_verified) - prev_verified);
    sum_sent += double(sent);
    prev_sent = double(sent);
    prev_verified = double(h.fw.delta_verified);
    if (h.out.state == SafetyState::Run) {
      ++run;
      ASSERT_EQ(h.fw.delta_verified, h.fw.c2.delta_out) << k;
      ASSERT_LE(sent, h.fw.c2.delta_out) << k;
      ASSERT_LE(sent, h.fw.delta1) << k;
      if (sent < h.fw.delta_verified) ++lowered;
    } else {
      ASSERT_EQ(sent, 0.0f) << k;
    }
  }
  EXPECT_GT(run, 10000);
  if (expect_lowered) {
    EXPECT_GT(lowered, 0);
  }
  std::printf("filter rise %.1f/s hold %llu us: %d RUN cycles, %d lowered by the filter, total variation "
              "sent %.2f verified %.2f, mean delta sent %.4f\n",
              double(fc.rise_rate), static_cast<unsigned long long>(fc.hold_us), run, lowered, tv_sent,
              tv_verified, sum_sent / 15000.0);
}

TEST(FwOutputFilter, SentDeltaNeverExceedsChannel1Or2InAnyCycle) {
  closed_loop(DeltaFilterConfig<float>{10000.0f, 0}, false);  // off
  closed_loop(default_config<float>().delta_filter, false);
  closed_loop(DeltaFilterConfig<float>{1.0f, 100000}, true);
  closed_loop(DeltaFilterConfig<float>{0.2f, 500000}, true);
}

TEST(FwOutputFilter, ConfigurationRefusesOutOfRangeValuesAndTheCrcCoversThem) {
  SafetyParams<float> p;
  FwConfig<float> c = default_config<float>();
  ASSERT_EQ(validate_config(c, p), Status::Ok);
  const std::uint32_t crc = c.crc;
  c.delta_filter.rise_rate = 2.0f;
  EXPECT_NE(config_crc(c), crc);
  c = default_config<float>();
  c.delta_filter.hold_us = 100000;
  EXPECT_NE(config_crc(c), crc);
  for (float bad : {0.0f, -1.0f, 20000.0f, std::numeric_limits<float>::quiet_NaN()}) {
    c = default_config<float>();
    c.delta_filter.rise_rate = bad;
    seal_config(c);
    EXPECT_EQ(validate_config(c, p), Status::OutOfRange) << bad;
  }
  c = default_config<float>();
  c.delta_filter.hold_us = kMaxFilterHoldUs + 1;
  seal_config(c);
  EXPECT_EQ(validate_config(c, p), Status::OutOfRange);
}

}  // namespace
}  // namespace dz::fw
