// The firmware replay format (tests/replay/replay_format.hpp, docs/firmware-replay.md): the
// configuration record carries every field the CRC covers (a decoded table has the same
// config_crc), a cycle at the firmware's capacities fits one record and round-trips bit for bit,
// and malformed records (an enum or count out of range, truncation, trailing bytes, a wrong
// header) are refused.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "tests/replay/replay_format.hpp"

namespace dz::replay {
namespace {

std::vector<std::uint8_t> encode(const Cfg& c) {
  std::vector<std::uint8_t> b(kMaxReplayRecordBytes);
  Writer w(b.data(), b.size());
  EXPECT_TRUE(encode_config(c, w));
  b.resize(w.size());
  return b;
}

TEST(FwReplayFormat, ConfigRecordCarriesEveryCrcField) {
  Cfg c = fw::default_config<float>();
  // Change fields of every kind (chain, braking, margins, channel 2, timeouts, holds, monitors)
  // so that a field left out of the record would change the CRC of the decoded table.
  c.chain.row[2].a = 0.123f;
  c.chain.clearance[6] = 0.02f;
  c.safety.braking.mode = BrakingPolicy<float>::Adaptive;
  c.safety.braking.qdd_max[5] = 7.5f;
  c.safety.margin.Z_r = 0.031f;
  c.channel2.agree_band = 0.2f;
  c.vision_margin.degraded_age_factor = 3.0f;
  c.robot_watchdog_us = 8000;
  c.hold_us[9] = 777777;
  c.obey_tol[3] = 0.07f;
  c.stop_escalation_us = 1234567;
  c.cap_vertices = 15;
  c.crc_reject_limit = 3;
  c.crc_window_us = 7200000000ull;
  fw::seal_config(c);
  const std::vector<std::uint8_t> b = encode(c);
  Cfg d;
  Reader r(b.data(), b.size());
  ASSERT_TRUE(decode_config(r, d));
  EXPECT_EQ(d.crc, c.crc);
  EXPECT_EQ(fw::config_crc(d), c.crc);
  // A table whose stored CRC is wrong stays wrong (SELFTEST must see what the recorder saw).
  c.crc ^= 1u;
  const std::vector<std::uint8_t> bad = encode(c);
  Reader rb(bad.data(), bad.size());
  ASSERT_TRUE(decode_config(rb, d));
  EXPECT_NE(fw::config_crc(d), d.crc);
  // Truncated, trailing byte, enum out of range.
  Reader rt(b.data(), b.size() - 1);
  EXPECT_FALSE(decode_config(rt, d));
  std::vector<std::uint8_t> longer = b;
  longer.push_back(0);
  Reader rl(longer.data(), longer.size());
  EXPECT_FALSE(decode_config(rl, d));
  std::vector<std::uint8_t> conv = b;
  conv[4] = 7;  // chain.convention
  Reader rc(conv.data(), conv.size());
  EXPECT_FALSE(decode_config(rc, d));
}

TEST(FwReplayFormat, CycleAtCapacityRoundTripsBitForBit) {
  static In in, back;
  in.robot.rx = fw::RxVerdict::Accepted;
  in.robot.seq = 41;
  in.robot.resync = true;
  in.robot.crc_rejects = 2;
  in.robot.n_joints = 6;
  for (std::size_t i = 0; i < kMaxJoints; ++i) { in.robot.q[i] = 0.1f * float(i) - 0.3f; in.robot.qd_n[i] = -0.7f; }
  in.robot.controller = fw::ControllerStatus::Stopped;
  in.robot.delta_applied = 0.625f;
  in.robot.robot_time_us = (std::uint64_t(1) << 40) + 5;
  in.vision.rx = fw::RxVerdict::Accepted;
  in.vision.seq = 9;
  in.vision.latency_us = 20000;
  in.vision.status = fw::SensorStatus::Degraded;
  in.vision.n_shapes = fw::kFwMaxHumanShapes;
  for (std::size_t k = 0; k < fw::kFwMaxHumanShapes; ++k) {
    fw::HumanShape<float>& h = in.vision.shapes[k];
    h.kind = fw::HumanShapeKind::Polytope;
    h.n_vertices = fw::kFwMaxPolytopeVertices;
    for (std::size_t i = 0; i < fw::kFwMaxPolytopeVertices; ++i) h.v[i] = Vec3<float>(float(k), float(i), -1e-7f);
    h.r = 0.01f;
    h.person_id = 2;
    h.part_id = static_cast<std::uint8_t>(k);
  }
  in.reset = {true, 0xABCDu, 0x12345678u};
  CycleOutputs o;
  o.index = 3;
  o.delta = 0.33f;
  o.delta1 = 0.34f;
  o.margin = 1.01f;
  o.causes = 0x41;
  std::vector<std::uint8_t> b(kMaxReplayRecordBytes);
  Writer w(b.data(), b.size());
  ASSERT_TRUE(encode_cycle(3, in, 123456789012ull, 250, o, w)) << "a cycle at capacity fits one record";
  fw::Micros now = 0, last = 0;
  CycleOutputs e;
  Reader r(b.data(), w.size());
  ASSERT_TRUE(decode_cycle(r, back, now, last, e));
  EXPECT_EQ(now, 123456789012ull);
  EXPECT_EQ(last, 250u);
  EXPECT_TRUE(parity_equal(e, o));
  EXPECT_EQ(back.robot.robot_time_us, in.robot.robot_time_us);
  EXPECT_TRUE(back.robot.resync);
  EXPECT_EQ(back.robot.crc_rejects, 2);
  EXPECT_EQ(std::memcmp(back.robot.q, in.robot.q, sizeof in.robot.q), 0);
  EXPECT_EQ(back.vision.n_shapes, in.vision.n_shapes);
  EXPECT_EQ(back.vision.shapes[31].v[15], in.vision.shapes[31].v[15]);
  EXPECT_EQ(back.vision.shapes[31].part_id, 31);
  EXPECT_EQ(back.reset.token, 0x12345678u);
  // A shape count above the capacity, a vertex count above the capacity: refused.
  std::vector<std::uint8_t> bad(b.begin(), b.begin() + long(w.size()));
  const std::size_t shape_count_at = 4 + 8 + 8 + 6 * 4 + 2 * 4 * kMaxJoints + 4 + 4 + 8 + 5 * 4 + 8 + 4;
  ASSERT_EQ(bad[shape_count_at], fw::kFwMaxHumanShapes);
  bad[shape_count_at] = fw::kFwMaxHumanShapes + 1;
  Reader rb(bad.data(), bad.size());
  EXPECT_FALSE(decode_cycle(rb, back, now, last, e));
  bad[shape_count_at] = fw::kFwMaxHumanShapes;
  const std::size_t n_vertices_at = shape_count_at + 4 + 4 + 12 + 12 + 4;
  bad[n_vertices_at] = fw::kFwMaxPolytopeVertices + 1;
  Reader rv(bad.data(), bad.size());
  EXPECT_FALSE(decode_cycle(rv, back, now, last, e));
}

TEST(FwReplayFormat, HeaderChecksMagicVersionAndCrc) {
  std::uint8_t h[kHeaderBytes];
  write_header(h, kMagicReplay, 17);
  std::uint32_t n = 0;
  EXPECT_TRUE(read_header(h, kMagicReplay, n));
  EXPECT_EQ(n, 17u);
  EXPECT_FALSE(read_header(h, kMagicOutputs, n));
  EXPECT_FALSE(read_header(h, vec::kMagicVectors, n));  // a vector file is not a replay
  h[8] ^= 1u;
  EXPECT_FALSE(read_header(h, kMagicReplay, n));
}

}  // namespace
}  // namespace dz::replay
