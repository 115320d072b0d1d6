// Fault handlers: print the System Control Block fault registers (ARMv7-M ARM B3.2.15-B3.2.18:
// CFSR 0xE000ED28, HFSR 0xE000ED2C, MMFAR 0xE000ED34, BFAR 0xE000ED38) and the stacked exception
// frame (r0-r3, r12, lr, pc, xPSR), then exit with kExitFault. MemManage, BusFault and
// UsageFault are enabled in SHCSR (B3.2.13) by enable_fault_handlers(); divide-by-zero traps
// (CCR.DIV_0_TRP, B3.2.8).
#include <cstdint>

#include "hal/target/board.hpp"
#include "hal/target/console.hpp"
#include "hal/target/semihosting.hpp"
#include "hal/target/faults.hpp"

namespace {
volatile std::uint32_t& reg(std::uint32_t addr) { return *reinterpret_cast<volatile std::uint32_t*>(addr); }
constexpr std::uint32_t kShcsr = 0xE000ED24u, kCfsr = 0xE000ED28u, kHfsr = 0xE000ED2Cu;
constexpr std::uint32_t kMmfar = 0xE000ED34u, kBfar = 0xE000ED38u, kCcr = 0xE000ED14u;
}  // namespace

namespace dz::target {
void enable_fault_handlers() {
  reg(kShcsr) = reg(kShcsr) | (1u << 16) | (1u << 17) | (1u << 18);  // MEMFAULTENA BUSFAULTENA USGFAULTENA
  reg(kCcr) = reg(kCcr) | (1u << 4);                                  // DIV_0_TRP
  __asm__ volatile("dsb\nisb" ::: "memory");
}
}  // namespace dz::target

extern "C" __attribute__((noreturn, used)) void dz_fault_report(const std::uint32_t* frame,
                                                                std::uint32_t kind) {
  using dz::target::Line;
  static const char* const kNames[] = {"HardFault", "MemManage", "BusFault", "UsageFault"};
  Line().str("dz-target: FAULT ").str(kNames[kind & 3u]).put();
  Line().str("  CFSR ").hex(reg(kCfsr)).str("  HFSR ").hex(reg(kHfsr)).put();
  Line().str("  MMFAR ").hex(reg(kMmfar)).str("  BFAR ").hex(reg(kBfar)).put();
  Line().str("  r0 ").hex(frame[0]).str("  r1 ").hex(frame[1]).str("  r2 ").hex(frame[2])
      .str("  r3 ").hex(frame[3]).put();
  Line().str("  r12 ").hex(frame[4]).str("  lr ").hex(frame[5]).str("  pc ").hex(frame[6])
      .str("  xpsr ").hex(frame[7]).put();
  dz::target::sh_exit(dz::target::kExitFault);
}

// EXC_RETURN bit 2 selects the stack that holds the frame (MSP or PSP).
#define DZ_FAULT_ENTRY(name, kind)                        \
  extern "C" __attribute__((naked)) void name() {         \
    __asm__ volatile(                                     \
        "tst lr, #4\n"                                    \
        "ite eq\n"                                        \
        "mrseq r0, msp\n"                                 \
        "mrsne r0, psp\n"                                 \
        "movs r1, #" #kind "\n"                           \
        "b dz_fault_report\n");                           \
  }
DZ_FAULT_ENTRY(dz_hardfault_handler, 0)
DZ_FAULT_ENTRY(dz_memmanage_handler, 1)
DZ_FAULT_ENTRY(dz_busfault_handler, 2)
DZ_FAULT_ENTRY(dz_usagefault_handler, 3)
