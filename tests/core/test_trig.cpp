// The core's own float sin/cos/asin (safety/core/trig.hpp): error against the double libm,
// rounded, over dense sweeps of the domain; NaN outside it; exact special values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "safety/core/trig.hpp"

namespace dz {
namespace {

// Distance in units in the last place between two finite floats.
std::int64_t ulps(float a, float b) {
  auto ord = [](float x) {
    std::int32_t i;
    std::memcpy(&i, &x, 4);
    return i < 0 ? std::int64_t(std::numeric_limits<std::int32_t>::min()) - i : std::int64_t(i);
  };
  return std::llabs(ord(a) - ord(b));
}

TEST(CoreTrig, SinCosWithinUlpsOverTheDomain) {
  constexpr int kSamples = 1 << 22;
  std::int64_t worst_s = 0, worst_c = 0;
  double worst_abs = 0;
  for (int k = 0; k <= kSamples; ++k) {
    const float x = -kTrigMaxArgument + 2.0f * kTrigMaxArgument * (float(k) / float(kSamples));
    float s, c;
    core_sin_cos(x, s, c);
    const double sd = std::sin(double(x)), cd = std::cos(double(x));
    worst_s = std::max(worst_s, ulps(s, float(sd)));
    worst_c = std::max(worst_c, ulps(c, float(cd)));
    worst_abs = std::max({worst_abs, std::fabs(double(s) - sd), std::fabs(double(c) - cd)});
  }
  std::printf("core_sin_cos over [-%g, %g], %d samples: max %lld ulp (sin), %lld ulp (cos) from the "
              "rounded double; max absolute error %.3g\n", double(kTrigMaxArgument),
              double(kTrigMaxArgument), kSamples + 1, (long long)worst_s, (long long)worst_c, worst_abs);
  EXPECT_LE(worst_s, kTrigMaxUlps);
  EXPECT_LE(worst_c, kTrigMaxUlps);
  EXPECT_LE(worst_abs, 1.2e-7);  // <= 2 ulp of 1: the FK error budget of docs/numerics.md
}

TEST(CoreTrig, SmallAnglesAndSpecialValues) {
  float s, c;
  core_sin_cos(0.0f, s, c);
  EXPECT_EQ(s, 0.0f);
  EXPECT_EQ(c, 1.0f);
  for (float x = 1e-30f; x < 1.0f; x *= 1.7f) {
    core_sin_cos(x, s, c);
    EXPECT_LE(ulps(s, float(std::sin(double(x)))), kTrigMaxUlps) << x;
    EXPECT_LE(ulps(c, float(std::cos(double(x)))), kTrigMaxUlps) << x;
    core_sin_cos(-x, s, c);
    EXPECT_LE(ulps(s, float(std::sin(-double(x)))), kTrigMaxUlps) << x;
  }
}

TEST(CoreTrig, OutsideTheDomainIsNaN) {
  const float bad[] = {std::nextafter(kTrigMaxArgument, 1e9f), -200.0f, 1e30f,
                       std::numeric_limits<float>::infinity(),
                       std::numeric_limits<float>::quiet_NaN()};
  for (float x : bad) {
    float s, c;
    core_sin_cos(x, s, c);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c)) << x;
  }
  EXPECT_FALSE(std::isnan(core_sin(kTrigMaxArgument)));
}

TEST(CoreTrig, AsinWithinUlps) {
  constexpr int kSamples = 1 << 22;
  std::int64_t worst = 0;
  for (int k = 0; k <= kSamples; ++k) {
    const float y = -1.0f + 2.0f * (float(k) / float(kSamples));
    worst = std::max(worst, ulps(core_asin(y), float(std::asin(double(y)))));
  }
  std::printf("core_asin over [-1, 1]: max %lld ulp from the rounded double\n", (long long)worst);
  EXPECT_LE(worst, kTrigMaxUlps);
  EXPECT_TRUE(std::isnan(core_asin(1.0000001f)));
  EXPECT_TRUE(std::isnan(core_asin(std::numeric_limits<float>::quiet_NaN())));
}

}  // namespace
}  // namespace dz
