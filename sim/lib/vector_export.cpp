#include "sim/lib/vector_export.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>

#include "safety/search/obstacle_set.hpp"
#include "sim/lib/check_run.hpp"
#include "sim/lib/robot_io.hpp"
#include "tests/vectors/vector_run.hpp"

namespace dz::sim {

namespace {

// double -> float exactly as check_run.cpp's narrow<float> (finite beyond range: +-max).
float to_float(double x) {
  const double m = static_cast<double>(std::numeric_limits<float>::max());
  return static_cast<float>(std::fmax(-m, std::fmin(m, x)));
}

void put3(float (&dst)[3], const std::array<double, 3>& a) {
  for (int k = 0; k < 3; ++k) dst[k] = to_float(a[std::size_t(k)]);
}

void row(float (&dst)[4], const DhRow<float>& r) {
  dst[0] = r.d;
  dst[1] = r.a;
  dst[2] = r.alpha;
  dst[3] = r.theta_offset;
}

bool same(float a, double json_value) {
  return std::isfinite(a) ? static_cast<double>(a) == json_value : false;
}

}  // namespace

void scenario_to_vector(const ScenarioSpec& s, std::uint32_t id, vec::SetTag set, vec::VectorInput& v) {
  v = vec::VectorInput{};
  v.id = id;
  v.set = set;
  switch (s.method) {
    case CheckMethod::Analytic: v.method = vec::Method::Analytic; break;
    case CheckMethod::Sampled: v.method = vec::Method::Sampled; break;
    case CheckMethod::Exact: v.method = vec::Method::Exact; break;
    default: throw InputError("method", "a vector runs analytic, sampled or exact (the target's GJK search)");
  }
  v.strict = s.parameters == ParametersProfile::Strict ? 1u : 0u;
  v.tolerance = to_float(s.tolerance);
  v.control_period = to_float(s.control_period);
  v.braking_adaptive = s.braking.mode == BrakingSpec::Mode::Adaptive ? 1u : 0u;
  v.Tr = to_float(s.braking.Tr);
  if (v.braking_adaptive == 0) {
    v.Tb = to_float(s.braking.Tb);
  } else {
    v.braking_n = static_cast<std::uint32_t>(s.braking.qdd_max.size());
    for (std::size_t i = 0; i < s.braking.qdd_max.size() && i < kMaxJoints; ++i)
      v.braking_qdd[i] = to_float(s.braking.qdd_max[i]);
  }
  v.margin_present = s.margin.present ? 1u : 0u;
  if (s.margin.present) {
    v.margin_iso = s.margin.policy == MarginSpec::Policy::IsoTs15066 ? 1u : 0u;
    v.margin_age = to_float(s.margin.age);
    v.margin_C = to_float(s.margin.C);
    v.margin_Zd = to_float(s.margin.Z_d);
    v.margin_Zr = to_float(s.margin.Z_r);
  }
  const DhChain<float, kMaxJoints> c = cast_chain<float>(s.robot.chain);  // as check_run.cpp
  v.modified_dh = c.convention == DhConvention::Modified ? 1u : 0u;
  v.n_joints = static_cast<std::uint32_t>(c.n_joints);
  v.has_flange = c.has_flange ? 1u : 0u;
  for (std::size_t i = 0; i < kMaxJoints; ++i) {
    row(v.dh[i], c.row[i]);
    v.q_min[i] = c.q_min[i];
    v.q_max[i] = c.q_max[i];
    v.qd_max[i] = c.qd_max[i];
    v.qdd_max[i] = c.qdd_max[i];
  }
  row(v.flange, c.flange);
  for (std::size_t i = 0; i < kMaxLinks; ++i) v.clearance[i] = c.clearance[i];
  const JointVector<float, kMaxJoints> q = to_joint_vector<float>(s.q);
  const JointVector<float, kMaxJoints> qd = to_joint_vector<float>(s.qd_nominal);
  for (std::size_t i = 0; i < kMaxJoints; ++i) {
    v.q[i] = q[Eigen::Index(i)];
    v.qd[i] = qd[Eigen::Index(i)];
  }
  if (s.obstacles.size() > vec::kMaxVectorObstacles)
    throw InputError("obstacles", "more than a vector holds");
  v.n_obstacles = static_cast<std::uint32_t>(s.obstacles.size());
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const ObstacleSpec& o = s.obstacles[i];
    vec::Obstacle& t = v.obstacles[i];
    put3(t.p, o.p);
    put3(t.b, o.b);
    t.r = to_float(o.r);
    switch (o.type) {
      case ObstacleSpec::Type::Point: t.type = vec::ObstacleType::Point; break;
      case ObstacleSpec::Type::Sphere: t.type = vec::ObstacleType::Sphere; break;
      case ObstacleSpec::Type::Capsule: t.type = vec::ObstacleType::Capsule; break;
      case ObstacleSpec::Type::Convex: t.type = vec::ObstacleType::Convex; break;
    }
    if (o.type == ObstacleSpec::Type::Convex) {
      if (v.n_vertices + o.vertices.size() > vec::kMaxVectorVertices)
        throw InputError("obstacles", "more convex vertices than a vector holds");
      t.first_vertex = v.n_vertices;
      t.n_vertices = static_cast<std::uint32_t>(o.vertices.size());
      for (const auto& p : o.vertices) put3(v.vertices[v.n_vertices++], p);
    }
  }
}

vec::VectorResult host_float_result(const vec::VectorInput& v) {
  auto set = std::make_unique<ObstacleSet<float>>(gjk_touch_tolerance<float>());
  auto ws = std::make_unique<SearchWorkspace>();
  return vec::run_vector(v, *set, *ws);
}

std::string compare_with_check(const vec::VectorResult& r, const Json& c) {
  if (c.contains("error")) return "error: " + c["error"].get<std::string>();
  if (c["status"].get<std::string>() != to_string(static_cast<Status>(r.status))) return "status";
  if (!same(r.delta, c["delta"].get<double>())) return "delta";
  const Json& pl = c["per_link_delta"];
  if (pl.size() != r.n_links) return "per_link_delta (count)";
  for (std::size_t i = 0; i < pl.size(); ++i)
    if (pl[i].is_null() || !same(r.per_link_delta[i], pl[i].get<double>())) return "per_link_delta";
  if (c["limiting_link"].get<int>() != r.limiting_link) return "limiting_link";
  if (c["limiting_obstacle"].get<int>() != r.limiting_obstacle) return "limiting_obstacle";
  const int rejected = c.contains("rejected_obstacle") ? c["rejected_obstacle"].get<int>() : -1;
  if (rejected != r.rejected_obstacle) return "rejected_obstacle";
  if (c["iterations"].get<std::uint32_t>() != r.iterations) return "iterations";
  if (c["support_calls"].get<std::uint32_t>() != r.support_calls) return "support_calls";
  const Json& sep = c["separation"];
  if (sep.is_null() ? std::isfinite(r.separation) : !same(r.separation, sep.get<double>()))
    return "separation";
  const Json& m = c["margin"];
  if (m.is_null() || !same(r.margin, m.get<double>())) return "margin";
  return "";
}

std::vector<std::uint8_t> frame_file(std::uint32_t magic, const std::vector<std::vector<std::uint8_t>>& payloads) {
  std::uint8_t h[vec::kHeaderBytes];
  vec::write_header(h, magic, static_cast<std::uint32_t>(payloads.size()));
  std::vector<std::uint8_t> out(h, h + vec::kHeaderBytes);
  auto u32 = [&out](std::uint32_t x) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<std::uint8_t>(x >> (8 * k)));
  };
  for (const auto& p : payloads) {
    u32(static_cast<std::uint32_t>(p.size()));
    out.insert(out.end(), p.begin(), p.end());
    u32(proto::crc32c(p.data(), p.size()));
  }
  return out;
}

std::vector<std::vector<std::uint8_t>> unframe_file(const std::vector<std::uint8_t>& b, std::uint32_t magic,
                                                    const std::string& what) {
  if (b.size() < vec::kHeaderBytes) throw InputError(what, "shorter than a header");
  std::uint8_t h[vec::kHeaderBytes];
  std::memcpy(h, b.data(), vec::kHeaderBytes);
  std::uint32_t count = 0;
  if (!vec::read_header(h, magic, count)) throw InputError(what, "bad header (magic, version or CRC)");
  std::size_t pos = vec::kHeaderBytes;
  auto u32 = [&](std::uint32_t& x) {
    if (pos + 4 > b.size()) throw InputError(what, "truncated");
    x = std::uint32_t(b[pos]) | std::uint32_t(b[pos + 1]) << 8 | std::uint32_t(b[pos + 2]) << 16 |
        std::uint32_t(b[pos + 3]) << 24;
    pos += 4;
  };
  std::vector<std::vector<std::uint8_t>> out;
  for (std::uint32_t k = 0; k < count; ++k) {
    std::uint32_t len = 0, crc = 0;
    u32(len);
    if (len > vec::kMaxRecordBytes || pos + len > b.size()) throw InputError(what, "bad record length");
    out.emplace_back(b.begin() + std::ptrdiff_t(pos), b.begin() + std::ptrdiff_t(pos + len));
    pos += len;
    u32(crc);
    if (crc != proto::crc32c(out.back().data(), len))
      throw InputError(what, "CRC mismatch in record " + std::to_string(k));
  }
  if (pos != b.size()) throw InputError(what, "trailing bytes after the last record");
  return out;
}

std::vector<std::uint8_t> encode_vector_payload(const vec::VectorInput& v, const vec::VectorResult& r) {
  std::vector<std::uint8_t> buf(vec::kMaxRecordBytes);
  vec::Writer w(buf.data(), buf.size());
  if (!vec::encode_vector(v, r, w)) throw InputError("", "vector larger than kMaxRecordBytes");
  buf.resize(w.size());
  return buf;
}

std::vector<std::uint8_t> encode_result_payload(const vec::VectorResult& r) {
  std::vector<std::uint8_t> buf(512);
  vec::Writer w(buf.data(), buf.size());
  if (!vec::encode_result(r, w)) throw InputError("", "result record overflow");
  buf.resize(w.size());
  return buf;
}

std::vector<std::uint8_t> read_binary_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "cannot open");
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

void write_binary_file(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw InputError(path, "cannot write");
  f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  if (!f) throw InputError(path, "write failed");
}

}  // namespace dz::sim
