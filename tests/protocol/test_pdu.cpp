// PDU codecs: round trips at the extremes of every field, every reject reason reached by a
// crafted input, the directed rounding of quantize.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>

#include "firmware/protocol/diagnostics.hpp"
#include "firmware/protocol/human_frame.hpp"
#include "firmware/protocol/quantize.hpp"
#include "firmware/protocol/reset_request.hpp"
#include "firmware/protocol/robot_link.hpp"
#include "tests/protocol/pdu_test_util.hpp"

namespace dz::proto {
namespace {

using testing::encode;
using testing::reseal;
using testing::test_header;

bool same(const RobotStatePdu& a, const RobotStatePdu& b) {
  return a.joint_count == b.joint_count && a.status == b.status &&
         a.applied_delta == b.applied_delta && a.echo_command_sequence == b.echo_command_sequence &&
         std::memcmp(a.q_urad, b.q_urad, sizeof a.q_urad) == 0 &&
         std::memcmp(a.qd_n_urad_s, b.qd_n_urad_s, sizeof a.qd_n_urad_s) == 0;
}
bool same(const SpeedCommandPdu& a, const SpeedCommandPdu& b) {
  return a.delta == b.delta && a.stop_request == b.stop_request &&
         a.stop_category == b.stop_category && a.safety_state == b.safety_state &&
         a.reserved == b.reserved && a.diagnostic_code == b.diagnostic_code &&
         a.echo_robot_sequence == b.echo_robot_sequence;
}
bool same(const HumanFramePdu& a, const HumanFramePdu& b) {
  if (a.latency_us != b.latency_us || a.sensor_status != b.sensor_status ||
      a.shape_count != b.shape_count || a.point_count != b.point_count) {
    return false;
  }
  for (int i = 0; i < a.shape_count; ++i) {
    const ShapeWire &x = a.shapes[i], &y = b.shapes[i];
    if (x.kind != y.kind || x.person_id != y.person_id || x.body_part_id != y.body_part_id ||
        x.point_count != y.point_count || x.radius_um != y.radius_um ||
        x.first_point != y.first_point) {
      return false;
    }
  }
  for (int i = 0; i < a.point_count; ++i) {
    if (a.points[i].x_um != b.points[i].x_um || a.points[i].y_um != b.points[i].y_um ||
        a.points[i].z_um != b.points[i].z_um) {
      return false;
    }
  }
  return true;
}
bool same(const DiagnosticsPdu& a, const DiagnosticsPdu& b) {
  return std::memcmp(&a.links, &b.links, sizeof a.links) == 0 && a.safety_state == b.safety_state &&
         a.last_diagnostic_code == b.last_diagnostic_code && a.cycles == b.cycles &&
         a.state_changes == b.state_changes && a.monitor_trips == b.monitor_trips &&
         a.cycle_time_worst_ns == b.cycle_time_worst_ns &&
         a.cycle_time_typical_ns == b.cycle_time_typical_ns && a.reset_nonce == b.reset_nonce;
}
bool same(const ResetRequestPdu& a, const ResetRequestPdu& b) {
  return a.nonce == b.nonce && a.token == b.token && a.requester_id == b.requester_id &&
         a.reserved == b.reserved;
}

template <class T>
void expect_round_trip(const Header& h, const T& p, std::size_t expect_size) {
  const auto b = encode(h, p);
  ASSERT_EQ(b.size(), expect_size);
  Header hd;
  auto out = std::make_unique<T>();
  ASSERT_EQ(decode_pdu(b.data(), b.size(), hd, *out), Reject::None);
  EXPECT_TRUE(same(p, *out));
  EXPECT_EQ(hd.connection_id, h.connection_id);
  EXPECT_EQ(hd.sequence, h.sequence);
  EXPECT_EQ(hd.timestamp_us, h.timestamp_us);
  EXPECT_EQ(hd.session_id, h.session_id);
  EXPECT_EQ(hd.type, T::kType);
}

TEST(PduSizes, AsDocumented) {
  EXPECT_EQ(kRobotStatePduBytes, 84u);
  EXPECT_EQ(kSpeedCommandPduBytes, 32u);
  EXPECT_EQ(kDiagnosticsPduBytes, 320u);
  EXPECT_EQ(kResetRequestPduBytes, 32u);
  EXPECT_EQ(kHumanFrameMinPduBytes, 28u);
  EXPECT_EQ(kHumanFrameMaxPduBytes, 40988u);
}

TEST(RobotState, RoundTripAtExtremes) {
  const std::uint32_t u32s[] = {0u, 1u, 0x7FFFFFFFu, 0xFFFFFFFFu};
  for (std::uint8_t n = 1; n <= 7; ++n) {
    for (int st = 1; st <= 5; ++st) {
      for (std::uint16_t d : {std::uint16_t(0), std::uint16_t(1), std::uint16_t(65535)}) {
        RobotStatePdu p;
        p.joint_count = n;
        p.status = static_cast<ControllerStatus>(st);
        p.applied_delta = d;
        p.echo_command_sequence = u32s[(n + st) % 4];
        for (int i = 0; i < n; ++i) {
          p.q_urad[i] = (i % 2 ? -1 : 1) * kMaxAngleUrad;
          p.qd_n_urad_s[i] = (i % 2 ? 1 : -1) * kMaxSpeedUradS;
        }
        expect_round_trip(test_header(PduType::RobotState, u32s[st % 4], u32s[n % 4],
                                      static_cast<std::uint16_t>(0xFFFF - st), 0xFFFF),
                          p, 84);
      }
    }
  }
}

TEST(SpeedCommand, RoundTripAtExtremes) {
  for (int st = 1; st <= 5; ++st) {
    for (int stop = 0; stop <= 1; ++stop) {
      for (int cat = 0; cat <= (stop ? 2 : 0); ++cat) {
        for (std::uint16_t d : {std::uint16_t(0), std::uint16_t(32767), std::uint16_t(65535)}) {
          if (stop && d) continue;
          SpeedCommandPdu p;
          p.delta = d;
          p.stop_request = static_cast<std::uint8_t>(stop);
          p.stop_category = static_cast<std::uint8_t>(cat);
          p.safety_state = static_cast<SafetyState>(st);
          p.diagnostic_code = static_cast<std::uint16_t>(d ^ 0xFFFF);
          p.echo_robot_sequence = d ? 0xFFFFFFFFu : 0u;
          expect_round_trip(test_header(PduType::SpeedCommand, 0xFFFFFFFFu, 0, 1, 1), p, 32);
        }
      }
    }
  }
}

TEST(HumanFrame, RoundTripEmptyAndAtCapacity) {
  auto f = std::make_unique<HumanFramePdu>();
  for (int st = 0; st <= 2; ++st) {
    f->sensor_status = static_cast<SensorStatus>(st);
    f->latency_us = st == 0 ? 0 : kMaxLatencyUs;
    expect_round_trip(test_header(PduType::HumanFrame), *f, 28);
  }
  // The largest frame: 16 polytopes of 128 vertices (the whole vertex pool), 496 capsules.
  *f = HumanFramePdu{};
  f->sensor_status = SensorStatus::Ok;
  std::mt19937 rng(3);
  auto coord = [&] { return static_cast<std::int32_t>(rng() % (2u * kMaxCoordUm + 1)) - kMaxCoordUm; };
  for (std::size_t s = 0; s < kMaxShapes; ++s) {
    ShapeWire& sh = f->shapes[s];
    const bool poly = s < 16;
    sh.kind = poly ? ShapeKind::Polytope : ShapeKind::Capsule;
    sh.person_id = static_cast<std::uint8_t>(s);
    sh.body_part_id = static_cast<std::uint8_t>(255 - s % 256);
    sh.point_count = poly ? 128 : 2;
    sh.radius_um = s % 2 ? kMaxRadiusUm : 0;
    sh.first_point = f->point_count;
    for (int k = 0; k < sh.point_count; ++k) f->points[f->point_count++] = {coord(), coord(), coord()};
  }
  f->shape_count = kMaxShapes;
  f->points[0] = {kMaxCoordUm, -kMaxCoordUm, kMaxCoordUm};
  EXPECT_EQ(f->point_count, 3040);
  expect_round_trip(test_header(PduType::HumanFrame), *f, 20 + 8 + 512 * 8 + 3040 * 12);
  // One more polytope vertex exceeds the shared pool: refused by the encoder and the decoder.
  f->shapes[16].kind = ShapeKind::Polytope;
  EXPECT_EQ(validate(*f), Reject::Capacity);
  EXPECT_EQ(encode(test_header(PduType::HumanFrame), *f).size(), 0u);
}

TEST(Diagnostics, RoundTripAtExtremes) {
  DiagnosticsPdu d;
  expect_round_trip(test_header(PduType::Diagnostics), d, 320);
  d.safety_state = SafetyState::Fault;
  d.last_diagnostic_code = 0xFFFF;
  d.cycles = d.state_changes = d.monitor_trips = d.cycle_time_worst_ns = d.cycle_time_typical_ns =
      0xFFFFFFFFu;
  for (auto& l : d.links) {
    l.lost = l.watchdog_expiries = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < kRejectSlots; ++i) l.counters[i] = 0xFFFFFFFFu - static_cast<std::uint32_t>(i);
  }
  d.reset_nonce = 0xFFFFFFFEu;
  expect_round_trip(test_header(PduType::Diagnostics), d, 320);
}

// ---- Every reject reason of the frame and payload checks, each from a crafted input. -----

std::vector<std::uint8_t> good_command() {
  SpeedCommandPdu p;
  p.delta = 100;
  p.stop_request = 0;
  p.safety_state = SafetyState::Run;
  return encode(test_header(PduType::SpeedCommand), p);
}

Reject decode_cmd(const std::vector<std::uint8_t>& b) {
  Header h;
  SpeedCommandPdu p;
  return decode_pdu(b.data(), b.size(), h, p);
}

TEST(FrameRejects, EveryReason) {
  auto b = good_command();
  ASSERT_EQ(decode_cmd(b), Reject::None);
  EXPECT_EQ(decode_cmd({}), Reject::TooShort);
  EXPECT_EQ(decode_cmd(std::vector<std::uint8_t>(b.begin(), b.begin() + 19)), Reject::TooShort);
  EXPECT_EQ(decode_cmd(std::vector<std::uint8_t>(kMaxPduBytes + 1, 0x55)), Reject::TooLong);
  EXPECT_EQ(decode_cmd(std::vector<std::uint8_t>(32, 0)), Reject::AllZero);
  auto c = b;
  put_u32_le(c.data() + c.size() - 4, 0);
  EXPECT_EQ(decode_cmd(c), Reject::CrcZero);
  c = b;
  c[20] ^= 0x01;
  EXPECT_EQ(decode_cmd(c), Reject::CrcMismatch);
  c = b;
  c[1] = 2;
  reseal(c);
  EXPECT_EQ(decode_cmd(c), Reject::BadVersion);
  c = b;
  c[0] = 9;
  reseal(c);
  EXPECT_EQ(decode_cmd(c), Reject::UnknownType);
  c = b;
  c[14] = 13;  // payload_length 13 != 12 present
  reseal(c);
  EXPECT_EQ(decode_cmd(c), Reject::LengthMismatch);
  c = b;
  c.insert(c.end() - 4, 0x00);  // 13 bytes present and announced: not a SpeedCommand size
  c[14] = 13;
  reseal(c);
  EXPECT_EQ(decode_cmd(c), Reject::LengthMismatch);
  c = b;
  c[2] = c[3] = 0;  // connection ID 0
  reseal(c);
  EXPECT_EQ(decode_cmd(c), Reject::FieldRange);
  c = b;
  c[12] = c[13] = 0;  // session ID 0
  reseal(c);
  EXPECT_EQ(decode_cmd(c), Reject::FieldRange);
  c = b;
  c[0] = static_cast<std::uint8_t>(PduType::RobotState);
  reseal(c);
  // A RobotState header with a SpeedCommand's length: the type's size rule rejects it.
  EXPECT_EQ(decode_cmd(c), Reject::LengthMismatch);
  RobotStatePdu rs;
  rs.joint_count = 1;
  const auto r = encode(test_header(PduType::RobotState), rs);
  EXPECT_EQ(decode_cmd(r), Reject::WrongType);
}

// Appends 4 bytes to `m` so that CRC-32C(m) = 0 (CRC reversal: the top byte of every table
// entry is unique, so the table indices of the last 4 steps follow from the target register).
std::vector<std::uint8_t> force_zero_crc(std::vector<std::uint8_t> m) {
  std::uint8_t idx[4];
  std::uint32_t t = 0xFFFFFFFFu;  // register before the final XOR
  for (int k = 3; k >= 0; --k) {
    int i = 0;
    while ((kCrc32cTable.v[i] >> 24) != (t >> 24)) ++i;
    idx[k] = static_cast<std::uint8_t>(i);
    t = (t ^ kCrc32cTable.v[i]) << 8;
  }
  std::uint32_t reg = crc32c_update(kCrc32cInit, m.data(), m.size());
  for (int k = 0; k < 4; ++k) {
    const auto b = static_cast<std::uint8_t>((reg ^ idx[k]) & 0xFFu);
    m.push_back(b);
    reg = crc32c_update(reg, &m.back(), 1);
  }
  return m;
}

TEST(FrameRejects, CrcComputingToZeroIsSentAsOne) {
  // A SpeedCommand body (header + payload, 28 bytes) whose CRC-32C is 0: the last 4 payload
  // bytes (echo_robot_sequence) are chosen by CRC reversal.
  auto b = good_command();
  std::vector<std::uint8_t> body(b.begin(), b.begin() + 24);
  body = force_zero_crc(body);
  ASSERT_EQ(crc32c(body.data(), body.size()), 0u);
  EXPECT_EQ(frame_crc(body.data(), body.size()), 1u);
  // The encoder sends 1, the decoder accepts it, and a CRC field of 0 is still refused.
  SpeedCommandPdu p;
  p.delta = 100;
  p.stop_request = 0;
  p.safety_state = SafetyState::Run;
  p.echo_robot_sequence = get_u32_le(body.data() + 24);
  const auto e = encode(test_header(PduType::SpeedCommand), p);
  ASSERT_EQ(e.size(), 32u);
  EXPECT_EQ(get_u32_le(e.data() + 28), 1u);
  EXPECT_EQ(decode_cmd(e), Reject::None);
  auto z = e;
  put_u32_le(z.data() + 28, 0);
  EXPECT_EQ(decode_cmd(z), Reject::CrcZero);
}

TEST(PayloadRejects, RobotState) {
  RobotStatePdu p;
  p.joint_count = 7;
  p.status = ControllerStatus::Running;
  const auto b = encode(test_header(PduType::RobotState), p);
  Header h;
  RobotStatePdu o;
  ASSERT_EQ(decode_pdu(b.data(), b.size(), h, o), Reject::None);
  auto edit = [&](std::size_t off, std::uint8_t v) {
    auto c = b;
    c[kHeaderBytes + off] = v;
    reseal(c);
    return decode_pdu(c.data(), c.size(), h, o);
  };
  EXPECT_EQ(edit(0, 0), Reject::FieldRange);   // 0 joints
  EXPECT_EQ(edit(0, 8), Reject::FieldRange);   // 8 joints
  EXPECT_EQ(edit(1, 0), Reject::FieldRange);   // status 0
  EXPECT_EQ(edit(1, 6), Reject::FieldRange);   // status 6
  auto c = b;
  put_u32_le(c.data() + kHeaderBytes + 8, static_cast<std::uint32_t>(kMaxAngleUrad + 1));
  reseal(c);
  EXPECT_EQ(decode_pdu(c.data(), c.size(), h, o), Reject::FieldRange);
  c = b;
  put_u32_le(c.data() + kHeaderBytes + 36, static_cast<std::uint32_t>(-kMaxSpeedUradS - 1));
  reseal(c);
  EXPECT_EQ(decode_pdu(c.data(), c.size(), h, o), Reject::FieldRange);
  c = b;
  c[kHeaderBytes] = 6;  // 6 joints, slot 6 must be zero
  c[kHeaderBytes + 8 + 6 * 4] = 1;
  reseal(c);
  EXPECT_EQ(decode_pdu(c.data(), c.size(), h, o), Reject::Inconsistent);
}

TEST(PayloadRejects, SpeedCommand) {
  const auto b = good_command();
  auto edit = [&](std::size_t off, std::uint8_t v) {
    auto c = b;
    c[kHeaderBytes + off] = v;
    reseal(c);
    return decode_cmd(c);
  };
  EXPECT_EQ(edit(2, 2), Reject::FieldRange);    // stop_request 2
  EXPECT_EQ(edit(3, 3), Reject::FieldRange);    // category 3
  EXPECT_EQ(edit(4, 0), Reject::FieldRange);    // safety state 0
  EXPECT_EQ(edit(4, 6), Reject::FieldRange);    // safety state 6
  EXPECT_EQ(edit(5, 1), Reject::Inconsistent);  // reserved
  EXPECT_EQ(edit(2, 1), Reject::Inconsistent);  // stop with delta 100
  EXPECT_EQ(edit(3, 1), Reject::Inconsistent);  // category without a stop
  // The encoder refuses the same PDUs: nothing inconsistent is ever sent.
  SpeedCommandPdu p;
  p.delta = 5;
  p.stop_request = 1;
  p.safety_state = SafetyState::Run;
  EXPECT_EQ(encode(test_header(PduType::SpeedCommand), p).size(), 0u);
}

TEST(PayloadRejects, HumanFrame) {
  auto f = std::make_unique<HumanFramePdu>();
  f->sensor_status = SensorStatus::Ok;
  const double c[2][3] = {{0, 0, 1}, {0.1, 0, 1}};
  ASSERT_EQ(add_shape(*f, ShapeKind::Capsule, 1, 2, c, 2, 0.05), Reject::None);
  const auto b = encode(test_header(PduType::HumanFrame), *f);
  ASSERT_EQ(b.size(), 20u + 8 + 8 + 24);
  Header h;
  auto o = std::make_unique<HumanFramePdu>();
  auto dec = [&](std::vector<std::uint8_t> x) {
    reseal(x);
    return decode_pdu(x.data(), x.size(), h, *o);
  };
  const std::size_t P = kHeaderBytes;
  auto e = b;
  EXPECT_EQ(dec(e), Reject::None);
  e = b; put_u32_le(e.data() + P, kMaxLatencyUs + 1);
  EXPECT_EQ(dec(e), Reject::FieldRange);
  e = b; e[P + 4] = 3;
  EXPECT_EQ(dec(e), Reject::FieldRange);
  e = b; e[P + 5] = 1;
  EXPECT_EQ(dec(e), Reject::Inconsistent);
  e = b; e[P + 6] = 0x01; e[P + 7] = 0x02;  // 513 shapes
  EXPECT_EQ(dec(e), Reject::Capacity);
  e = b; e[P + 6] = 2;  // 2 shapes announced, 1 present
  EXPECT_EQ(dec(e), Reject::LengthMismatch);
  e = b; e[P + 8] = 4;  // kind 4
  EXPECT_EQ(dec(e), Reject::BadShape);
  e = b; e[P + 11] = 3;  // capsule with 3 points
  EXPECT_EQ(dec(e), Reject::BadShape);
  e = b; put_u32_le(e.data() + P + 12, kMaxRadiusUm + 1);
  EXPECT_EQ(dec(e), Reject::FieldRange);
  e = b; put_u32_le(e.data() + P + 16, static_cast<std::uint32_t>(kMaxCoordUm + 1));
  EXPECT_EQ(dec(e), Reject::FieldRange);
  e = b; e.insert(e.end() - 4, 0x00); e[P - 2] = static_cast<std::uint8_t>(e[P - 2] + 1);
  EXPECT_EQ(dec(e), Reject::LengthMismatch);  // a trailing byte after the last shape
  // Polytope with 0 and 129 vertices.
  e = b; e[P + 8] = 3; e[P + 11] = 0;
  EXPECT_EQ(dec(e), Reject::BadShape);
  e = b; e[P + 8] = 3; e[P + 11] = 129;
  EXPECT_EQ(dec(e), Reject::BadShape);
}

TEST(PayloadRejects, Diagnostics) {
  DiagnosticsPdu d;
  auto b = encode(test_header(PduType::Diagnostics), d);
  Header h;
  DiagnosticsPdu o;
  b[kHeaderBytes] = 0;
  reseal(b);
  EXPECT_EQ(decode_pdu(b.data(), b.size(), h, o), Reject::FieldRange);
  b[kHeaderBytes] = 2;
  b[kHeaderBytes + 1] = 1;
  reseal(b);
  EXPECT_EQ(decode_pdu(b.data(), b.size(), h, o), Reject::Inconsistent);
  // A reset nonce outside FAULT (docs/protocol.md 6.2); in FAULT it is accepted.
  b[kHeaderBytes + 1] = 0;
  put_u32_le(b.data() + kHeaderBytes + 296, 7);
  reseal(b);
  EXPECT_EQ(decode_pdu(b.data(), b.size(), h, o), Reject::Inconsistent);
  b[kHeaderBytes] = 5;
  reseal(b);
  EXPECT_EQ(decode_pdu(b.data(), b.size(), h, o), Reject::None);
  EXPECT_EQ(o.reset_nonce, 7u);
}

TEST(ResetRequest, RoundTripAtExtremes) {
  for (std::uint32_t nonce : {1u, 0x80000000u, 0xFFFFFFFFu}) {
    for (std::uint32_t token : {0u, 1u, 0xFFFFFFFFu}) {
      for (std::uint16_t req : {std::uint16_t(1), std::uint16_t(0xFFFF)}) {
        ResetRequestPdu p;
        p.nonce = nonce;
        p.token = token;
        p.requester_id = req;
        expect_round_trip(test_header(PduType::ResetRequest, nonce, token, 0x0501, req), p, 32);
      }
    }
  }
}

TEST(PayloadRejects, ResetRequest) {
  ResetRequestPdu p;
  p.nonce = 0x1234;
  p.token = 0xABCD;
  p.requester_id = 3;
  const auto b = encode(test_header(PduType::ResetRequest), p);
  ASSERT_EQ(b.size(), 32u);
  Header h;
  ResetRequestPdu o;
  auto dec = [&](std::vector<std::uint8_t> x) {
    reseal(x);
    return decode_pdu(x.data(), x.size(), h, o);
  };
  const std::size_t P = kHeaderBytes;
  auto e = b;
  EXPECT_EQ(dec(e), Reject::None);
  e = b; put_u32_le(e.data() + P, 0);  // nonce 0: never published
  EXPECT_EQ(dec(e), Reject::FieldRange);
  e = b; e[P + 8] = 0; e[P + 9] = 0;  // requester 0
  EXPECT_EQ(dec(e), Reject::FieldRange);
  e = b; e[P + 10] = 1;  // reserved
  EXPECT_EQ(dec(e), Reject::Inconsistent);
  e = b; e[P - 2] = 13; e.insert(e.end() - 4, 0x00);  // payload 13 bytes
  EXPECT_EQ(dec(e), Reject::LengthMismatch);
  e = b; e[0] = 6;  // the type after ResetRequest is unknown
  EXPECT_EQ(dec(e), Reject::UnknownType);
  e = b; e[0] = static_cast<std::uint8_t>(PduType::SpeedCommand);  // 12 bytes too, other type
  EXPECT_EQ(dec(e), Reject::WrongType);
  // The encoder refuses the same PDUs.
  p.nonce = 0;
  EXPECT_EQ(encode(test_header(PduType::ResetRequest), p).size(), 0u);
}

// ---- Directed rounding (quantize.hpp). ------------------------------------------------------

TEST(Quantize, DeltaRoundsDownCommandedUpApplied) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 100000; ++i) {
    const double d = u(rng);
    const std::uint16_t lo = delta_to_wire_down(d);
    const std::uint16_t hi = delta_to_wire_up(d);
    // Exact rational comparisons: lo/65535 <= d <= hi/65535, one step apart at most.
    ASSERT_LE(static_cast<long double>(lo), static_cast<long double>(d) * 65535.0L);
    ASSERT_GE(static_cast<long double>(hi), static_cast<long double>(d) * 65535.0L);
    ASSERT_LE(hi - lo, 1);
    const float f = static_cast<float>(d);
    ASSERT_LE(static_cast<long double>(delta_to_wire_down(f)), static_cast<long double>(f) * 65535.0L);
  }
  EXPECT_EQ(delta_to_wire_down(std::nan("")), 0);
  EXPECT_EQ(delta_to_wire_down(-0.5), 0);
  EXPECT_EQ(delta_to_wire_down(1.0), 65535);
  EXPECT_EQ(delta_to_wire_down(2.0), 65535);
  EXPECT_EQ(delta_to_wire_down(std::nextafter(1.0, 0.0)), 65534);
  EXPECT_EQ(delta_to_wire_up(std::nan("")), 65535);
  EXPECT_EQ(delta_to_wire_up(1e-300), 1);
  // k/65535 exactly representable? No for most k; the floor must never exceed the input.
  for (std::uint32_t k = 0; k <= 65535; ++k) {
    const double d = static_cast<double>(k) / 65535.0;
    ASSERT_LE(static_cast<long double>(delta_to_wire_down(d)), static_cast<long double>(d) * 65535.0L);
  }
}

TEST(Quantize, ShapesRoundOutwards) {
  // The decoded sphere (float) contains the sent one: |c' - c| + r <= r'.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> uc(-7.999, 7.999), ur(0.0, 1.9);
  using LD = long double;
  auto f = std::make_unique<HumanFramePdu>();
  for (int i = 0; i < 100000; ++i) {
    const double c[1][3] = {{uc(rng), uc(rng), uc(rng)}};
    const double r = ur(rng);
    f->shape_count = 0;
    f->point_count = 0;
    ASSERT_EQ(add_shape(*f, ShapeKind::Sphere, 0, 0, c, 1, r), Reject::None);
    const PointWire& p = f->points[0];
    const LD cx = static_cast<LD>(coord_from_wire<float>(p.x_um));
    const LD cy = static_cast<LD>(coord_from_wire<float>(p.y_um));
    const LD cz = static_cast<LD>(coord_from_wire<float>(p.z_um));
    const LD rf = static_cast<LD>(radius_from_wire<float>(f->shapes[0].radius_um));
    const LD dx = cx - static_cast<LD>(c[0][0]);
    const LD dy = cy - static_cast<LD>(c[0][1]);
    const LD dz = cz - static_cast<LD>(c[0][2]);
    ASSERT_LE(std::sqrt(dx * dx + dy * dy + dz * dz) + static_cast<LD>(r), rf) << i;
    // And in double, the encoder's own slack suffices without the decoder's.
    const LD ex = p.x_um * 1e-6L - static_cast<LD>(c[0][0]);
    const LD ey = p.y_um * 1e-6L - static_cast<LD>(c[0][1]);
    const LD ez = p.z_um * 1e-6L - static_cast<LD>(c[0][2]);
    ASSERT_LE(std::sqrt(ex * ex + ey * ey + ez * ez) + static_cast<LD>(r),
              f->shapes[0].radius_um * 1e-6L);
  }
  f->shape_count = 0;
  f->point_count = 0;
  const double far[1][3] = {{8.0001, 0, 0}};
  EXPECT_EQ(add_shape(*f, ShapeKind::Sphere, 0, 0, far, 1, 0.1), Reject::FieldRange);
  const double ok[1][3] = {{0, 0, 0}};
  EXPECT_EQ(add_shape(*f, ShapeKind::Sphere, 0, 0, ok, 1, std::nan("")), Reject::FieldRange);
  EXPECT_EQ(add_shape(*f, ShapeKind::Sphere, 0, 0, ok, 1, 2.0), Reject::FieldRange);
  EXPECT_EQ(add_shape(*f, ShapeKind::Capsule, 0, 0, ok, 1, 0.1), Reject::BadShape);
  EXPECT_EQ(f->shape_count, 0);
}

TEST(Quantize, SpeedAwayFromZeroLatencyUp) {
  std::int32_t w = 0;
  ASSERT_TRUE(speed_to_wire(1.0000001, &w));
  EXPECT_EQ(w, 1000001);
  ASSERT_TRUE(speed_to_wire(-1.0000001, &w));
  EXPECT_EQ(w, -1000001);
  ASSERT_TRUE(speed_to_wire(-0.0, &w));
  EXPECT_EQ(w, 0);
  EXPECT_FALSE(speed_to_wire(100.0000001, &w));
  EXPECT_FALSE(speed_to_wire(std::numeric_limits<double>::infinity(), &w));
  EXPECT_GE(std::fabs(speed_from_wire<float>(-1000001)), 1.000001f);
  EXPECT_GT(static_cast<double>(speed_from_wire<float>(3)), 3e-6);
  std::uint32_t l = 0;
  ASSERT_TRUE(latency_to_wire(0.0333331, &l));
  EXPECT_EQ(l, 33334u);
  EXPECT_FALSE(latency_to_wire(-1e-9, &l));
  EXPECT_FALSE(latency_to_wire(1.0000001, &l));
  std::int32_t q = 0;
  ASSERT_TRUE(angle_to_wire(-0.0000014, &q));
  EXPECT_EQ(q, -1);
  EXPECT_FALSE(angle_to_wire(64.000001, &q));
}

}  // namespace
}  // namespace dz::proto
