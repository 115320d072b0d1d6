// Writes the pcap that ctest hal_wireshark_dissector feeds to tshark with
// sim/wireshark/dangerzone.lua (check_dissector.py asserts the result). PDUs come from the
// protocol's own encoders (firmware/protocol), CAN frames from the HAL's cannelloni writer
// (hal/api/cannelloni.hpp); the pcap framing (Ethernet / IPv4 / UDP) is written here.
// Usage: hal_wireshark_pcap OUT.pcap. Each record's role is listed in check_dissector.py; after
// them come the hex vectors of docs/protocol.md appendix A (tests/protocol/vectors_hex.inc), one
// per UDP datagram, each announced on stdout as "vector FRAME TYPE NAME".
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "firmware/protocol/can_fd.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/diagnostics.hpp"
#include "firmware/protocol/human_frame.hpp"
#include "firmware/protocol/robot_link.hpp"
#include "hal/api/cannelloni.hpp"

namespace {

struct Committed {
  const char* name;
  const char* hex;
};
const Committed kSpecVectors[] = {
#include "tests/protocol/vectors_hex.inc"
};

using Bytes = std::vector<std::uint8_t>;
using namespace dz::proto;

// docs/protocol.md 7.2 suggested defaults: RobotState to 30101 (safety listens), SpeedCommand
// and Diagnostics to 30102 / 30104 (robot or peer listens), HumanFrame to 30103.
constexpr std::uint16_t kRobotStatePort = 30101;
constexpr std::uint16_t kSpeedCommandPort = 30102;
constexpr std::uint16_t kHumanFramePort = 30103;
constexpr std::uint16_t kDiagnosticsPort = 30104;
constexpr std::uint16_t kEphemeral = 40000;  // senders' source port
constexpr std::uint16_t kCannelloni = dz::hal::kCannelloniDefaultPort;

void put16be(Bytes& b, std::size_t at, std::uint16_t v) {
  b[at] = static_cast<std::uint8_t>(v >> 8);
  b[at + 1] = static_cast<std::uint8_t>(v);
}

// Ethernet II + IPv4 (checksum computed) + UDP (checksum 0: none, allowed over IPv4).
Bytes udp_packet(std::uint16_t sport, std::uint16_t dport, const Bytes& payload) {
  Bytes p(14 + 20 + 8 + payload.size(), 0);
  const std::uint8_t dst[6] = {0x02, 0, 0, 0, 0, 0x02}, src[6] = {0x02, 0, 0, 0, 0, 0x01};
  std::memcpy(&p[0], dst, 6);
  std::memcpy(&p[6], src, 6);
  put16be(p, 12, 0x0800);
  std::uint8_t* ip = &p[14];
  ip[0] = 0x45;
  const std::size_t ip_len = 20 + 8 + payload.size();
  ip[2] = static_cast<std::uint8_t>(ip_len >> 8);
  ip[3] = static_cast<std::uint8_t>(ip_len);
  ip[8] = 64;  // TTL
  ip[9] = 17;  // UDP
  const std::uint8_t a[4] = {10, 0, 0, 1}, b[4] = {10, 0, 0, 2};
  std::memcpy(ip + 12, a, 4);
  std::memcpy(ip + 16, b, 4);
  std::uint32_t sum = 0;
  for (int i = 0; i < 20; i += 2) sum += static_cast<std::uint32_t>((ip[i] << 8) | ip[i + 1]);
  while (sum >> 16) sum = (sum & 0xFFFF) + (sum >> 16);
  const auto cs = static_cast<std::uint16_t>(~sum);
  ip[10] = static_cast<std::uint8_t>(cs >> 8);
  ip[11] = static_cast<std::uint8_t>(cs);
  put16be(p, 34, sport);
  put16be(p, 36, dport);
  put16be(p, 38, static_cast<std::uint16_t>(8 + payload.size()));
  std::memcpy(&p[42], payload.data(), payload.size());
  return p;
}

struct Pcap {
  std::FILE* f = nullptr;
  std::uint32_t t_us = 0;
  explicit Pcap(const char* path) : f(std::fopen(path, "wb")) {
    if (f == nullptr) return;
    const std::uint32_t hdr[6] = {0xA1B2C3D4u, 0x00040002u, 0, 0, 262144, 1};  // LE, v2.4, EN10MB
    // version is two u16 (2, 4): written as one LE u32 0x00040002.
    std::fwrite(hdr, sizeof hdr, 1, f);
  }
  ~Pcap() {
    if (f != nullptr) std::fclose(f);
  }
  void record(const Bytes& pkt) {
    t_us += 2000;  // one 2 ms cycle per record
    const std::uint32_t rec[4] = {1700000000u + t_us / 1000000u, t_us % 1000000u,
                                  static_cast<std::uint32_t>(pkt.size()),
                                  static_cast<std::uint32_t>(pkt.size())};
    std::fwrite(rec, sizeof rec, 1, f);
    std::fwrite(pkt.data(), pkt.size(), 1, f);
  }
};

Header header(std::uint16_t conn, std::uint32_t seq, std::uint32_t ts, std::uint16_t session) {
  Header h;
  h.connection_id = conn;
  h.sequence = seq;
  h.timestamp_us = ts;
  h.session_id = session;
  return h;
}

template <class T>
Bytes encode(const Header& h, const T& pdu) {
  static std::uint8_t buf[kMaxPduBytes];
  const std::size_t n = encode_pdu(h, pdu, buf, sizeof buf);
  if (n == 0) {
    std::fprintf(stderr, "hal_wireshark_pcap: encode_pdu refused a PDU\n");
    std::exit(1);
  }
  return Bytes(buf, buf + n);
}

RobotStatePdu robot_state(std::uint32_t echo) {
  RobotStatePdu p;
  p.joint_count = 6;
  p.status = ControllerStatus::Running;
  p.applied_delta = 32768;
  p.echo_command_sequence = echo;
  const std::int32_t q[6] = {0, 1570796, -1570796, 3141593, -64000000, 64000000};
  const std::int32_t qd[6] = {100000, -200000, 0, 100000000, -100000000, 1};
  for (int i = 0; i < 6; ++i) {
    p.q_urad[i] = q[i];
    p.qd_n_urad_s[i] = qd[i];
  }
  return p;
}

SpeedCommandPdu speed_command(std::uint16_t delta, std::uint32_t echo) {
  SpeedCommandPdu p;
  p.delta = delta;
  p.stop_request = delta == 0 ? 1 : 0;
  p.stop_category = delta == 0 ? 1 : 0;
  p.safety_state = delta == 0 ? SafetyState::SafeStop : SafetyState::Run;
  p.diagnostic_code = delta == 0 ? 0x0101 : 0;
  p.echo_robot_sequence = echo;
  return p;
}

HumanFramePdu& human_frame() {
  static HumanFramePdu f;
  f = HumanFramePdu{};
  f.latency_us = 33000;
  f.sensor_status = SensorStatus::Degraded;
  auto add = [](ShapeKind k, std::uint8_t person, std::uint8_t part, std::uint32_t r,
                std::initializer_list<PointWire> pts) {
    ShapeWire& s = f.shapes[f.shape_count++];
    s.kind = k;
    s.person_id = person;
    s.body_part_id = part;
    s.radius_um = r;
    s.first_point = f.point_count;
    s.point_count = static_cast<std::uint8_t>(pts.size());
    for (const PointWire& p : pts) f.points[f.point_count++] = p;
  };
  add(ShapeKind::Sphere, 1, 0, 120000, {{1500000, -250000, 1700000}});
  add(ShapeKind::Capsule, 1, 3, 60000, {{1400000, 0, 1300000}, {1450000, 100000, 1000000}});
  add(ShapeKind::Polytope, 2, 9, 0, {{0, 0, 0}, {100000, 0, 0}, {0, 100000, 0}, {0, 0, 100000}});
  return f;
}

Bytes cannelloni(std::uint8_t seq, const std::vector<CanFdFrame>& frames) {
  static dz::hal::CannelloniWriter w;
  w.begin(seq);
  for (const CanFdFrame& cf : frames) {
    dz::hal::CanFrame f;
    f.id = cf.id;
    f.flags = dz::hal::kCanFlagFd | dz::hal::kCanFlagBrs;
    f.len = cf.len;
    std::memcpy(f.data, cf.data, cf.len);
    if (w.append(f) != dz::hal::Status::Ok) std::exit(1);
  }
  return Bytes(w.data(), w.data() + w.size());
}

std::vector<CanFdFrame> fragments(const Bytes& pdu) {
  std::vector<CanFdFrame> out(kCanMaxFragments);
  const std::size_t n =
      can_fragment(pdu.data(), pdu.size(), kCanDefaultBaseId, out.data(), out.size());
  if (n == 0) std::exit(1);
  out.resize(n);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: hal_wireshark_pcap OUT.pcap\n");
    return 2;
  }
  Pcap pcap(argv[1]);
  if (pcap.f == nullptr) {
    std::perror(argv[1]);
    return 1;
  }
  const std::uint16_t kRs = 0x0101, kSc = 0x0102, kHf = 0x0201, kDg = 0x0103;
  const std::uint16_t session = 0x5A5A;
  auto robot = [&](const Bytes& b) { pcap.record(udp_packet(kEphemeral, kRobotStatePort, b)); };
  auto safety = [&](const Bytes& b) {
    pcap.record(
        udp_packet(kEphemeral, b.empty() || b[0] != 4 ? kSpeedCommandPort : kDiagnosticsPort, b));
  };
  // 1-3: good UDP robot link and vision link.
  robot(encode(header(kRs, 1, 1000, session), robot_state(0)));
  safety(encode(header(kSc, 1, 1500, 0x1234), speed_command(40000, 1)));
  pcap.record(udp_packet(kEphemeral, kHumanFramePort,
                         encode(header(kHf, 7, 900000, 0x0777), human_frame())));
  // 4: good RobotState seq 2.
  robot(encode(header(kRs, 2, 3000, session), robot_state(1)));
  // 5: corrupted: one payload bit flipped (CRC mismatch).
  Bytes bad = encode(header(kRs, 3, 5000, session), robot_state(1));
  bad[20] ^= 0x04;
  robot(bad);
  // 6: unintended repetition: seq 2 again (valid CRC).
  robot(encode(header(kRs, 2, 7000, session), robot_state(1)));
  // 7: loss: seq 3 and 4 missing, seq 5 arrives (valid CRC).
  robot(encode(header(kRs, 5, 9000, session), robot_state(1)));
  // 8: all-zero PDU of RobotState size.
  robot(Bytes(kRobotStatePduBytes, 0));
  // 9: truncated PDU (last 10 bytes missing).
  Bytes cut = encode(header(kRs, 6, 11000, session), robot_state(1));
  cut.resize(cut.size() - 10);
  robot(cut);
  // 10: SpeedCommand with stop and delta = 0 (good: stop category 1).
  safety(encode(header(kSc, 2, 3500, 0x1234), speed_command(0, 2)));
  // 11: Diagnostics (good).
  DiagnosticsPdu d;
  d.safety_state = SafetyState::SafeStop;
  d.last_diagnostic_code = 0x0101;
  d.cycles = 500;
  d.links[0].lost = 2;
  d.links[0].counters[0] = 5;
  d.links[0].counters[static_cast<int>(Reject::CrcMismatch)] = 1;
  safety(encode(header(kDg, 1, 4000, 0x1234), d));
  // 12: cannelloni datagram: RobotState seq 9 (2 fragments) + SpeedCommand seq 3 (1 fragment).
  const Bytes rs9 = encode(header(kRs, 9, 20000, session), robot_state(2));
  const Bytes sc3 = encode(header(kSc, 3, 20500, 0x1234), speed_command(65535, 9));
  auto f_rs9 = fragments(rs9);
  auto f_sc3 = fragments(sc3);
  pcap.record(udp_packet(kCannelloni, kCannelloni,
                         cannelloni(0, {f_rs9[1], f_rs9[0], f_sc3[0]})));  // any order (-s)
  // 13, 14: RobotState seq 10 split over two cannelloni datagrams; reassembled in 14.
  auto f_rs10 = fragments(encode(header(kRs, 10, 22000, session), robot_state(3)));
  pcap.record(udp_packet(kCannelloni, kCannelloni, cannelloni(1, {f_rs10[0]})));
  pcap.record(udp_packet(kCannelloni, kCannelloni, cannelloni(2, {f_rs10[1]})));
  // 15: cannelloni SpeedCommand seq 4 whose PDU has a corrupted CRC.
  Bytes sc4 = encode(header(kSc, 4, 22500, 0x1234), speed_command(65535, 10));
  sc4[sc4.size() - 1] ^= 0xFF;
  pcap.record(udp_packet(kCannelloni, kCannelloni, cannelloni(3, fragments(sc4))));
  // 16: bad version (CRC recomputed so only the version is wrong).
  Bytes v = encode(header(kSc, 5, 24500, 0x1234), speed_command(65535, 10));
  v[1] = 2;
  put_u32_le(&v[v.size() - 4], frame_crc(v.data(), v.size() - 4));
  safety(v);
  // 17: out-of-range field with a valid CRC: SpeedCommand stop_category 3.
  Bytes r = encode(header(kSc, 6, 26500, 0x1234), speed_command(0, 10));
  r[kHeaderBytes + 3] = 3;
  put_u32_le(&r[r.size() - 4], frame_crc(r.data(), r.size() - 4));
  safety(r);
  // 18...: the spec's vectors, verbatim.
  int frame = 17;
  for (const Committed& vec : kSpecVectors) {
    Bytes b;
    for (const char* h = vec.hex; h[0] != 0 && h[1] != 0; h += 2) {
      b.push_back(static_cast<std::uint8_t>(std::strtoul(std::string(h, 2).c_str(), nullptr, 16)));
    }
    const std::uint16_t ports[6] = {0, kRobotStatePort, kSpeedCommandPort, kHumanFramePort,
                                    kDiagnosticsPort, kRobotStatePort};  // ResetRequest: robot link
    pcap.record(udp_packet(kEphemeral, b.empty() || b[0] > 5 ? 1 : ports[b[0]], b));
    std::printf("vector %d %d %s\n", ++frame, b.empty() ? 0 : b[0], vec.name);
  }
  return 0;
}
