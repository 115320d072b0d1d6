// docs/protocol.md appendix A: the committed hex of every vector (vectors_hex.inc) decodes to
// the documented values, equals what the encoder produces from those values, and appears
// byte for byte in the document.
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "firmware/state/reset_token.hpp"
#include "tests/protocol/vectors.hpp"

namespace dz::proto {
namespace {

struct Committed {
  const char* name;
  const char* hex;
};
const Committed kCommitted[] = {
#include "tests/protocol/vectors_hex.inc"
};

std::vector<std::uint8_t> unhex(const std::string& s) {
  std::vector<std::uint8_t> b;
  for (std::size_t i = 0; i + 1 < s.size(); i += 2) {
    b.push_back(static_cast<std::uint8_t>(std::stoi(s.substr(i, 2), nullptr, 16)));
  }
  return b;
}

// The document's appendix, whitespace removed and the "0000:" offsets dropped.
std::string doc_hex_stream() {
  std::ifstream in(DZ_PROTOCOL_DOC);
  std::string line, out;
  bool in_block = false;
  while (std::getline(in, line)) {
    if (line.rfind("```", 0) == 0) {
      in_block = !in_block;
      out += '|';
      continue;
    }
    if (!in_block) continue;
    std::istringstream ls(line);
    std::string tok;
    while (ls >> tok) {
      if (tok.back() != ':') out += tok;
    }
  }
  return out;
}

TEST(SpecVectors, CommittedBytesMatchEncoderAndDocument) {
  const auto built = vectors::all();
  ASSERT_EQ(built.size(), sizeof kCommitted / sizeof kCommitted[0]);
  const std::string doc = doc_hex_stream();
  ASSERT_FALSE(doc.empty()) << DZ_PROTOCOL_DOC;
  int per_type[6] = {};
  for (std::size_t i = 0; i < built.size(); ++i) {
    EXPECT_EQ(built[i].name, kCommitted[i].name);
    EXPECT_EQ(vectors::hex(built[i].bytes), kCommitted[i].hex) << built[i].name;
    EXPECT_NE(doc.find(std::string("|") + kCommitted[i].hex + "|"), std::string::npos)
        << built[i].name << " is not in docs/protocol.md appendix A";
    const auto b = unhex(kCommitted[i].hex);
    ASSERT_GE(b.size(), 1u);
    ++per_type[b[0] % 6];
  }
  for (int t = 1; t <= 5; ++t) EXPECT_GE(per_type[t], 3) << "type " << t;
}

// Decodes exactly the committed bytes and checks the decoded values field by field.
TEST(SpecVectors, DecodeCommittedBytes) {
  Header h;
  {
    const auto b = unhex(kCommitted[0].hex);  // RS-1
    RobotStatePdu p;
    ASSERT_EQ(decode_pdu(b.data(), b.size(), h, p), Reject::None);
    EXPECT_EQ(h.connection_id, 0x0101);
    EXPECT_EQ(h.sequence, 42u);
    EXPECT_EQ(h.timestamp_us, 84000u);
    EXPECT_EQ(h.session_id, 0x5A17);
    EXPECT_EQ(p.joint_count, 7);
    EXPECT_EQ(p.status, ControllerStatus::Running);
    EXPECT_EQ(p.applied_delta, 65535);
    EXPECT_EQ(p.echo_command_sequence, 41u);
    const std::int32_t q[7] = {0, -785398, 0, -2356194, 0, 1570796, 785398};
    const std::int32_t qd[7] = {500000, -250000, 100001, 1000000, -1, 2610000, 0};
    for (int i = 0; i < 7; ++i) {
      EXPECT_EQ(p.q_urad[i], q[i]);
      EXPECT_EQ(p.qd_n_urad_s[i], qd[i]);
    }
  }
  {
    const auto b = unhex(kCommitted[2].hex);  // RS-3
    RobotStatePdu p;
    ASSERT_EQ(decode_pdu(b.data(), b.size(), h, p), Reject::None);
    EXPECT_EQ(h.sequence, 0xFFFFFFFFu);
    EXPECT_EQ(p.status, ControllerStatus::Fault);
    EXPECT_EQ(p.q_urad[0], -1570796);
  }
  {
    const auto b = unhex(kCommitted[4].hex);  // SC-2
    SpeedCommandPdu p;
    ASSERT_EQ(decode_pdu(b.data(), b.size(), h, p), Reject::None);
    EXPECT_EQ(h.connection_id, 0x0201);
    EXPECT_EQ(p.delta, 0);
    EXPECT_EQ(p.stop_request, 1);
    EXPECT_EQ(p.stop_category, 1);
    EXPECT_EQ(p.safety_state, SafetyState::SafeStop);
    EXPECT_EQ(p.diagnostic_code, 0x0102);
    EXPECT_EQ(p.echo_robot_sequence, 1000u);
  }
  {
    const auto b = unhex(kCommitted[3].hex);  // SC-1
    SpeedCommandPdu p;
    ASSERT_EQ(decode_pdu(b.data(), b.size(), h, p), Reject::None);
    EXPECT_EQ(p.delta, 32767);  // floor(0.5 * 65535)
    EXPECT_EQ(p.stop_request, 0);
  }
  {
    const auto b = unhex(kCommitted[8].hex);  // HF-2
    auto f = std::make_unique<HumanFramePdu>();
    ASSERT_EQ(decode_pdu(b.data(), b.size(), h, *f), Reject::None);
    EXPECT_EQ(f->sensor_status, SensorStatus::Degraded);
    EXPECT_EQ(f->latency_us, 33001u);  // binary64 0.033 is above 0.033: rounded up
    ASSERT_EQ(f->shape_count, 3);
    EXPECT_EQ(f->shapes[0].kind, ShapeKind::Sphere);
    EXPECT_EQ(f->shapes[0].radius_um, 200002u);  // binary64 0.2 > 0.2: ceil 200001, + 1 um
    EXPECT_EQ(f->shapes[1].kind, ShapeKind::Capsule);
    EXPECT_EQ(f->shapes[1].body_part_id, 7);
    EXPECT_EQ(f->shapes[2].kind, ShapeKind::Polytope);
    EXPECT_EQ(f->shapes[2].point_count, 4);
    EXPECT_EQ(f->shapes[2].radius_um, 1u);  // inflation 0 + 1 um
    EXPECT_EQ(f->points[0].x_um, 1200000);
    EXPECT_EQ(f->points[6].z_um, 1050000);
  }
  {
    const auto b = unhex(kCommitted[9].hex);  // HF-3
    auto f = std::make_unique<HumanFramePdu>();
    ASSERT_EQ(decode_pdu(b.data(), b.size(), h, *f), Reject::None);
    EXPECT_EQ(f->sensor_status, SensorStatus::Blind);
    EXPECT_EQ(f->shape_count, 0);
  }
  {
    const auto b = unhex(kCommitted[12].hex);  // DG-2
    DiagnosticsPdu d;
    ASSERT_EQ(decode_pdu(b.data(), b.size(), h, d), Reject::None);
    EXPECT_EQ(d.safety_state, SafetyState::Run);
    EXPECT_EQ(d.cycles, 500000u);
    EXPECT_EQ(d.cycle_time_worst_ns, 612000u);
    EXPECT_EQ(d.links[0].counters[0], 499990u);
    EXPECT_EQ(d.links[0].counters[static_cast<int>(Reject::CrcMismatch)], 4u);
    EXPECT_EQ(d.links[1].watchdog_expiries, 1u);
  }
  {
    const auto b = unhex(kCommitted[14].hex);  // RR-1
    ResetRequestPdu r;
    ASSERT_EQ(decode_pdu(b.data(), b.size(), h, r), Reject::None);
    EXPECT_EQ(h.connection_id, 0x0501);
    EXPECT_EQ(r.nonce, 0x6B8B4567u);
    EXPECT_EQ(r.token, fw::reset_token(0x1D5A6C3Eu, 0x6B8B4567u));
    EXPECT_NE(r.token, fw::reset_token(0x1D5A6C3Eu ^ 1u, 0x6B8B4567u));
    EXPECT_EQ(r.requester_id, 1);
  }
  {
    const auto b = unhex(kCommitted[13].hex);  // DG-3: in FAULT, with its reset nonce
    DiagnosticsPdu d;
    ASSERT_EQ(decode_pdu(b.data(), b.size(), h, d), Reject::None);
    EXPECT_EQ(d.reset_nonce, 0xFFFFFFFFu);
  }
  // Every committed vector decodes (the generic check of the rest).
  for (const auto& c : kCommitted) {
    const auto b = unhex(c.hex);
    const FrameView f = parse_frame(b.data(), b.size());
    EXPECT_EQ(f.reason, Reject::None) << c.name;
  }
}

}  // namespace
}  // namespace dz::proto
