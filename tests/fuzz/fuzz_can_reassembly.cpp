// libFuzzer target: the CAN FD reassembler fed any sequence of frames (input: records of
// [u8 id offset][u8 time step][64 data bytes]); every PDU it completes has a valid fragment
// structure and the type's exact size, and its counters never exceed the frames pushed.
#include "firmware/protocol/can_fd.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dz::proto;
  using dz::fuzz::require;
  CanReassembler r;
  std::uint64_t now = 0;
  std::size_t pushed = 0;
  constexpr std::size_t kRec = 2 + kCanFdFrameBytes;
  for (std::size_t off = 0; off + kRec <= size; off += kRec) {  // bound: size / kRec records
    CanFdFrame f;
    f.id = kCanDefaultBaseId + (data[off] & 0x3Fu);
    f.len = (data[off] & 0x40u) ? 48 : kCanFdFrameBytes;
    now += data[off + 1] * 16u;
    for (std::size_t i = 0; i < kCanFdFrameBytes; ++i) f.data[i] = data[off + 2 + i];
    bool complete = false;
    (void)r.push(f, now, &complete);
    ++pushed;
    if (complete) {
      const std::uint8_t type = r.pdu()[0];
      require(valid_type(type) && type != static_cast<std::uint8_t>(PduType::HumanFrame));
      const std::size_t expect = type == 1 ? kRobotStatePduBytes
                                 : type == 2 ? kSpeedCommandPduBytes : kDiagnosticsPduBytes;
      require(r.pdu_size() == expect);
      (void)parse_frame(r.pdu(), r.pdu_size());
    }
  }
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < kRejectSlots; ++i) total += r.counters().n[i];
  require(total <= pushed);
  return 0;
}
