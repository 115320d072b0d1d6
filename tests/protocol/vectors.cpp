#include "tests/protocol/vectors.hpp"

#include <cstdio>

#include "firmware/state/reset_token.hpp"

namespace dz::proto::vectors {

namespace {
std::string joints(const std::int32_t* v, int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}
std::string rs_text(const Header& h, const RobotStatePdu& p) {
  return hdr_text(h) + "; joint_count " + std::to_string(p.joint_count) + ", status " +
         std::to_string(int(p.status)) + ", applied_delta " + std::to_string(p.applied_delta) +
         " (" + std::to_string(p.applied_delta / 65535.0) + "), echo_command_sequence " +
         std::to_string(p.echo_command_sequence) + "; q_urad " + joints(p.q_urad, p.joint_count) +
         "; qd_n_urad_s " + joints(p.qd_n_urad_s, p.joint_count);
}
std::string sc_text(const Header& h, const SpeedCommandPdu& p) {
  char code[8];
  std::snprintf(code, sizeof code, "0x%04x", p.diagnostic_code);
  return hdr_text(h) + "; delta " + std::to_string(p.delta) + " (" +
         std::to_string(p.delta / 65535.0) + "), stop_request " + std::to_string(p.stop_request) +
         ", stop_category " + std::to_string(p.stop_category) + ", safety_state " +
         std::to_string(int(p.safety_state)) + ", diagnostic_code " + code +
         ", echo_robot_sequence " + std::to_string(p.echo_robot_sequence);
}
}  // namespace

std::vector<Vector> robot_state_vectors() {
  std::vector<Vector> v;
  {  // 7 joints (Panda-like), running at full speed
    RobotStatePdu p;
    p.joint_count = 7;
    p.status = ControllerStatus::Running;
    p.applied_delta = 65535;
    p.echo_command_sequence = 41;
    const double q[7] = {0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398};
    const double qd[7] = {0.5, -0.25, 0.1, 1.0, -0.000001, 2.61, 0.0};
    for (int i = 0; i < 7; ++i) {
      angle_to_wire(q[i], &p.q_urad[i]);
      speed_to_wire(qd[i], &p.qd_n_urad_s[i]);
    }
    const Header h = hdr(0x0101, 42, 84000, 0x5A17);
    v.push_back({"RS-1: 7 joints, running, delta 1", rs_text(h, p), enc(h, p)});
  }
  {  // 6 joints at the range extremes, holding, delta 0
    RobotStatePdu p;
    p.joint_count = 6;
    p.status = ControllerStatus::Holding;
    p.applied_delta = 0;
    p.echo_command_sequence = 0;
    const std::int32_t q[6] = {64000000, -64000000, 1, -1, 0, 47123890};
    const std::int32_t qd[6] = {100000000, -100000000, 0, 1, -1, 0};
    for (int i = 0; i < 6; ++i) {
      p.q_urad[i] = q[i];
      p.qd_n_urad_s[i] = qd[i];
    }
    const Header h = hdr(0x0101, 1, 0, 0x0001);
    v.push_back({"RS-2: 6 joints at the range extremes, holding, delta 0", rs_text(h, p), enc(h, p)});
  }
  {  // 1 joint, fault, sequence and timestamp at the wrap
    RobotStatePdu p;
    p.joint_count = 1;
    p.status = ControllerStatus::Fault;
    p.applied_delta = 32768;
    p.echo_command_sequence = 0xFFFFFFFEu;
    p.q_urad[0] = -1570796;
    p.qd_n_urad_s[0] = 0;
    const Header h = hdr(0xFFFF, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFF);
    v.push_back({"RS-3: 1 joint, fault, sequence/timestamp at the wrap", rs_text(h, p), enc(h, p)});
  }
  return v;
}

std::vector<Vector> speed_command_vectors() {
  std::vector<Vector> v;
  auto mk = [&](const char* name, std::uint16_t d, int stop, int cat, SafetyState s, DiagCode c,
                std::uint32_t echo, const Header& h) {
    SpeedCommandPdu p;
    p.delta = d;
    p.stop_request = static_cast<std::uint8_t>(stop);
    p.stop_category = static_cast<std::uint8_t>(cat);
    p.safety_state = s;
    p.diagnostic_code = static_cast<std::uint16_t>(c);
    p.echo_robot_sequence = echo;
    v.push_back({name, sc_text(h, p), enc(h, p)});
  };
  mk("SC-1: run, delta = floor(0.5 * 65535)", delta_to_wire_down(0.5), 0, 0, SafetyState::Run,
     DiagCode::None, 42, hdr(0x0201, 42, 84010, 0x3C5D));
  mk("SC-2: safe stop, category 1, vision link timeout", 0, 1, 1, SafetyState::SafeStop,
     DiagCode::VisionLinkTimeout, 1000, hdr(0x0201, 1000, 2000000, 0x3C5D));
  mk("SC-3: fault, stop category 0, internal mismatch", 0, 1, 0, SafetyState::Fault,
     DiagCode::InternalMismatch, 0xFFFFFFFFu, hdr(0x0201, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFF));
  mk("SC-4: degraded, delta 1, no stop", 65535, 0, 0, SafetyState::Degraded,
     DiagCode::VisionDegraded, 7, hdr(0x0201, 8, 16000, 0x0001));
  return v;
}

std::vector<Vector> human_frame_vectors() {
  std::vector<Vector> v;
  auto text = [](const Header& h, const HumanFramePdu& f) {
    std::string s = hdr_text(h) + "; latency_us " + std::to_string(f.latency_us) +
                    ", sensor_status " + std::to_string(int(f.sensor_status)) + ", shape_count " +
                    std::to_string(f.shape_count);
    for (int i = 0; i < f.shape_count; ++i) {
      const ShapeWire& sh = f.shapes[i];
      s += "; shape " + std::to_string(i) + ": kind " + std::to_string(int(sh.kind)) +
           ", person " + std::to_string(sh.person_id) + ", part " +
           std::to_string(sh.body_part_id) + ", radius_um " + std::to_string(sh.radius_um) +
           ", points_um";
      for (int k = 0; k < sh.point_count; ++k) {
        const PointWire& p = f.points[sh.first_point + k];
        s += " (" + std::to_string(p.x_um) + ", " + std::to_string(p.y_um) + ", " +
             std::to_string(p.z_um) + ")";
      }
    }
    return s;
  };
  auto f = std::make_unique<HumanFramePdu>();
  {  // one head sphere
    *f = HumanFramePdu{};
    f->sensor_status = SensorStatus::Ok;
    latency_to_wire(0.0125, &f->latency_us);
    const double c[1][3] = {{0.85, -0.2, 1.65}};
    add_shape(*f, ShapeKind::Sphere, 1, 1, c, 1, 0.12);
    const Header h = hdr(0x0301, 900, 30000000, 0x7E01);
    v.push_back({"HF-1: ok, one head sphere", text(h, *f), enc(h, *f)});
  }
  {  // sphere, capsule forearm, tetrahedron (hand), degraded
    *f = HumanFramePdu{};
    f->sensor_status = SensorStatus::Degraded;
    latency_to_wire(0.033, &f->latency_us);
    const double c[1][3] = {{1.2, 0.3, 1.1}};
    add_shape(*f, ShapeKind::Sphere, 2, 2, c, 1, 0.2);
    const double cap[2][3] = {{0.9, 0.1, 1.2}, {0.65, 0.05, 1.15}};
    add_shape(*f, ShapeKind::Capsule, 2, 7, cap, 2, 0.05);
    const double tet[4][3] = {{0.6, 0.0, 1.1}, {0.55, 0.05, 1.1}, {0.58, -0.04, 1.15},
                              {0.57, 0.0, 1.05}};
    add_shape(*f, ShapeKind::Polytope, 2, 8, tet, 4, 0.0);
    const Header h = hdr(0x0301, 901, 30033333, 0x7E01);
    v.push_back({"HF-2: degraded, sphere + capsule + polytope", text(h, *f), enc(h, *f)});
  }
  {  // blind: no shapes
    *f = HumanFramePdu{};
    f->sensor_status = SensorStatus::Blind;
    f->latency_us = kMaxLatencyUs;
    const Header h = hdr(0x0301, 1, 5, 0x0002);
    v.push_back({"HF-3: blind, no shapes, latency at its maximum", text(h, *f), enc(h, *f)});
  }
  {  // coordinate and radius extremes
    *f = HumanFramePdu{};
    f->sensor_status = SensorStatus::Ok;
    f->shape_count = 1;
    f->point_count = 2;
    f->shapes[0] = ShapeWire{ShapeKind::Capsule, 255, 255, 2, kMaxRadiusUm, 0};
    f->points[0] = PointWire{kMaxCoordUm, -kMaxCoordUm, kMaxCoordUm};
    f->points[1] = PointWire{-kMaxCoordUm, kMaxCoordUm, -kMaxCoordUm};
    const Header h = hdr(0x0301, 2, 33333, 0x0002);
    v.push_back({"HF-4: capsule at the coordinate and radius extremes", text(h, *f), enc(h, *f)});
  }
  return v;
}

std::vector<Vector> diagnostics_vectors() {
  std::vector<Vector> v;
  auto text = [](const Header& h, const DiagnosticsPdu& d) {
    std::string s = hdr_text(h) + "; safety_state " + std::to_string(int(d.safety_state)) +
                    ", last_diagnostic_code " + std::to_string(d.last_diagnostic_code) +
                    ", cycles " + std::to_string(d.cycles) + ", state_changes " +
                    std::to_string(d.state_changes) + ", monitor_trips " +
                    std::to_string(d.monitor_trips) + ", cycle_time_worst_ns " +
                    std::to_string(d.cycle_time_worst_ns) + ", cycle_time_typical_ns " +
                    std::to_string(d.cycle_time_typical_ns);
    for (int l = 0; l < 2; ++l) {
      s += "; link " + std::to_string(l) + ": lost " + std::to_string(d.links[l].lost) +
           ", watchdog_expiries " + std::to_string(d.links[l].watchdog_expiries) +
           ", non-zero counters {";
      bool first = true;
      for (int i = 0; i < 32; ++i) {
        if (d.links[l].counters[i] == 0) continue;
        s += (first ? "" : ", ") + std::string("[") + std::to_string(i) + "] " +
             std::to_string(d.links[l].counters[i]);
        first = false;
      }
      s += "}";
    }
    return s + "; reset_nonce " + std::to_string(d.reset_nonce);
  };
  {
    DiagnosticsPdu d;
    const Header h = hdr(0x0401, 1, 1000, 0x3C5D);
    v.push_back({"DG-1: start-up, all counters zero", text(h, d), enc(h, d)});
  }
  {
    DiagnosticsPdu d;
    d.safety_state = SafetyState::Run;
    d.cycles = 500000;
    d.state_changes = 3;
    d.monitor_trips = 1;
    d.cycle_time_worst_ns = 612000;
    d.cycle_time_typical_ns = 180500;
    d.links[0].counters[0] = 499990;
    d.links[0].counters[static_cast<int>(Reject::CrcMismatch)] = 4;
    d.links[0].counters[static_cast<int>(Reject::Repeated)] = 2;
    d.links[0].lost = 6;
    d.links[1].counters[0] = 30000;
    d.links[1].counters[static_cast<int>(Reject::Delay)] = 1;
    d.links[1].watchdog_expiries = 1;
    d.last_diagnostic_code = static_cast<std::uint16_t>(DiagCode::VisionLinkTimeout);
    const Header h = hdr(0x0401, 1000, 1000000000, 0x3C5D);
    v.push_back({"DG-2: running, a few rejects", text(h, d), enc(h, d)});
  }
  {
    DiagnosticsPdu d;
    d.safety_state = SafetyState::Fault;
    d.last_diagnostic_code = 0xFFFF;
    d.cycles = d.state_changes = d.monitor_trips = 0xFFFFFFFFu;
    d.cycle_time_worst_ns = d.cycle_time_typical_ns = 0xFFFFFFFFu;
    for (auto& l : d.links) {
      l.lost = l.watchdog_expiries = 0xFFFFFFFFu;
      for (auto& c : l.counters) c = 0xFFFFFFFFu;
    }
    d.reset_nonce = 0xFFFFFFFFu;
    const Header h = hdr(0x0401, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFF);
    v.push_back({"DG-3: fault, every counter saturated", text(h, d), enc(h, d)});
  }
  return v;
}

// The token is reset_token(config_crc, nonce) of firmware/state/reset_token.hpp (docs/firmware.md
// "Authenticated reset"); the config CRC is the requester's knowledge, never on the wire.
std::vector<Vector> reset_request_vectors() {
  std::vector<Vector> v;
  auto mk = [&v](const char* name, const Header& h, std::uint32_t config_crc, std::uint32_t nonce,
                 std::uint16_t requester) {
    ResetRequestPdu p;
    p.nonce = nonce;
    p.token = fw::reset_token(config_crc, nonce);
    p.requester_id = requester;
    char tok[64];
    std::snprintf(tok, sizeof tok, "0x%08x (config_crc 0x%08x)", p.token, config_crc);
    v.push_back({name,
                 hdr_text(h) + "; nonce " + std::to_string(p.nonce) + ", token " + tok +
                     ", requester_id " + std::to_string(p.requester_id),
                 enc(h, p)});
  };
  mk("RR-1: reset of cell 1, requester 1", hdr(0x0501, 1, 7000000, 0x2B11), 0x1D5A6C3Eu, 0x6B8B4567u, 1);
  mk("RR-2: second attempt, the next nonce", hdr(0x0501, 2, 7250000, 0x2B11), 0x1D5A6C3Eu,
     fw::next_nonce(0x6B8B4567u, 3500), 1);
  mk("RR-3: sequence/timestamp at the wrap, extreme fields", hdr(0x0501, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFF),
     0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFF);
  return v;
}

}  // namespace dz::proto::vectors
