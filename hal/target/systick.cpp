#include "hal/target/systick.hpp"

namespace {
volatile std::uint32_t& reg(std::uint32_t addr) { return *reinterpret_cast<volatile std::uint32_t*>(addr); }
constexpr std::uint32_t kCsr = 0xE000E010u, kRvr = 0xE000E014u, kCvr = 0xE000E018u;
constexpr std::uint32_t kReload = 0xFFFFFFu;
volatile std::uint32_t g_wraps = 0;
}  // namespace

extern "C" void dz_systick_handler() { g_wraps = g_wraps + 1u; }

namespace dz::target {

void systick_start() {
  reg(kCsr) = 0u;
  reg(kRvr) = kReload;
  reg(kCvr) = 0u;
  g_wraps = 0u;
  reg(kCsr) = 7u;  // ENABLE | TICKINT | CLKSOURCE (processor clock)
  // The counter loads the reload value on its first tick after enable; until then it reads 0.
  constexpr int kMaxLoadWait = 4096;
  for (int i = 0; i < kMaxLoadWait && reg(kCvr) == 0u; ++i) {  // bound: kMaxLoadWait
  }
}

std::uint64_t systick_now() {
  // Re-read until the wrap count is stable around the counter read (an interrupt in between).
  constexpr int kMaxRetries = 4;
  std::uint32_t w = 0, v = 0;
  for (int i = 0; i < kMaxRetries; ++i) {  // bound: kMaxRetries
    w = g_wraps;
    v = reg(kCvr);
    if (g_wraps == w) break;
  }
  return (static_cast<std::uint64_t>(w) + 1u) * (kReload + 1u) - 1u - v;
}

}  // namespace dz::target
