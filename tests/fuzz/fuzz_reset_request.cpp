// libFuzzer target: decode_pdu<ResetRequestPdu> over any bytes (total, bounded, canonical).
#include "firmware/protocol/reset_request.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dz::fuzz::decode_and_reencode<dz::proto::ResetRequestPdu>(data, size);
  return 0;
}
