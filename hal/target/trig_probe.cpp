// libm measurement image (docs/numerics.md, "sin/cos on the target"): writes the bits of
// sinf(x), cosf(x) for kSamples x evenly spaced in [-64, 64] rad (the joint-angle domain) and
// asinf(y) for y in [-1, 1], as computed by the target's newlib, to the file named on the
// command line. toolchain/vectors/libm_diff.py compares them with the host's glibc. It also
// makes one deliberate double libm call (sin(double)), so that tests/target can show the
// evidence step's double-libm detector flags such an image (this image is not a product image).
#include <cmath>
#include <cstdint>
#include <cstring>

#include "hal/target/board.hpp"
#include "hal/target/console.hpp"
#include "hal/target/semihosting.hpp"

namespace {
constexpr std::uint32_t kSamples = 1u << 18;
constexpr std::uint32_t kChunk = 256;
std::uint32_t g_buf[3 * kChunk];
volatile float g_span = 128.0f;  // volatile: keep the arithmetic at run time
volatile double g_double = 0.5;
}  // namespace

int dz_main() {
  static char cmd[1024];
  if (!dz::target::sh_get_cmdline(cmd, sizeof cmd)) return 2;
  const char* arg = cmd;
  for (const char* p = cmd; *p != '\0' && p < cmd + sizeof cmd; ++p)  // bound: sizeof cmd
    if (*p == ' ') arg = p + 1;
  const std::int32_t fh = dz::target::sh_open(arg, dz::target::kShModeWriteBinary);
  if (fh < 0) return 2;
  for (std::uint32_t k0 = 0; k0 < kSamples; k0 += kChunk) {  // bound: kSamples / kChunk
    for (std::uint32_t j = 0; j < kChunk; ++j) {  // bound: kChunk
      const std::uint32_t k = k0 + j;
      const float t = static_cast<float>(k) / static_cast<float>(kSamples);
      const float x = -64.0f + g_span * t;
      const float y = -1.0f + 2.0f * t;
      const float s = std::sin(x), c = std::cos(x), a = std::asin(y);
      std::memcpy(&g_buf[3 * j], &s, 4);
      std::memcpy(&g_buf[3 * j + 1], &c, 4);
      std::memcpy(&g_buf[3 * j + 2], &a, 4);
    }
    if (dz::target::sh_write(fh, g_buf, sizeof g_buf) != 0) return 2;
  }
  dz::target::sh_close(fh);
  g_double = std::sin(g_double);  // the deliberate double libm call (see above)
  dz::target::Line().str("trig_probe: ").dec(kSamples).str(" samples written").put();
  return 0;
}
