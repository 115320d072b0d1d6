// Arm semihosting (Arm "Semihosting for AArch32 and AArch64", v2.0: BKPT 0xAB, operation in r0,
// parameter block in r1) for the target images under qemu-system-arm -semihosting-config
// enable=on,target=native. Test input and output only: the product talks through its HAL, never
// through a debugger. Every call is bounded by the host; errors are return values.
#pragma once
#include <cstddef>
#include <cstdint>

namespace dz::target {

// Semihosting operation numbers (specification section 6).
enum class ShOp : std::uint32_t {
  Open = 0x01, Close = 0x02, Write0 = 0x04, Write = 0x05, Read = 0x06, Flen = 0x0C,
  GetCmdline = 0x15, ExitExtended = 0x20,
};

// open modes (fopen-like, specification 6.1): 0 "r", 1 "rb", 4 "w", 5 "wb".
inline constexpr std::uint32_t kShModeReadBinary = 1;
inline constexpr std::uint32_t kShModeWriteBinary = 5;

std::int32_t sh_call(ShOp op, const void* arg);

// NUL-terminated string to the debug console.
void sh_write0(const char* s);
// File handle (>= 0) or -1.
std::int32_t sh_open(const char* path, std::uint32_t mode);
void sh_close(std::int32_t fh);
// Bytes NOT transferred (0 = all written / read), or -1.
std::int32_t sh_write(std::int32_t fh, const void* buf, std::size_t n);
std::int32_t sh_read(std::int32_t fh, void* buf, std::size_t n);
// File length in bytes, or -1.
std::int32_t sh_flen(std::int32_t fh);
// The command line (QEMU: -append "..."), NUL-terminated into buf; false if unavailable.
bool sh_get_cmdline(char* buf, std::size_t capacity);
// Ends the emulation; QEMU exits with `code` (0 ok, non-zero failure). Never returns.
[[noreturn]] void sh_exit(std::int32_t code);

}  // namespace dz::target
