// libFuzzer target: a black-channel receiver (RobotState link) fed a stream of arbitrary
// PDUs at arbitrary times (input: records of [u16 time step][u8 length][length bytes]).
// Properties: exactly one counter slot moves per delivery; the state only changes on an
// accepted PDU; an accepted PDU's sequence advanced (modulo 2^32) within the allowed gap
// unless the link was resynchronising; the link is alive only within the watchdog.
#include "firmware/black_channel/receiver.hpp"
#include "firmware/protocol/robot_link.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace dz;
  using fuzz::require;
  bc::LinkConfig c;
  c.connection_id = 0x0101;
  c.type = proto::PduType::RobotState;
  c.watchdog_us = 6000;
  c.max_sequence_gap = 2;
  c.max_delay_growth_us = 1000;
  c.clock_drift_ppm = 200;
  bc::LinkRx rx{c};
  std::uint64_t now = 1000;
  std::size_t off = 0;
  std::uint64_t deliveries = 0;
  while (off + 3 <= size) {  // bound: size (off grows by >= 3 per record)
    now += static_cast<std::uint64_t>(data[off] | (data[off + 1] << 8));
    const std::size_t len = data[off + 2];
    off += 3;
    const std::size_t n = len <= size - off ? len : size - off;
    rx.poll(now);  // the watchdog first, as receive() does: `before` is the state it checks
    const bc::LinkState before = rx.state;
    const std::uint32_t seq_before = rx.last_seq;
    std::uint64_t sum_before = 0;
    for (auto v : rx.counters.n) sum_before += v;
    proto::Header h;
    proto::RobotStatePdu p;
    // Odd time steps deliver the record as it is, even ones with its CRC made valid.
    const std::uint8_t* pdu = (data[off - 3] & 1u) ? data + off : fuzz::with_valid_crc(data + off, n);
    const proto::Reject r = bc::receive(rx, pdu, n, now, h, p);
    ++deliveries;
    off += n;
    std::uint64_t sum = 0;
    for (auto v : rx.counters.n) sum += v;
    require(sum == sum_before + 1);
    if (r == proto::Reject::None) {
      require(rx.state == bc::LinkState::Alive && rx.last_seq == h.sequence &&
              h.connection_id == c.connection_id);
      if (before == bc::LinkState::Alive) {
        const std::uint32_t step = h.sequence - seq_before;
        require(step >= 1 && step <= c.max_sequence_gap);
      }
    } else {
      require(rx.last_seq == seq_before);
    }
    require(!rx.alive(now) || now - rx.last_good_us <= c.watchdog_us);
  }
  require(rx.counters[proto::Reject::None] <= deliveries);
  return 0;
}
