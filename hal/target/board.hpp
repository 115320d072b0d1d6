// Board support of the target images on the Arm MPS2+ AN500 (Cortex-M7, qemu-system-arm -M
// mps2-an500; memory map in mps2_an500.ld). Start-up (startup.cpp): FPU on, .data copied, .bss
// zeroed, the main stack painted with kStackPaint, C++ static constructors, then
// `int dz_main()`; its return value becomes the exit status (semihosting). Faults and heap use
// print a diagnostic and exit non-zero (faults.cpp, heap_trap.cpp).
#pragma once
#include <cstddef>
#include <cstdint>

// Defined by the application (the runner, later the firmware).
int dz_main();

namespace dz::target {

// Exit statuses of the board support (the application uses 0 and its own small codes).
inline constexpr std::int32_t kExitFault = 70;     // HardFault/MemManage/BusFault/UsageFault
inline constexpr std::int32_t kExitHeapUse = 71;   // malloc/free/new/delete/exceptions
inline constexpr std::int32_t kExitUnexpected = 72;  // an unexpected interrupt or return

// The 32-bit pattern the start-up code writes over the unused main stack.
inline constexpr std::uint32_t kStackPaint = 0xDEADBEEFu;

// Main stack: [stack_bottom, stack_top). Bytes of it ever written since reset (the high-water
// mark), found by scanning for the first word that no longer holds kStackPaint.
std::size_t stack_size();
std::size_t stack_high_water();
// Paints the unused part of the main stack again (below the caller's frame), so that the next
// stack_high_water() measures what runs after this call.
void stack_repaint();

// Reports `what` and exits with `code` (never returns).
[[noreturn]] void panic(const char* what, std::int32_t code);

}  // namespace dz::target
