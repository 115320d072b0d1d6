// The paper's three experiments (Section V.B) as deterministic tests: the Comau follows a
// trapezoidal joint path (5 s, 1 s accel/decel) in scaled time, tau_{k+1} = tau_k + delta dt
// (Section V.A), against a single capsule human inflated by the paper's margin
// v_H (age + control period) (margins.hpp, PaperReproduction policy, 30 Hz perception).
//   1: human far          -> delta = 1 throughout, separation > 0.
//   2: human near         -> 0 < delta < 1 for a while, the zone then touches the human
//                            (separation ~ 0), never a stop, delta returns to 1.
//   3: human too close    -> delta = 0 (stop) until the human walks away, then delta recovers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "safety/kinematics/presets.hpp"
#include "safety/search/delta_search.hpp"
#include "safety/search/margins.hpp"

namespace dz {
namespace {

using JV = JointVector<double, kMaxJoints>;

constexpr double kDuration = 5.0, kAccel = 1.0;
constexpr double kDt = 0.01;  // simulation step (the paper's loop is 2 ms; 10 ms keeps it fast)

// Trapezoidal profile on [0, 5] s: path parameter sigma(tau) in [0,1] and its rate.
void trapezoid(double tau, double& sigma, double& rate) {
  const double v = 1.0 / (kDuration - kAccel);  // cruise rate
  if (tau <= 0) { sigma = 0; rate = 0; return; }
  if (tau >= kDuration) { sigma = 1; rate = 0; return; }
  if (tau < kAccel) { sigma = 0.5 * v * tau * tau / kAccel; rate = v * tau / kAccel; return; }
  if (tau < kDuration - kAccel) { sigma = 0.5 * v * kAccel + v * (tau - kAccel); rate = v; return; }
  const double u = kDuration - tau;
  sigma = 1 - 0.5 * v * u * u / kAccel;
  rate = v * u / kAccel;
}

struct Trace {
  double min_delta = 2, max_delta = -1, min_sep_free = 1e9, max_sep_scaled = -1;
  double max_sep_excess = -1e9;  // max over scaled steps of separation - its derived bound
  int steps_scaled = 0, steps_stopped = 0, steps_one = 0, errors = 0;
  double finish_time = -1;
  bool recovered_after_stop = false;
};

// human_x(t): position of the capsule axis (x, 0, 0)-(x, 0, 1.8) at wall time t.
template <class F>
Trace run(F human_x, double t_end) {
  DhChain<double, kMaxJoints> c;
  EXPECT_EQ(make_preset(Preset::ComauSmartSix, c), Status::Ok);
  JV q0 = JV::Zero(), q1 = JV::Zero();
  const double a0[6] = {-1.0, 0.3, -0.4, 0, 0.6, 0}, a1[6] = {1.0, 0.3, -0.4, 0, 0.6, 0};
  for (int i = 0; i < 6; ++i) { q0[i] = a0[i]; q1[i] = a1[i]; }
  double margin = 0;
  EXPECT_EQ(human_margin(paper_margin_params<double>(), 1.0 / 30.0,
                         MarginConstants<double>::kControlPeriod, 0.0, 0.0, 1.0, margin),
            Status::Ok);
  SearchConfig<double> cfg;
  cfg.method = ZoneMethod::Analytic;
  cfg.tolerance = 1e-3;
  cfg.braking.Tb = 0.2823;  // paper
  Trace tr;
  double tau = 0;
  bool stopped_before = false;
  for (int k = 0; k * kDt <= t_end; ++k) {
    const double t = k * kDt;
    if (tau >= kDuration) { tr.finish_time = t; break; }
    double sigma = 0, rate = 0;
    trapezoid(tau, sigma, rate);
    const JV q = q0 + sigma * (q1 - q0), qd_n = rate * (q1 - q0);
    ObstacleSet<double> set(gjk_touch_tolerance<double>());
    const double x = human_x(t);
    EXPECT_EQ(set.add_capsule(Vec3<double>(x, 0, 0), Vec3<double>(x, 0, 1.8), 0.2, margin),
              Status::Ok);
    const DeltaResult<double> r = delta_search(c, q, qd_n, set, cfg);
    if (r.status != Status::Ok) { ++tr.errors; break; }
    const bool moving = rate > 0;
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
        EXPECT_EQ(wire_model(c, q, qd_n, w), Status::Ok);
        double v_max = 0;
        for (std::size_t f = 0; f < w.n_frames; ++f) v_max = std::fmax(v_max, w.velocity[f].norm());
        const double cell = std::ldexp(1.0, -int(bisection_steps(cfg.tolerance)));
        const double bound = cell * cfg.braking.Tb * v_max + gjk_touch_tolerance<double>();
        tr.max_sep_excess = std::fmax(tr.max_sep_excess, r.separation - bound);
      }
      if (r.delta <= 0) { ++tr.steps_stopped; stopped_before = true; }
      if (stopped_before && r.delta >= 1) tr.recovered_after_stop = true;
    }
    tau += r.delta * kDt;  // scaled time (Section V.A)
  }
  return tr;
}

TEST(PaperExperiments, HumanFarNominalSpeed) {
  const Trace tr = run([](double) { return 2.2; }, 20.0);
  EXPECT_EQ(tr.errors, 0);
  EXPECT_EQ(tr.min_delta, 1.0);
  EXPECT_EQ(tr.steps_scaled, 0);
  EXPECT_EQ(tr.steps_stopped, 0);
  EXPECT_GT(tr.min_sep_free, 0.1);                // the zone never reaches the human
  EXPECT_NEAR(tr.finish_time, kDuration, 2 * kDt);  // nominal duration
}

TEST(PaperExperiments, HumanNearScalesButNeverStops) {
  const Trace tr = run([](double) { return 1.3; }, 30.0);
  std::printf("exp2: min delta %.4f, scaled steps %d, max separation while scaled %.2e m (max "
              "excess over its bound %.2e m), finish %.2f s\n", tr.min_delta, tr.steps_scaled,
              tr.max_sep_scaled, tr.max_sep_excess, tr.finish_time);
  EXPECT_EQ(tr.errors, 0);
  EXPECT_GT(tr.steps_scaled, 10);
  EXPECT_GT(tr.min_delta, 0.0);       // not forced to stop
  EXPECT_LT(tr.min_delta, 0.9);
  EXPECT_EQ(tr.steps_stopped, 0);
  EXPECT_LE(tr.max_sep_excess, 0.0);  // touching within one bisection cell while delta < 1
  EXPECT_GE(tr.max_sep_scaled, 0.0);
  EXPECT_GT(tr.steps_one, 10);          // nominal speed before and after
  EXPECT_GT(tr.finish_time, kDuration + 0.2);  // slowed down ...
  EXPECT_LT(tr.finish_time, 30.0);             // ... but completed
}

TEST(PaperExperiments, HumanTooCloseStopsThenRecovers) {
  // Stands at 1.0 m, then walks away at 1.6 m/s from t = 8 s.
  auto x = [](double t) { return t < 8.0 ? 1.0 : std::fmin(3.0, 1.0 + 1.6 * (t - 8.0)); };
  const Trace tr = run(x, 30.0);
  std::printf("exp3: stopped steps %d, scaled steps %d, finish %.2f s\n", tr.steps_stopped,
              tr.steps_scaled, tr.finish_time);
  EXPECT_EQ(tr.errors, 0);
  EXPECT_GT(tr.steps_stopped, 200);  // a real stop (> 2 s), held while the human stays
  EXPECT_TRUE(tr.recovered_after_stop);
  EXPECT_GT(tr.finish_time, 8.0);  // only after the human left
  EXPECT_LT(tr.finish_time, 30.0);
}

}  // namespace
}  // namespace dz
