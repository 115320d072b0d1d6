// SI <-> wire conversions with the directed rounding of docs/protocol.md section 2.2:
//   delta commanded (SpeedCommand)        rounds DOWN  (never faster than computed)
//   delta applied (RobotState)            rounds UP    (never assume slower than real)
//   nominal joint speed qd_n              rounds AWAY from zero (a larger danger zone)
//   radius / inflation of a human shape   rounds UP, + kEncodeSlackUm for the centre rounding
//   latency                               rounds UP
//   joint angle, shape coordinates        round to NEAREST (covered by the radius slack)
// Encoders return false for NaN, Inf or a value outside the field's range (the caller then
// sends a fail-safe PDU); nothing is clamped silently except delta into [0, 1].
// Decoders to S (float on the target, double for the reference) keep the direction too:
// a radius is decoded + kDecodeSlackUm and rounded up, which covers the binary32 rounding of
// the coordinates (<= 0.48 um per component at |x| <= 8 m, <= 0.83 um in norm).
#pragma once
#include <cmath>
#include <cstdint>

#include "firmware/protocol/human_frame.hpp"
#include "firmware/protocol/robot_link.hpp"

namespace dz::proto {

inline constexpr std::uint32_t kEncodeSlackUm = 1;  // >= sqrt(3)/2 um: nearest-rounded centre
inline constexpr std::uint32_t kDecodeSlackUm = 1;  // >= 0.83 um: binary32 coordinates

// floor(x * k) and ceil(x * k) for finite x >= 0, exact even when the product rounds:
// fma(x, k, -w) has the sign of x*k - w exactly.
inline double floor_mul(double x, double k) {
  double w = std::floor(x * k);
  if (std::fma(x, k, -w) < 0.0) w -= 1.0;
  return w;
}
inline double ceil_mul(double x, double k) {
  double w = std::ceil(x * k);
  if (std::fma(x, k, -w) > 0.0) w += 1.0;
  return w;
}

template <class S>
std::uint16_t delta_to_wire_down(S delta) {
  const double d = static_cast<double>(delta);
  if (!(d > 0.0)) return 0;  // NaN, negative, zero: stop speed
  if (d >= 1.0) return kDeltaOne;
  return static_cast<std::uint16_t>(floor_mul(d, double(kDeltaOne)));
}
template <class S>
std::uint16_t delta_to_wire_up(S delta) {
  const double d = static_cast<double>(delta);
  if (!(d < 1.0)) return kDeltaOne;  // NaN or >= 1: full speed (the conservative assumption)
  if (d <= 0.0) return 0;
  return static_cast<std::uint16_t>(ceil_mul(d, double(kDeltaOne)));
}
template <class S>
S delta_from_wire(std::uint16_t w) {
  return static_cast<S>(static_cast<double>(w) / double(kDeltaOne));
}

// Signed quantity with scale k (wire = value * k), limit m on the wire.
template <class S>
bool to_wire_nearest(S v, double k, std::int32_t m, std::int32_t* out) {
  const double x = static_cast<double>(v) * k;
  if (!std::isfinite(x) || std::fabs(x) > double(m)) return false;
  const double r = std::nearbyint(x);
  if (std::fabs(r) > double(m)) return false;
  *out = static_cast<std::int32_t>(r);
  return true;
}
template <class S>
bool to_wire_away(S v, double k, std::int32_t m, std::int32_t* out) {
  const double x = static_cast<double>(v);
  if (!std::isfinite(x)) return false;
  const double a = ceil_mul(std::fabs(x), k);
  if (a > double(m)) return false;
  *out = static_cast<std::int32_t>(x < 0 ? -a : a);
  return true;
}
template <class S>
bool to_wire_up(S v, double k, std::uint32_t m, std::uint32_t* out) {
  const double x = static_cast<double>(v);
  if (!std::isfinite(x) || x < 0.0) return false;
  const double a = ceil_mul(x, k);
  if (a > double(m)) return false;
  *out = static_cast<std::uint32_t>(a);
  return true;
}

template <class S>
bool angle_to_wire(S q_rad, std::int32_t* out) {
  return to_wire_nearest(q_rad, 1e6, kMaxAngleUrad, out);
}
template <class S>
bool speed_to_wire(S qd_rad_s, std::int32_t* out) {
  return to_wire_away(qd_rad_s, 1e6, kMaxSpeedUradS, out);
}
template <class S>
bool coord_to_wire(S x_m, std::int32_t* out) {
  return to_wire_nearest(x_m, 1e6, kMaxCoordUm, out);
}
// Radius + the encoder's slack; fails if the result exceeds kMaxRadiusUm.
template <class S>
bool radius_to_wire(S r_m, std::uint32_t* out) {
  std::uint32_t w = 0;
  if (!to_wire_up(r_m, 1e6, kMaxRadiusUm, &w) || w + kEncodeSlackUm > kMaxRadiusUm) return false;
  *out = w + kEncodeSlackUm;
  return true;
}
template <class S>
bool latency_to_wire(S seconds, std::uint32_t* out) {
  return to_wire_up(seconds, 1e6, kMaxLatencyUs, out);
}

template <class S>
S angle_from_wire(std::int32_t w) {
  return static_cast<S>(static_cast<double>(w) * 1e-6);
}
template <class S>
S speed_from_wire(std::int32_t w) {  // away from zero
  const S v = static_cast<S>(static_cast<double>(w) / 1e6);
  if (w == 0) return v;
  return std::nextafter(v, w > 0 ? S(INFINITY) : S(-INFINITY));
}
template <class S>
S coord_from_wire(std::int32_t w) {
  return static_cast<S>(static_cast<double>(w) / 1e6);
}
template <class S>
S radius_from_wire(std::uint32_t w) {  // + kDecodeSlackUm, rounded up
  const S v = static_cast<S>(static_cast<double>(w + kDecodeSlackUm) / 1e6);
  return std::nextafter(v, S(INFINITY));
}
template <class S>
S latency_from_wire(std::uint32_t w) {
  return static_cast<S>(static_cast<double>(w) / 1e6);
}

// Appends one shape to a HumanFramePdu from SI values (centre/ends/vertices, radius in m).
// Returns Reject::None, or the reason the shape could not be represented (frame unchanged).
template <class S>
Reject add_shape(HumanFramePdu& f, ShapeKind kind, std::uint8_t person, std::uint8_t part,
                 const S (*pts)[3], std::size_t n, S radius_m) {
  if (f.shape_count >= kMaxShapes || f.point_count + n > kMaxHumanFramePoints) {
    return Reject::Capacity;
  }
  if (!valid_point_count(kind, n)) return Reject::BadShape;
  ShapeWire sh;
  sh.kind = kind;
  sh.person_id = person;
  sh.body_part_id = part;
  sh.point_count = static_cast<std::uint8_t>(n);
  sh.first_point = f.point_count;
  if (!radius_to_wire(radius_m, &sh.radius_um)) return Reject::FieldRange;
  for (std::size_t k = 0; k < n; ++k) {  // bound: kMaxPolytopeVertices
    PointWire& p = f.points[f.point_count + k];
    if (!coord_to_wire(pts[k][0], &p.x_um) || !coord_to_wire(pts[k][1], &p.y_um) ||
        !coord_to_wire(pts[k][2], &p.z_um)) {
      return Reject::FieldRange;
    }
  }
  f.shapes[f.shape_count++] = sh;
  f.point_count = static_cast<std::uint16_t>(f.point_count + n);
  return Reject::None;
}

}  // namespace dz::proto
