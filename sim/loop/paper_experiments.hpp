// The paper's three experiments (Section V.B), one implementation for the test
// (tests/search/test_safety_property_experiments.cpp) and `dz sim experiments`: the Comau follows a
// trapezoidal joint path (5 s, 1 s accel/decel; q from (-1, 0.3, -0.4, 0, 0.6, 0) to
// (1, 0.3, -0.4, 0, 0.6, 0) rad) in scaled time, tau_{k+1} = tau_k + delta dt (Section V.A),
// against a single vertical capsule human (axis (x, 0, 0)-(x, 0, 1.8) m, radius 0.2 m) inflated
// by the paper's margin v_H (age + control period) (margins.hpp PaperReproduction, 30 Hz
// perception: age 1/30 s), constant T_b = 0.2823 s, analytic zones, tolerance 1e-3:
//   1 human far       x = 2.2 m                                 -> delta = 1 throughout
//   2 human near      x = 1.3 m                                 -> scaled, never stopped
//   3 human too close x = 1.0 m, walks away at 1.6 m/s from 8 s -> stop, then recovery
// Referee (instantaneous, as the paper claims it): the closed-form delta* of the state against
// the TRUE capsule at t (spheres covering it, no margin); a step with delta > delta* is a
// violation.
#pragma once
#include <vector>

namespace dz::sim {

struct PaperExperimentStep {
  double t{0}, tau{0}, delta{0}, separation{0}, tool_speed{0}, human_x{0}, delta_ref{0};
};

struct PaperExperimentTrace {
  double min_delta = 2, max_delta = -1, min_sep_free = 1e9, max_sep_scaled = -1;
  double max_sep_excess = -1e9;  // max over scaled steps of separation - its derived bound
  int steps_scaled = 0, steps_stopped = 0, steps_one = 0, errors = 0, violations = 0;
  double finish_time = -1;
  bool recovered_after_stop = false;
  std::vector<PaperExperimentStep> steps;  // every step (when record)
};

double paper_experiment_human_x(int which, double t);  // which = 1, 2, 3
double paper_experiment_t_end(int which);              // s: 20, 30, 30
PaperExperimentTrace run_paper_experiment(int which, double dt, bool record);

}  // namespace dz::sim
