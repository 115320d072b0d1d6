#include "hal/target/console.hpp"

#include "hal/target/semihosting.hpp"

namespace dz::target {

void Line::ch(char c) {
  if (n_ < kCapacity) buf_[n_++] = c;  // a longer line is truncated, never overflows
}

Line& Line::str(const char* s) {
  for (std::size_t i = 0; i < kCapacity && s[i] != '\0'; ++i) ch(s[i]);  // bound: kCapacity
  return *this;
}

Line& Line::dec(std::uint64_t v) {
  char d[20];
  std::size_t k = 0;
  do {  // bound: 20 digits of a 64-bit value
    d[k++] = static_cast<char>('0' + static_cast<int>(v % 10u));
    v /= 10u;
  } while (v != 0 && k < sizeof d);
  while (k > 0) ch(d[--k]);  // bound: 20
  return *this;
}

Line& Line::sdec(std::int64_t v) {
  if (v < 0) {
    ch('-');
    return dec(static_cast<std::uint64_t>(-(v + 1)) + 1u);
  }
  return dec(static_cast<std::uint64_t>(v));
}

Line& Line::hex(std::uint32_t v) {
  static const char kDigits[] = "0123456789abcdef";
  ch('0');
  ch('x');
  for (int s = 28; s >= 0; s -= 4) ch(kDigits[(v >> s) & 0xFu]);  // bound: 8 nibbles
  return *this;
}

void Line::put() {
  buf_[n_] = '\n';
  buf_[n_ + 1] = '\0';
  sh_write0(buf_);
  n_ = 0;
}

}  // namespace dz::target
