// The referee of the closed loop (docs/simulator.md section 4). It sees the TRUE human (the
// HumanTrack, no perception, no margin) and the robot's ACTUAL motion, and is computed by a
// different algorithm than the δ-search that drove the robot (the closed form of
// closed_form.hpp, the core's diverse channel).
//
// Definition. At control step k the robot is at q_k and runs during the period at the applied
// scaling s (actual joint velocity s qd_n(tau_k); s = delta_k for the immediate controller, the
// lagged one's own s otherwise). Let T(s) = T_r + T_b(s) be the braking time of the product's
// braking policy at that velocity (braking.hpp: constant, or eq. 14 at s qd_n). Let H_k be the
// true human over [t_k, t_k + T(s)]: the union of the body capsules at every instant of the
// window. The referee's delta_ref = the closed-form delta* of the chain at (q_k, qd_n) against
// H_k (conservative: never above the true optimum), computed in two stages: coarse, the capsules
// at t_k with their radius grown by the largest displacement of their end joints over the window
// (a point of a segment moves at most as far as its farther end); if that flags the step, sharp:
// the capsules at every track sample in the window, each grown by its displacement to the next
// sample (the track is linear in between), delta_ref = the smallest. Step k is a SAFETY VIOLATION
// iff the robot moves
// (s > 0) and s > delta_ref + kRefereeSlack: the danger zone at the actual velocity and the real
// braking time reaches where the human actually is before the robot can have stopped.
// A stopped robot (s = 0) has no danger zone beyond its links; the human touching a stopped robot
// is counted as `contact_while_stopped`, not as a violation (ISO/TS 15066 5.5.4).
#pragma once
#include <vector>

#include "safety/geometry/shapes.hpp"
#include "safety/kinematics/dh_chain.hpp"
#include "safety/search/braking.hpp"
#include "sim/human/human_track.hpp"
#include "sim/plant/trajectory.hpp"

namespace dz::sim {

inline constexpr double kRefereeTolerance = 1e-9;

struct RefereeVerdict {
  bool ok{false};          // false: the closed form failed (status below); counted as violation
  Status status{Status::InvalidArgument};
  double delta_ref{0};     // closed-form delta* against the true swept human
  double window{0};        // s, T(s)
  double separation{0};    // m, true distance robot link capsules <-> true human capsules at t_k
  bool violation{false};
  bool contact{false};     // separation <= 0
};

class Referee {
 public:
  // All references must outlive the referee. `human_bones`: the body capsules' joint indices and
  // radii (HumanGeometry via bone_indices).
  Referee(const DhChain<double, kMaxJoints>& chain, const HumanTrack& truth,
          std::vector<std::pair<int, int>> bones, std::vector<double> radii,
          const BrakingPolicy<double>& braking);
  RefereeVerdict check(double t, const JointVec& q, const JointVec& qd_n, double s) const;
  // True distance robot <-> human at t (m): the link segments minus their clearance against the
  // body capsules. Exposed for the summary's minimum separation.
  double separation(double t, const JointVec& q) const;

 private:
  double delta_against(const std::vector<Sphere<double>>& spheres, const JointVec& q,
                       const JointVec& qd_n, Status& st) const;
  const DhChain<double, kMaxJoints>& chain_;
  const HumanTrack& truth_;
  std::vector<std::pair<int, int>> bones_;
  std::vector<double> radii_;
  BrakingPolicy<double> braking_;
};

}  // namespace dz::sim
