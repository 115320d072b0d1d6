// BVH loader against hand-computed joint positions, the human geometry and the scripted task.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "sim/human/bvh.hpp"
#include "sim/human/human_model.hpp"
#include "sim/human/scripted_human.hpp"
#include "sim/lib/json_fields.hpp"

namespace dz::sim {
namespace {

// Root with 6 channels (ZYX), a child with XYZ order (non-default), an End Site.
const char* kSmall = R"(HIERARCHY
ROOT Base
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
  JOINT Arm
  {
    OFFSET 1 0 0
    CHANNELS 3 Xrotation Yrotation Zrotation
    End Site
    {
      OFFSET 0 2 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.5
0 0 0 0 0 0 0 0 0
10 20 30 90 0 0 90 0 90
)";

TEST(Bvh, HandComputedPositions) {
  std::istringstream in(kSmall);
  const BvhClip c = parse_bvh(in, "small.bvh");
  ASSERT_EQ(c.joints.size(), 3u);
  EXPECT_EQ(c.n_channels, 9u);
  EXPECT_EQ(c.joints[2].name, "Arm_End");
  EXPECT_DOUBLE_EQ(c.duration(), 1.0);
  // Frame 0: rest pose, offsets add up.
  auto p = bvh_positions(c, c.frames[0]);
  EXPECT_NEAR((p[1] - Vec3<double>(1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((p[2] - Vec3<double>(1, 2, 0)).norm(), 0, 1e-12);
  // Frame 1: root at (10, 20, 30) turned Rz(90): x -> y. Arm: Rx(90) then Rz(90) (listed
  // order X, Y, Z: R = Rx Ry Rz). End offset (0,2,0): Rz(90) -> (-2,0,0); Rx(90) -> (-2,0,0);
  // root Rz(90) -> (0,-2,0). Arm at root + Rz(90)(1,0,0) = (10,21,30); end at (10,19,30).
  p = bvh_positions(c, c.frames[1]);
  EXPECT_NEAR((p[0] - Vec3<double>(10, 20, 30)).norm(), 0, 1e-12);
  EXPECT_NEAR((p[1] - Vec3<double>(10, 21, 30)).norm(), 0, 1e-12);
  EXPECT_NEAR((p[2] - Vec3<double>(10, 19, 30)).norm(), 0, 1e-12);
}

TEST(Bvh, ChannelOrderMatters) {
  // The same angles in the order Z, Y, X give a different end position: (0,2,0) -Rx(90)->
  // (0,0,2) -Rz(90)-> (0,0,2); root Rz(90) keeps it: end = (10,21,32).
  std::string s = kSmall;
  s.replace(s.find("Xrotation Yrotation Zrotation"), 29, "Zrotation Yrotation Xrotation");
  std::istringstream in(s);
  const BvhClip c = parse_bvh(in, "small.bvh");
  const auto p = bvh_positions(c, c.frames[1]);
  EXPECT_NEAR((p[2] - Vec3<double>(10, 21, 32)).norm(), 0, 1e-12);
}

TEST(Bvh, MalformedInputNamesTheLine) {
  std::string s = kSmall;
  s.replace(s.find("10 20 30"), 8, "10 20");  // one value short
  std::istringstream in(s);
  try {
    parse_bvh(in, "bad.bvh");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.bvh:20"), std::string::npos) << e.what();
  }
  std::istringstream in2("HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 1 Wrotation\n}\n");
  EXPECT_THROW(parse_bvh(in2, "x"), InputError);
  EXPECT_THROW(load_bvh("/nonexistent/file.bvh"), InputError);
}

std::shared_ptr<const BvhClip> cmu() {
  return std::make_shared<const BvhClip>(load_bvh(DZ_MOCAP_DIR "/cmu_131_01_start_walk_stop.bvh"));
}

TEST(CmuClip, PlacementZUpAndGeometry) {
  const auto clip = cmu();
  EXPECT_EQ(clip->frames.size(), 995u);
  EXPECT_NEAR(clip->frame_time, 1.0 / 120, 1e-5);
  Placement at;
  at.x = 3.0;
  at.y = 0.5;
  at.yaw = 1.0;
  const MocapHuman h(clip, at);
  const auto p0 = h.joints(0);
  EXPECT_NEAR(p0[0].x(), 3.0, 1e-12);
  EXPECT_NEAR(p0[0].y(), 0.5, 1e-12);
  EXPECT_NEAR(p0[0].z(), 0.95, 0.02);                             // hips ~0.95 m, Z up
  const int head = clip->find("Head_End");
  EXPECT_GT(p0[std::size_t(head)].z(), 1.4);
  // Walks 2.6 m; with yaw the direction rotates but the distance stays.
  const auto p1 = h.joints(h.duration());
  const double walked = std::hypot(p1[0].x() - p0[0].x(), p1[0].y() - p0[0].y());
  EXPECT_NEAR(walked, 2.6, 0.15);
  const HumanGeometry g(*clip);
  EXPECT_EQ(g.n_bones(), 17u);
  EXPECT_EQ(g.mesh(p0).size(), 340u);  // about 350 triangles (Part III)
  const Capsule s = g.shoulder_capsule(p0);
  EXPECT_GT(s.r, 0.12);
  EXPECT_LT(s.r, 0.25);
  EXPECT_NEAR(s.a.z(), s.r, 1e-12);
}

TEST(CmuClip, ScriptedReachStaysBelowArmSpeed) {
  const auto clip = cmu();
  Placement at;
  at.x = 4.0;
  at.yaw = yaw_for_heading(*clip, 3.14159265358979323846);  // walk towards -x
  ReachTask task;
  task.target = Vec3<double>(0.5, 0, 1.0);
  const ScriptedHuman h(clip, at, task);
  const int hand = clip->find("RFingers_End");
  double vmax = 0;
  const double dt = 1.0 / 120;
  // The scripted part (reach, hold, retract, turn, blend). The clip itself has end-site speeds up
  // to 10 m/s (fingertips, toes: marker noise and the swing of the feet), docs/simulator.md.
  const double t_end = h.leave_start() + ScriptedHuman::kTurnTime + ScriptedHuman::kFadeTime;
  for (double t = h.reach_start() - 0.5; t + dt < t_end; t += dt) {
    const auto a = h.joints(t), b = h.joints(t + dt);
    for (std::size_t i = 0; i < a.size(); ++i) vmax = std::fmax(vmax, (b[i] - a[i]).norm() / dt);
  }
  EXPECT_LT(vmax, 2.0);  // ISO 13855 arm speed: the margins' K covers every joint
  // At full reach the hand is on the shoulder-target line, farther than at rest.
  const auto rest = h.joints(h.reach_start()), full = h.joints(h.reach_start() + 2.0);
  EXPECT_LT(full[std::size_t(hand)].x(), rest[std::size_t(hand)].x() - 0.3);
  // Leaves: ends far from where it stood.
  EXPECT_GT(h.joints(h.duration())[0].x(), rest[0].x() + 2.0);
  EXPECT_NEAR(rest[0].x(), 4.0 - 2.6, 0.15);  // walked 2.6 m towards -x
}

}  // namespace
}  // namespace dz::sim
