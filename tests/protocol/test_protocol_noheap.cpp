// The protocol code never allocates: every codec, the COBS deframer, the CAN reassembler and
// the black-channel receiver run with the counting allocation hook armed (tests/noheap).
// Under a sanitizer the hook is inert and the test reports SKIPPED, never passed.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>

#include "firmware/black_channel/receiver.hpp"
#include "firmware/protocol/can_fd.hpp"
#include "firmware/protocol/cobs.hpp"
#include "firmware/protocol/diagnostics.hpp"
#include "firmware/protocol/human_frame.hpp"
#include "firmware/protocol/quantize.hpp"
#include "tests/noheap/alloc_counter.hpp"
#include "tests/protocol/pdu_test_util.hpp"

namespace dz::proto {
namespace {

std::uint8_t g_buf[kMaxPduBytes];
std::uint8_t g_enc[kMaxPduBytes + kMaxPduBytes / 254 + 2];
HumanFramePdu g_frame, g_frame_out;
CobsDeframer<kMaxPduBytes + kMaxPduBytes / 254 + 2> g_deframer;

TEST(ProtocolNoHeap, EveryCodecAndReceiver) {
  if (!test::alloc_hook_active()) GTEST_SKIP() << "allocation hook is inert under sanitizers";
  const double pts[4][3] = {{0, 0, 1}, {0.1, 0, 1}, {0, 0.1, 1}, {0, 0, 1.1}};
  bc::LinkConfig cfg;
  cfg.connection_id = 0x0101;
  cfg.type = PduType::RobotState;
  cfg.watchdog_us = 6000;
  cfg.max_sequence_gap = 2;
  cfg.max_delay_growth_us = 1000;
  bc::LinkRx rx{cfg};
  CanReassembler reasm;
  test::arm_alloc_counter();
  std::size_t ok = 0;
  // HumanFrame: build, encode, COBS, deframe, decode.
  g_frame = HumanFramePdu{};
  g_frame.sensor_status = SensorStatus::Ok;
  ok += add_shape(g_frame, ShapeKind::Polytope, 1, 8, pts, 4, 0.0) == Reject::None;
  ok += add_shape(g_frame, ShapeKind::Capsule, 1, 6, pts, 2, 0.05) == Reject::None;
  const Header hh = testing::test_header(PduType::HumanFrame, 1, 0, 0x0301);
  const std::size_t n = encode_pdu(hh, g_frame, g_buf, sizeof g_buf);
  const CobsResult e = cobs_encode(g_buf, n, g_enc, sizeof g_enc);
  bool frame = false;
  for (std::size_t i = 0; i < e.size; ++i) (void)g_deframer.push(g_enc[i]);
  frame = g_deframer.push(0) == decltype(g_deframer)::Event::Frame;
  Header h;
  ok += decode_pdu(g_deframer.frame(), g_deframer.frame_size(), h, g_frame_out) == Reject::None;
  // RobotState: encode, CAN FD split, reassemble, receive twice (second is a repetition).
  RobotStatePdu rs;
  rs.joint_count = 7;
  bc::LinkTx tx{0x0101, 0x77, 1};
  const std::size_t m = encode_pdu(tx.next(2000), rs, g_buf, sizeof g_buf);
  CanFdFrame f[kCanMaxFragments];
  const std::size_t k = can_fragment(g_buf, m, kCanDefaultBaseId, f, kCanMaxFragments);
  bool complete = false;
  for (std::size_t i = 0; i < k; ++i) (void)reasm.push(f[i], 10, &complete);
  RobotStatePdu out;
  ok += bc::receive(rx, reasm.pdu(), reasm.pdu_size(), 100, h, out) == Reject::None;
  ok += bc::receive(rx, reasm.pdu(), reasm.pdu_size(), 200, h, out) == Reject::Repeated;
  // SpeedCommand and Diagnostics round trips.
  SpeedCommandPdu sc;
  sc.safety_state = SafetyState::SafeStop;
  const std::size_t s = encode_pdu(testing::test_header(PduType::SpeedCommand), sc, g_buf, sizeof g_buf);
  ok += decode_pdu(g_buf, s, h, sc) == Reject::None;
  DiagnosticsPdu dg;
  const std::size_t d = encode_pdu(testing::test_header(PduType::Diagnostics), dg, g_buf, sizeof g_buf);
  ok += decode_pdu(g_buf, d, h, dg) == Reject::None;
  const std::size_t allocs = test::disarm_alloc_counter();
  EXPECT_EQ(allocs, 0u);
  EXPECT_EQ(ok, 7u);
  EXPECT_TRUE(frame);
  EXPECT_TRUE(complete);
  EXPECT_EQ(k, 2u);
}

}  // namespace
}  // namespace dz::proto
