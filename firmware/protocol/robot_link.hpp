// Robot link PDUs (docs/protocol.md section 4): RobotState (robot controller -> safety) and
// SpeedCommand (safety -> robot controller), every 2 ms each way. Wire units throughout; the
// SI conversions with their directed rounding are in quantize.hpp.
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/codec.hpp"
#include "safety/core/capacities.hpp"

namespace dz::proto {

inline constexpr std::size_t kWireJoints = 7;  // slots on the wire, = kMaxJoints
static_assert(kWireJoints == kMaxJoints, "RobotState carries kMaxJoints slots");
inline constexpr std::int32_t kMaxAngleUrad = 64000000;     // kMaxJointAngle = 64 rad
inline constexpr std::int32_t kMaxSpeedUradS = 100000000;   // 100 rad/s
inline constexpr std::uint16_t kDeltaOne = 65535;           // delta = wire / 65535

enum class ControllerStatus : std::uint8_t {
  Running = 1,   // following its trajectory at the applied delta
  Holding = 2,   // standstill, drives powered
  Stopping = 3,  // braking (stop category 1 or 2 in progress)
  Stopped = 4,   // standstill, drives off or brakes engaged
  Fault = 5,     // controller fault
};

enum class SafetyState : std::uint8_t {
  Startup = 1,   // not yet monitoring (links not established): delta = 0, stop
  Run = 2,       // monitoring, delta from the danger-zone search
  Degraded = 3,  // monitoring with a reduced input (vision degraded): delta limited
  SafeStop = 4,  // stopped after a recoverable event: delta = 0, stop
  Fault = 5,     // latched fault, needs a reset: delta = 0, stop category 0 or 1
};

struct RobotStatePdu {
  static constexpr PduType kType = PduType::RobotState;
  std::uint8_t joint_count = 0;  // 1..7
  ControllerStatus status = ControllerStatus::Running;
  std::uint16_t applied_delta = 0;           // delta the controller applies, rounded up
  std::uint32_t echo_command_sequence = 0;   // sequence of the last SpeedCommand accepted
  std::int32_t q_urad[kWireJoints] = {};     // joint positions, 1 urad
  std::int32_t qd_n_urad_s[kWireJoints] = {};  // nominal velocities at delta = 1, 1 urad/s
};

struct SpeedCommandPdu {
  static constexpr PduType kType = PduType::SpeedCommand;
  std::uint16_t delta = 0;           // speed scaling, rounded down
  std::uint8_t stop_request = 1;     // 0 none, 1 stop
  std::uint8_t stop_category = 0;    // IEC 60204-1 stop category 0, 1 or 2
  SafetyState safety_state = SafetyState::Startup;
  std::uint8_t reserved = 0;
  std::uint16_t diagnostic_code = 0;     // diagnostics.hpp DiagCode, 0 = none
  std::uint32_t echo_robot_sequence = 0;  // sequence of the last RobotState accepted
};

constexpr bool valid_controller_status(std::uint8_t s) { return s >= 1 && s <= 5; }
constexpr bool valid_safety_state(std::uint8_t s) { return s >= 1 && s <= 5; }
constexpr bool in_abs_range(std::int32_t v, std::int32_t m) { return v >= -m && v <= m; }

inline std::size_t payload_size(const RobotStatePdu&) { return kRobotStatePayload; }
inline void write_payload(WireWriter& w, const RobotStatePdu& p) {
  w.u8(p.joint_count);
  w.u8(static_cast<std::uint8_t>(p.status));
  w.u16(p.applied_delta);
  w.u32(p.echo_command_sequence);
  for (std::size_t i = 0; i < kWireJoints; ++i) w.i32(p.q_urad[i]);       // bound: kWireJoints
  for (std::size_t i = 0; i < kWireJoints; ++i) w.i32(p.qd_n_urad_s[i]);  // bound: kWireJoints
}
inline Reject read_payload(WireReader& r, RobotStatePdu& p) {
  p.joint_count = r.u8();
  const std::uint8_t st = r.u8();
  if (!valid_controller_status(st)) return Reject::FieldRange;
  p.status = static_cast<ControllerStatus>(st);
  p.applied_delta = r.u16();
  p.echo_command_sequence = r.u32();
  for (std::size_t i = 0; i < kWireJoints; ++i) p.q_urad[i] = r.i32();       // bound: kWireJoints
  for (std::size_t i = 0; i < kWireJoints; ++i) p.qd_n_urad_s[i] = r.i32();  // bound: kWireJoints
  return Reject::None;
}
inline Reject validate(const RobotStatePdu& p) {
  if (p.joint_count < 1 || p.joint_count > kWireJoints) return Reject::FieldRange;
  if (!valid_controller_status(static_cast<std::uint8_t>(p.status))) return Reject::FieldRange;
  for (std::size_t i = 0; i < kWireJoints; ++i) {  // bound: kWireJoints
    if (i >= p.joint_count) {
      if (p.q_urad[i] != 0 || p.qd_n_urad_s[i] != 0) return Reject::Inconsistent;
      continue;
    }
    if (!in_abs_range(p.q_urad[i], kMaxAngleUrad)) return Reject::FieldRange;
    if (!in_abs_range(p.qd_n_urad_s[i], kMaxSpeedUradS)) return Reject::FieldRange;
  }
  return Reject::None;
}

inline std::size_t payload_size(const SpeedCommandPdu&) { return kSpeedCommandPayload; }
inline void write_payload(WireWriter& w, const SpeedCommandPdu& p) {
  w.u16(p.delta);
  w.u8(p.stop_request);
  w.u8(p.stop_category);
  w.u8(static_cast<std::uint8_t>(p.safety_state));
  w.u8(p.reserved);
  w.u16(p.diagnostic_code);
  w.u32(p.echo_robot_sequence);
}
inline Reject read_payload(WireReader& r, SpeedCommandPdu& p) {
  p.delta = r.u16();
  p.stop_request = r.u8();
  p.stop_category = r.u8();
  const std::uint8_t st = r.u8();
  if (!valid_safety_state(st)) return Reject::FieldRange;
  p.safety_state = static_cast<SafetyState>(st);
  p.reserved = r.u8();
  p.diagnostic_code = r.u16();
  p.echo_robot_sequence = r.u32();
  return Reject::None;
}
inline Reject validate(const SpeedCommandPdu& p) {
  if (p.stop_request > 1 || p.stop_category > 2) return Reject::FieldRange;
  if (!valid_safety_state(static_cast<std::uint8_t>(p.safety_state))) return Reject::FieldRange;
  if (p.reserved != 0) return Reject::Inconsistent;
  if (p.stop_request == 1 && p.delta != 0) return Reject::Inconsistent;  // a stop has delta = 0
  if (p.stop_request == 0 && p.stop_category != 0) return Reject::Inconsistent;
  return Reject::None;
}

}  // namespace dz::proto
