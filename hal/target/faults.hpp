// Fault handling of the target images (faults.cpp).
#pragma once

namespace dz::target {
// Routes MemManage, BusFault and UsageFault to their own handlers (else they escalate to
// HardFault) and traps integer division by zero. Called by the application at start.
void enable_fault_handlers();
}  // namespace dz::target
