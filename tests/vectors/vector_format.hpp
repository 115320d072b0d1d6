// Certification vectors (docs/vectors.md): the compact, versioned, CRC-protected binary format
// shared by the host exporter (`dz vectors export`), the target runner (hal/target) and the host
// comparison (`dz vectors compare`). A vector is one `dz check` scenario at the float level (the
// values the float core receives after the host's double -> float narrowing) plus the host float
// build's full result. Target-safe: no heap, fixed capacities, every decode step bounds-checked.
//
// File:   header (16 bytes) then `count` records.
//   header: magic u32 'DZVF' (vectors) or 'DZVR' (results), version u32 (kVectorFormatVersion),
//           count u32, crc32c u32 of the first 12 bytes.
//   record: length u32 (payload bytes, <= kMaxRecordBytes), payload, crc32c u32 of the payload.
// Every integer and float is little-endian, 4 bytes (floats as their IEEE-754 binary32 bits).
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "firmware/protocol/crc32c.hpp"
#include "safety/core/capacities.hpp"

namespace dz::vec {

inline constexpr std::uint32_t kMagicVectors = 0x46565A44u;  // "DZVF" little-endian
inline constexpr std::uint32_t kMagicResults = 0x52565A44u;  // "DZVR"
inline constexpr std::uint32_t kVectorFormatVersion = 1u;
inline constexpr std::size_t kHeaderBytes = 16;
// Capacities of one vector (the core's, capacities.hpp) and of one record.
inline constexpr std::size_t kMaxVectorObstacles = kMaxShapes;
// One polytope beyond the pool, so that an over-capacity input is representable.
inline constexpr std::size_t kMaxVectorVertices = kMaxObstacleVertices + kMaxPolytopeVertices;
inline constexpr std::size_t kMaxRecordBytes = 56u * 1024u;
inline constexpr std::uint32_t kMaxVectorsPerFile = 1000000u;

enum class Method : std::uint32_t { Analytic = 0, Sampled = 1, Exact = 2 };
enum class ObstacleType : std::uint32_t { Point = 0, Sphere = 1, Capsule = 2, Convex = 3 };
// Which family of the certification sets a vector belongs to (docs/vectors.md).
enum class SetTag : std::uint32_t {
  PaperExperiment = 0, SafetyProperty = 1, BenchmarkHuman = 2, DomainEdge = 3, RandomDh = 4,
  Other = 5,
};

struct Obstacle {
  ObstacleType type{ObstacleType::Point};
  float p[3]{};  // point, sphere centre, capsule end a
  float b[3]{};  // capsule end b
  float r{0};
  std::uint32_t first_vertex{0};  // convex: into VectorInput::vertices
  std::uint32_t n_vertices{0};
};

// The float inputs of one `dz check` computation (scenario-format.md), field by field. Every
// member is zero-initialised (a static instance lives in .bss, not in flash-backed .data);
// decode_vector sets all of them.
struct VectorInput {
  std::uint32_t id{0};
  SetTag set{SetTag::PaperExperiment};  // zero value; decode_vector sets it
  Method method{Method::Analytic};
  std::uint32_t strict{0};            // 1: make_safety_params, 0: paper_reproduction
  float tolerance{0};
  float control_period{0};
  // braking (BrakingPolicy<float>)
  std::uint32_t braking_adaptive{0};
  float Tb{0}, Tr{0};
  std::uint32_t braking_n{0};
  float braking_qdd[kMaxJoints]{};
  // human margin (MarginSpec)
  std::uint32_t margin_present{0};
  std::uint32_t margin_iso{0};        // 1: iso_ts_15066, 0: paper_reproduction
  float margin_age{0}, margin_C{0}, margin_Zd{0}, margin_Zr{0};
  // chain (DhChain<float, kMaxJoints>)
  std::uint32_t modified_dh{0};
  std::uint32_t n_joints{0};
  std::uint32_t has_flange{0};
  float dh[kMaxJoints][4]{};          // d, a, alpha, theta_offset
  float flange[4]{};
  float q_min[kMaxJoints]{}, q_max[kMaxJoints]{}, qd_max[kMaxJoints]{}, qdd_max[kMaxJoints]{};
  float clearance[kMaxLinks]{};
  float q[kMaxJoints]{}, qd[kMaxJoints]{};
  std::uint32_t n_obstacles{0};
  Obstacle obstacles[kMaxVectorObstacles]{};
  std::uint32_t n_vertices{0};
  float vertices[kMaxVectorVertices][3]{};
};

// The full result of one computation (the `dz check` output fields that the core decides).
struct VectorResult {
  std::uint32_t id{0};
  std::uint32_t status{0};             // dz::Status
  std::int32_t rejected_obstacle{-1};  // index of a refused obstacle, else -1
  float delta{0};
  std::uint32_t n_links{0};
  float per_link_delta[kMaxLinks]{};
  std::int32_t limiting_link{-1};
  std::int32_t limiting_obstacle{-1};
  std::uint32_t iterations{0};
  std::uint32_t support_calls{0};
  float separation{0};
  float margin{0};
  // Target measurements (not part of the parity comparison): instructions of the delta
  // computation (SysTick under -icount shift=0, 40 per tick) and the stack high-water mark.
  std::uint32_t instructions{0};
  std::uint32_t stack_bytes{0};
};

// ---- little-endian byte stream with bounds ---------------------------------------------------
class Writer {
 public:
  Writer(std::uint8_t* buf, std::size_t cap) : buf_(buf), cap_(cap) {}
  void u32(std::uint32_t v) {
    if (n_ + 4 > cap_) { ok_ = false; return; }
    for (int k = 0; k < 4; ++k) buf_[n_++] = static_cast<std::uint8_t>(v >> (8 * k));  // bound: 4
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f32(float v) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    u32(u);
  }
  void f32s(const float* v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) f32(v[i]);  // bound: caller's capacity
  }
  bool ok() const { return ok_; }
  std::size_t size() const { return n_; }

 private:
  std::uint8_t* buf_;
  std::size_t cap_;
  std::size_t n_{0};
  bool ok_{true};
};

class Reader {
 public:
  Reader(const std::uint8_t* buf, std::size_t n) : buf_(buf), n_(n) {}
  std::uint32_t u32() {
    if (pos_ + 4 > n_) { ok_ = false; return 0; }
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= std::uint32_t(buf_[pos_++]) << (8 * k);  // bound: 4
    return v;
  }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  float f32() {
    const std::uint32_t u = u32();
    float v;
    std::memcpy(&v, &u, 4);
    return v;
  }
  void f32s(float* v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) v[i] = f32();  // bound: caller's capacity
  }
  bool ok() const { return ok_; }
  bool at_end() const { return pos_ == n_; }
  void fail() { ok_ = false; }

 private:
  const std::uint8_t* buf_;
  std::size_t n_;
  std::size_t pos_{0};
  bool ok_{true};
};

// ---- header ---------------------------------------------------------------------------------
// version / max_count: the defaults are this format's; the firmware replays (tests/replay) share
// the framing with their own.
inline void write_header(std::uint8_t (&h)[kHeaderBytes], std::uint32_t magic, std::uint32_t count,
                         std::uint32_t version = kVectorFormatVersion) {
  Writer w(h, kHeaderBytes);
  w.u32(magic);
  w.u32(version);
  w.u32(count);
  w.u32(proto::crc32c(h, 12));
}

// Ok if magic, version and CRC match; count out.
inline bool read_header(const std::uint8_t (&h)[kHeaderBytes], std::uint32_t magic, std::uint32_t& count,
                        std::uint32_t version = kVectorFormatVersion,
                        std::uint32_t max_count = kMaxVectorsPerFile) {
  Reader r(h, kHeaderBytes);
  const std::uint32_t m = r.u32(), v = r.u32();
  count = r.u32();
  const std::uint32_t crc = r.u32();
  return r.ok() && m == magic && v == version && crc == proto::crc32c(h, 12) && count <= max_count;
}

// ---- vector payload -------------------------------------------------------------------------
inline void write_obstacle(Writer& w, const Obstacle& o) {
  w.u32(static_cast<std::uint32_t>(o.type));
  w.f32s(o.p, 3);
  w.f32s(o.b, 3);
  w.f32(o.r);
  w.u32(o.first_vertex);
  w.u32(o.n_vertices);
}

inline void write_result_fields(Writer& w, const VectorResult& r) {
  w.u32(r.status);
  w.i32(r.rejected_obstacle);
  w.f32(r.delta);
  w.u32(r.n_links);
  w.f32s(r.per_link_delta, kMaxLinks);
  w.i32(r.limiting_link);
  w.i32(r.limiting_obstacle);
  w.u32(r.iterations);
  w.u32(r.support_calls);
  w.f32(r.separation);
  w.f32(r.margin);
}

inline void read_result_fields(Reader& rd, VectorResult& r) {
  r.status = rd.u32();
  r.rejected_obstacle = rd.i32();
  r.delta = rd.f32();
  r.n_links = rd.u32();
  rd.f32s(r.per_link_delta, kMaxLinks);
  r.limiting_link = rd.i32();
  r.limiting_obstacle = rd.i32();
  r.iterations = rd.u32();
  r.support_calls = rd.u32();
  r.separation = rd.f32();
  r.margin = rd.f32();
}

// Payload of a vector record: the input, then the expected (host float) result.
inline bool encode_vector(const VectorInput& v, const VectorResult& expected, Writer& w) {
  if (v.n_obstacles > kMaxVectorObstacles || v.n_vertices > kMaxVectorVertices) return false;
  w.u32(v.id);
  w.u32(static_cast<std::uint32_t>(v.set));
  w.u32(static_cast<std::uint32_t>(v.method));
  w.u32(v.strict);
  w.f32(v.tolerance);
  w.f32(v.control_period);
  w.u32(v.braking_adaptive);
  w.f32(v.Tb);
  w.f32(v.Tr);
  w.u32(v.braking_n);
  w.f32s(v.braking_qdd, kMaxJoints);
  w.u32(v.margin_present);
  w.u32(v.margin_iso);
  w.f32(v.margin_age);
  w.f32(v.margin_C);
  w.f32(v.margin_Zd);
  w.f32(v.margin_Zr);
  w.u32(v.modified_dh);
  w.u32(v.n_joints);
  w.u32(v.has_flange);
  for (std::size_t i = 0; i < kMaxJoints; ++i) w.f32s(v.dh[i], 4);  // bound: kMaxJoints
  w.f32s(v.flange, 4);
  w.f32s(v.q_min, kMaxJoints);
  w.f32s(v.q_max, kMaxJoints);
  w.f32s(v.qd_max, kMaxJoints);
  w.f32s(v.qdd_max, kMaxJoints);
  w.f32s(v.clearance, kMaxLinks);
  w.f32s(v.q, kMaxJoints);
  w.f32s(v.qd, kMaxJoints);
  w.u32(v.n_obstacles);
  for (std::size_t i = 0; i < v.n_obstacles; ++i) write_obstacle(w, v.obstacles[i]);  // bound: kMaxVectorObstacles
  w.u32(v.n_vertices);
  for (std::size_t i = 0; i < v.n_vertices; ++i) w.f32s(v.vertices[i], 3);  // bound: kMaxVectorVertices
  write_result_fields(w, expected);
  return w.ok();
}

inline bool decode_vector(Reader& rd, VectorInput& v, VectorResult& expected) {
  v.id = rd.u32();
  const std::uint32_t set = rd.u32(), method = rd.u32();
  if (set > static_cast<std::uint32_t>(SetTag::Other) || method > static_cast<std::uint32_t>(Method::Exact)) rd.fail();
  v.set = static_cast<SetTag>(set);
  v.method = static_cast<Method>(method);
  v.strict = rd.u32();
  v.tolerance = rd.f32();
  v.control_period = rd.f32();
  v.braking_adaptive = rd.u32();
  v.Tb = rd.f32();
  v.Tr = rd.f32();
  v.braking_n = rd.u32();
  rd.f32s(v.braking_qdd, kMaxJoints);
  v.margin_present = rd.u32();
  v.margin_iso = rd.u32();
  v.margin_age = rd.f32();
  v.margin_C = rd.f32();
  v.margin_Zd = rd.f32();
  v.margin_Zr = rd.f32();
  v.modified_dh = rd.u32();
  v.n_joints = rd.u32();
  v.has_flange = rd.u32();
  for (std::size_t i = 0; i < kMaxJoints; ++i) rd.f32s(v.dh[i], 4);  // bound: kMaxJoints
  rd.f32s(v.flange, 4);
  rd.f32s(v.q_min, kMaxJoints);
  rd.f32s(v.q_max, kMaxJoints);
  rd.f32s(v.qd_max, kMaxJoints);
  rd.f32s(v.qdd_max, kMaxJoints);
  rd.f32s(v.clearance, kMaxLinks);
  rd.f32s(v.q, kMaxJoints);
  rd.f32s(v.qd, kMaxJoints);
  v.n_obstacles = rd.u32();
  if (v.n_obstacles > kMaxVectorObstacles) { rd.fail(); return false; }
  for (std::size_t i = 0; i < v.n_obstacles; ++i) {  // bound: kMaxVectorObstacles
    Obstacle& o = v.obstacles[i];
    const std::uint32_t t = rd.u32();
    if (t > static_cast<std::uint32_t>(ObstacleType::Convex)) rd.fail();
    o.type = static_cast<ObstacleType>(t);
    rd.f32s(o.p, 3);
    rd.f32s(o.b, 3);
    o.r = rd.f32();
    o.first_vertex = rd.u32();
    o.n_vertices = rd.u32();
  }
  v.n_vertices = rd.u32();
  if (v.n_vertices > kMaxVectorVertices) { rd.fail(); return false; }
  for (std::size_t i = 0; i < v.n_vertices; ++i) rd.f32s(v.vertices[i], 3);  // bound: kMaxVectorVertices
  for (std::size_t i = 0; i < v.n_obstacles; ++i) {  // bound: kMaxVectorObstacles
    const Obstacle& o = v.obstacles[i];
    if (o.type == ObstacleType::Convex &&
        (o.first_vertex > v.n_vertices || o.n_vertices > v.n_vertices - o.first_vertex))
      rd.fail();
  }
  read_result_fields(rd, expected);
  expected.id = v.id;
  return rd.ok() && rd.at_end();
}

// Payload of a result record: id, the result fields, then the target measurements.
inline bool encode_result(const VectorResult& r, Writer& w) {
  w.u32(r.id);
  write_result_fields(w, r);
  w.u32(r.instructions);
  w.u32(r.stack_bytes);
  return w.ok();
}

inline bool decode_result(Reader& rd, VectorResult& r) {
  r.id = rd.u32();
  read_result_fields(rd, r);
  r.instructions = rd.u32();
  r.stack_bytes = rd.u32();
  return rd.ok() && rd.at_end();
}

// Bit-for-bit equality of the parity fields (floats compared as their bit patterns).
inline bool same_bits(float a, float b) { return std::memcmp(&a, &b, 4) == 0; }
inline bool parity_equal(const VectorResult& a, const VectorResult& b) {
  bool eq = a.id == b.id && a.status == b.status && a.rejected_obstacle == b.rejected_obstacle &&
            same_bits(a.delta, b.delta) && a.n_links == b.n_links &&
            a.limiting_link == b.limiting_link && a.limiting_obstacle == b.limiting_obstacle &&
            a.iterations == b.iterations && a.support_calls == b.support_calls &&
            same_bits(a.separation, b.separation) && same_bits(a.margin, b.margin);
  for (std::size_t i = 0; i < kMaxLinks; ++i) eq = eq && same_bits(a.per_link_delta[i], b.per_link_delta[i]);  // bound: kMaxLinks
  return eq;
}

}  // namespace dz::vec
