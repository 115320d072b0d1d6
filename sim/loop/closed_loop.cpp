#include "sim/loop/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "safety/kinematics/wire_model.hpp"
#include "safety/search/obstacle_set.hpp"
#include "safety/search/validated_search.hpp"
#include "sim/referee/segment_distance.hpp"

namespace dz::sim {

const char* repr_name(HumanRepr r) {
  switch (r) {
    case HumanRepr::Capsules: return "capsules";
    case HumanRepr::Mesh: return "mesh";
    case HumanRepr::ShoulderCapsule: return "shoulder_capsule";
    case HumanRepr::Points: return "points";
  }
  return "?";
}

namespace {

SafetyParams<double> build_strict(const SafetyParamsSpec<double>& spec) {
  SafetyParams<double> p;
  if (make_safety_params(spec, p) != Status::Ok)
    throw std::runtime_error("product safety parameters rejected by make_safety_params");
  return p;
}

// The perceived human as core obstacles inflated by `margin`. Returns the core status.
Status add_human(ObstacleSet<double>& set, HumanRepr repr, const HumanGeometry& g,
                 const std::vector<Vec3<double>>& joints, double margin) {
  Status st = Status::Ok;
  switch (repr) {
    case HumanRepr::Capsules:
      for (const Capsule& c : g.capsules(joints))
        if ((st = set.add_capsule(c.a, c.b, c.r, margin)) != Status::Ok) return st;
      return st;
    case HumanRepr::Mesh:
      for (const Triangle& t : g.mesh(joints))
        if ((st = set.add_triangle(t.v[0], t.v[1], t.v[2], margin)) != Status::Ok) return st;
      return st;
    case HumanRepr::ShoulderCapsule: {
      const Capsule c = g.shoulder_capsule(joints);
      return set.add_capsule(c.a, c.b, c.r, margin);
    }
    case HumanRepr::Points:
      for (const Vec3<double>& p : g.points(joints))
        if ((st = set.add_point(p, margin)) != Status::Ok) return st;
      return st;
  }
  return Status::InvalidArgument;
}

std::vector<Capsule> perceived_capsules(HumanRepr repr, const HumanGeometry& g,
                                        const std::vector<Vec3<double>>& joints) {
  if (repr == HumanRepr::ShoulderCapsule) return {g.shoulder_capsule(joints)};
  if (repr == HumanRepr::Points) {
    std::vector<Capsule> c;
    for (const auto& p : joints) c.push_back({p, p, 0.0});
    return c;
  }
  return g.capsules(joints);  // the mesh lies inside the capsules
}

}  // namespace

SafetyParams<double> product_params_p(double dt) {
  SafetyParamsSpec<double> s;
  s.braking.mode = BrakingPolicy<double>::Constant;
  s.braking.Tb = 0.2823;  // Section IV.A
  s.braking.Tr = dt;      // R1: one control period on the last command
  s.control_period = dt;
  return build_strict(s);
}

SafetyParams<double> product_params_pa(const DhChain<double, kMaxJoints>& chain, double dt) {
  SafetyParamsSpec<double> s;
  s.braking.mode = BrakingPolicy<double>::Adaptive;
  s.braking.Tr = dt;
  s.braking.n_joints = chain.n_joints;
  for (std::size_t i = 0; i < chain.n_joints; ++i) s.braking.qdd_max[i] = chain.qdd_max[i];
  s.control_period = dt;
  return build_strict(s);
}

LoopResult run_closed_loop(const DhChain<double, kMaxJoints>& chain,
                           const NominalTrajectory& traj, const HumanTrack& truth,
                           const HumanGeometry& geometry, const SafetyParams<double>& params,
                           const LoopConfig& cfg, const LoopHooks& hooks) {
  std::unique_ptr<Controller> ctl;
  if (cfg.lagged) {
    JointVec qdd = JointVec::Zero();
    for (std::size_t i = 0; i < chain.n_joints; ++i) qdd[Eigen::Index(i)] = chain.qdd_max[i];
    ctl = std::make_unique<LaggedController>(traj, cfg.dt, qdd);
  } else {
    ctl = std::make_unique<ScaledTimeController>(traj, cfg.dt);
  }
  Perception perception(truth, cfg.perception);
  const Referee referee(chain, truth, geometry.bones(), geometry.radii(), params.braking());
  LoopResult out;
  LoopSummary& sum = out.summary;
  std::vector<double> times;
  double delta_sum = 0;
  std::size_t scaled = 0, stopped = 0;
  WireModel<double, kMaxJoints> w;
  const std::size_t max_steps = std::size_t(std::ceil(cfg.t_end / cfg.dt));
  for (std::size_t k = 0; k < max_steps && !ctl->finished(); ++k) {
    const PlantState st = ctl->state();
    StepRecord rec;
    rec.t = st.t;
    rec.tau = st.tau;
    const PerceivedHuman& ph = perception.at(st.t);
    double delta = 0;
    StepContext ctx;
    ctx.t = st.t;
    ctx.q = &st.q;
    ctx.qd_n = &st.qd_n;
    rec.age = -1;
    if (ph.valid && ph.age(st.t) <= cfg.max_age) {
      rec.age = ph.age(st.t);
      const double sep = robot_capsule_distance(chain, st.q, perceived_capsules(cfg.repr, geometry, ph.joints));
      double margin = 0;
      Status s = human_margin(params, rec.age, st.qd_n, chain.n_joints, std::max(sep, 0.0), margin);
      ObstacleSet<double> set;
      if (s == Status::Ok) s = add_human(set, cfg.repr, geometry, ph.joints, margin);
      rec.margin = margin;
      ctx.age = rec.age;
      ctx.margin = margin;
      ctx.perceived_joints = &ph.joints;
      if (s == Status::Ok) {
        const auto t0 = std::chrono::steady_clock::now();
        const DeltaResult<double> r = delta_search(chain, st.q, st.qd_n, set, params, cfg.search);
        const auto t1 = std::chrono::steady_clock::now();
        rec.compute_us = std::chrono::duration<double, std::micro>(t1 - t0).count();
        times.push_back(rec.compute_us);
        s = r.status;
        if (s == Status::Ok) delta = r.delta;
      }
      rec.status = int(s);
      if (s != Status::Ok) ++sum.core_errors;
    } else {
      ++sum.stale_steps;  // no frame yet, or older than max_age: stop (fail safe)
    }
    rec.delta = delta;
    ctl->step(delta);
    rec.s = ctl->state().s;
    const RefereeVerdict v = referee.check(st.t, st.q, st.qd_n, rec.s);
    rec.delta_ref = v.delta_ref;
    rec.referee_status = int(v.status);
    rec.separation = v.separation;
    rec.violation = v.violation;
    rec.contact_stopped = v.contact && rec.s <= 0;
    if (wire_model(chain, st.q, JointVec(rec.s * st.qd_n), w) == Status::Ok) {
      rec.tool = w.origin[w.n_frames - 1];
      rec.tool_speed = w.velocity[w.n_frames - 1].norm();
    }
    if (hooks.after_step) hooks.after_step(ctx, rec);
    sum.violations += rec.violation ? 1 : 0;
    sum.contact_stopped += rec.contact_stopped ? 1 : 0;
    sum.min_separation = std::min(sum.min_separation, rec.separation);
    if (rec.s > 0) sum.min_delta_ref_gap = std::min(sum.min_delta_ref_gap, rec.delta_ref - rec.s);
    sum.delta_min = std::min(sum.delta_min, delta);
    delta_sum += delta;
    scaled += (delta > 0 && delta < 1) ? 1 : 0;
    stopped += delta <= 0 ? 1 : 0;
    out.steps.push_back(rec);
  }
  sum.cycles = out.steps.size();
  sum.frames_dropped = perception.dropped();
  if (ctl->finished()) sum.finish_time = ctl->state().t;
  if (sum.cycles > 0) {
    sum.delta_mean = delta_sum / double(sum.cycles);
    sum.scaled_fraction = double(scaled) / double(sum.cycles);
    sum.stopped_fraction = double(stopped) / double(sum.cycles);
  }
  if (!times.empty()) {
    std::vector<double> t = times;
    std::nth_element(t.begin(), t.begin() + std::ptrdiff_t(t.size() / 2), t.end());
    sum.compute_median_us = t[t.size() / 2];
    sum.compute_max_us = *std::max_element(times.begin(), times.end());
  }
  return out;
}

}  // namespace dz::sim
