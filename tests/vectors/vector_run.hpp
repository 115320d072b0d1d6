// Runs one certification vector through the float core exactly as `dz check` does for
// "scalar": "float" (sim/lib/check_run.cpp run_search_method): parameter set through
// make_safety_params / make_paper_reproduction_params, human margin, obstacle set (first refusal
// wins), the raw delta_search overload with cfg.braking = params.braking(). Shared by the host
// exporter (which also cross-checks every result against `dz check`) and the target runner, so
// both sides execute the same source. Target-safe: no heap; the obstacle set (~60 kB) and the
// search workspace (search_workspace.hpp, ~21 kB) are the caller's (static storage on the target).
#pragma once
#include <cstddef>
#include <cstdint>

#include "safety/search/delta_search.hpp"
#include "safety/search/obstacle_set.hpp"
#include "safety/search/safety_params.hpp"
#include "safety/search/search_workspace.hpp"
#include "tests/vectors/vector_format.hpp"

namespace dz::vec {

using Chain = DhChain<float, kMaxJoints>;
using JV = JointVector<float, kMaxJoints>;

inline Chain vector_chain(const VectorInput& v) {
  Chain c;
  c.convention = v.modified_dh != 0 ? DhConvention::Modified : DhConvention::Standard;
  c.n_joints = v.n_joints;
  c.has_flange = v.has_flange != 0;
  auto row = [](const float (&x)[4]) {
    DhRow<float> r;
    r.d = x[0];
    r.a = x[1];
    r.alpha = x[2];
    r.theta_offset = x[3];
    return r;
  };
  for (std::size_t i = 0; i < kMaxJoints; ++i) {  // bound: kMaxJoints
    c.row[i] = row(v.dh[i]);
    c.q_min[i] = v.q_min[i];
    c.q_max[i] = v.q_max[i];
    c.qd_max[i] = v.qd_max[i];
    c.qdd_max[i] = v.qdd_max[i];
  }
  c.flange = row(v.flange);
  for (std::size_t i = 0; i < kMaxLinks; ++i) c.clearance[i] = v.clearance[i];  // bound: kMaxLinks
  return c;
}

inline Status vector_params(const VectorInput& v, const JV& qd, SafetyParams<float>& params,
                            float& margin) {
  SafetyParamsSpec<float> spec;
  spec.braking.mode = v.braking_adaptive != 0 ? BrakingPolicy<float>::Adaptive
                                              : BrakingPolicy<float>::Constant;
  spec.braking.Tr = v.Tr;
  if (v.braking_adaptive == 0) {
    spec.braking.Tb = v.Tb;
  } else {
    spec.braking.n_joints = v.braking_n;
    for (std::size_t i = 0; i < v.braking_n && i < kMaxJoints; ++i)  // bound: kMaxJoints
      spec.braking.qdd_max[i] = v.braking_qdd[i];
  }
  spec.control_period = v.control_period;
  if (v.margin_present != 0) {
    spec.margin.policy = v.margin_iso != 0 ? MarginPolicy::IsoTs15066 : MarginPolicy::PaperReproduction;
    spec.margin.C = v.margin_C;
    spec.margin.Z_d = v.margin_Zd;
    spec.margin.Z_r = v.margin_Zr;
  }
  margin = 0.0f;
  Status st = v.strict != 0 ? make_safety_params(spec, params)
                            : make_paper_reproduction_params(spec, params);
  if (st == Status::Ok && v.margin_present != 0)
    st = human_margin(params, v.margin_age, qd, static_cast<std::size_t>(v.n_joints), 0.0f, margin);
  return st;
}

// Adds the vector's obstacles in input order; the first refusal's status and index.
inline Status vector_obstacles(const VectorInput& v, float margin, ObstacleSet<float>& set,
                               std::int32_t& refused) {
  refused = -1;
  for (std::size_t i = 0; i < v.n_obstacles; ++i) {  // bound: kMaxVectorObstacles
    const Obstacle& o = v.obstacles[i];
    const int idx = static_cast<int>(i);
    const Vec3<float> p(o.p[0], o.p[1], o.p[2]), b(o.b[0], o.b[1], o.b[2]);
    Status st = Status::Ok;
    switch (o.type) {
      case ObstacleType::Point: st = set.add_point(p, margin, idx); break;
      case ObstacleType::Sphere: st = set.add_sphere(p, o.r, margin, idx); break;
      case ObstacleType::Capsule: st = set.add_capsule(p, b, o.r, margin, idx); break;
      case ObstacleType::Convex: {
        Vec3<float> pts[kMaxPolytopeVertices];
        const std::size_t n = o.n_vertices <= kMaxPolytopeVertices ? o.n_vertices : kMaxPolytopeVertices + 1;
        for (std::size_t k = 0; k < n && k < kMaxPolytopeVertices; ++k) {  // bound: kMaxPolytopeVertices
          const float* x = v.vertices[o.first_vertex + k];
          pts[k] = Vec3<float>(x[0], x[1], x[2]);
        }
        st = set.add_convex(pts, n, margin, idx);  // n > capacity: refused (InvalidArgument)
        break;
      }
    }
    if (st != Status::Ok) {
      refused = idx;
      return st;
    }
  }
  return Status::Ok;
}

// No-op timing hooks (the target passes its SysTick reader).
struct NoTimer {
  void start() {}
  void stop() {}
};

// The computation; `set` is cleared first. `timer` brackets the delta computation alone
// (FK, braking law and the search), as `dz check`'s compute_ns does.
template <class Timer = NoTimer>
inline VectorResult run_vector(const VectorInput& v, ObstacleSet<float>& set, SearchWorkspace& ws,
                               Timer&& timer = Timer{}) {
  VectorResult out;
  out.id = v.id;
  const Chain chain = vector_chain(v);
  JV q = JV::Zero(), qd = JV::Zero();
  for (std::size_t i = 0; i < v.n_joints && i < kMaxJoints; ++i) {  // bound: kMaxJoints
    q[Eigen::Index(i)] = v.q[i];
    qd[Eigen::Index(i)] = v.qd[i];
  }
  SafetyParams<float> params;
  float margin = 0.0f;
  const Status pst = vector_params(v, qd, params, margin);
  if (pst != Status::Ok) {
    out.status = static_cast<std::uint32_t>(pst);
    return out;  // delta 0, no links, margin 0 (check_run.cpp params_failure)
  }
  set.clear();
  std::int32_t refused = -1;
  const Status ost = vector_obstacles(v, margin, set, refused);
  SearchConfig<float> cfg;
  cfg.tolerance = v.tolerance;
  cfg.braking = params.braking();
  cfg.method = v.method == Method::Sampled ? ZoneMethod::Sampled
               : v.method == Method::Exact ? ZoneMethod::Exact
                                           : ZoneMethod::Analytic;
  timer.start();
  const DeltaResult<float> r = delta_search(chain, q, qd, set, cfg, ws);
  timer.stop();
  const Status st = ost != Status::Ok ? ost : r.status;
  const bool ok = st == Status::Ok;
  out.status = static_cast<std::uint32_t>(st);
  out.rejected_obstacle = refused;
  out.delta = ok ? r.delta : 0.0f;
  out.n_links = static_cast<std::uint32_t>(r.n_links);
  for (std::size_t i = 0; i < r.n_links && i < kMaxLinks; ++i)  // bound: kMaxLinks
    out.per_link_delta[i] = ok ? r.per_link_delta[i] : 0.0f;
  out.limiting_link = ok ? r.limiting_link : -1;
  out.limiting_obstacle = ok ? r.limiting_obstacle : -1;
  out.iterations = r.iterations;
  out.support_calls = r.support_calls;
  out.separation = ok ? r.separation : 0.0f;
  out.margin = margin;
  return out;
}

}  // namespace dz::vec
