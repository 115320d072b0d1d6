#include "sim/loop/demo_scenario.hpp"

#include <stdexcept>

#include "safety/kinematics/presets.hpp"

namespace dz::sim {

DemoScenario make_demo_scenario(const DemoOptions& o) {
  DemoScenario d;
  if (make_preset(Preset::ComauSmartSix, d.chain) != Status::Ok)
    throw std::runtime_error("Comau preset failed");
  d.bridge = make_bridge_trajectory(d.chain);
  d.cycle = std::make_unique<PingPongTrajectory>(*d.bridge, o.legs, 0.5);
  d.clip = std::make_shared<const BvhClip>(load_bvh(o.bvh_path));
  Placement at;
  at.x = o.human_x;
  at.y = o.human_y;
  at.yaw = yaw_for_heading(*d.clip, o.heading);
  ReachTask task;
  task.target = o.reach_target;
  d.human = std::make_unique<ScriptedHuman>(d.clip, at, task);
  d.t_end = d.human->duration() + o.tail;
  d.track = std::make_unique<HumanTrack>(*d.human, d.t_end + 2.0);  // + the referee's window
  d.geometry = std::make_unique<HumanGeometry>(*d.clip);
  return d;
}

}  // namespace dz::sim
