// Vision link PDU (docs/protocol.md section 5): HumanFrame, vision unit -> safety, 30 Hz.
// The frame sequence number is the black-channel sequence (one PDU per captured frame).
// Shapes are in the robot base frame, in micrometres; every shape's radius already includes
// the encoder's outward rounding (quantize.hpp), so the decoded set contains the sent one.
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/codec.hpp"
#include "safety/core/capacities.hpp"

namespace dz::proto {

inline constexpr std::int32_t kMaxCoordUm = 8000000;     // kMaxCoordinate = 8 m
inline constexpr std::uint32_t kMaxRadiusUm = 2000000;   // kMaxShapeRadius = 2 m
inline constexpr std::uint32_t kMaxLatencyUs = 1000000;  // 1 s
static_assert(kMaxPolytopeVertices <= 255, "point_count is one byte");

enum class SensorStatus : std::uint8_t { Ok = 0, Degraded = 1, Blind = 2 };
enum class ShapeKind : std::uint8_t { Sphere = 1, Capsule = 2, Polytope = 3 };

struct PointWire {
  std::int32_t x_um = 0, y_um = 0, z_um = 0;
};

struct ShapeWire {
  ShapeKind kind = ShapeKind::Sphere;
  std::uint8_t person_id = 0;
  std::uint8_t body_part_id = 0;
  std::uint8_t point_count = 1;   // sphere 1 (centre), capsule 2 (ends), polytope 1..128
  std::uint32_t radius_um = 0;    // sphere/capsule radius, polytope inflation (may be 0)
  std::uint16_t first_point = 0;  // index into HumanFramePdu::points (contiguous, in order)
};

struct HumanFramePdu {
  static constexpr PduType kType = PduType::HumanFrame;
  std::uint32_t latency_us = 0;  // capture-to-send latency, rounded up
  SensorStatus sensor_status = SensorStatus::Blind;
  std::uint8_t reserved = 0;
  std::uint16_t shape_count = 0;
  std::uint16_t point_count = 0;  // total points of all shapes (not on the wire: implied)
  ShapeWire shapes[kMaxShapes];
  PointWire points[kMaxHumanFramePoints];
};

constexpr bool in_range(const PointWire& p) {
  return p.x_um >= -kMaxCoordUm && p.x_um <= kMaxCoordUm && p.y_um >= -kMaxCoordUm &&
         p.y_um <= kMaxCoordUm && p.z_um >= -kMaxCoordUm && p.z_um <= kMaxCoordUm;
}

constexpr bool valid_point_count(ShapeKind k, std::size_t n) {
  switch (k) {
    case ShapeKind::Sphere: return n == 1;
    case ShapeKind::Capsule: return n == 2;
    case ShapeKind::Polytope: return n >= 1 && n <= kMaxPolytopeVertices;
  }
  return false;
}

inline std::size_t payload_size(const HumanFramePdu& p) {
  return kHumanFrameFixedPayload + kShapeRecordBytes * p.shape_count +
         kPointBytes * p.point_count;
}

inline void write_payload(WireWriter& w, const HumanFramePdu& p) {
  w.u32(p.latency_us);
  w.u8(static_cast<std::uint8_t>(p.sensor_status));
  w.u8(p.reserved);
  w.u16(p.shape_count);
  const std::size_t ns = p.shape_count <= kMaxShapes ? p.shape_count : 0;
  for (std::size_t s = 0; s < ns; ++s) {  // bound: kMaxShapes
    const ShapeWire& sh = p.shapes[s];
    w.u8(static_cast<std::uint8_t>(sh.kind));
    w.u8(sh.person_id);
    w.u8(sh.body_part_id);
    w.u8(sh.point_count);
    w.u32(sh.radius_um);
    for (std::size_t k = 0; k < sh.point_count; ++k) {  // bound: 255 (u8), validate: <= 128
      const std::size_t i = sh.first_point + k;
      if (i >= kMaxHumanFramePoints) return;  // validate() refused this already
      w.i32(p.points[i].x_um);
      w.i32(p.points[i].y_um);
      w.i32(p.points[i].z_um);
    }
  }
}

inline Reject read_payload(WireReader& r, HumanFramePdu& p) {
  p.latency_us = r.u32();
  const std::uint8_t st = r.u8();
  if (st > 2) return Reject::FieldRange;
  p.sensor_status = static_cast<SensorStatus>(st);
  p.reserved = r.u8();
  p.shape_count = r.u16();
  p.point_count = 0;
  if (p.shape_count > kMaxShapes) return Reject::Capacity;
  for (std::size_t s = 0; s < p.shape_count; ++s) {  // bound: kMaxShapes
    ShapeWire& sh = p.shapes[s];
    const std::uint8_t kind = r.u8();
    if (kind < 1 || kind > 3) return r.ok ? Reject::BadShape : Reject::LengthMismatch;
    sh.kind = static_cast<ShapeKind>(kind);
    sh.person_id = r.u8();
    sh.body_part_id = r.u8();
    sh.point_count = r.u8();
    sh.radius_um = r.u32();
    if (!r.ok) return Reject::LengthMismatch;
    if (!valid_point_count(sh.kind, sh.point_count)) return Reject::BadShape;
    if (p.point_count + sh.point_count > kMaxHumanFramePoints) return Reject::Capacity;
    sh.first_point = p.point_count;
    for (std::size_t k = 0; k < sh.point_count; ++k) {  // bound: kMaxPolytopeVertices
      PointWire& pt = p.points[p.point_count++];
      pt.x_um = r.i32();
      pt.y_um = r.i32();
      pt.z_um = r.i32();
    }
    if (!r.ok) return Reject::LengthMismatch;
  }
  return Reject::None;
}

inline Reject validate(const HumanFramePdu& p) {
  if (p.latency_us > kMaxLatencyUs) return Reject::FieldRange;
  if (static_cast<std::uint8_t>(p.sensor_status) > 2) return Reject::FieldRange;
  if (p.reserved != 0) return Reject::Inconsistent;
  if (p.shape_count > kMaxShapes || p.point_count > kMaxHumanFramePoints) return Reject::Capacity;
  std::size_t next = 0;
  std::size_t polytope_vertices = 0;
  for (std::size_t s = 0; s < p.shape_count; ++s) {  // bound: kMaxShapes
    const ShapeWire& sh = p.shapes[s];
    const auto kind = static_cast<std::uint8_t>(sh.kind);
    if (kind < 1 || kind > 3 || !valid_point_count(sh.kind, sh.point_count)) return Reject::BadShape;
    if (sh.first_point != next) return Reject::Inconsistent;  // contiguous, in order
    next += sh.point_count;
    if (next > p.point_count) return Reject::Inconsistent;
    if (sh.kind == ShapeKind::Polytope) polytope_vertices += sh.point_count;
    if (polytope_vertices > kMaxObstacleVertices) return Reject::Capacity;
    if (sh.radius_um > kMaxRadiusUm) return Reject::FieldRange;
    for (std::size_t k = 0; k < sh.point_count; ++k) {  // bound: kMaxPolytopeVertices
      const PointWire& pt = p.points[sh.first_point + k];
      if (!in_range(pt)) return Reject::FieldRange;
    }
  }
  if (next != p.point_count) return Reject::Inconsistent;
  return Reject::None;
}

}  // namespace dz::proto
