#include "sim/human/scripted_human.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dz::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
double quintic_blend(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10 - 15 * u + 6 * u * u);
}
}  // namespace

ScriptedHuman::ScriptedHuman(std::shared_ptr<const BvhClip> clip, Placement walk_in,
                             ReachTask task, bool leave)
    : clip_(clip), in_(clip, walk_in), task_(task) {
  if (!(task.reach_time > 0) || task.hold_time < 0 || task.wait_before < 0 || task.wait_after < 0)
    throw std::invalid_argument("reach task: reach_time > 0 and non-negative waits");
  shoulder_ = clip_->find(task.right_arm ? "RightShoulder" : "LeftShoulder");
  if (shoulder_ < 0) throw std::invalid_argument("reach task: the clip has no shoulder joint");
  // The arm = every joint whose ancestor chain contains the shoulder (parents precede children).
  std::vector<double> len(clip_->joints.size(), -1.0);
  len[std::size_t(shoulder_)] = 0;
  for (std::size_t i = std::size_t(shoulder_) + 1; i < clip_->joints.size(); ++i) {
    const int p = clip_->joints[i].parent;
    if (p >= 0 && len[std::size_t(p)] >= 0) {
      len[i] = len[std::size_t(p)] + clip_->joints[i].offset.norm() * walk_in.scale;
      arm_.push_back(int(i));
      arm_len_.push_back(len[i]);
    }
  }
  if (leave) {
    const std::vector<Vec3<double>> end = in_.frame_joints(clip_->frames.size() - 1);
    Placement out = walk_in;
    out.x = end[0].x();
    out.y = end[0].y();
    out.yaw = walk_in.yaw + kPi;
    out_ = std::make_unique<MocapHuman>(clip_, out);
    // Turn from the last pose's shoulder line to the walk-out's first one (about 180 deg).
    const int l = clip_->find(task.right_arm ? "LeftShoulder" : "RightShoulder");
    if (l >= 0) {
      const std::vector<Vec3<double>> b = out_->joints(0);
      const Vec3<double> u = end[std::size_t(l)] - end[std::size_t(shoulder_)];
      const Vec3<double> v = b[std::size_t(l)] - b[std::size_t(shoulder_)];
      double a = std::atan2(v.y(), v.x()) - std::atan2(u.y(), u.x());
      while (a <= 0) a += 2 * kPi;  // turn counter-clockwise, in (0, 2 pi]
      while (a > 2 * kPi) a -= 2 * kPi;
      turn_angle_ = a;
    }
  }
}

double ScriptedHuman::duration() const {
  return leave_start() + (out_ ? kTurnTime + kFadeTime + out_->duration() : 0.0);
}

std::vector<Vec3<double>> ScriptedHuman::reach_pose(double w) const {
  std::vector<Vec3<double>> p = in_.frame_joints(clip_->frames.size() - 1);
  const Vec3<double> s = p[std::size_t(shoulder_)];
  Vec3<double> dir = task_.target - s;
  dir = dir.norm() > 1e-9 ? Vec3<double>(dir.normalized()) : Vec3<double>::UnitX();
  for (std::size_t k = 0; k < arm_.size(); ++k) {
    Vec3<double>& x = p[std::size_t(arm_[k])];
    const Vec3<double> rest = x - s;
    const double d_rest = rest.norm();
    const Vec3<double> u_rest = d_rest > 1e-9 ? Vec3<double>(rest / d_rest) : dir;
    Vec3<double> u = (1 - w) * u_rest + w * dir;
    u = u.norm() > 1e-9 ? Vec3<double>(u.normalized()) : dir;
    x = s + ((1 - w) * d_rest + w * arm_len_[k]) * u;
  }
  return p;
}

std::vector<Vec3<double>> ScriptedHuman::joints(double t) const {
  if (t < in_.duration()) return in_.joints(t);
  const double r0 = reach_start(), rt = task_.reach_time;
  if (t < leave_start()) {
    double w = 0;
    if (t < r0) w = 0;
    else if (t < r0 + rt) w = quintic_blend((t - r0) / rt);
    else if (t < r0 + rt + task_.hold_time) w = 1;
    else w = 1 - quintic_blend((t - r0 - rt - task_.hold_time) / rt);
    return reach_pose(w);
  }
  if (!out_) return reach_pose(0);
  const double tl = t - leave_start();
  if (tl < kTurnTime + kFadeTime) {
    std::vector<Vec3<double>> p = reach_pose(0);
    const Vec3<double> c(p[0].x(), p[0].y(), 0);
    const Eigen::AngleAxisd turn(turn_angle_ * quintic_blend(tl / kTurnTime),
                                 Eigen::Vector3d::UnitZ());
    for (auto& x : p) x = c + turn * (x - c);
    if (tl > kTurnTime) {
      const double w = quintic_blend((tl - kTurnTime) / kFadeTime);
      const std::vector<Vec3<double>> b = out_->joints(0);
      for (std::size_t i = 0; i < p.size(); ++i) p[i] = (1 - w) * p[i] + w * b[i];
    }
    return p;
  }
  return out_->joints(tl - kTurnTime - kFadeTime);
}

}  // namespace dz::sim
