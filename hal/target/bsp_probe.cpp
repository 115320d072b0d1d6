// Board-support self-test image (tests/target): the command line (QEMU -append) picks one
// behaviour. "hello": FPU arithmetic + SysTick + stack paint, exit 0. "usagefault": undefined
// instruction; "divzero": integer division by zero (CCR.DIV_0_TRP); "busfault": load from an
// unmapped address; "hardfault": a fault with the configurable handlers disabled; "malloc",
// "free", "new", "delete", "exception": each heap trap. Every fault/trap must exit non-zero.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>

#include "hal/target/board.hpp"
#include "hal/target/console.hpp"
#include "hal/target/faults.hpp"
#include "hal/target/semihosting.hpp"
#include "hal/target/systick.hpp"

extern "C" void* __cxa_allocate_exception(std::size_t);

namespace {
volatile float g_a = 1.5f, g_b = 2.25f;
volatile std::uint32_t g_zero = 0;
void* volatile g_ptr = nullptr;

bool is(const char* a, const char* b) { return std::strcmp(a, b) == 0; }

int hello() {
  using dz::target::Line;
  const float c = g_a * g_b + 0.125f;  // 3.5
  std::uint32_t bits;
  std::memcpy(&bits, &c, sizeof bits);
  Line().str("bsp_probe: float 1.5*2.25+0.125 bits ").hex(bits).put();
  dz::target::systick_start();
  const std::uint64_t t0 = dz::target::systick_now();
  for (volatile int i = 0; i < 1000; i = i + 1) {  // bound: 1000
  }
  const std::uint64_t t1 = dz::target::systick_now();
  Line().str("bsp_probe: 1000-iteration loop ticks ").dec(t1 - t0).put();
  Line().str("bsp_probe: stack ").dec(dz::target::stack_size()).str(" B, high water ")
      .dec(dz::target::stack_high_water()).str(" B").put();
  return bits == 0x40600000u ? 0 : 1;
}
}  // namespace

int dz_main() {
  dz::target::enable_fault_handlers();
  static char cmd[1024];  // QEMU passes "KERNEL_PATH ARGS"
  if (!dz::target::sh_get_cmdline(cmd, sizeof cmd)) cmd[0] = '\0';
  // QEMU passes "-append" text after the kernel name; use the last word.
  const char* arg = cmd;
  for (const char* p = cmd; *p != '\0' && p < cmd + sizeof cmd; ++p)  // bound: sizeof cmd
    if (*p == ' ') arg = p + 1;
  dz::target::Line().str("bsp_probe: command '").str(arg).str("'").put();
  if (is(arg, "hello")) return hello();
  if (is(arg, "usagefault")) __asm__ volatile("udf #0");
  if (is(arg, "divzero")) return static_cast<int>(100u / g_zero);
  if (is(arg, "busfault")) return static_cast<int>(*reinterpret_cast<volatile std::uint32_t*>(0xF0000000u));
  if (is(arg, "hardfault")) {
    *reinterpret_cast<volatile std::uint32_t*>(0xE000ED24u) = 0u;  // SHCSR: escalate to HardFault
    __asm__ volatile("udf #1");
  }
  if (is(arg, "malloc")) g_ptr = std::malloc(16);
  if (is(arg, "free")) std::free(g_ptr);
  if (is(arg, "new")) g_ptr = new std::uint32_t(7);
  if (is(arg, "delete")) {
    static std::uint32_t s_word = 0;
    g_ptr = &s_word;  // non-null: a null delete may skip the call
    delete static_cast<std::uint32_t*>(g_ptr);
  }
  if (is(arg, "exception")) g_ptr = __cxa_allocate_exception(8);
  dz::target::Line().str("bsp_probe: unknown or non-trapping command").put();
  return 3;
}
