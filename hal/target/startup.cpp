// Reset handler and vector table (ARMv7-M Architecture Reference Manual B1.5.2-B1.5.3). The
// first instructions enable the FPU (CPACR CP10/CP11 full access, B3.2.20) before any code that
// the compiler may give a floating-point instruction runs.
#include <cstdint>

#include "hal/target/board.hpp"
#include "hal/target/console.hpp"
#include "hal/target/semihosting.hpp"

extern "C" {
extern std::uint32_t __data_start, __data_end, __data_load, __bss_start, __bss_end;
extern std::uint32_t __stack_bottom, __stack_top;
using InitFn = void (*)();
extern InitFn __init_array_start[], __init_array_end[];

void dz_reset_handler();
void dz_reset_continue();
void dz_hardfault_handler();
void dz_memmanage_handler();
void dz_busfault_handler();
void dz_usagefault_handler();
void dz_systick_handler();
void dz_default_handler();
}

namespace {
// Capacities of the start-up loops (the linker script bounds the regions: <= 256 KiB RAM).
constexpr std::uint32_t kMaxRamWords = 256u * 1024u / 4u;
constexpr std::uint32_t kMaxInitFns = 1024u;
// Words below the live stack pointer that painting leaves alone (this function's own frame).
constexpr std::uint32_t kPaintGuardWords = 64u;
}  // namespace

// Naked: FPU on first, then the C++ part. CPACR = 0xE000ED88.
extern "C" __attribute__((naked, noreturn)) void dz_reset_handler() {
  __asm__ volatile(
      "ldr r0, =0xE000ED88\n"
      "ldr r1, [r0]\n"
      "orr r1, r1, #(0xF << 20)\n"
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n"
      "ldr r0, =__stack_top\n"
      "mov sp, r0\n"
      "b dz_reset_continue\n");
}

extern "C" __attribute__((noreturn, noinline)) void dz_reset_continue() {
  const std::uint32_t n_data = static_cast<std::uint32_t>(&__data_end - &__data_start);
  for (std::uint32_t i = 0; i < n_data && i < kMaxRamWords; ++i)  // bound: kMaxRamWords
    (&__data_start)[i] = (&__data_load)[i];
  const std::uint32_t n_bss = static_cast<std::uint32_t>(&__bss_end - &__bss_start);
  for (std::uint32_t i = 0; i < n_bss && i < kMaxRamWords; ++i)  // bound: kMaxRamWords
    (&__bss_start)[i] = 0u;
  // Paint the main stack below the current frame.
  std::uint32_t* sp;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  std::uint32_t* const end = sp - kPaintGuardWords;
  for (std::uint32_t* p = &__stack_bottom; p < end && p < &__stack_top; ++p)  // bound: stack words
    *p = dz::target::kStackPaint;
  const std::uint32_t n_init = static_cast<std::uint32_t>(__init_array_end - __init_array_start);
  for (std::uint32_t i = 0; i < n_init && i < kMaxInitFns; ++i)  // bound: kMaxInitFns
    __init_array_start[i]();
  const int rc = dz_main();
  dz::target::sh_exit(rc);
}

namespace dz::target {

std::size_t stack_size() {
  return static_cast<std::size_t>(&__stack_top - &__stack_bottom) * sizeof(std::uint32_t);
}

std::size_t stack_high_water() {
  const std::uint32_t* p = &__stack_bottom;
  while (p < &__stack_top && *p == kStackPaint) ++p;  // bound: stack words
  return static_cast<std::size_t>(&__stack_top - p) * sizeof(std::uint32_t);
}

void stack_repaint() {
  std::uint32_t* sp;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  std::uint32_t* const end = sp - kPaintGuardWords;
  for (std::uint32_t* p = &__stack_bottom; p < end && p < &__stack_top; ++p)  // bound: stack words
    *p = kStackPaint;
}

void panic(const char* what, std::int32_t code) {
  Line().str("dz-target: PANIC: ").str(what).put();
  sh_exit(code);
}

}  // namespace dz::target

extern "C" void dz_default_handler() {
  std::uint32_t ipsr;
  __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
  dz::target::Line().str("dz-target: unexpected exception, IPSR ").dec(ipsr).put();
  dz::target::sh_exit(dz::target::kExitUnexpected);
}

// Cortex-M7 vector table: 16 system entries + the AN500's external interrupts (all unexpected).
namespace {
constexpr int kExternalIrqs = 64;
using Vector = void (*)();
struct VectorTable {
  std::uint32_t* initial_sp;
  Vector entry[15 + kExternalIrqs];
};
}  // namespace

constexpr VectorTable make_vector_table() {
  VectorTable t{};
  t.initial_sp = &__stack_top;
  for (int i = 0; i < 15 + kExternalIrqs; ++i) t.entry[i] = dz_default_handler;  // bound: table size
  t.entry[0] = dz_reset_handler;       // 1 Reset
  t.entry[2] = dz_hardfault_handler;   // 3 HardFault
  t.entry[3] = dz_memmanage_handler;   // 4 MemManage
  t.entry[4] = dz_busfault_handler;    // 5 BusFault
  t.entry[5] = dz_usagefault_handler;  // 6 UsageFault
  for (int i = 6; i < 10; ++i) t.entry[i] = nullptr;  // bound: 7-10 reserved
  t.entry[12] = nullptr;               // 13 reserved
  t.entry[14] = dz_systick_handler;    // 15 SysTick
  return t;                            // 2 NMI, 11 SVCall, 12 DebugMonitor, 14 PendSV, 16+: default
}

extern "C" __attribute__((section(".isr_vector"), used)) const VectorTable dz_vector_table =
    make_vector_table();
