// libFuzzer target: COBS decode and the stream deframer over any bytes; every decoded frame
// re-encodes to a frame that decodes to the same bytes, and encoding never exceeds its bound.
#include <cstring>

#include "firmware/protocol/cobs.hpp"
#include "tests/fuzz/fuzz_common.hpp"

namespace {
constexpr std::size_t kMax = 4096;
std::uint8_t dec[kMax], enc[kMax + kMax / 254 + 2], again[kMax];
dz::proto::CobsDeframer<512> deframer;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dz::proto;
  using dz::fuzz::require;
  if (size > kMax) return 0;
  const CobsResult d = cobs_decode(data, size, dec, kMax);
  require(d.size <= size);
  if (d.reason == Reject::None) {
    const CobsResult e = cobs_encode(dec, d.size, enc, sizeof enc);
    require(e.reason == Reject::None && e.size <= cobs_max_encoded_size(d.size));
    for (std::size_t i = 0; i < e.size; ++i) require(enc[i] != 0);
    const CobsResult a = cobs_decode(enc, e.size, again, kMax);
    require(a.reason == Reject::None && a.size == d.size && std::memcmp(again, dec, d.size) == 0);
  }
  // Raw bytes as a stream; then the data encoded as one frame must come out whole.
  for (std::size_t i = 0; i < size; ++i) (void)deframer.push(data[i]);
  (void)deframer.push(0);
  const std::size_t n = size < 400 ? size : 400;
  const CobsResult e = cobs_encode(data, n, enc, sizeof enc);
  require(e.reason == Reject::None);
  for (std::size_t i = 0; i < e.size; ++i) require(deframer.push(enc[i]) == decltype(deframer)::Event::None);
  const bool got = deframer.push(0) == decltype(deframer)::Event::Frame;
  require(got && deframer.frame_size() == n && std::memcmp(deframer.frame(), data, n) == 0);
  return 0;
}
