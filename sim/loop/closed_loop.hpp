// The closed loop of the simulator (docs/simulator.md section 5): every control period dt
//   1. perception delivers the newest frame of the true human (sim/perception)
//   2. the human geometry of that frame (capsules, mesh, shoulder capsule or points) is inflated
//      by the core's human margin at the frame's age (safety_params.hpp human_margin)
//   3. the REAL safety core computes delta through the product entry (validated_search.hpp,
//      strict SafetyParams); any error -> delta = 0
//   4. the controller model applies it (sim/plant: immediate or lagged scaled time)
//   5. the referee checks the step against the true human (sim/referee)
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "safety/search/delta_search.hpp"
#include "safety/search/safety_params.hpp"
#include "sim/human/human_model.hpp"
#include "sim/human/human_track.hpp"
#include "sim/perception/perception.hpp"
#include "sim/plant/controller.hpp"
#include "sim/referee/referee.hpp"

namespace dz::sim {

enum class HumanRepr { Capsules, Mesh, ShoulderCapsule, Points };
const char* repr_name(HumanRepr r);

struct LoopConfig {
  double dt{0.002};      // s, control period (Section V.A)
  double t_end{30.0};    // s, wall-time limit (the run also ends when the trajectory is done)
  HumanRepr repr{HumanRepr::Capsules};
  PerceptionConfig perception{};
  double max_age{0.25};  // s, older perception -> delta = 0 (stale input, fail safe)
  bool lagged{false};    // LaggedController with the chain's qdd_max
  SearchConfig<double> search{};
};

// What one control step saw and did. delta: the core's command; s: the applied scaling.
struct StepRecord {
  double t{0}, tau{0}, delta{0}, s{0}, delta_ref{0};
  double separation{0};      // m, true robot-human distance
  double margin{0};          // m, human margin applied (0 without a frame)
  double age{0};             // s, perception age (-1 without a frame)
  double compute_us{0};      // wall time of the core call (us)
  double tool_speed{0};      // m/s, actual tool-point speed
  Vec3<double> tool = Vec3<double>::Zero();
  int status{0};             // core Status (0 = Ok)
  int referee_status{0};     // referee's closed-form Status (0 = Ok)
  bool violation{false};
  bool contact_stopped{false};
  std::vector<double> extra;  // filled by LoopHooks::after_step (e.g. would-be deltas)
};

struct LoopSummary {
  std::size_t cycles{0}, violations{0}, core_errors{0}, stale_steps{0}, contact_stopped{0};
  std::uint64_t frames_dropped{0};
  double delta_min{1}, delta_mean{0}, scaled_fraction{0}, stopped_fraction{0};
  double min_separation{1e9}, min_delta_ref_gap{1e9};  // min over steps of delta_ref - s
  double compute_median_us{0}, compute_max_us{0};
  double finish_time{-1};  // s, when the nominal trajectory completed (-1: not within t_end)
};

// Context given to hooks: the state the core saw and the perceived, inflated human.
struct StepContext {
  double t{0}, age{0}, margin{0};
  const JointVec* q{nullptr};
  const JointVec* qd_n{nullptr};
  const std::vector<Vec3<double>>* perceived_joints{nullptr};
};

struct LoopHooks {
  std::function<void(const StepContext&, StepRecord&)> after_step;
};

struct LoopResult {
  std::vector<StepRecord> steps;
  LoopSummary summary;
};

LoopResult run_closed_loop(const DhChain<double, kMaxJoints>& chain,
                           const NominalTrajectory& traj, const HumanTrack& truth,
                           const HumanGeometry& geometry, const SafetyParams<double>& params,
                           const LoopConfig& cfg, const LoopHooks& hooks = {});

// The product parameter sets of the methods p and pa (strict: T_r = one control period,
// ISO/TS 15066 margin). p: constant T_b = 0.2823 s (Section IV.A); pa: eq. 14 with qdd_max.
SafetyParams<double> product_params_p(double dt = 0.002);
SafetyParams<double> product_params_pa(const DhChain<double, kMaxJoints>& chain, double dt = 0.002);

}  // namespace dz::sim
