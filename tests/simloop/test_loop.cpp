// Perception model, referee and the closed loop (a short `dz demo` scenario) against the real core.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "safety/kinematics/presets.hpp"
#include "sim/loop/demo_scenario.hpp"
#include "sim/perception/perception.hpp"
#include "sim/referee/referee.hpp"

namespace dz::sim {
namespace {

DemoOptions short_demo() {
  DemoOptions o;
  o.bvh_path = DZ_MOCAP_DIR "/cmu_131_01_start_walk_stop.bvh";
  o.human_x = 3.4;  // stops about 0.8 m from the tool's plane: the robot must slow and stop
  return o;
}

TEST(Perception, RateLatencyDropsAndBoundedNoise) {
  const DemoScenario d = make_demo_scenario(short_demo());
  PerceptionConfig c;
  c.latency = 0.05;
  c.noise = 0.02;
  c.drop_probability = 0.3;
  c.seed = 7;
  Perception p(*d.track, c), p2(*d.track, c);
  EXPECT_FALSE(p.at(0.049).valid);  // frame 0 is delivered at 0 + latency
  std::uint64_t last = 0;
  int delivered = 0;
  for (int k = 25; k < 1500; ++k) {  // 3 s at 2 ms
    const double t = k * 0.002;
    const PerceivedHuman& h = p.at(t);
    ASSERT_TRUE(h.valid);
    EXPECT_LE(h.capture_time + c.latency, t + 1e-12);
    EXPECT_GE(h.age(t), c.latency - 1e-12);
    if (h.frame != last) { ++delivered; last = h.frame; }
    const auto truth = d.track->joints(h.capture_time);
    for (std::size_t j = 0; j < truth.size(); ++j) EXPECT_LE((h.joints[j] - truth[j]).norm(), c.noise + 1e-12);
  }
  EXPECT_GT(delivered, 50);   // ~90 frames at 30 Hz minus ~30 % drops
  EXPECT_LT(delivered, 80);
  EXPECT_GT(p.dropped(), 15u);
  // Deterministic: the same frame whatever the query pattern.
  const PerceivedHuman a = p2.at(2.0);
  Perception p3(*d.track, c);
  EXPECT_EQ(p3.at(2.0).frame, a.frame);
  EXPECT_EQ((p3.at(2.0).joints[5] - a.joints[5]).norm(), 0.0);
}

TEST(Referee, FlagsAnUnscaledRobotAndNotAStoppedOne) {
  const DemoScenario d = make_demo_scenario(short_demo());
  const Referee ref(d.chain, *d.track, d.geometry->bones(), d.geometry->radii(),
                    product_params_p().braking());
  // The human stands in front of the bridge at the end of its walk-in; the robot crosses.
  const double t = 8.5;
  int flagged = 0, clear_stopped = 0;
  for (double tau = 0.5; tau < 4.6; tau += 0.1) {
    const TrajectorySample x = d.bridge->sample(tau);
    const RefereeVerdict v = ref.check(t, x.q, x.qd, 1.0);
    ASSERT_EQ(v.status, Status::Ok);
    flagged += v.violation ? 1 : 0;
    const RefereeVerdict z = ref.check(t, x.q, x.qd, 0.0);
    clear_stopped += z.violation ? 0 : 1;
    EXPECT_LE(v.delta_ref, 1.0);
  }
  EXPECT_GT(flagged, 5);         // full speed next to the human: the zone reaches the true human
  EXPECT_EQ(clear_stopped, 41);  // a stopped robot never violates
  // Far away (t = 0, human 3.4 m off): full speed is fine.
  const TrajectorySample x = d.bridge->sample(2.5);
  EXPECT_FALSE(ref.check(0.0, x.q, x.qd, 1.0).violation);
}

struct LoopRun {
  LoopResult r;
  std::size_t moving_above_ref{0};
};

LoopRun run_loop(const DemoScenario& d, const SafetyParams<double>& prm, bool lagged, double t_end) {
  LoopConfig cfg;
  cfg.t_end = t_end;
  cfg.lagged = lagged;
  cfg.perception.latency = 0.02;
  cfg.perception.noise = 0.01;
  cfg.perception.drop_probability = 0.1;
  LoopRun out{run_closed_loop(d.chain, *d.cycle, *d.track, *d.geometry, prm, cfg)};
  for (const StepRecord& s : out.r.steps)
    if (s.s > 0 && s.s > s.delta_ref + kRefereeTolerance) ++out.moving_above_ref;
  return out;
}

TEST(ClosedLoop, ShortDemoZeroViolationsForPAndPa) {
  const DemoScenario d = make_demo_scenario(short_demo());
  for (int m = 0; m < 2; ++m) {
    const LoopRun x = run_loop(d, m == 0 ? product_params_p() : product_params_pa(d.chain), false, 10.0);
    const LoopSummary& s = x.r.summary;
    std::printf("%s: cycles %zu violations %zu delta min %.3f mean %.3f stopped %.2f min sep %.3f m\n",
                m == 0 ? "p" : "pa", s.cycles, s.violations, s.delta_min, s.delta_mean,
                s.stopped_fraction, s.min_separation);
    EXPECT_EQ(s.cycles, 5000u);
    EXPECT_EQ(s.core_errors, 0u);
    EXPECT_EQ(s.violations, 0u);
    EXPECT_EQ(x.moving_above_ref, 0u);  // delta_p <= the referee's delta at every moving step
    EXPECT_GT(s.stopped_fraction, 0.05);  // the human came close: the robot had to stop
    EXPECT_LT(s.delta_min, 0.5);
    EXPECT_GT(s.delta_mean, 0.2);       // and it worked before that
  }
}

TEST(ClosedLoop, LaggedControllerViolationsAreMeasured) {
  const DemoScenario d = make_demo_scenario(short_demo());
  const LoopRun x = run_loop(d, product_params_p(), true, 10.0);
  // Reported, not hidden (the lag itself is tested in test_plant.cpp; here the stops fall on
  // leg starts where qd_n ~ 0 and the lag is short).
  std::size_t lag_steps = 0;
  for (const StepRecord& s : x.r.steps) lag_steps += s.s > s.delta + 1e-12 ? 1 : 0;
  std::printf("p_lagged: cycles %zu violations %zu, steps running above delta %zu\n",
              x.r.summary.cycles, x.r.summary.violations, lag_steps);
  EXPECT_EQ(x.r.summary.core_errors, 0u);
  EXPECT_EQ(x.r.summary.violations, x.moving_above_ref);
}

TEST(ClosedLoop, PaperReproductionParamsAreRefusedByTheProductEntry) {
  const DemoScenario d = make_demo_scenario(short_demo());
  SafetyParamsSpec<double> spec;
  spec.margin = paper_margin_params<double>();
  SafetyParams<double> paper;
  ASSERT_EQ(make_paper_reproduction_params(spec, paper), Status::Ok);
  LoopConfig cfg;
  cfg.t_end = 0.2;
  const LoopResult r = run_closed_loop(d.chain, *d.cycle, *d.track, *d.geometry, paper, cfg);
  EXPECT_EQ(r.summary.core_errors, r.summary.cycles);  // InvalidArgument every step ...
  EXPECT_EQ(r.summary.delta_mean, 0.0);               // ... and delta = 0: the robot never moves
  EXPECT_EQ(r.steps.back().tau, 0.0);
}

}  // namespace
}  // namespace dz::sim
