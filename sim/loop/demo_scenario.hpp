// The scenario of `dz demo` (docs/simulator.md section 6), shared by the command and its test:
// the Comau Smart SiX palletizing on the bridge path (forward, 0.5 s dwell, backward, ...) while
// the CMU clip walks in towards the robot, reaches into the robot's path with the right arm,
// holds, retracts, turns and walks away.
#pragma once
#include <memory>
#include <string>

#include "sim/human/scripted_human.hpp"
#include "sim/loop/closed_loop.hpp"
#include "sim/plant/bridge_path.hpp"
#include "sim/plant/repeated_trajectory.hpp"

namespace dz::sim {

struct DemoOptions {
  std::string bvh_path;           // the mocap clip
  double human_x{4.2}, human_y{0.0};  // m, where the walk-in starts (root floor projection)
  double heading{3.14159265358979323846};  // rad, walking direction (pi: towards the robot)
  Vec3<double> reach_target{1.0, 0.0, 0.93};  // m, the top of the bridge
  double tail{1.5};               // s, simulated after the human has left
  int legs{10};                   // bridge legs programmed (more than the run needs)
};

struct DemoScenario {
  DhChain<double, kMaxJoints> chain;
  std::unique_ptr<CartesianPathTrajectory> bridge;
  std::unique_ptr<PingPongTrajectory> cycle;
  std::shared_ptr<const BvhClip> clip;
  std::unique_ptr<ScriptedHuman> human;
  std::unique_ptr<HumanTrack> track;
  std::unique_ptr<HumanGeometry> geometry;
  double t_end{0};  // s, the human's script plus the tail
};

// Throws InputError (unreadable/malformed BVH) or std::runtime_error.
DemoScenario make_demo_scenario(const DemoOptions& o);

}  // namespace dz::sim
