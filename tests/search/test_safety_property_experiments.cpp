// The paper's three experiments (Section V.B) as deterministic tests: the Comau follows a
// trapezoidal joint path (5 s, 1 s accel/decel) in scaled time, tau_{k+1} = tau_k + delta dt
// (Section V.A), against a single capsule human inflated by the paper's margin
// v_H (age + control period) (margins.hpp, PaperReproduction policy, 30 Hz perception).
//   1: human far          -> delta = 1 throughout, separation > 0.
//   2: human near         -> 0 < delta < 1 for a while, the zone then touches the human
//                            (separation ~ 0), never a stop, delta returns to 1.
//   3: human too close    -> delta = 0 (stop) until the human walks away, then delta recovers.
// The scenario code is sim/loop/paper_experiments.hpp (shared with `dz sim experiments`).
#include <gtest/gtest.h>

#include <cstdio>

#include "sim/loop/paper_experiments.hpp"

namespace dz {
namespace {

using sim::PaperExperimentTrace;
constexpr double kDuration = 5.0;
constexpr double kDt = 0.01;  // simulation step (the paper's loop is 2 ms; 10 ms keeps it fast)

PaperExperimentTrace run_exp(int which) { return sim::run_paper_experiment(which, kDt, false); }

TEST(PaperExperiments, HumanFarNominalSpeed) {
  const PaperExperimentTrace tr = run_exp(1);
  EXPECT_EQ(tr.errors, 0);
  EXPECT_EQ(tr.violations, 0);  // delta <= the closed-form delta* against the true capsule
  EXPECT_EQ(tr.min_delta, 1.0);
  EXPECT_EQ(tr.steps_scaled, 0);
  EXPECT_EQ(tr.steps_stopped, 0);
  EXPECT_GT(tr.min_sep_free, 0.1);                // the zone never reaches the human
  EXPECT_NEAR(tr.finish_time, kDuration, 2 * kDt);  // nominal duration
}

TEST(PaperExperiments, HumanNearScalesButNeverStops) {
  const PaperExperimentTrace tr = run_exp(2);
  std::printf("exp2: min delta %.4f, scaled steps %d, max separation while scaled %.2e m (max "
              "excess over its bound %.2e m), finish %.2f s\n", tr.min_delta, tr.steps_scaled,
              tr.max_sep_scaled, tr.max_sep_excess, tr.finish_time);
  EXPECT_EQ(tr.errors, 0);
  EXPECT_EQ(tr.violations, 0);  // delta <= the closed-form delta* against the true capsule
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
  const PaperExperimentTrace tr = run_exp(3);
  std::printf("exp3: stopped steps %d, scaled steps %d, finish %.2f s\n", tr.steps_stopped,
              tr.steps_scaled, tr.finish_time);
  EXPECT_EQ(tr.errors, 0);
  EXPECT_EQ(tr.violations, 0);  // delta <= the closed-form delta* against the true capsule
  EXPECT_GT(tr.steps_stopped, 200);  // a real stop (> 2 s), held while the human stays
  EXPECT_TRUE(tr.recovered_after_stop);
  EXPECT_GT(tr.finish_time, 8.0);  // only after the human left
  EXPECT_LT(tr.finish_time, 30.0);
}

}  // namespace
}  // namespace dz
