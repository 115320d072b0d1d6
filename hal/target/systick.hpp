// SysTick time base (ARMv7-M ARM B3.3): processor clock, reload 0xFFFFFF, wrap interrupt
// extending the 24-bit down-counter to a 64-bit up-count. Under qemu-system-arm -icount shift=0
// one tick is 40 guest instructions on mps2-an500 (docs/wcet.md), so tick differences are a
// deterministic instruction measure with 40-instruction resolution.
#pragma once
#include <cstdint>

namespace dz::target {

void systick_start();
// Ticks since systick_start(), monotonic.
std::uint64_t systick_now();

}  // namespace dz::target
