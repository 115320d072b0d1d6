#include "sim/lib/check_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "safety/gjk/gjk.hpp"
#include "safety/kinematics/wire_model.hpp"
#include "safety/search/braking.hpp"
#include "safety/search/closed_form.hpp"
#include "safety/search/delta_search.hpp"
#include "safety/search/obstacle_set.hpp"
#include "safety/search/safety_params.hpp"
#include "sim/lib/libccd_check.hpp"

namespace dz::sim {

namespace {

using Clock = std::chrono::steady_clock;

// double -> S without undefined behaviour: a finite magnitude beyond S's range becomes +-max(S),
// which lies outside every domain of the core, so the core answers out_of_range (as it does in
// double for the same value) instead of the value turning into Inf or an input error.
template <class S>
S narrow(double x) {
  const double m = static_cast<double>(std::numeric_limits<S>::max());
  return static_cast<S>(std::fmax(-m, std::fmin(m, x)));
}

template <class S>
Vec3<S> vec(const std::array<double, 3>& a) {
  return Vec3<S>(narrow<S>(a[0]), narrow<S>(a[1]), narrow<S>(a[2]));
}

// JSON number, or null for NaN/Inf (JSON has neither).
template <class S>
Json number(S x) {
  return std::isfinite(x) ? Json(static_cast<double>(x)) : Json(nullptr);
}

std::int64_t median(std::vector<std::int64_t> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

template <class S>
BrakingPolicy<S> braking_policy(const ScenarioSpec& s) {
  BrakingPolicy<S> b;
  b.Tr = narrow<S>(s.braking.Tr);  // reaction time, both modes
  if (s.braking.mode == BrakingSpec::Mode::Constant) {
    b.mode = BrakingPolicy<S>::Constant;
    b.Tb = narrow<S>(s.braking.Tb);
  } else {
    b.mode = BrakingPolicy<S>::Adaptive;
    b.n_joints = s.braking.qdd_max.size();
    for (std::size_t i = 0; i < b.n_joints && i < kMaxJoints; ++i)
      b.qdd_max[i] = narrow<S>(s.braking.qdd_max[i]);
  }
  return b;
}

// The parameter set through the core's constructor (strict, or the named reproduction hatch),
// and the human margin it gives at qd_nominal (0 without a "margin" object). The separation is
// not measured here, so the margin uses K = 2.0 m/s (separation treated as <= 0.5 m).
template <class S>
struct CheckParams {
  Status status{Status::InvalidArgument};
  SafetyParams<S> params;
  S margin{0};
};

template <class S>
CheckParams<S> check_params(const ScenarioSpec& s, const JointVector<S, kMaxJoints>& qd) {
  SafetyParamsSpec<S> spec;
  spec.braking = braking_policy<S>(s);
  spec.control_period = narrow<S>(s.control_period);
  if (s.margin.present) {
    spec.margin.policy = s.margin.policy == MarginSpec::Policy::IsoTs15066
                             ? MarginPolicy::IsoTs15066
                             : MarginPolicy::PaperReproduction;
    spec.margin.C = narrow<S>(s.margin.C);
    spec.margin.Z_d = narrow<S>(s.margin.Z_d);
    spec.margin.Z_r = narrow<S>(s.margin.Z_r);
  }
  CheckParams<S> out;
  out.status = s.parameters == ParametersProfile::Strict
                   ? make_safety_params(spec, out.params)
                   : make_paper_reproduction_params(spec, out.params);
  if (out.status == Status::Ok && s.margin.present)
    out.status = human_margin(out.params, narrow<S>(s.margin.age), qd,
                              s.robot.chain.n_joints, S(0), out.margin);
  return out;
}

// The first obstacle that ObstacleSet::add_* refused, and its status. A refused obstacle is not an
// input error: like the core's poisoned set, it makes the whole answer that status with delta = 0,
// for every method (closed_form included, which validates through the same set).
struct Refusal {
  Status status{Status::Ok};
  int obstacle{-1};  // index into the input obstacles
};

template <class S>
Refusal fill_obstacles(const ScenarioSpec& s, S margin, ObstacleSet<S>& set) {
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const ObstacleSpec& o = s.obstacles[i];
    const int idx = static_cast<int>(i);
    Status st = Status::Ok;
    switch (o.type) {
      case ObstacleSpec::Type::Point:
        st = set.add_point(vec<S>(o.p), margin, idx);
        break;
      case ObstacleSpec::Type::Sphere:
        st = set.add_sphere(vec<S>(o.p), narrow<S>(o.r), margin, idx);
        break;
      case ObstacleSpec::Type::Capsule:
        st = set.add_capsule(vec<S>(o.p), vec<S>(o.b), narrow<S>(o.r), margin, idx);
        break;
      case ObstacleSpec::Type::Convex: {
        std::vector<Vec3<S>> v;
        for (const auto& p : o.vertices) v.push_back(vec<S>(p));
        st = set.add_convex(v.data(), v.size(), margin, idx);
        break;
      }
    }
    if (st != Status::Ok) return Refusal{st, idx};
  }
  return Refusal{};
}

template <class S>
Json result_json(const ScenarioSpec& s, const Refusal& refused, Status computed, S delta, const S* per_link,
                 std::size_t n_links, int limiting_link, int limiting_obstacle,
                 std::uint32_t iterations, std::uint32_t support_calls, Json separation,
                 std::int64_t ns) {
  Json out = Json::object();
  if (!s.id.is_null()) out["id"] = s.id;
  const Status status = refused.status != Status::Ok ? refused.status : computed;
  if (refused.status != Status::Ok) out["rejected_obstacle"] = refused.obstacle;
  out["status"] = to_string(status);
  out["method"] = check_method_name(s.method);
  out["scalar"] = s.scalar == ScalarType::Float ? "float" : "double";
  const bool ok = status == Status::Ok;
  out["delta"] = ok ? number(delta) : Json(0.0);  // any non-Ok status means delta = 0
  Json pl = Json::array();
  for (std::size_t i = 0; i < n_links; ++i) pl.push_back(ok ? number(per_link[i]) : Json(0.0));
  out["per_link_delta"] = pl;
  out["limiting_link"] = ok ? limiting_link : -1;
  out["limiting_obstacle"] = ok ? limiting_obstacle : -1;
  out["iterations"] = iterations;
  out["support_calls"] = support_calls;
  out["separation"] = ok ? separation : Json(0.0);
  out["compute_ns"] = ns;
  out["repeat"] = s.repeat;
  out["parameters"] = s.parameters == ParametersProfile::Strict ? "strict" : "paper_reproduction";
  return out;
}

template <class S>
Json params_failure(const ScenarioSpec& s, Status st) {
  Json out = result_json<S>(s, Refusal{}, st, S(0), nullptr, 0, -1, -1, 0, 0, Json(0.0), 0);
  out["margin"] = 0.0;
  return out;
}

template <class S>
Json run_search_method(const ScenarioSpec& s) {
  const DhChain<S, kMaxJoints> chain = cast_chain<S>(s.robot.chain);
  const JointVector<S, kMaxJoints> q = to_joint_vector<S>(s.q);
  const JointVector<S, kMaxJoints> qd = to_joint_vector<S>(s.qd_nominal);
  const CheckParams<S> params = check_params<S>(s, qd);
  if (params.status != Status::Ok) return params_failure<S>(s, params.status);
  auto set = std::make_unique<ObstacleSet<S>>(gjk_touch_tolerance<S>());
  const Refusal refused = fill_obstacles(s, params.margin, *set);
  SearchConfig<S> cfg;
  cfg.tolerance = narrow<S>(s.tolerance);
  cfg.braking = params.params.braking();
  cfg.method = s.method == CheckMethod::Sampled ? ZoneMethod::Sampled
               : s.method == CheckMethod::Exact ? ZoneMethod::Exact
                                                : ZoneMethod::Analytic;
  std::unique_ptr<LibccdSampledCollider<S>> ccd;
  if (s.method == CheckMethod::SampledLibccd) ccd = std::make_unique<LibccdSampledCollider<S>>(*set);

  std::vector<std::int64_t> ns;
  DeltaResult<S> r;
  for (long long k = 0; k < s.repeat; ++k) {
    if (ccd) ccd->reset_counters();
    const Clock::time_point t0 = Clock::now();
    r = ccd ? delta_search_with(chain, q, qd, *set, cfg, *ccd)
            : delta_search(chain, q, qd, *set, cfg);
    const Clock::time_point t1 = Clock::now();
    ns.push_back(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count());
  }
  std::uint32_t calls = r.support_calls;
  if (ccd) calls += ccd->support_calls();  // libccd's support callbacks of the last run
  Json out = result_json<S>(s, refused, r.status, r.delta, r.per_link_delta, r.n_links,
                            r.limiting_link, r.limiting_obstacle, r.iterations, calls,
                            number(r.separation), median(ns));
  out["margin"] = number(params.margin);
  return out;
}

template <class S>
Json run_closed_form(const ScenarioSpec& s) {
  const DhChain<S, kMaxJoints> chain = cast_chain<S>(s.robot.chain);
  const JointVector<S, kMaxJoints> q = to_joint_vector<S>(s.q);
  const JointVector<S, kMaxJoints> qd = to_joint_vector<S>(s.qd_nominal);
  const CheckParams<S> params = check_params<S>(s, qd);
  if (params.status != Status::Ok) return params_failure<S>(s, params.status);
  std::vector<Vec3<S>> points;
  std::vector<Sphere<S>> spheres;
  std::vector<int> input_index;  // closed-form index (points first, then spheres) -> input index
  // With a margin every point becomes a sphere of that radius, so all obstacles are spheres.
  const bool inflate = params.margin > S(0);
  for (std::size_t i = 0; i < s.obstacles.size(); ++i)
    if (s.obstacles[i].type == ObstacleSpec::Type::Point) {
      const Vec3<S> p = vec<S>(s.obstacles[i].p);
      if (inflate) spheres.push_back(Sphere<S>{p, params.margin});
      else points.push_back(p);
      input_index.push_back(static_cast<int>(i));
    }
  for (std::size_t i = 0; i < s.obstacles.size(); ++i)
    if (s.obstacles[i].type == ObstacleSpec::Type::Sphere) {
      Sphere<S> sp;
      sp.c = vec<S>(s.obstacles[i].p);
      sp.r = narrow<S>(s.obstacles[i].r) + params.margin;
      spheres.push_back(sp);
      input_index.push_back(static_cast<int>(i));
    }
  ClosedFormObstacles<S> obs;
  obs.points = points.data();
  obs.n_points = points.size();
  obs.spheres = spheres.data();
  obs.n_spheres = spheres.size();
  const BrakingPolicy<S> policy = params.params.braking();
  // Validated through the search's obstacle set, so that every method refuses the same obstacles.
  const Refusal refused =
      fill_obstacles(s, params.margin, *std::make_unique<ObstacleSet<S>>(gjk_touch_tolerance<S>()));

  std::vector<std::int64_t> ns;
  ClosedFormResult<S> r;
  for (long long k = 0; k < s.repeat; ++k) {
    const Clock::time_point t0 = Clock::now();
    // The robot-level entry: joint limits, FK, wire domain and braking law as delta_search.
    r = closed_form_delta(chain, q, qd, obs, policy);
    const Clock::time_point t1 = Clock::now();
    ns.push_back(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count());
  }
  int lim = r.limiting_obstacle;
  if (lim >= 0 && static_cast<std::size_t>(lim) < input_index.size()) lim = input_index[std::size_t(lim)];
  Json out = result_json<S>(s, refused, r.status, r.delta, r.per_link_delta, r.n_links,
                            r.limiting_link, lim, 0, 0, Json(nullptr), median(ns));
  out["delta_upper"] = out["status"] == "ok" ? number(r.delta_upper) : Json(0.0);
  out["margin"] = number(params.margin);
  return out;
}

template <class S>
Json run_typed(const ScenarioSpec& s) {
  return s.method == CheckMethod::ClosedForm ? run_closed_form<S>(s) : run_search_method<S>(s);
}

}  // namespace

Json run_check(const ScenarioSpec& s) {
  return s.scalar == ScalarType::Float ? run_typed<float>(s) : run_typed<double>(s);
}

Json error_object(const std::string& message, const Json& id) {
  Json out = Json::object();
  if (!id.is_null()) out["id"] = id;
  out["error"] = message;
  return out;
}

}  // namespace dz::sim
