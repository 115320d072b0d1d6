// hal/api: CAN frame checks, the cannelloni v2 codec (against a datagram written by hand from
// the format description), CAN over an in-memory datagram link, the in-memory transports and the
// COBS link (partial writes, full buffers, resynchronisation, oversize frames).
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "hal/api/can_over_datagram.hpp"
#include "hal/api/cannelloni.hpp"
#include "hal/api/cobs_link.hpp"
#include "hal/api/memory_transports.hpp"
#include "hal/api/time.hpp"

namespace dz::hal {
namespace {

using Bytes = std::vector<std::uint8_t>;

CanFrame make_frame(std::uint32_t id, std::uint8_t flags, std::uint8_t len, std::uint8_t seed) {
  CanFrame f;
  f.id = id;
  f.flags = flags;
  f.len = len;
  for (std::size_t i = 0; i < len && (flags & kCanFlagRtr) == 0; ++i)
    f.data[i] = static_cast<std::uint8_t>(seed + i);
  return f;
}

void expect_same(const CanFrame& a, const CanFrame& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.flags, b.flags);
  ASSERT_EQ(a.len, b.len);
  if ((a.flags & kCanFlagRtr) == 0) {
    for (std::size_t i = 0; i < a.len; ++i) EXPECT_EQ(a.data[i], b.data[i]) << i;
  }
}

TEST(CanFrameCheck, LengthsIdsAndFlags) {
  for (std::size_t len = 0; len <= 64; ++len) {
    const bool fd_ok = len <= 8 || len == 12 || len == 16 || len == 20 || len == 24 || len == 32 ||
                       len == 48 || len == 64;
    EXPECT_EQ(can_fd_len_valid(len), fd_ok) << len;
    CanFrame f = make_frame(0x10, kCanFlagFd, static_cast<std::uint8_t>(len), 0);
    EXPECT_EQ(can_frame_check(f) == Status::Ok, fd_ok) << len;
    f.flags = 0;
    EXPECT_EQ(can_frame_check(f) == Status::Ok, len <= 8) << len;
  }
  EXPECT_EQ(can_frame_check(make_frame(0x7FF, 0, 0, 0)), Status::Ok);
  EXPECT_EQ(can_frame_check(make_frame(0x800, 0, 0, 0)), Status::InvalidArgument);
  EXPECT_EQ(can_frame_check(make_frame(0x1FFFFFFF, kCanFlagExtended, 0, 0)), Status::Ok);
  EXPECT_EQ(can_frame_check(make_frame(0x20000000, kCanFlagExtended, 0, 0)),
            Status::InvalidArgument);
  EXPECT_EQ(can_frame_check(make_frame(1, kCanFlagBrs, 0, 0)), Status::InvalidArgument);
  EXPECT_EQ(can_frame_check(make_frame(1, kCanFlagFd | kCanFlagRtr, 0, 0)),
            Status::InvalidArgument);
  EXPECT_EQ(can_frame_check(make_frame(1, 0x20, 0, 0)), Status::InvalidArgument);
}

// Written by hand from the cannelloni v2 description (docs/hal.md), not by our encoder:
// header: version 2, op DATA, seq_no 7, count 3; then
//  (1) classic, standard id 0x123, len 2, data DE AD
//  (2) FD with BRS, extended id 0x1ABCDEF0 (EFF set: 0x9ABCDEF0), len 12 (0x80 | 12 = 0x8C),
//      flags 0x01, data 00 01 .. 0B
//  (3) classic remote request, id 0x7FF (RTR set: 0x400007FF), len 4, no data bytes
const Bytes kHandDatagram = {
    0x02, 0x00, 0x07, 0x00, 0x03,              // header
    0x00, 0x00, 0x01, 0x23, 0x02, 0xDE, 0xAD,  // (1)
    0x9A, 0xBC, 0xDE, 0xF0, 0x8C, 0x01,        // (2) id, len, flags
    0x00, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08,
    0x09, 0x0A, 0x0B, 0x40, 0x00, 0x07, 0xFF, 0x04,  // (3)
};

std::vector<CanFrame> hand_frames() {
  CanFrame a = make_frame(0x123, 0, 2, 0);
  a.data[0] = 0xDE;
  a.data[1] = 0xAD;
  const CanFrame b = make_frame(0x1ABCDEF0, kCanFlagExtended | kCanFlagFd | kCanFlagBrs, 12, 0);
  const CanFrame c = make_frame(0x7FF, kCanFlagRtr, 4, 0);
  return {a, b, c};
}

TEST(Cannelloni, HandWrittenDatagramDecodesExactly) {
  MemoryDatagramLink<4, kCannelloniMaxDatagramBytes> link;
  CanOverDatagram can(link.b());
  ASSERT_EQ(link.a().send(kHandDatagram.data(), kHandDatagram.size()), Status::Ok);
  const auto want = hand_frames();
  for (const CanFrame& w : want) {
    CanFrame got;
    ASSERT_EQ(can.receive(got), Status::Ok);
    expect_same(got, w);
  }
  CanFrame none;
  EXPECT_EQ(can.receive(none), Status::Empty);
  EXPECT_EQ(can.counters().datagrams_rx, 1u);
  EXPECT_EQ(can.counters().frames_rx, 3u);
}

TEST(Cannelloni, EncoderWritesTheHandWrittenBytes) {
  CannelloniWriter w;
  w.begin(7);
  for (const CanFrame& f : hand_frames()) ASSERT_EQ(w.append(f), Status::Ok);
  EXPECT_EQ(Bytes(w.data(), w.data() + w.size()), kHandDatagram);
}

TEST(Cannelloni, EveryRejectReasonDropsTheWholeDatagram) {
  struct Case {
    Bytes bytes;
    std::uint32_t CanOverDatagramCounters::*counter;
  };
  Bytes bad_version = kHandDatagram;
  bad_version[0] = 1;
  Bytes ack = kHandDatagram;
  ack[1] = kCannelloniOpAck;
  Bytes count_high = kHandDatagram;  // 4 frames announced, 3 present
  count_high[4] = 4;
  Bytes count_low = kHandDatagram;  // 2 announced: the third is trailing
  count_low[4] = 2;
  Bytes cut = kHandDatagram;  // ends inside frame (2)
  cut.resize(20);
  Bytes bad_fd_len = kHandDatagram;  // FD len 13 is no DLC
  bad_fd_len[16] = 0x8D;
  Bytes bad_classic_len = kHandDatagram;  // classic len 9
  bad_classic_len[9] = 0x09;
  Bytes bad_std_id = kHandDatagram;  // 11-bit id with bit 11 set
  bad_std_id[7] = 0x09;
  Bytes bad_fd_flags = kHandDatagram;
  bad_fd_flags[17] = 0x80;
  Bytes huge_count = {0x02, 0x00, 0x00, 0xFF, 0xFF, 0x00, 0x00, 0x00, 0x01, 0x00};
  const std::vector<Case> cases = {
      {Bytes{0x02, 0x00, 0x00, 0x00}, &CanOverDatagramCounters::too_short},
      {bad_version, &CanOverDatagramCounters::bad_version},
      {ack, &CanOverDatagramCounters::not_data},
      {count_high, &CanOverDatagramCounters::truncated},
      {count_low, &CanOverDatagramCounters::trailing_bytes},
      {cut, &CanOverDatagramCounters::truncated},
      {bad_fd_len, &CanOverDatagramCounters::bad_frame},
      {bad_classic_len, &CanOverDatagramCounters::bad_frame},
      {bad_std_id, &CanOverDatagramCounters::bad_frame},
      {bad_fd_flags, &CanOverDatagramCounters::bad_frame},
      {huge_count, &CanOverDatagramCounters::truncated},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    MemoryDatagramLink<4, kCannelloniMaxDatagramBytes> link;
    CanOverDatagram can(link.b());
    ASSERT_EQ(link.a().send(cases[i].bytes.data(), cases[i].bytes.size()), Status::Ok);
    CanFrame f;
    EXPECT_EQ(can.receive(f), Status::Malformed) << "case " << i;
    EXPECT_EQ(can.counters().*cases[i].counter, 1u) << "case " << i;
    EXPECT_EQ(can.counters().frames_rx, 0u) << "case " << i << ": no frame of a bad datagram";
    EXPECT_EQ(can.receive(f), Status::Empty) << "case " << i;
  }
}

TEST(Cannelloni, ErrorFramesAreSkippedAndCounted) {
  const Bytes d = {0x02, 0x00, 0x00, 0x00, 0x02, 0x20, 0x00, 0x00, 0x04,
                   0x08, 0,    0,    0,    0,    0,    0,    0,    0,  // ERR frame, len 8
                   0x00, 0x00, 0x00, 0x42, 0x01, 0x99};
  MemoryDatagramLink<4, kCannelloniMaxDatagramBytes> link;
  CanOverDatagram can(link.b());
  ASSERT_EQ(link.a().send(d.data(), d.size()), Status::Ok);
  CanFrame f;
  ASSERT_EQ(can.receive(f), Status::Ok);
  EXPECT_EQ(f.id, 0x42u);
  EXPECT_EQ(f.data[0], 0x99);
  EXPECT_EQ(can.counters().error_frames_rx, 1u);
  // A datagram of error frames only: the call that reads it returns Empty without reading the
  // next datagram (one datagram receive per call); the next call delivers the next one.
  const Bytes only_err = {0x02, 0x00, 0x01, 0x00, 0x01, 0x20, 0x00, 0x00, 0x04, 0x00};
  ASSERT_EQ(link.a().send(only_err.data(), only_err.size()), Status::Ok);
  ASSERT_EQ(link.a().send(d.data(), d.size()), Status::Ok);
  EXPECT_EQ(can.receive(f), Status::Empty);
  EXPECT_EQ(can.counters().datagrams_rx, 2u);
  ASSERT_EQ(can.receive(f), Status::Ok);
  EXPECT_EQ(f.id, 0x42u);
  EXPECT_EQ(can.counters().datagrams_rx, 3u);
}

TEST(CanOverDatagram, BatchesUntilFlushAndSplitsFullDatagrams) {
  MemoryDatagramLink<8, kCannelloniMaxDatagramBytes> link;
  CanOverDatagram tx(link.a());
  CanOverDatagram rx(link.b());
  // 64-byte FD frames take 70 bytes: (1472 - 5) / 70 = 20 per datagram.
  std::vector<CanFrame> sent;
  for (std::uint8_t i = 0; i < 45; ++i) {
    sent.push_back(make_frame(0x100u + i, kCanFlagFd | kCanFlagBrs, 64, i));
    ASSERT_EQ(tx.send(sent.back()), Status::Ok);
  }
  EXPECT_EQ(tx.counters().datagrams_tx, 2u);  // two full datagrams went out inside send()
  ASSERT_EQ(tx.flush(), Status::Ok);
  EXPECT_EQ(tx.counters().datagrams_tx, 3u);
  EXPECT_EQ(tx.flush(), Status::Ok);  // nothing pending: no empty datagram
  EXPECT_EQ(tx.counters().datagrams_tx, 3u);
  for (const CanFrame& w : sent) {
    CanFrame got;
    ASSERT_EQ(rx.receive(got), Status::Ok);
    expect_same(got, w);
  }
  CanFrame none;
  EXPECT_EQ(rx.receive(none), Status::Empty);
  EXPECT_EQ(rx.counters().rx_seq_gaps, 0u);
}

TEST(CanOverDatagram, FullLinkReportsAndCountsNeverPartial) {
  MemoryDatagramLink<1, kCannelloniMaxDatagramBytes> link;
  CanOverDatagram tx(link.a());
  ASSERT_EQ(tx.send(make_frame(1, 0, 8, 1)), Status::Ok);
  ASSERT_EQ(tx.flush(), Status::Ok);
  ASSERT_EQ(tx.send(make_frame(2, 0, 8, 2)), Status::Ok);
  EXPECT_EQ(tx.flush(), Status::Full);  // queue depth 1, the first datagram still unread
  EXPECT_EQ(tx.counters().tx_failed, 1u);
  link.a().fault = {1, Status::IoError};
  CanOverDatagram rx(link.b());
  CanFrame got;
  ASSERT_EQ(rx.receive(got), Status::Ok);
  EXPECT_EQ(got.id, 1u);
  ASSERT_EQ(tx.send(make_frame(3, 0, 8, 3)), Status::Ok);
  EXPECT_EQ(tx.flush(), Status::IoError);
  EXPECT_EQ(tx.counters().tx_failed, 2u);
  EXPECT_EQ(tx.send(make_frame(0x800, 0, 8, 3)), Status::InvalidArgument);
  ASSERT_EQ(tx.send(make_frame(4, 0, 8, 4)), Status::Ok);
  ASSERT_EQ(tx.flush(), Status::Ok);
  ASSERT_EQ(rx.receive(got), Status::Ok);
  EXPECT_EQ(got.id, 4u);
  EXPECT_EQ(rx.counters().rx_seq_gaps, 1u);  // the lost datagrams show as a seq_no gap
}

TEST(CanOverDatagram, OversizeDatagramDroppedAndCounted) {
  MemoryDatagramLink<2, 2000> link;
  CanOverDatagram rx(link.b());
  const Bytes big(kCannelloniMaxDatagramBytes + 1, 0x01);
  ASSERT_EQ(link.a().send(big.data(), big.size()), Status::Ok);
  ASSERT_EQ(link.a().send(kHandDatagram.data(), kHandDatagram.size()), Status::Ok);
  CanFrame f;
  EXPECT_EQ(rx.receive(f), Status::TooLarge);
  EXPECT_EQ(rx.counters().oversize_rx, 1u);
  ASSERT_EQ(rx.receive(f), Status::Ok);  // the next datagram is read whole
  EXPECT_EQ(f.id, 0x123u);
  EXPECT_EQ(link.a().send(big.data(), 2001), Status::TooLarge);
}

TEST(MemoryCanBus, QueuesBothWaysAndReportsFull) {
  MemoryCanBus<2> bus;
  ASSERT_EQ(bus.a().send(make_frame(1, 0, 1, 1)), Status::Ok);
  ASSERT_EQ(bus.a().send(make_frame(2, 0, 1, 2)), Status::Ok);
  EXPECT_EQ(bus.a().send(make_frame(3, 0, 1, 3)), Status::Full);
  ASSERT_EQ(bus.b().send(make_frame(9, kCanFlagFd, 64, 9)), Status::Ok);
  CanFrame f;
  ASSERT_EQ(bus.b().receive(f), Status::Ok);
  EXPECT_EQ(f.id, 1u);
  ASSERT_EQ(bus.b().receive(f), Status::Ok);
  EXPECT_EQ(f.id, 2u);
  EXPECT_EQ(bus.b().receive(f), Status::Empty);
  ASSERT_EQ(bus.a().receive(f), Status::Ok);
  EXPECT_EQ(f.len, 64);
  bus.a().fault = {1, Status::IoError};
  EXPECT_EQ(bus.a().send(make_frame(4, 0, 0, 0)), Status::IoError);
  EXPECT_EQ(bus.b().receive(f), Status::Empty);
}

TEST(MemoryByteStream, PartialWritesFullAndClose) {
  MemoryByteStream<8> s;
  s.a().max_chunk = 3;
  const std::uint8_t data[10] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  std::size_t w = 0;
  ASSERT_EQ(s.a().write(data, 10, w), Status::Ok);
  EXPECT_EQ(w, 3u);
  ASSERT_EQ(s.a().write(data + 3, 7, w), Status::Ok);
  ASSERT_EQ(s.a().write(data + 6, 4, w), Status::Ok);
  EXPECT_EQ(w, 2u);  // 8-byte ring: only 2 left
  EXPECT_EQ(s.a().write(data + 8, 2, w), Status::Full);
  EXPECT_EQ(w, 0u);
  std::uint8_t buf[16];
  std::size_t got = 0;
  ASSERT_EQ(s.b().read(buf, sizeof buf, got), Status::Ok);
  ASSERT_EQ(got, 8u);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(buf[i], data[i]);
  EXPECT_EQ(s.b().read(buf, sizeof buf, got), Status::Empty);
  s.a().close();
  EXPECT_EQ(s.a().write(data, 1, w), Status::Closed);
  EXPECT_EQ(s.b().read(buf, sizeof buf, got), Status::Closed);
}

// PDU bytes with zeros in them (COBS must remove every 0x00 from the frame body).
Bytes pdu(std::size_t n, std::uint8_t seed) {
  Bytes b(n);
  for (std::size_t i = 0; i < n; ++i)
    b[i] = static_cast<std::uint8_t>((i * 7u + seed) % 5u == 0 ? 0 : i + seed);
  return b;
}

constexpr std::size_t kPdu = 300;  // > 254: COBS blocks of 0xFF are exercised too

TEST(CobsLink, WholePdusThroughPartialWritesInOrder) {
  MemoryByteStream<64> s;
  s.a().max_chunk = 5;
  CobsLink<kPdu> tx(s.a());
  CobsLink<kPdu> rx(s.b());
  std::vector<Bytes> sent;
  std::vector<Bytes> got;
  std::uint8_t out[kPdu];
  for (std::size_t step = 0; step < 5000 && got.size() < 20; ++step) {  // bound: 5000 steps
    if (sent.size() < 20) {
      const Bytes p = pdu(sent.size() * 15 + (sent.size() == 3 ? kPdu - 45 : 0),
                          static_cast<std::uint8_t>(sent.size()));
      const Status st = tx.send_pdu(p.data(), p.size());
      if (st == Status::Ok)
        sent.push_back(p);
      else
        ASSERT_EQ(st, Status::Full);
    }
    const Status ps = tx.pump();
    ASSERT_TRUE(ps == Status::Ok || ps == Status::Full);
    std::size_t n = 0;
    const Status rs = rx.receive_pdu(out, sizeof out, n);
    if (rs == Status::Ok)
      got.emplace_back(out, out + n);
    else
      ASSERT_EQ(rs, Status::Empty);
  }
  ASSERT_EQ(got.size(), 20u);
  for (std::size_t i = 0; i < 20; ++i) EXPECT_EQ(got[i], sent[i]) << i;
  EXPECT_GT(tx.counters().tx_full, 0u);  // the 2-frame ring filled: the refusals were whole
  EXPECT_EQ(rx.counters().decode_errors + rx.counters().oversize_rx, 0u);
}

TEST(CobsLink, ResyncAfterGarbageAndOversizeDropped) {
  MemoryByteStream<4096> s;
  CobsLink<16> rx(s.b());
  CobsLink<16> tx(s.a());
  Bytes garbage = {0x05, 0x11, 0x00};  // code 5 announces 4 bytes, only 1: truncated
  Bytes oversize(40, 0x01);            // 40 non-zero bytes > the 18-byte frame bound
  oversize.push_back(0x00);
  std::size_t w = 0;
  ASSERT_EQ(s.a().write(garbage.data(), garbage.size(), w), Status::Ok);
  ASSERT_EQ(s.a().write(oversize.data(), oversize.size(), w), Status::Ok);
  const Bytes good = {0x00, 0x01, 0x02, 0x00};
  ASSERT_EQ(tx.send_pdu(good.data(), good.size()), Status::Ok);
  ASSERT_EQ(tx.pump(), Status::Ok);
  std::uint8_t out[16];
  std::size_t n = 0;
  EXPECT_EQ(rx.receive_pdu(out, sizeof out, n), Status::Malformed);
  EXPECT_EQ(rx.counters().rejects[proto::Reject::CobsTruncated], 1u);
  EXPECT_EQ(rx.receive_pdu(out, sizeof out, n), Status::Malformed);
  EXPECT_EQ(rx.counters().oversize_rx, 1u);
  ASSERT_EQ(rx.receive_pdu(out, sizeof out, n), Status::Ok);
  EXPECT_EQ(Bytes(out, out + n), good);
  EXPECT_EQ(rx.receive_pdu(out, sizeof out, n), Status::Empty);
  EXPECT_EQ(tx.send_pdu(good.data(), 17), Status::TooLarge);
}

TEST(CobsLink, StreamErrorsKeepQueuedBytes) {
  MemoryByteStream<256> s;
  CobsLink<32> tx(s.a());
  CobsLink<32> rx(s.b());
  const Bytes p = pdu(20, 3);
  ASSERT_EQ(tx.send_pdu(p.data(), p.size()), Status::Ok);
  s.a().fault = {1, Status::IoError};
  EXPECT_EQ(tx.pump(), Status::IoError);
  EXPECT_EQ(tx.counters().stream_errors, 1u);
  EXPECT_GT(tx.tx_pending(), 0u);
  ASSERT_EQ(tx.pump(), Status::Ok);
  std::uint8_t out[32];
  std::size_t n = 0;
  ASSERT_EQ(rx.receive_pdu(out, sizeof out, n), Status::Ok);
  EXPECT_EQ(Bytes(out, out + n), p);
  s.a().close();
  EXPECT_EQ(rx.receive_pdu(out, sizeof out, n), Status::Closed);
}

TEST(Time, ManualClockIsMonotonicOrFaults) {
  ManualClock c;
  MonotonicTime t;
  c.set(1000);
  ASSERT_EQ(c.now(t), Status::Ok);
  EXPECT_EQ(t.us, 1000u);
  c.advance(2000);
  ASSERT_EQ(c.now(t), Status::Ok);
  EXPECT_EQ(t.us, 3000u);
  c.set(2999);
  EXPECT_EQ(c.now(t), Status::ClockFault);
  EXPECT_EQ(t.us, 3000u);  // untouched
  c.set(5000);
  EXPECT_EQ(c.now(t), Status::ClockFault);  // sticky
}

}  // namespace
}  // namespace dz::hal
