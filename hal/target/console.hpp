// Minimal line output over semihosting without stdio (newlib's printf would pull in malloc):
// strings, unsigned decimal and hexadecimal. Lines are assembled in a fixed buffer.
#pragma once
#include <cstddef>
#include <cstdint>

namespace dz::target {

class Line {
 public:
  static constexpr std::size_t kCapacity = 160;
  Line& str(const char* s);
  Line& dec(std::uint64_t v);
  Line& sdec(std::int64_t v);
  Line& hex(std::uint32_t v);  // 0x%08x
  // Writes the line plus '\n' to the console and empties the buffer.
  void put();

 private:
  void ch(char c);
  char buf_[kCapacity + 2]{};
  std::size_t n_{0};
};

}  // namespace dz::target
