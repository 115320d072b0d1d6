#include "hal/target/semihosting.hpp"

namespace dz::target {

std::int32_t sh_call(ShOp op, const void* arg) {
  register std::uint32_t r0 __asm__("r0") = static_cast<std::uint32_t>(op);
  register const void* r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return static_cast<std::int32_t>(r0);
}

void sh_write0(const char* s) { sh_call(ShOp::Write0, s); }

namespace {
std::size_t bounded_strlen(const char* s) {
  std::size_t n = 0;
  constexpr std::size_t kMaxPath = 1024;
  while (n < kMaxPath && s[n] != '\0') ++n;  // bound: kMaxPath
  return n;
}
}  // namespace

std::int32_t sh_open(const char* path, std::uint32_t mode) {
  const std::uint32_t block[3] = {reinterpret_cast<std::uint32_t>(path), mode,
                                  static_cast<std::uint32_t>(bounded_strlen(path))};
  return sh_call(ShOp::Open, block);
}

void sh_close(std::int32_t fh) {
  const std::uint32_t block[1] = {static_cast<std::uint32_t>(fh)};
  sh_call(ShOp::Close, block);
}

std::int32_t sh_write(std::int32_t fh, const void* buf, std::size_t n) {
  const std::uint32_t block[3] = {static_cast<std::uint32_t>(fh),
                                  reinterpret_cast<std::uint32_t>(buf),
                                  static_cast<std::uint32_t>(n)};
  return sh_call(ShOp::Write, block);
}

std::int32_t sh_read(std::int32_t fh, void* buf, std::size_t n) {
  const std::uint32_t block[3] = {static_cast<std::uint32_t>(fh),
                                  reinterpret_cast<std::uint32_t>(buf),
                                  static_cast<std::uint32_t>(n)};
  return sh_call(ShOp::Read, block);
}

std::int32_t sh_flen(std::int32_t fh) {
  const std::uint32_t block[1] = {static_cast<std::uint32_t>(fh)};
  return sh_call(ShOp::Flen, block);
}

bool sh_get_cmdline(char* buf, std::size_t capacity) {
  if (capacity < 2) return false;
  std::uint32_t block[2] = {reinterpret_cast<std::uint32_t>(buf),
                            static_cast<std::uint32_t>(capacity - 1)};
  if (sh_call(ShOp::GetCmdline, block) != 0) return false;
  buf[block[1] < capacity ? block[1] : capacity - 1] = '\0';
  return true;
}

void sh_exit(std::int32_t code) {
  // ADP_Stopped_ApplicationExit (0x20026) with the exit code as subcode (SYS_EXIT_EXTENDED).
  const std::uint32_t block[2] = {0x20026u, static_cast<std::uint32_t>(code)};
  sh_call(ShOp::ExitExtended, block);
  for (;;) {  // bound: none needed, the emulator has stopped; a real board halts here
    __asm__ volatile("bkpt 0");
  }
}

}  // namespace dz::target
