// A counting allocation hook for tests: every malloc/calloc/realloc/aligned alloc and
// every operator new made while armed is counted. Used to prove that safety/ never allocates.
#pragma once
#include <cstddef>

namespace dz::test {

void arm_alloc_counter();            // reset the count and start counting
std::size_t disarm_alloc_counter();  // stop counting and return the count
bool alloc_hook_active();            // false when a sanitizer owns malloc (the hook is inert)

}  // namespace dz::test
