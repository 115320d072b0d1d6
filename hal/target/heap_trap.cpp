// Traps for accidental heap or exception use. The certified code must never allocate
// (docs/target-build.md): these definitions replace newlib's and libstdc++'s, so a stray call
// reports and exits with kExitHeapUse instead of allocating. In a correct image nothing
// references them and --gc-sections removes them: toolchain/target-evidence.sh fails the build
// when any of these symbols is present in the linked image.
#include <cstddef>
#include <new>

#include "hal/target/board.hpp"

namespace {
[[noreturn]] void trap(const char* what) { dz::target::panic(what, dz::target::kExitHeapUse); }
}  // namespace

extern "C" {
void* malloc(std::size_t) { trap("malloc called"); }
void free(void*) { trap("free called"); }
void* calloc(std::size_t, std::size_t) { trap("calloc called"); }
void* realloc(void*, std::size_t) { trap("realloc called"); }
void* _sbrk(int) { trap("_sbrk called"); }
void* __cxa_allocate_exception(std::size_t) { trap("__cxa_allocate_exception called"); }
void __cxa_throw(void*, void*, void (*)(void*)) { trap("__cxa_throw called"); }
}

void* operator new(std::size_t) { trap("operator new called"); }
void* operator new[](std::size_t) { trap("operator new[] called"); }
void* operator new(std::size_t, const std::nothrow_t&) noexcept { trap("operator new called"); }
void* operator new[](std::size_t, const std::nothrow_t&) noexcept { trap("operator new[] called"); }
void operator delete(void*) noexcept { trap("operator delete called"); }
void operator delete[](void*) noexcept { trap("operator delete[] called"); }
void operator delete(void*, std::size_t) noexcept { trap("operator delete called"); }
void operator delete[](void*, std::size_t) noexcept { trap("operator delete[] called"); }
