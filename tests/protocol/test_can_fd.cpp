// CAN FD fragmentation (docs/protocol.md section 7.1): split, reassembly in any order, and the
// refusal of mixed cycles, duplicates, malformed and stale fragments.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "firmware/protocol/can_fd.hpp"
#include "firmware/protocol/diagnostics.hpp"
#include "firmware/protocol/robot_link.hpp"
#include "tests/protocol/pdu_test_util.hpp"

namespace dz::proto {
namespace {

using testing::encode;
using testing::test_header;

std::vector<std::uint8_t> robot_state(std::uint32_t seq, std::int32_t q0) {
  RobotStatePdu p;
  p.joint_count = 7;
  p.q_urad[0] = q0;
  return encode(test_header(PduType::RobotState, seq), p);
}

std::vector<CanFdFrame> split(const std::vector<std::uint8_t>& pdu) {
  std::vector<CanFdFrame> f(kCanMaxFragments);
  f.resize(can_fragment(pdu.data(), pdu.size(), kCanDefaultBaseId, f.data(), f.size()));
  return f;
}

TEST(CanFd, SplitLayoutAndIds) {
  const auto pdu = robot_state(0x1234, 5);
  const auto f = split(pdu);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].id, 0x110u);
  EXPECT_EQ(f[1].id, 0x111u);
  EXPECT_EQ(f[0].data[0], 0x01);  // index 0, count 2
  EXPECT_EQ(f[1].data[0], 0x11);  // index 1, count 2
  EXPECT_EQ(f[0].data[1], 0x34);
  EXPECT_EQ(f[1].data[1], 0x34);
  EXPECT_TRUE(std::equal(pdu.begin(), pdu.begin() + 62, f[0].data + 2));
  EXPECT_TRUE(std::equal(pdu.begin() + 62, pdu.end(), f[1].data + 2));
  for (std::size_t i = 2 + 22; i < 64; ++i) EXPECT_EQ(f[1].data[i], 0);
  SpeedCommandPdu sc;
  sc.safety_state = SafetyState::SafeStop;
  const auto c = split(encode(test_header(PduType::SpeedCommand), sc));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].id, 0x100u);
  DiagnosticsPdu d;
  const auto g = split(encode(test_header(PduType::Diagnostics), d));
  ASSERT_EQ(g.size(), 6u);
  EXPECT_EQ(g[5].id, 0x125u);
  EXPECT_EQ(can_fragment_count(kRobotStatePduBytes), 2u);
}

TEST(CanFd, ReassemblesInAnyOrder) {
  for (int order = 0; order < 2; ++order) {
    CanReassembler r;
    const auto pdu = robot_state(77, -9);
    auto f = split(pdu);
    if (order) std::swap(f[0], f[1]);
    bool complete = false;
    EXPECT_EQ(r.push(f[0], 10, &complete), Reject::None);
    EXPECT_FALSE(complete);
    EXPECT_EQ(r.push(f[1], 20, &complete), Reject::None);
    ASSERT_TRUE(complete);
    ASSERT_EQ(r.pdu_size(), pdu.size());
    EXPECT_TRUE(std::equal(pdu.begin(), pdu.end(), r.pdu()));
  }
}

TEST(CanFd, RefusesMixedCycles) {
  CanReassembler r;
  const auto a = split(robot_state(10, 1));
  const auto b = split(robot_state(11, 2));
  bool complete = false;
  EXPECT_EQ(r.push(a[0], 0, &complete), Reject::None);
  // Part 1 of the next cycle: the partial cycle 10 is dropped, never combined.
  EXPECT_EQ(r.push(b[1], 100, &complete), Reject::FragmentMixed);
  EXPECT_FALSE(complete);
  EXPECT_EQ(r.push(a[1], 200, &complete), Reject::FragmentMixed);  // drops 11, starts 10 again
  EXPECT_FALSE(complete);
  EXPECT_EQ(r.push(b[0], 300, &complete), Reject::FragmentMixed);
  EXPECT_FALSE(complete);
  EXPECT_EQ(r.push(b[1], 400, &complete), Reject::None);
  ASSERT_TRUE(complete);
  EXPECT_EQ(get_u32_le(r.pdu() + 4), 11u);
  EXPECT_EQ(r.counters()[Reject::FragmentMixed], 3u);
  // Same tag, different cycles (sequences 256 apart): the tag cannot tell, the header check does.
  const auto c = split(robot_state(12 + 256, 3));
  const auto d = split(robot_state(12 + 512, 4));
  CanFdFrame bad = d[0];
  bad.data[2 + 4] = 0x55;  // fragment 0's header sequence disagrees with its tag
  EXPECT_EQ(r.push(c[1], 500, &complete), Reject::None);
  EXPECT_EQ(r.push(bad, 510, &complete), Reject::FragmentMixed);
  EXPECT_FALSE(complete);
}

TEST(CanFd, RefusesDuplicatesBadAndStaleFragments) {
  CanReassembler r(kCanDefaultBaseId, 1000);
  const auto a = split(robot_state(10, 1));
  bool complete = false;
  EXPECT_EQ(r.push(a[0], 0, &complete), Reject::None);
  EXPECT_EQ(r.push(a[0], 1, &complete), Reject::FragmentDuplicate);
  CanFdFrame f = a[1];
  f.len = 48;
  EXPECT_EQ(r.push(f, 2, &complete), Reject::FragmentBad);
  f = a[1];
  f.id = 0x110;  // index 1 under the CAN ID of index 0
  EXPECT_EQ(r.push(f, 3, &complete), Reject::FragmentBad);
  f = a[1];
  f.data[0] = 0x12;  // count 3 for a 2-fragment type
  EXPECT_EQ(r.push(f, 4, &complete), Reject::FragmentBad);
  f = a[1];
  f.id = 0x0FF;  // below the base
  EXPECT_EQ(r.push(f, 5, &complete), Reject::FragmentBad);
  f = a[1];
  f.id = 0x150;  // above the CAN types
  EXPECT_EQ(r.push(f, 6, &complete), Reject::FragmentBad);
  f = a[1];
  f.data[63] = 1;  // non-zero padding
  EXPECT_EQ(r.push(a[0], 7, &complete), Reject::None);
  EXPECT_EQ(r.push(f, 8, &complete), Reject::FragmentBad);
  EXPECT_FALSE(complete);
  // A partial cycle older than the timeout is discarded when the next fragment comes.
  EXPECT_EQ(r.push(a[0], 100, &complete), Reject::None);
  EXPECT_EQ(r.push(a[1], 1200, &complete), Reject::FragmentStale);
  EXPECT_FALSE(complete);
  EXPECT_EQ(r.counters()[Reject::FragmentStale], 1u);
  EXPECT_EQ(r.counters()[Reject::FragmentBad], 6u);
  EXPECT_EQ(r.counters()[Reject::FragmentDuplicate], 1u);
}

TEST(CanFd, SplitRefusesNonCanPdus) {
  std::vector<std::uint8_t> hf(28, 0);
  hf[0] = static_cast<std::uint8_t>(PduType::HumanFrame);
  CanFdFrame f[16];
  EXPECT_EQ(can_fragment(hf.data(), hf.size(), kCanDefaultBaseId, f, 16), 0u);
  const auto rs = robot_state(1, 1);
  EXPECT_EQ(can_fragment(rs.data(), rs.size(), kCanDefaultBaseId, f, 1), 0u);  // too few frames
  EXPECT_EQ(can_fragment(rs.data(), rs.size() - 1, kCanDefaultBaseId, f, 16), 2u - 1u + 1u);
}

}  // namespace
}  // namespace dz::proto
