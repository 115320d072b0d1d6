#include "sim/loop/paper_experiments.hpp"

#include <cmath>
#include <stdexcept>

#include "safety/kinematics/presets.hpp"
#include "safety/search/closed_form.hpp"
#include "safety/search/delta_search.hpp"
#include "safety/search/margins.hpp"
#include "sim/plant/controller.hpp"

namespace dz::sim {

namespace {
constexpr double kDuration = 5.0, kAccel = 1.0, kRadius = 0.2, kHeight = 1.8;

// Spheres covering the capsule (x, 0, 0)-(x, 0, 1.8), r = 0.2: centres every r, radius
// sqrt(r^2 + (r/2)^2).
ClosedFormResult<double> referee(const DhChain<double, kMaxJoints>& c, const JointVec& q,
                                 const JointVec& qd_n, double x, const BrakingPolicy<double>& b) {
  const int n = int(std::ceil(kHeight / kRadius));
  const double h = kHeight / n, R = std::sqrt(kRadius * kRadius + 0.25 * h * h);
  Sphere<double> s[32];
  for (int k = 0; k <= n; ++k) s[k] = {Vec3<double>(x, 0, k * h), R};
  ClosedFormObstacles<double> obs;
  obs.spheres = s;
  obs.n_spheres = std::size_t(n + 1);
  return closed_form_delta(c, q, qd_n, obs, b);
}
}  // namespace

double paper_experiment_human_x(int which, double t) {
  switch (which) {
    case 1: return 2.2;
    case 2: return 1.3;
    case 3: return t < 8.0 ? 1.0 : std::fmin(3.0, 1.0 + 1.6 * (t - 8.0));  // walks away
  }
  throw std::invalid_argument("paper experiment: which must be 1, 2 or 3");
}

double paper_experiment_t_end(int which) { return which == 1 ? 20.0 : 30.0; }

PaperExperimentTrace run_paper_experiment(int which, double dt, bool record) {
  DhChain<double, kMaxJoints> c;
  if (make_preset(Preset::ComauSmartSix, c) != Status::Ok) throw std::runtime_error("preset");
  JointVec q0 = JointVec::Zero(), q1 = JointVec::Zero();
  const double a0[6] = {-1.0, 0.3, -0.4, 0, 0.6, 0}, a1[6] = {1.0, 0.3, -0.4, 0, 0.6, 0};
  for (int i = 0; i < 6; ++i) { q0[i] = a0[i]; q1[i] = a1[i]; }
  const JointPathTrajectory traj({q0, q1}, 6, kDuration, kAccel);
  double margin = 0;
  if (human_margin(paper_margin_params<double>(), 1.0 / 30.0,
                   MarginConstants<double>::kControlPeriod, 0.0, 0.0, 1.0, margin) != Status::Ok)
    throw std::runtime_error("paper margin");
  SearchConfig<double> cfg;
  cfg.method = ZoneMethod::Analytic;
  cfg.tolerance = 1e-3;
  cfg.braking.Tb = 0.2823;  // paper
  PaperExperimentTrace tr;
  ScaledTimeController ctl(traj, dt);
  bool stopped_before = false;
  const double t_end = paper_experiment_t_end(which);
  for (int k = 0; k * dt <= t_end; ++k) {
    const double t = k * dt;
    if (ctl.finished()) { tr.finish_time = t; break; }
    const PlantState st = ctl.state();
    const JointVec& q = st.q;
    const JointVec& qd_n = st.qd_n;
    ObstacleSet<double> set(gjk_touch_tolerance<double>());
    const double x = paper_experiment_human_x(which, t);
    if (set.add_capsule(Vec3<double>(x, 0, 0), Vec3<double>(x, 0, kHeight), kRadius, margin) !=
        Status::Ok) { ++tr.errors; break; }
    const DeltaResult<double> r = delta_search(c, q, qd_n, set, cfg);
    if (r.status != Status::Ok) { ++tr.errors; break; }
    const bool moving = qd_n.squaredNorm() > 0;
    if (moving) {
      tr.min_delta = std::fmin(tr.min_delta, r.delta);
      tr.max_delta = std::fmax(tr.max_delta, r.delta);
      if (r.delta >= 1) { ++tr.steps_one; tr.min_sep_free = std::fmin(tr.min_sep_free, r.separation); }
      if (r.delta > 0 && r.delta < 1) {
        ++tr.steps_scaled;
        tr.max_sep_scaled = std::fmax(tr.max_sep_scaled, r.separation);
        // delta + one bisection cell collides, i.e. the zone there is within T of the inflated
        // human (gjk.hpp); a zone support point moves by at most (T_b / 2)(|v| + v.u) <= T_b |v|
        // per unit delta (eqs. 10-12, constant T_b), so the separation at delta is at most
        // cell T_b v_max + T, v_max the largest link end speed at qd_n.
        WireModel<double, kMaxJoints> w;
        if (wire_model(c, q, qd_n, w) != Status::Ok) { ++tr.errors; break; }
        double v_max = 0;
        for (std::size_t f = 0; f < w.n_frames; ++f) v_max = std::fmax(v_max, w.velocity[f].norm());
        const double cell = std::ldexp(1.0, -int(bisection_steps(cfg.tolerance)));
        const double bound = cell * cfg.braking.Tb * v_max + gjk_touch_tolerance<double>();
        tr.max_sep_excess = std::fmax(tr.max_sep_excess, r.separation - bound);
      }
      if (r.delta <= 0) { ++tr.steps_stopped; stopped_before = true; }
      if (stopped_before && r.delta >= 1) tr.recovered_after_stop = true;
    }
    const ClosedFormResult<double> ref = referee(c, q, qd_n, x, cfg.braking);
    const double d_ref = ref.status == Status::Ok ? ref.delta : 0.0;
    if (moving && r.delta > d_ref + 1e-9) ++tr.violations;
    if (record) {
      WireModel<double, kMaxJoints> w;
      PaperExperimentStep s;
      s.t = t;
      s.tau = st.tau;
      s.delta = r.delta;
      s.separation = r.separation;
      s.human_x = x;
      s.delta_ref = d_ref;
      if (wire_model(c, q, JointVec(r.delta * qd_n), w) == Status::Ok)
        s.tool_speed = w.velocity[w.n_frames - 1].norm();
      tr.steps.push_back(s);
    }
    ctl.step(r.delta);  // scaled time (Section V.A)
  }
  return tr;
}

}  // namespace dz::sim
