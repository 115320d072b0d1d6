// Byte stream (serial line, pseudo-terminal, TCP). Frames are laid on it by hal/api/cobs_link.hpp.
#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/api/status.hpp"

namespace dz::hal {

// An ordered byte pipe with no message boundaries. Every call does at most one OS/driver
// transfer and never waits. A stream may accept or deliver fewer bytes than asked (that is what
// a stream does); the COBS layer above keeps PDUs whole.
class ByteStream {
 public:
  ByteStream() = default;
  ByteStream(const ByteStream&) = delete;
  ByteStream& operator=(const ByteStream&) = delete;

  // Writes up to `len` bytes: Ok with `written` in [1, len] (or 0 when len == 0), Full with
  // written = 0 (no room now), IoError / Closed with written = 0.
  virtual Status write(const std::uint8_t* data, std::size_t len, std::size_t& written) = 0;
  // Reads up to `cap` bytes: Ok with `got` in [1, cap], Empty (got = 0), IoError / Closed.
  virtual Status read(std::uint8_t* buf, std::size_t cap, std::size_t& got) = 0;

 protected:
  ~ByteStream() = default;
};

}  // namespace dz::hal
