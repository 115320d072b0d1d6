// Human models of the simulator (docs/simulator.md section 2), all in the cell frame (Z up, m):
//   MocapHuman      a BVH clip (any BVH) placed and rotated in the cell; joint positions at any t
//                   (linear interpolation between frames, clamped to the clip)
//   ScriptedHuman   a timeline of mocap segments and scripted manual tasks (reach_task.hpp)
// and the geometry derived from joint positions:
//   capsule skeleton (human_capsules), triangle mesh (human_mesh, about 350 triangles for the CMU
//   skeleton), the single shoulder-to-shoulder capsule of the experiments (shoulder_capsule,
//   Section V.A), points (human_points).
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "sim/human/bvh.hpp"

namespace dz::sim {

// Placement of a BVH clip in the cell: the file's axes are first mapped to Z up
// ((x, y, z)_file -> (x, -z, y) for a Y-up file; identity for a Z-up file), scaled to metres,
// rotated by `yaw` about the cell's Z axis and translated so that the root's floor projection at
// frame 0 lands on (x, y). The root's height is kept (the file's floor is z = 0).
struct Placement {
  double x{0}, y{0};  // m, root position at frame 0 (floor projection)
  double yaw{0};      // rad, about Z, applied after the axis mapping
  double scale{1};    // file units -> m
  bool y_up{true};
};

// The yaw that makes the clip's net walking direction (root, first to last frame, floor
// projection) point along `heading` (rad, from the cell's +X axis towards +Y).
double yaw_for_heading(const BvhClip& clip, double heading, bool y_up = true);

struct Capsule {
  Vec3<double> a = Vec3<double>::Zero(), b = Vec3<double>::Zero();
  double r{0};  // m
};

struct Triangle {
  Vec3<double> v[3];
};

// A human body as joints (cell frame) and bones (capsules between two joints).
struct BoneSpec {
  std::string from, to;  // joint names of the clip
  double radius;         // m
};

class HumanModel {
 public:
  virtual ~HumanModel() = default;
  virtual double duration() const = 0;
  virtual std::vector<Vec3<double>> joints(double t) const = 0;  // cell frame
  virtual const BvhClip& clip() const = 0;                        // joint names and hierarchy
};

class MocapHuman : public HumanModel {
 public:
  MocapHuman(std::shared_ptr<const BvhClip> clip, Placement where);
  double duration() const override { return clip_->duration(); }
  std::vector<Vec3<double>> joints(double t) const override;
  const BvhClip& clip() const override { return *clip_; }
  std::vector<Vec3<double>> frame_joints(std::size_t f) const;

 private:
  Vec3<double> to_cell(const Vec3<double>& p) const;
  std::shared_ptr<const BvhClip> clip_;
  Placement where_;
  Vec3<double> origin_ = Vec3<double>::Zero();  // root at frame 0 in the rotated axes
};

// The bones of the CMU skeleton (17 capsules: torso, head, pelvis, clavicles, arms, hands,
// legs, feet) when every name exists in the clip; otherwise every parent-child bone at least
// 3 cm long with radius 5 cm (any BVH).
std::vector<std::pair<int, int>> bone_indices(const BvhClip& clip, std::vector<double>* radii);

class HumanGeometry {
 public:
  explicit HumanGeometry(const BvhClip& clip);
  std::vector<Capsule> capsules(const std::vector<Vec3<double>>& joints) const;
  // A pentagonal prism with pyramid caps around every bone capsule (20 triangles per bone; 340
  // for the CMU skeleton), its vertices at the capsule's radius: it approximates the capsule and
  // lies inside it.
  std::vector<Triangle> mesh(const std::vector<Vec3<double>>& joints) const;
  // Section V.A: vertical capsule whose axis passes through the midpoint m of the shoulders,
  // radius |shoulder - m|, from the floor (z = r) to the top of the head (or m.z + 0.3 m).
  Capsule shoulder_capsule(const std::vector<Vec3<double>>& joints) const;
  // Every joint position (End Sites included): the point human of Part I.
  std::vector<Vec3<double>> points(const std::vector<Vec3<double>>& joints) const { return joints; }
  std::size_t n_bones() const { return bones_.size(); }
  const std::vector<std::pair<int, int>>& bones() const { return bones_; }
  const std::vector<double>& radii() const { return radii_; }

 private:
  std::vector<std::pair<int, int>> bones_;
  std::vector<double> radii_;
  int l_shoulder_{-1}, r_shoulder_{-1}, head_top_{-1};
};

}  // namespace dz::sim
