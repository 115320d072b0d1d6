// Test-input plumbing shared by the target runner images (vector_runner.cpp, fw_replay.cpp): the
// QEMU command line split into two file names, and exact semihosting reads and writes of framed
// records (length u32, payload, CRC-32C u32; tests/vectors/vector_format.hpp). Test I/O only.
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/crc32c.hpp"
#include "hal/target/semihosting.hpp"

namespace dz::target {

inline bool read_exact(std::int32_t fh, void* buf, std::size_t n) { return sh_read(fh, buf, n) == 0; }
inline bool write_exact(std::int32_t fh, const void* buf, std::size_t n) { return sh_write(fh, buf, n) == 0; }

inline std::uint32_t le32(const std::uint8_t* b) {
  return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
}

// Splits "A B" (or "KERNEL A B": QEMU's command line starts with the kernel name) into two
// NUL-terminated words in place; false for fewer than two or more than three words.
inline bool split_args(char* cmd, std::size_t cap, const char*& a, const char*& b) {
  a = nullptr;
  b = nullptr;
  const char* words[3] = {nullptr, nullptr, nullptr};
  std::size_t n = 0;
  for (std::size_t i = 0; i < cap && cmd[i] != '\0'; ++i) {  // bound: cap
    if (cmd[i] == ' ') {
      cmd[i] = '\0';
    } else if (i == 0 || cmd[i - 1] == '\0') {
      if (n < 3) words[n] = &cmd[i];
      ++n;
    }
  }
  if (n < 2) return false;
  a = n >= 3 ? words[1] : words[0];
  b = n >= 3 ? words[2] : words[1];
  return n <= 3;
}

enum class RecordRead : std::uint8_t { Ok, Truncated, TooLong, BadCrc };

// One framed record into buf (capacity cap); len out.
inline RecordRead read_record(std::int32_t fh, std::uint8_t* buf, std::size_t cap, std::uint32_t& len) {
  std::uint8_t len_bytes[4];
  if (!read_exact(fh, len_bytes, 4)) return RecordRead::Truncated;
  len = le32(len_bytes);
  if (len > cap) return RecordRead::TooLong;
  std::uint8_t crc_bytes[4];
  if (!read_exact(fh, buf, len) || !read_exact(fh, crc_bytes, 4)) return RecordRead::Truncated;
  return proto::crc32c(buf, len) == le32(crc_bytes) ? RecordRead::Ok : RecordRead::BadCrc;
}

}  // namespace dz::target
