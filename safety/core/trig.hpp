// sin, cos and asin of the certified core, identical on every platform (docs/numerics.md,
// "One sin/cos on host and target"). For float: a port of fdlibm's single-precision routines
// (Sun Microsystems, 1993; e_rem_pio2f.c medium-size reduction, k_sinf.c, k_cosf.c, e_asinf.c)
// evaluated in float arithmetic only: every operation is an IEEE binary32 +, -, *, / or sqrt,
// so with -ffp-contract=off the host (x86-64 SSE) and the target (Cortex-M7 FPv5, Cortex-M4F
// FPv4-SP) produce the same bits, and the M4F needs no double arithmetic. The libraries differ:
// newlib's sinf/cosf evaluate in double (soft-float on the M4F) and glibc's may use FMA.
// Domain of the float sin/cos: |x| <= kTrigMaxArgument (the FK domain kMaxJointAngle = 64 rad
// and any DH angle up to 128 rad); beyond it, and for NaN/Inf, the result is NaN, which every
// caller turns into a refusal (wire_in_domain: NonFinite, delta = 0). double keeps <cmath>: the
// double build is the reference. Accuracy (float, measured against double over 2^22 samples by
// tests/core/test_trig.cpp): <= kTrigMaxUlps ulp.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace dz {

inline constexpr float kTrigMaxArgument = 128.0f;  // rad; fn = round(x 2/pi) <= 82 < 2^7
inline constexpr int kTrigMaxUlps = 1;             // measured over the sweeps of test_trig.cpp

namespace trig_detail {

inline std::uint32_t bits(float x) {
  std::uint32_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}
inline float from_bits(std::uint32_t u) {
  float x;
  std::memcpy(&x, &u, sizeof x);
  return x;
}

// k_sinf.c: sin(x + y) for |x| <= pi/4, y the tail of x; iy = 0 if y is zero.
inline float kernel_sin(float x, float y, bool has_tail) {
  constexpr float S1 = -1.6666667163e-01f, S2 = 8.3333337680e-03f, S3 = -1.9841270114e-04f;
  constexpr float S4 = 2.7557314297e-06f, S5 = -2.5050759689e-08f, S6 = 1.5896910177e-10f;
  const float z = x * x;
  const float v = z * x;
  const float r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
  if (!has_tail) return x + v * (S1 + z * r);
  return x - ((z * (0.5f * y - v * r) - y) - v * S1);
}

// k_cosf.c: cos(x + y) for |x| <= pi/4.
inline float kernel_cos(float x, float y) {
  constexpr float C1 = 4.1666667908e-02f, C2 = -1.3888889225e-03f, C3 = 2.4801587642e-05f;
  constexpr float C4 = -2.7557314297e-07f, C5 = 2.0875723372e-09f, C6 = -1.1359647598e-11f;
  const std::uint32_t ix = bits(x) & 0x7fffffffu;
  if (ix < 0x32000000u) return 1.0f;  // |x| < 2^-27
  const float z = x * x;
  const float r = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  if (ix < 0x3e99999au) return 1.0f - (0.5f * z - (z * r - x * y));  // |x| < 0.3
  const float qx = ix > 0x3f480000u ? 0.28125f : from_bits(ix - 0x01000000u);  // x/4
  const float hz = 0.5f * z - qx;
  const float a = 1.0f - qx;
  return a - (hz - (z * r - x * y));
}

// e_rem_pio2f.c, medium case: x = n pi/2 + (y0 + y1), |y0 + y1| <= pi/4, for |x| <= 2^7 pi/2.
inline int rem_pio2(float x, float& y0, float& y1) {
  constexpr float invpio2 = 6.3661980629e-01f;
  constexpr float pio2_1 = 1.5707855225e+00f, pio2_1t = 1.0804334124e-05f;
  constexpr float pio2_2 = 1.0804273188e-05f, pio2_2t = 6.0770999344e-11f;
  constexpr float pio2_3 = 6.0770943833e-11f, pio2_3t = 6.1232342629e-17f;
  const float t = std::fabs(x);
  const int n = static_cast<int>(t * invpio2 + 0.5f);
  const float fn = static_cast<float>(n);
  float r = t - fn * pio2_1;
  float w = fn * pio2_1t;  // first round, good to 40 bits
  const std::uint32_t j = bits(t) >> 23;
  y0 = r - w;
  std::uint32_t i = j - ((bits(y0) >> 23) & 0xffu);
  if (i > 8u) {  // second round, good to 57 bits
    float u = r;
    w = fn * pio2_2;
    r = u - w;
    w = fn * pio2_2t - ((u - r) - w);
    y0 = r - w;
    i = j - ((bits(y0) >> 23) & 0xffu);
    if (i > 25u) {  // third round, 74 bits
      u = r;
      w = fn * pio2_3;
      r = u - w;
      w = fn * pio2_3t - ((u - r) - w);
      y0 = r - w;
    }
  }
  y1 = (r - y0) - w;
  if (x < 0.0f) {
    y0 = -y0;
    y1 = -y1;
    return -n;
  }
  return n;
}

}  // namespace trig_detail

// sin x and cos x (float: fdlibm port above; NaN outside |x| <= kTrigMaxArgument).
inline void core_sin_cos(float x, float& s, float& c) {
  using namespace trig_detail;
  const std::uint32_t ix = bits(x) & 0x7fffffffu;
  if (ix <= 0x3f490fd8u) {  // |x| <= pi/4
    s = ix < 0x32000000u ? x : kernel_sin(x, 0.0f, false);
    c = kernel_cos(x, 0.0f);
    return;
  }
  if (!(std::fabs(x) <= kTrigMaxArgument)) {  // also NaN
    s = c = std::numeric_limits<float>::quiet_NaN();
    return;
  }
  float y0 = 0.0f, y1 = 0.0f;
  const int n = rem_pio2(x, y0, y1);
  const float ks = kernel_sin(y0, y1, true), kc = kernel_cos(y0, y1);
  switch (n & 3) {
    case 0: s = ks; c = kc; break;
    case 1: s = kc; c = -ks; break;
    case 2: s = -ks; c = -kc; break;
    default: s = -kc; c = ks; break;
  }
}

inline void core_sin_cos(double x, double& s, double& c) {
  s = std::sin(x);
  c = std::cos(x);
}

template <class S>
inline S core_sin(S x) {
  S s, c;
  core_sin_cos(x, s, c);
  return s;
}

template <class S>
inline S core_cos(S x) {
  S s, c;
  core_sin_cos(x, s, c);
  return c;
}

// asin (float: e_asinf.c; NaN outside [-1, 1]).
inline float core_asin(float x) {
  using trig_detail::bits;
  constexpr float pio2_hi = 1.57079637050628662109375f, pio2_lo = -4.37113900018624283e-8f;
  constexpr float pio4_hi = 0.785398185253143310546875f;
  constexpr float pS0 = 1.6666667163e-01f, pS1 = -3.2556581497e-01f, pS2 = 2.0121252537e-01f;
  constexpr float pS3 = -4.0055535734e-02f, pS4 = 7.9153501429e-04f, pS5 = 3.4793309169e-05f;
  constexpr float qS1 = -2.4033949375e+00f, qS2 = 2.0209457874e+00f, qS3 = -6.8828397989e-01f;
  constexpr float qS4 = 7.7038154006e-02f;
  const std::uint32_t ix = bits(x) & 0x7fffffffu;
  if (ix == 0x3f800000u) return x * pio2_hi + x * pio2_lo;  // +-1
  if (ix > 0x3f800000u) return std::numeric_limits<float>::quiet_NaN();  // |x| > 1, NaN
  if (ix < 0x3f000000u) {  // |x| < 0.5
    if (ix < 0x32000000u) return x;  // |x| < 2^-27
    const float t = x * x;
    const float p = t * (pS0 + t * (pS1 + t * (pS2 + t * (pS3 + t * (pS4 + t * pS5)))));
    const float q = 1.0f + t * (qS1 + t * (qS2 + t * (qS3 + t * qS4)));
    return x + x * (p / q);
  }
  const float w = 1.0f - std::fabs(x);  // 0.5 <= |x| < 1
  float t = w * 0.5f;
  float p = t * (pS0 + t * (pS1 + t * (pS2 + t * (pS3 + t * (pS4 + t * pS5)))));
  float q = 1.0f + t * (qS1 + t * (qS2 + t * (qS3 + t * qS4)));
  const float s = std::sqrt(t);
  if (ix >= 0x3f79999au) {  // |x| > 0.975
    t = pio2_hi - (2.0f * (s + s * (p / q)) - pio2_lo);
  } else {
    const float hi = trig_detail::from_bits(bits(s) & 0xfffff000u);
    const float c = (t - hi * hi) / (s + hi);
    const float r = p / q;
    p = 2.0f * s * r - (pio2_lo - 2.0f * c);
    q = pio4_hi - 2.0f * hi;
    t = pio4_hi - (p - q);
  }
  return x > 0.0f ? t : -t;
}

inline double core_asin(double x) { return std::asin(x); }

}  // namespace dz
