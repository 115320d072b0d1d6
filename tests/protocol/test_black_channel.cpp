// The eight IEC 61784-3 communication errors, each injected into a receiver and detected with
// its counter incremented (docs/protocol.md section 8.4 maps each error to these tests).
#include <gtest/gtest.h>

#include <vector>

#include "firmware/black_channel/link_diag.hpp"
#include "firmware/black_channel/receiver.hpp"
#include "firmware/protocol/robot_link.hpp"
#include "tests/protocol/pdu_test_util.hpp"

namespace dz::bc {
namespace {

using proto::Reject;
using proto::RobotStatePdu;
using proto::testing::encode;

constexpr std::uint16_t kRobotConn = 0x0101;
constexpr std::uint32_t kCycleUs = 2000;

LinkConfig robot_cfg() {
  LinkConfig c;
  c.connection_id = kRobotConn;
  c.type = PduType::RobotState;
  c.watchdog_us = 3 * kCycleUs;
  c.max_sequence_gap = 2;        // one lost PDU tolerated, the watchdog covers the rest
  c.max_delay_growth_us = 1000;  // half a cycle
  c.clock_drift_ppm = 200;
  return c;
}

struct RobotPeer {
  LinkTx tx{kRobotConn, 0x5A17, 1};
  std::uint32_t clock_us = 0;  // sender's clock
  RobotStatePdu p;
  RobotPeer() {
    p.joint_count = 6;
    p.status = proto::ControllerStatus::Running;
  }
  std::vector<std::uint8_t> next() {
    clock_us += kCycleUs;
    return encode(tx.next(clock_us), p);
  }
};

struct Fixture : ::testing::Test {
  LinkRx rx{robot_cfg()};
  RobotPeer peer;
  std::uint64_t now = 1000000;  // receiver's clock: another origin than the sender's
  Header h;
  RobotStatePdu out;

  Reject deliver(const std::vector<std::uint8_t>& b) {
    return receive(rx, b.data(), b.size(), now, h, out);
  }
  // n good cycles, each arriving 300 us after it was sent.
  void run_good(int n) {
    for (int i = 0; i < n; ++i) {
      now += kCycleUs;
      ASSERT_EQ(deliver(peer.next()), Reject::None);
    }
  }
  std::uint32_t accepted() const { return rx.counters[Reject::None]; }
};

TEST_F(Fixture, GoodStreamIsAcceptedAndAlive) {
  run_good(100);
  EXPECT_EQ(accepted(), 100u);
  EXPECT_TRUE(rx.alive(now));
  EXPECT_EQ(rx.lost, 0u);
  EXPECT_EQ(rx.last_seq, 100u);
}

TEST_F(Fixture, Corruption) {
  run_good(3);
  auto b = peer.next();
  b[30] ^= 0x10;  // one bit flipped in q[5]
  now += kCycleUs;
  EXPECT_EQ(deliver(b), Reject::CrcMismatch);
  EXPECT_EQ(rx.counters[Reject::CrcMismatch], 1u);
  EXPECT_EQ(rx.last_seq, 3u);  // state unchanged
}

TEST_F(Fixture, UnintendedRepetition) {
  run_good(3);
  const auto b = peer.next();
  now += kCycleUs;
  ASSERT_EQ(deliver(b), Reject::None);
  now += 100;
  EXPECT_EQ(deliver(b), Reject::Repeated);
  EXPECT_EQ(rx.counters[Reject::Repeated], 1u);
}

TEST_F(Fixture, IncorrectSequence) {
  run_good(3);
  const auto b4 = peer.next();
  const auto b5 = peer.next();
  now += kCycleUs;
  ASSERT_EQ(deliver(b5), Reject::None);  // 5 overtakes 4 (one PDU counted lost)...
  now += 100;
  EXPECT_EQ(deliver(b4), Reject::OutOfOrder);  // ...and 4 arrives late: refused
  EXPECT_EQ(rx.counters[Reject::OutOfOrder], 1u);
  EXPECT_EQ(rx.lost, 1u);
}

TEST_F(Fixture, Loss) {
  run_good(3);
  peer.next();  // lost on the wire
  now += 2 * kCycleUs;
  ASSERT_EQ(deliver(peer.next()), Reject::None);
  EXPECT_EQ(rx.lost, 1u);
  // Two in a row exceed max_sequence_gap: refused, and the watchdog then expires.
  peer.next();
  peer.next();
  now += 3 * kCycleUs;
  EXPECT_EQ(deliver(peer.next()), Reject::SequenceJump);
  EXPECT_EQ(rx.counters[Reject::SequenceJump], 1u);
  now += 2 * kCycleUs;
  EXPECT_FALSE(rx.alive(now));
  EXPECT_EQ(rx.watchdog_expiries, 1u);
  // The same session moving forwards resynchronises after the expiry.
  now += kCycleUs;
  EXPECT_EQ(deliver(peer.next()), Reject::None);
  EXPECT_TRUE(rx.alive(now));
}

TEST_F(Fixture, LossOfEverythingExpiresTheWatchdogOnce) {
  run_good(3);
  now += robot_cfg().watchdog_us;
  EXPECT_TRUE(rx.alive(now));  // exactly at the bound: still alive
  now += 1;
  EXPECT_FALSE(rx.alive(now));
  EXPECT_FALSE(rx.alive(now + 100000));
  EXPECT_EQ(rx.watchdog_expiries, 1u);
}

TEST_F(Fixture, UnacceptableDelay) {
  run_good(5);
  // Each PDU arrives 400 us later than the previous one relative to its timestamp: the transit
  // delay grows by 400, 800, 1200 us (> 1000 us bound) while the watchdog stays satisfied.
  now += kCycleUs + 400;
  EXPECT_EQ(deliver(peer.next()), Reject::None);
  now += kCycleUs + 400;
  EXPECT_EQ(deliver(peer.next()), Reject::None);
  now += kCycleUs + 400;
  EXPECT_EQ(deliver(peer.next()), Reject::Delay);
  EXPECT_EQ(rx.counters[Reject::Delay], 1u);
  // A constant offset between the clocks and 200 ppm of drift are not a delay.
  LinkRx rx2{robot_cfg()};
  RobotPeer p2;
  std::uint64_t t = 5000000000ull;
  for (int i = 0; i < 20000; ++i) {  // 40 s, receiver clock 150 ppm fast
    t += kCycleUs + (i % 20 == 0 ? 3 : 0);
    const auto b = p2.next();
    ASSERT_EQ(receive(rx2, b.data(), b.size(), t, h, out), Reject::None) << i;
  }
}

TEST_F(Fixture, OversizedInputIsRefusedBeforeTheCrc) {
  run_good(3);
  std::vector<std::uint8_t> big(proto::kRobotStatePduBytes + 1, 0x5A);
  now += kCycleUs;
  EXPECT_EQ(deliver(big), Reject::TooLong);
  EXPECT_EQ(rx.counters[Reject::TooLong], 1u);
  // A valid HumanFrame is refused on the RobotState link by its length alone.
  big.assign(proto::kHumanFrameMinPduBytes + 100, 0x01);
  EXPECT_EQ(deliver(big), Reject::TooLong);
}

TEST_F(Fixture, TimestampGoingBackwardsIsRefused) {
  run_good(3);
  peer.clock_us -= 3 * kCycleUs;
  now += kCycleUs;
  EXPECT_EQ(deliver(peer.next()), Reject::TimestampBackwards);
  EXPECT_EQ(rx.counters[Reject::TimestampBackwards], 1u);
}

TEST_F(Fixture, Insertion) {
  run_good(3);
  // A PDU inserted by a faulty node with a plausible connection ID but its own session...
  RobotPeer intruder;
  intruder.tx.session_id = 0x0BAD;
  intruder.tx.next_seq = 4;
  intruder.clock_us = peer.clock_us;
  now += kCycleUs;
  EXPECT_EQ(deliver(intruder.next()), Reject::SessionChange);
  // ...or the right session with a sequence far ahead.
  intruder.tx.session_id = peer.tx.session_id;
  intruder.tx.next_seq = 1000;
  EXPECT_EQ(deliver(intruder.next()), Reject::SequenceJump);
  EXPECT_EQ(rx.counters[Reject::SessionChange], 1u);
  EXPECT_EQ(rx.counters[Reject::SequenceJump], 1u);
  ASSERT_EQ(deliver(peer.next()), Reject::None);  // the genuine stream continues
}

TEST_F(Fixture, Masquerade) {
  run_good(3);
  // A non-safety node (or the other link) sends a SpeedCommand-shaped PDU under the robot
  // link's connection ID: the type check refuses it.
  proto::SpeedCommandPdu sc;
  sc.safety_state = proto::SafetyState::Run;
  sc.stop_request = 0;
  sc.delta = 65535;
  const auto b = encode(peer.tx.next(peer.clock_us + kCycleUs), sc);
  now += kCycleUs;
  EXPECT_EQ(deliver(b), Reject::WrongType);
  EXPECT_EQ(rx.counters[Reject::WrongType], 1u);
  // A copy whose header was rewritten to look genuine fails the CRC (identity in the CRC).
  auto m = peer.next();
  m[12] ^= 0x01;  // session ID edited without knowing to re-seal
  EXPECT_EQ(deliver(m), Reject::CrcMismatch);
}

TEST_F(Fixture, Addressing) {
  run_good(3);
  RobotPeer other;
  other.tx.connection_id = 0x0102;  // robot link of another cell
  now += kCycleUs;
  EXPECT_EQ(deliver(other.next()), Reject::WrongConnection);
  EXPECT_EQ(rx.counters[Reject::WrongConnection], 1u);
  // Table-driven routing: the table counts a PDU no entry expects.
  RxTable<2> table;
  table.links[0] = LinkRx{robot_cfg()};
  LinkConfig vc;
  vc.connection_id = 0x0301;
  vc.type = PduType::HumanFrame;
  vc.watchdog_us = 100000;
  table.links[1] = LinkRx{vc};
  const auto b = other.next();
  EXPECT_EQ(table.route(b.data(), b.size()), nullptr);
  EXPECT_EQ(table.unrouted[Reject::WrongConnection], 1u);
  const auto g = peer.next();
  EXPECT_EQ(table.route(g.data(), g.size()), &table.links[0]);
  auto z = std::vector<std::uint8_t>(84, 0);
  EXPECT_EQ(table.route(z.data(), z.size()), nullptr);
  EXPECT_EQ(table.unrouted[Reject::AllZero], 1u);
}

TEST_F(Fixture, PeerRestartIsAcceptedOnlyAfterTheWatchdog) {
  run_good(3);
  RobotPeer restarted;  // new session, sequence from 1
  restarted.tx.session_id = 0x1111;
  now += kCycleUs;
  EXPECT_EQ(deliver(restarted.next()), Reject::SessionChange);
  now += 4 * kCycleUs;  // old session silent beyond the watchdog
  EXPECT_EQ(deliver(restarted.next()), Reject::None);
  EXPECT_EQ(rx.session, 0x1111);
  // A replay of the old session is now refused.
  EXPECT_EQ(deliver(peer.next()), Reject::SessionChange);
}

TEST_F(Fixture, CountersGoIntoTheDiagnosticsLinkBlock) {
  run_good(3);
  peer.next();
  now += 2 * kCycleUs;
  ASSERT_EQ(deliver(peer.next()), Reject::None);
  auto b = peer.next();
  b[20] ^= 1;
  EXPECT_EQ(deliver(b), Reject::CrcMismatch);
  now += 10 * kCycleUs;
  EXPECT_FALSE(rx.alive(now));
  proto::LinkDiag d;
  fill_link_diag(rx, d);
  EXPECT_EQ(d.counters[0], 4u);
  EXPECT_EQ(d.counters[static_cast<int>(Reject::CrcMismatch)], 1u);
  EXPECT_EQ(d.lost, 1u);
  EXPECT_EQ(d.watchdog_expiries, 1u);
}

TEST(Echo, FreshnessOfTheEchoedSequence) {
  EXPECT_TRUE(echo_fresh(10, 10, 2));
  EXPECT_TRUE(echo_fresh(8, 10, 2));
  EXPECT_FALSE(echo_fresh(7, 10, 2));
  EXPECT_FALSE(echo_fresh(11, 10, 2));  // ahead of what was sent: never fresh
  EXPECT_TRUE(echo_fresh(0xFFFFFFFFu, 1, 2));  // across the wrap
}

TEST(Sender, SequenceWrapsAndHeaderIsFilled) {
  LinkTx tx{7, 9, 0xFFFFFFFFu};
  const Header a = tx.next(5);
  const Header b = tx.next(6);
  EXPECT_EQ(a.sequence, 0xFFFFFFFFu);
  EXPECT_EQ(b.sequence, 0u);
  EXPECT_EQ(b.connection_id, 7);
  EXPECT_EQ(b.session_id, 9);
  // The receiver follows the wrap.
  LinkConfig c = robot_cfg();
  c.connection_id = 7;
  LinkRx rx{c};
  RobotStatePdu p;
  p.joint_count = 1;
  Header h;
  const auto x = encode(a, p);
  const auto y = encode(b, p);
  EXPECT_EQ(receive(rx, x.data(), x.size(), 100, h, p), Reject::None);
  EXPECT_EQ(receive(rx, y.data(), y.size(), 101, h, p), Reject::None);
  EXPECT_EQ(rx.lost, 0u);
}

}  // namespace
}  // namespace dz::bc
