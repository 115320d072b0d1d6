// Steps 2 and 7 of the cycle at the wire boundary (docs/firmware.md, docs/protocol.md): the
// decoded PDUs of the protocol codecs (firmware/protocol) into the executive's inputs, and its
// SpeedCommand out. Decoding rounds in the safe direction already (radii up, speeds away from
// zero); here only capacities and mappings are checked. A frame the firmware cannot hold (more
// shapes or polytope vertices than kFwMaxHumanShapes / kFwMaxPolytopeVertices) is refused with
// Reject::Capacity: it never reaches the executive, whose vision watchdog then stops the robot.
#pragma once
#include <cstdint>

#include "firmware/io/inputs.hpp"
#include "firmware/protocol/human_frame.hpp"
#include "firmware/protocol/quantize.hpp"
#include "firmware/protocol/reset_request.hpp"
#include "firmware/protocol/robot_link.hpp"

namespace dz::fw {

// 64-bit monotonic extension of the header's wrapping 32-bit timestamp (forward steps < 2^31 us).
constexpr Micros unwrap_us(Micros prev, std::uint32_t ts) {
  return prev + static_cast<std::uint32_t>(ts - static_cast<std::uint32_t>(prev));
}

template <class S>
inline proto::Reject robot_from_wire(const proto::RobotStatePdu& p, std::uint32_t seq,
                                     Micros robot_time_us, RobotStateIn<S>& out) {
  if (p.joint_count < 1 || p.joint_count > kMaxJoints) return proto::Reject::FieldRange;
  RobotStateIn<S> r;
  r.rx = RxVerdict::Accepted;
  r.seq = seq;
  r.n_joints = p.joint_count;
  for (std::size_t i = 0; i < r.n_joints; ++i) {  // bound: kMaxJoints
    r.q[i] = proto::angle_from_wire<S>(p.q_urad[i]);
    r.qd_n[i] = proto::speed_from_wire<S>(p.qd_n_urad_s[i]);
  }
  r.controller = p.status == proto::ControllerStatus::Fault ? ControllerStatus::Fault
                 : p.status == proto::ControllerStatus::Running ? ControllerStatus::Ok
                                                                : ControllerStatus::Stopped;
  r.delta_applied = static_cast<S>(static_cast<double>(p.applied_delta) / double(proto::kDeltaOne));
  r.robot_time_us = robot_time_us;
  out = r;
  return proto::Reject::None;
}

template <class S>
inline proto::Reject vision_from_wire(const proto::HumanFramePdu& p, std::uint32_t seq,
                                      HumanFrameIn<S>& out) {
  if (p.shape_count > kFwMaxHumanShapes) return proto::Reject::Capacity;
  out.rx = RxVerdict::Accepted;
  out.seq = seq;
  out.latency_us = p.latency_us;
  out.status = p.sensor_status == proto::SensorStatus::Ok         ? SensorStatus::Ok
               : p.sensor_status == proto::SensorStatus::Degraded ? SensorStatus::Degraded
                                                                  : SensorStatus::Blind;
  out.n_shapes = 0;
  for (std::size_t k = 0; k < p.shape_count; ++k) {  // bound: kFwMaxHumanShapes
    const proto::ShapeWire& w = p.shapes[k];
    const std::size_t first = w.first_point, n = w.point_count;
    if (!proto::valid_point_count(w.kind, n) || first + n > p.point_count) return proto::Reject::BadShape;
    if (w.kind == proto::ShapeKind::Polytope && n > kFwMaxPolytopeVertices) return proto::Reject::Capacity;
    HumanShape<S>& h = out.shapes[k];
    auto pt = [&](std::size_t i) {
      const proto::PointWire& q = p.points[first + i];
      return Vec3<S>(proto::coord_from_wire<S>(q.x_um), proto::coord_from_wire<S>(q.y_um),
                     proto::coord_from_wire<S>(q.z_um));
    };
    h.person_id = w.person_id;
    h.part_id = w.body_part_id;
    h.r = proto::radius_from_wire<S>(w.radius_um);
    h.n_vertices = 0;
    switch (w.kind) {
      case proto::ShapeKind::Sphere: h.kind = HumanShapeKind::Sphere; h.a = h.b = pt(0); break;
      case proto::ShapeKind::Capsule: h.kind = HumanShapeKind::Capsule; h.a = pt(0); h.b = pt(1); break;
      case proto::ShapeKind::Polytope:
        h.kind = HumanShapeKind::Polytope;
        h.n_vertices = static_cast<std::uint8_t>(n);
        for (std::size_t i = 0; i < n; ++i) h.v[i] = pt(i);  // bound: kFwMaxPolytopeVertices
        break;
      default: return proto::Reject::BadShape;
    }
    out.n_shapes = k + 1;
  }
  return proto::Reject::None;
}

inline proto::SafetyState wire_state(std::uint8_t fw_state) {
  switch (fw_state) {
    case 3: return proto::SafetyState::Run;            // RUN
    case 4: return proto::SafetyState::SafeStop;       // PROTECTIVE_STOP
    case 5: return proto::SafetyState::Fault;          // FAULT
    default: return proto::SafetyState::Startup;       // BOOT, SELFTEST, WAIT_INPUTS
  }
}

// delta rounds DOWN on the wire; a stop carries its category, never delta > 0.
template <class S>
inline proto::SpeedCommandPdu command_to_wire(const SpeedCommandOut<S>& c) {
  proto::SpeedCommandPdu p;
  p.stop_request = c.stop_request ? 1 : 0;
  p.delta = c.stop_request ? std::uint16_t(0) : proto::delta_to_wire_down(c.delta);
  p.stop_category = c.stop_request && c.category != StopCategory::None
                        ? static_cast<std::uint8_t>(c.category) : std::uint8_t(0);
  p.safety_state = wire_state(c.safety_state);
  p.diagnostic_code = c.diag_code;
  p.echo_robot_sequence = c.echo_robot_seq;
  return p;
}

// A decoded ResetRequest (docs/protocol.md 6.2) as the cycle's reset request; the executive
// decides in FAULT whether nonce and token match (firmware/state/reset_token.hpp).
inline ResetRequestIn reset_from_wire(const proto::ResetRequestPdu& p) {
  ResetRequestIn r;
  r.present = true;
  r.nonce = p.nonce;
  r.token = p.token;
  return r;
}

}  // namespace dz::fw
