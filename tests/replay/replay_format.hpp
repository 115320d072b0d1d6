// Firmware replays (docs/firmware-replay.md): the per-cycle inputs of the executive's step(fw, cfg,
// in, now, last_cycle_us), recorded on the host (`dzfw --record`, `dzfw-replay generate`) into a
// compact, versioned binary file with a CRC per record, and replayed by the target image
// dz_fw_replay (hal/target/fw_replay.cpp) and by the host float build (`dzfw-replay run`). Each
// cycle record also carries the recorder's outputs of that cycle, so that both replays are
// compared field by field, bit for bit. Same framing as the certification vectors
// (tests/vectors/vector_format.hpp). Target-safe: no heap, fixed capacities, every decode step
// bounds-checked.
//
// File:   header (16 bytes), the configuration record, then `count` cycle records.
//   header: magic u32 'DZFR' (replay) or 'DZFO' (outputs of a replay), version u32
//           (kReplayFormatVersion), count u32, crc32c u32 of the first 12 bytes.
//   record: length u32 (payload bytes, <= kMaxReplayRecordBytes), payload, crc32c u32 of it.
// An outputs file has no configuration record. Integers little-endian (u64 = low u32, high u32),
// floats as their IEEE-754 binary32 bits.
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/config/config.hpp"
#include "firmware/executive/executive.hpp"
#include "tests/vectors/vector_format.hpp"

namespace dz::replay {

using vec::Reader;
using vec::Writer;

inline constexpr std::uint32_t kMagicReplay = 0x52465A44u;   // "DZFR" little-endian
inline constexpr std::uint32_t kMagicOutputs = 0x4F465A44u;  // "DZFO"
inline constexpr std::uint32_t kReplayFormatVersion = 2u;  // 2: CRC reject-rate fields
inline constexpr std::size_t kHeaderBytes = vec::kHeaderBytes;
// A cycle at the firmware's capacities: 32 polytopes of 16 vertices, ~8 KiB.
inline constexpr std::size_t kMaxReplayRecordBytes = 16u * 1024u;
inline constexpr std::uint32_t kMaxCyclesPerFile = 10000000u;  // 5.5 h at 2 ms

using Cfg = fw::FwConfig<float>;
using In = fw::CycleInputs<float>;

// What one cycle produced: step()'s outputs plus two internal values of FwState that every
// output depends on (channel 1's delta and the human margin), compared bit for bit.
struct CycleOutputs {
  std::uint32_t index{0};
  std::uint32_t state{0}, previous{0}, state_changed{0}, causes{0}, fault{0}, diag_due{0};
  std::uint32_t nonce{0};
  float delta{0};
  std::uint32_t stop_request{0}, category{0}, safety_state{0}, diag_code{0}, echo_robot_seq{0};
  float delta1{0};
  float margin{0};
  // Target measurements (not compared): instructions of step() (SysTick under -icount
  // shift=0, 40 per tick) and the stack high-water mark of the cycle.
  std::uint32_t instructions{0};
  std::uint32_t stack_bytes{0};
};

inline CycleOutputs outputs_of(std::uint32_t index, const fw::FwOutputs<float>& o,
                               const fw::FwState<float>& f) {
  CycleOutputs c;
  c.index = index;
  c.state = static_cast<std::uint32_t>(o.state);
  c.previous = static_cast<std::uint32_t>(o.previous);
  c.state_changed = o.state_changed ? 1u : 0u;
  c.causes = o.causes;
  c.fault = static_cast<std::uint32_t>(o.fault);
  c.diag_due = o.diag_due ? 1u : 0u;
  c.nonce = o.nonce;
  c.delta = o.cmd.delta;
  c.stop_request = o.cmd.stop_request ? 1u : 0u;
  c.category = static_cast<std::uint32_t>(o.cmd.category);
  c.safety_state = o.cmd.safety_state;
  c.diag_code = o.cmd.diag_code;
  c.echo_robot_seq = o.cmd.echo_robot_seq;
  c.delta1 = f.delta1;
  c.margin = f.margin;
  return c;
}

inline bool parity_equal(const CycleOutputs& a, const CycleOutputs& b) {
  return a.index == b.index && a.state == b.state && a.previous == b.previous &&
         a.state_changed == b.state_changed && a.causes == b.causes && a.fault == b.fault &&
         a.diag_due == b.diag_due && a.nonce == b.nonce && vec::same_bits(a.delta, b.delta) &&
         a.stop_request == b.stop_request && a.category == b.category &&
         a.safety_state == b.safety_state && a.diag_code == b.diag_code &&
         a.echo_robot_seq == b.echo_robot_seq && vec::same_bits(a.delta1, b.delta1) &&
         vec::same_bits(a.margin, b.margin);
}

// ---- header (the vector format's, with this format's version and count limit) ------------
inline void write_header(std::uint8_t (&h)[kHeaderBytes], std::uint32_t magic, std::uint32_t count) {
  vec::write_header(h, magic, count, kReplayFormatVersion);
}
inline bool read_header(const std::uint8_t (&h)[kHeaderBytes], std::uint32_t magic, std::uint32_t& count) {
  return vec::read_header(h, magic, count, kReplayFormatVersion, kMaxCyclesPerFile);
}

// ---- scalar helpers -------------------------------------------------------------------------
inline void put_u64(Writer& w, std::uint64_t v) {
  w.u32(static_cast<std::uint32_t>(v));
  w.u32(static_cast<std::uint32_t>(v >> 32));
}
inline std::uint64_t get_u64(Reader& r) {
  const std::uint64_t lo = r.u32();
  return lo | (std::uint64_t(r.u32()) << 32);
}
inline void put_vec3(Writer& w, const Vec3<float>& v) { w.f32(v[0]); w.f32(v[1]); w.f32(v[2]); }
inline Vec3<float> get_vec3(Reader& r) {
  const float x = r.f32(), y = r.f32(), z = r.f32();
  return Vec3<float>(x, y, z);
}
inline void put_row(Writer& w, const DhRow<float>& d) { w.f32(d.d); w.f32(d.a); w.f32(d.alpha); w.f32(d.theta_offset); }
inline void get_row(Reader& r, DhRow<float>& d) { d.d = r.f32(); d.a = r.f32(); d.alpha = r.f32(); d.theta_offset = r.f32(); }
// An enum stored as u32, refused above its largest value.
template <class E>
inline E get_enum(Reader& r, std::uint32_t max) {
  const std::uint32_t v = r.u32();
  if (v > max) r.fail();
  return static_cast<E>(v <= max ? v : 0u);
}

// ---- configuration record (every field of config_crc, in its order, then crc) ---------------
inline bool encode_config(const Cfg& c, Writer& w) {
  w.u32(c.version);
  w.u32(static_cast<std::uint32_t>(c.chain.convention));
  w.u32(static_cast<std::uint32_t>(c.chain.n_joints));
  for (std::size_t i = 0; i < kMaxJoints; ++i) {  // bound: kMaxJoints
    put_row(w, c.chain.row[i]);
    w.f32(c.chain.q_min[i]); w.f32(c.chain.q_max[i]); w.f32(c.chain.qd_max[i]); w.f32(c.chain.qdd_max[i]);
  }
  w.u32(c.chain.has_flange ? 1u : 0u);
  put_row(w, c.chain.flange);
  w.f32s(c.chain.clearance, kMaxJoints + 1);
  const BrakingPolicy<float>& b = c.safety.braking;
  w.u32(static_cast<std::uint32_t>(b.mode)); w.f32(b.Tb); w.f32(b.Tr); w.u32(static_cast<std::uint32_t>(b.n_joints));
  w.f32s(b.qdd_max, kMaxJoints);
  w.u32(static_cast<std::uint32_t>(c.safety.margin.policy));
  w.f32(c.safety.margin.C); w.f32(c.safety.margin.Z_d); w.f32(c.safety.margin.Z_r);
  w.f32(c.safety.control_period);
  w.f32(c.search_tolerance);
  w.f32(c.channel2.agree_band); w.f32(c.channel2.fk_tol);
  w.f32(c.vision_margin.degraded_extra); w.f32(c.vision_margin.degraded_age_factor);
  put_u64(w, c.period_us); put_u64(w, c.cycle_budget_us); put_u64(w, c.vision_max_age_us);
  put_u64(w, c.robot_watchdog_us); w.u32(c.max_robot_gap); w.u32(c.max_vision_gap);
  for (std::size_t i = 0; i < fw::kStopCauseCount; ++i) put_u64(w, c.hold_us[i]);  // bound: kStopCauseCount
  w.f32s(c.obey_tol, kMaxJoints);
  w.u32(c.obey_trip_cycles); w.u32(c.actual_zone_trip_cycles); w.f32(c.standstill_tol);
  put_u64(w, c.stop_escalation_us); w.u32(c.diag_period_cycles);
  w.u32(c.crc_reject_limit); put_u64(w, c.crc_window_us);
  w.u32(c.cap_shapes); w.u32(c.cap_vertices);
  w.u32(c.crc);
  return w.ok();
}

// The decoded table is not validated here: a replay of a bad table must reach the firmware's
// SELFTEST (which refuses it) exactly as the recorder's did.
inline bool decode_config(Reader& r, Cfg& c) {
  c.version = r.u32();
  c.chain.convention = get_enum<DhConvention>(r, 1);
  c.chain.n_joints = r.u32();
  for (std::size_t i = 0; i < kMaxJoints; ++i) {  // bound: kMaxJoints
    get_row(r, c.chain.row[i]);
    c.chain.q_min[i] = r.f32(); c.chain.q_max[i] = r.f32(); c.chain.qd_max[i] = r.f32(); c.chain.qdd_max[i] = r.f32();
  }
  c.chain.has_flange = r.u32() != 0;
  get_row(r, c.chain.flange);
  r.f32s(c.chain.clearance, kMaxJoints + 1);
  BrakingPolicy<float>& b = c.safety.braking;
  b.mode = get_enum<BrakingPolicy<float>::Mode>(r, 1);
  b.Tb = r.f32(); b.Tr = r.f32(); b.n_joints = r.u32();
  r.f32s(b.qdd_max, kMaxJoints);
  c.safety.margin.policy = get_enum<MarginPolicy>(r, 1);
  c.safety.margin.C = r.f32(); c.safety.margin.Z_d = r.f32(); c.safety.margin.Z_r = r.f32();
  c.safety.control_period = r.f32();
  c.search_tolerance = r.f32();
  c.channel2.agree_band = r.f32(); c.channel2.fk_tol = r.f32();
  c.vision_margin.degraded_extra = r.f32(); c.vision_margin.degraded_age_factor = r.f32();
  c.period_us = get_u64(r); c.cycle_budget_us = get_u64(r); c.vision_max_age_us = get_u64(r);
  c.robot_watchdog_us = get_u64(r); c.max_robot_gap = r.u32(); c.max_vision_gap = r.u32();
  for (std::size_t i = 0; i < fw::kStopCauseCount; ++i) c.hold_us[i] = get_u64(r);  // bound: kStopCauseCount
  r.f32s(c.obey_tol, kMaxJoints);
  c.obey_trip_cycles = r.u32(); c.actual_zone_trip_cycles = r.u32(); c.standstill_tol = r.f32();
  c.stop_escalation_us = get_u64(r); c.diag_period_cycles = r.u32();
  c.crc_reject_limit = r.u32(); c.crc_window_us = get_u64(r);
  c.cap_shapes = r.u32(); c.cap_vertices = r.u32();
  c.crc = r.u32();
  return r.ok() && r.at_end();
}

// ---- cycle record ---------------------------------------------------------------------------
inline void put_outputs(Writer& w, const CycleOutputs& o) {
  w.u32(o.state); w.u32(o.previous); w.u32(o.state_changed); w.u32(o.causes); w.u32(o.fault);
  w.u32(o.diag_due); w.u32(o.nonce); w.f32(o.delta); w.u32(o.stop_request); w.u32(o.category);
  w.u32(o.safety_state); w.u32(o.diag_code); w.u32(o.echo_robot_seq); w.f32(o.delta1); w.f32(o.margin);
}
inline void get_outputs(Reader& r, CycleOutputs& o) {
  o.state = r.u32(); o.previous = r.u32(); o.state_changed = r.u32(); o.causes = r.u32(); o.fault = r.u32();
  o.diag_due = r.u32(); o.nonce = r.u32(); o.delta = r.f32(); o.stop_request = r.u32(); o.category = r.u32();
  o.safety_state = r.u32(); o.diag_code = r.u32(); o.echo_robot_seq = r.u32(); o.delta1 = r.f32(); o.margin = r.f32();
}

inline void put_shape(Writer& w, const fw::HumanShape<float>& h) {
  w.u32(static_cast<std::uint32_t>(h.kind));
  put_vec3(w, h.a);
  put_vec3(w, h.b);
  w.f32(h.r);
  w.u32(h.n_vertices);
  for (std::size_t i = 0; i < h.n_vertices && i < fw::kFwMaxPolytopeVertices; ++i) put_vec3(w, h.v[i]);  // bound: kFwMaxPolytopeVertices
  w.u32(h.person_id);
  w.u32(h.part_id);
}
inline void get_shape(Reader& r, fw::HumanShape<float>& h) {
  h.kind = get_enum<fw::HumanShapeKind>(r, 2);
  h.a = get_vec3(r);
  h.b = get_vec3(r);
  h.r = r.f32();
  const std::uint32_t n = r.u32();
  if (n > fw::kFwMaxPolytopeVertices) { r.fail(); return; }
  h.n_vertices = static_cast<std::uint8_t>(n);
  for (std::size_t i = 0; i < fw::kFwMaxPolytopeVertices; ++i)  // bound: kFwMaxPolytopeVertices
    h.v[i] = i < n ? get_vec3(r) : Vec3<float>::Zero();
  h.person_id = static_cast<std::uint8_t>(r.u32());
  h.part_id = static_cast<std::uint8_t>(r.u32());
}

// Payload of a cycle record: index, now, last_cycle_us, the robot, vision and reset inputs, then
// the recorder's outputs. The vision shapes are stored only when the frame was accepted (the
// executive reads nothing else of a frame that was not).
inline bool encode_cycle(std::uint32_t index, const In& in, fw::Micros now, fw::Micros last_cycle_us,
                         const CycleOutputs& expected, Writer& w) {
  const fw::RobotStateIn<float>& ro = in.robot;
  const fw::HumanFrameIn<float>& vi = in.vision;
  if (ro.n_joints > kMaxJoints || vi.n_shapes > fw::kFwMaxHumanShapes) return false;
  w.u32(index);
  put_u64(w, now);
  put_u64(w, last_cycle_us);
  w.u32(static_cast<std::uint32_t>(ro.rx)); w.u32(ro.reject_reason); w.u32(ro.seq); w.u32(ro.resync ? 1u : 0u);
  w.u32(ro.crc_rejects);
  w.u32(static_cast<std::uint32_t>(ro.n_joints));
  w.f32s(ro.q, kMaxJoints);
  w.f32s(ro.qd_n, kMaxJoints);
  w.u32(static_cast<std::uint32_t>(ro.controller));
  w.f32(ro.delta_applied);
  put_u64(w, ro.robot_time_us);
  const bool shapes = vi.rx == fw::RxVerdict::Accepted;
  w.u32(static_cast<std::uint32_t>(vi.rx)); w.u32(vi.reject_reason); w.u32(vi.seq); w.u32(vi.resync ? 1u : 0u);
  w.u32(vi.crc_rejects);
  put_u64(w, vi.latency_us);
  w.u32(static_cast<std::uint32_t>(vi.status));
  w.u32(shapes ? static_cast<std::uint32_t>(vi.n_shapes) : 0u);
  for (std::size_t k = 0; shapes && k < vi.n_shapes; ++k) put_shape(w, vi.shapes[k]);  // bound: kFwMaxHumanShapes
  w.u32(in.reset.present ? 1u : 0u); w.u32(in.reset.nonce); w.u32(in.reset.token);
  put_outputs(w, expected);
  return w.ok();
}

inline bool decode_cycle(Reader& r, In& in, fw::Micros& now, fw::Micros& last_cycle_us,
                         CycleOutputs& expected) {
  expected.index = r.u32();
  now = get_u64(r);
  last_cycle_us = get_u64(r);
  fw::RobotStateIn<float>& ro = in.robot;
  ro.rx = get_enum<fw::RxVerdict>(r, 2);
  ro.reject_reason = static_cast<std::uint8_t>(r.u32());
  ro.seq = r.u32();
  ro.resync = r.u32() != 0;
  ro.crc_rejects = static_cast<std::uint8_t>(r.u32());
  ro.n_joints = r.u32();
  if (ro.n_joints > kMaxJoints) r.fail();
  r.f32s(ro.q, kMaxJoints);
  r.f32s(ro.qd_n, kMaxJoints);
  ro.controller = get_enum<fw::ControllerStatus>(r, 2);
  ro.delta_applied = r.f32();
  ro.robot_time_us = get_u64(r);
  fw::HumanFrameIn<float>& vi = in.vision;
  vi.rx = get_enum<fw::RxVerdict>(r, 2);
  vi.reject_reason = static_cast<std::uint8_t>(r.u32());
  vi.seq = r.u32();
  vi.resync = r.u32() != 0;
  vi.crc_rejects = static_cast<std::uint8_t>(r.u32());
  vi.latency_us = get_u64(r);
  vi.status = get_enum<fw::SensorStatus>(r, 2);
  const std::uint32_t n = r.u32();
  if (n > fw::kFwMaxHumanShapes) { r.fail(); return false; }
  vi.n_shapes = n;
  for (std::size_t k = 0; k < n; ++k) get_shape(r, vi.shapes[k]);  // bound: kFwMaxHumanShapes
  in.reset.present = r.u32() != 0;
  in.reset.nonce = r.u32();
  in.reset.token = r.u32();
  get_outputs(r, expected);
  return r.ok() && r.at_end();
}

// Payload of an outputs record: the outputs (with index), then the target measurements.
inline bool encode_result(const CycleOutputs& o, Writer& w) {
  w.u32(o.index);
  put_outputs(w, o);
  w.u32(o.instructions);
  w.u32(o.stack_bytes);
  return w.ok();
}
inline bool decode_result(Reader& r, CycleOutputs& o) {
  o.index = r.u32();
  get_outputs(r, o);
  o.instructions = r.u32();
  o.stack_bytes = r.u32();
  return r.ok() && r.at_end();
}

// Frames a payload already written at buf + 4 (n bytes): length before, CRC-32C after.
// Returns the record's total size (n + 8).
inline std::size_t frame_record(std::uint8_t* buf, std::size_t n) {
  const std::uint32_t crc = proto::crc32c(buf + 4, n);
  for (std::size_t b = 0; b < 4; ++b) {  // bound: 4 bytes
    buf[b] = static_cast<std::uint8_t>(n >> (8 * b));
    buf[4 + n + b] = static_cast<std::uint8_t>(crc >> (8 * b));
  }
  return n + 8;
}

}  // namespace dz::replay
