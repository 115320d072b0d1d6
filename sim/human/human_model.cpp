#include "sim/human/human_model.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace dz::sim {

MocapHuman::MocapHuman(std::shared_ptr<const BvhClip> clip, Placement where)
    : clip_(std::move(clip)), where_(where) {
  if (!clip_ || clip_->frames.empty()) throw std::invalid_argument("mocap human: empty clip");
  Placement p0 = where_;
  where_.x = 0;
  where_.y = 0;
  const Vec3<double> r0 = to_cell(bvh_positions(*clip_, clip_->frames[0])[0]);
  origin_ = Vec3<double>(r0.x() - p0.x, r0.y() - p0.y, 0);
  where_ = p0;
}

Vec3<double> MocapHuman::to_cell(const Vec3<double>& p) const {
  Vec3<double> z_up = where_.y_up ? Vec3<double>(p.x(), -p.z(), p.y()) : p;
  z_up *= where_.scale;
  const Vec3<double> r = Eigen::AngleAxisd(where_.yaw, Eigen::Vector3d::UnitZ()) * z_up;
  return r - origin_;
}

double yaw_for_heading(const BvhClip& clip, double heading, bool y_up) {
  Placement p;
  p.y_up = y_up;
  const MocapHuman h(std::make_shared<const BvhClip>(clip), p);
  const Vec3<double> d = h.frame_joints(clip.frames.size() - 1)[0] - h.frame_joints(0)[0];
  return heading - std::atan2(d.y(), d.x());
}

std::vector<Vec3<double>> MocapHuman::frame_joints(std::size_t f) const {
  std::vector<Vec3<double>> p = bvh_positions(*clip_, clip_->frames.at(f));
  for (auto& x : p) x = to_cell(x);
  return p;
}

std::vector<Vec3<double>> MocapHuman::joints(double t) const {
  const double x = t / clip_->frame_time;
  const std::size_t last = clip_->frames.size() - 1;
  if (!(x > 0)) return frame_joints(0);
  if (x >= double(last)) return frame_joints(last);
  const std::size_t f = std::size_t(x);
  const double u = x - double(f);
  std::vector<Vec3<double>> a = frame_joints(f);
  const std::vector<Vec3<double>> b = frame_joints(f + 1);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = (1 - u) * a[i] + u * b[i];
  return a;
}

namespace {
const BoneSpec kCmuBones[] = {
    {"Hips", "lowerneck", 0.15},        {"lowerneck", "Head_End", 0.11},
    {"LeftHip", "RightHip", 0.10},      {"LeftCollar", "LeftShoulder", 0.06},
    {"RightCollar", "RightShoulder", 0.06},
    {"LeftShoulder", "LeftElbow", 0.055},  {"RightShoulder", "RightElbow", 0.055},
    {"LeftElbow", "LeftWrist", 0.045},     {"RightElbow", "RightWrist", 0.045},
    {"LeftWrist", "LFingers_End", 0.045},  {"RightWrist", "RFingers_End", 0.045},
    {"LeftHip", "LeftKnee", 0.08},         {"RightHip", "RightKnee", 0.08},
    {"LeftKnee", "LeftAnkle", 0.06},       {"RightKnee", "RightAnkle", 0.06},
    {"LeftAnkle", "LeftToe_End", 0.05},    {"RightAnkle", "RightToe_End", 0.05},
};
}  // namespace

std::vector<std::pair<int, int>> bone_indices(const BvhClip& clip, std::vector<double>* radii) {
  std::vector<std::pair<int, int>> out;
  std::vector<double> r;
  bool cmu = true;
  for (const BoneSpec& b : kCmuBones) {
    const int i = clip.find(b.from), j = clip.find(b.to);
    if (i < 0 || j < 0) { cmu = false; break; }
    out.emplace_back(i, j);
    r.push_back(b.radius);
  }
  if (!cmu) {
    out.clear();
    r.clear();
    for (std::size_t i = 0; i < clip.joints.size(); ++i) {
      const BvhJoint& j = clip.joints[i];
      if (j.parent >= 0 && j.offset.norm() >= 0.03) {
        out.emplace_back(j.parent, int(i));
        r.push_back(0.05);
      }
    }
  }
  if (radii) *radii = r;
  return out;
}

HumanGeometry::HumanGeometry(const BvhClip& clip) {
  bones_ = bone_indices(clip, &radii_);
  l_shoulder_ = clip.find("LeftShoulder");
  r_shoulder_ = clip.find("RightShoulder");
  head_top_ = clip.find("Head_End");
}

std::vector<Capsule> HumanGeometry::capsules(const std::vector<Vec3<double>>& p) const {
  std::vector<Capsule> c;
  for (std::size_t i = 0; i < bones_.size(); ++i)
    c.push_back({p.at(std::size_t(bones_[i].first)), p.at(std::size_t(bones_[i].second)), radii_[i]});
  return c;
}

std::vector<Triangle> HumanGeometry::mesh(const std::vector<Vec3<double>>& p) const {
  constexpr int kSides = 5;
  constexpr double kPi = 3.14159265358979323846;
  std::vector<Triangle> tris;
  for (const Capsule& c : capsules(p)) {
    Vec3<double> axis = c.b - c.a;
    const double len = axis.norm();
    axis = len > 1e-9 ? Vec3<double>(axis / len) : Vec3<double>::UnitZ();
    const Vec3<double> u = axis.unitOrthogonal(), w = axis.cross(u);
    Vec3<double> ra[kSides], rb[kSides];
    // Ring vertices at radius r * cos(36 deg) so the prism's caps (pyramids of height r) and
    // sides stay inside the capsule.
    const double rr = c.r * std::cos(kPi / kSides);
    for (int k = 0; k < kSides; ++k) {
      const double a = 2 * kPi * k / kSides;
      const Vec3<double> d = rr * (std::cos(a) * u + std::sin(a) * w);
      ra[k] = c.a + d;
      rb[k] = c.b + d;
    }
    const Vec3<double> tip_a = c.a - c.r * axis, tip_b = c.b + c.r * axis;
    for (int k = 0; k < kSides; ++k) {
      const int n = (k + 1) % kSides;
      tris.push_back({{ra[k], ra[n], rb[n]}});
      tris.push_back({{ra[k], rb[n], rb[k]}});
      tris.push_back({{tip_a, ra[n], ra[k]}});
      tris.push_back({{tip_b, rb[k], rb[n]}});
    }
  }
  return tris;
}

Capsule HumanGeometry::shoulder_capsule(const std::vector<Vec3<double>>& p) const {
  if (l_shoulder_ < 0 || r_shoulder_ < 0)
    throw std::invalid_argument("shoulder capsule: the clip has no LeftShoulder/RightShoulder");
  const Vec3<double> l = p.at(std::size_t(l_shoulder_)), r = p.at(std::size_t(r_shoulder_));
  const Vec3<double> m = 0.5 * (l + r);
  const double rad = (l - m).norm();
  const double top = head_top_ >= 0 ? std::fmax(p.at(std::size_t(head_top_)).z(), m.z()) : m.z() + 0.3;
  Capsule c;
  c.r = rad;
  c.a = Vec3<double>(m.x(), m.y(), rad);
  c.b = Vec3<double>(m.x(), m.y(), std::fmax(rad, top - rad));
  return c;
}

}  // namespace dz::sim
