// A scripted manual task around a mocap clip (docs/simulator.md section 2.3):
//   [0, D)            walk in: the clip, placed by `walk_in` (D = the clip's duration)
//   reach phase       standing in the clip's last pose, one arm swings from its rest pose to
//                     point straight at `target` (quintic blend over `reach_time`), holds it
//                     for `hold_time` and returns over `reach_time`
//   turn              (if `leave`) the last pose turns about the root's vertical axis (to the
//                     walk-out's shoulder line, about 180 deg)
//                     over kTurnTime, then blends into the walk-out's first pose over kFadeTime
//   walk out          the same clip turned by 180 deg, starting where the walk-in stopped;
//                     afterwards the last pose of the walk-out.
// The arm's joints keep their distance from the shoulder blended between the rest pose and the
// stretched arm (cumulative bone lengths), so the hand moves at most 1.875 L / reach_time
// (L = shoulder to fingertip, about 0.65 m) along the arc it sweeps; < 2 m/s at 1.5 s.
#pragma once
#include <memory>
#include <string>

#include "sim/human/human_model.hpp"

namespace dz::sim {

struct ReachTask {
  Vec3<double> target = Vec3<double>::Zero();  // m, cell frame, where the arm points
  double reach_time{1.5};                      // s, extend (and retract) duration
  double hold_time{2.0};                       // s
  double wait_before{0.5};                     // s, standing still before reaching
  double wait_after{0.5};                      // s, standing still before leaving
  bool right_arm{true};
};

class ScriptedHuman : public HumanModel {
 public:
  ScriptedHuman(std::shared_ptr<const BvhClip> clip, Placement walk_in, ReachTask task,
                bool leave = true);
  double duration() const override;
  std::vector<Vec3<double>> joints(double t) const override;
  const BvhClip& clip() const override { return *clip_; }
  double reach_start() const { return in_.duration() + task_.wait_before; }
  double reach_end() const { return reach_start() + 2 * task_.reach_time + task_.hold_time; }
  double leave_start() const { return reach_end() + task_.wait_after; }
  static constexpr double kTurnTime = 2.5;  // s (fingertips ~0.5 m off the axis: < 2 m/s)
  static constexpr double kFadeTime = 1.5;  // s (the clip's first and last poses differ by up to 0.8 m at the hands)

 private:
  std::vector<Vec3<double>> reach_pose(double w) const;  // w in [0, 1]
  std::shared_ptr<const BvhClip> clip_;
  MocapHuman in_;
  std::unique_ptr<MocapHuman> out_;
  ReachTask task_;
  int shoulder_{-1};
  std::vector<int> arm_;          // joints below the shoulder (the arm's subtree)
  std::vector<double> arm_len_;   // cumulative bone length from the shoulder to each
  double turn_angle_{3.14159265358979323846};  // rad, last pose -> walk-out's first pose
};

}  // namespace dz::sim
