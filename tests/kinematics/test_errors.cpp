// Fail-safe behaviour: invalid chains, NaN/Inf inputs, joint limits, preset names, zero-length
// links, and the preset limit tables.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kin_test_util.hpp"
#include "safety/danger_zone/danger_zone.hpp"

namespace dz {
namespace {

using namespace kin_test;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(KinematicsErrors, NonFiniteJointStateIsRejectedAndOutputUntouched) {
  const Chain c = preset(Preset::ComauSmartSix);
  Wire w;
  w.n_frames = 42;
  JV q = JV::Zero(), qd = JV::Zero();
  q[2] = kNaN;
  EXPECT_EQ(wire_model(c, q, qd, w), Status::NonFinite);
  EXPECT_EQ(w.n_frames, 42u);
  q[2] = 0;
  qd[5] = kInf;
  EXPECT_EQ(wire_model(c, q, qd, w), Status::NonFinite);
  qd[5] = -kInf;
  EXPECT_EQ(wire_model(c, q, qd, w), Status::NonFinite);
  EXPECT_EQ(check_joint_limits(c, q, qd), Status::NonFinite);
  EXPECT_EQ(w.n_frames, 42u);
  // Entries beyond n_joints are never read.
  qd[5] = 0;
  q[6] = kNaN;
  EXPECT_EQ(wire_model(c, q, qd, w), Status::Ok);
}

TEST(KinematicsErrors, OverflowingVelocityIsNonFinite) {
  // Finite but huge lengths and speeds: |v| ~ 1e10 m * 1e300 rad/s overflows to Inf.
  Chain c = preset(Preset::ComauSmartSix);
  c.row[1].a = 1e10;
  JV q = JV::Zero(), qd = JV::Constant(1e300);
  Wire w;
  EXPECT_EQ(wire_model(c, q, qd, w), Status::NonFinite);
}

TEST(KinematicsErrors, BadJointCountIsInvalidArgument) {
  Chain c = preset(Preset::ComauSmartSix);
  Wire w;
  const JV z = JV::Zero();
  c.n_joints = 0;
  EXPECT_EQ(c.validate(), Status::InvalidArgument);
  EXPECT_EQ(wire_model(c, z, z, w), Status::InvalidArgument);
  EXPECT_EQ(check_joint_limits(c, z, z), Status::InvalidArgument);
  c.n_joints = kMaxJoints + 1;
  EXPECT_EQ(c.validate(), Status::InvalidArgument);
  EXPECT_EQ(wire_model(c, z, z, w), Status::InvalidArgument);
  c.n_joints = 1;  // a one-joint chain is valid
  EXPECT_EQ(c.validate(), Status::Ok);
  ASSERT_EQ(wire_model(c, z, z, w), Status::Ok);
  EXPECT_EQ(w.n_frames, 2u);
}

TEST(KinematicsErrors, ValidateRejectsBadParameters) {
  const Chain good = preset(Preset::FrankaPanda);
  ASSERT_EQ(good.validate(), Status::Ok);
  Wire w;
  const JV z = JV::Zero();
  {
    Chain c = good;
    c.row[3].a = kNaN;
    EXPECT_EQ(c.validate(), Status::NonFinite);
    EXPECT_EQ(wire_model(c, z, z, w), Status::InvalidArgument);
  }
  {
    Chain c = good;
    c.flange.d = kInf;
    EXPECT_EQ(c.validate(), Status::NonFinite);
  }
  {
    Chain c = good;
    c.q_min[1] = c.q_max[1];
    EXPECT_EQ(c.validate(), Status::OutOfRange);
  }
  {
    Chain c = good;
    c.qd_max[0] = 0;
    EXPECT_EQ(c.validate(), Status::OutOfRange);
  }
  {
    Chain c = good;
    c.qdd_max[6] = -1;
    EXPECT_EQ(c.validate(), Status::OutOfRange);
  }
  {
    Chain c = good;
    c.clearance[7] = -0.01;  // the flange link of the Panda
    EXPECT_EQ(c.validate(), Status::OutOfRange);
    c.clearance[7] = 0.05;
    EXPECT_EQ(c.validate(), Status::Ok);
  }
  {
    Chain c = good;
    c.convention = static_cast<DhConvention>(7);
    EXPECT_EQ(c.validate(), Status::InvalidArgument);
  }
}

TEST(KinematicsErrors, JointLimits) {
  const Chain c = preset(Preset::ComauSmartSix);
  JV q = JV::Zero(), qd = JV::Zero();
  EXPECT_EQ(check_joint_limits(c, q, qd), Status::Ok);
  q[1] = c.q_max[1];  // on the limit is inside
  EXPECT_EQ(check_joint_limits(c, q, qd), Status::Ok);
  q[1] = std::nextafter(c.q_max[1], 10.0);
  EXPECT_EQ(check_joint_limits(c, q, qd), Status::OutOfRange);
  q[1] = 0;
  q[2] = c.q_min[2] - 1e-9;
  EXPECT_EQ(check_joint_limits(c, q, qd), Status::OutOfRange);
  q[2] = 0;
  qd[3] = -c.qd_max[3] * 1.0001;
  EXPECT_EQ(check_joint_limits(c, q, qd), Status::OutOfRange);
  qd[3] = -c.qd_max[3];
  EXPECT_EQ(check_joint_limits(c, q, qd), Status::Ok);
  // wire_model itself does not enforce limits (it is pure kinematics).
  q[0] = 10.0;
  Wire w;
  EXPECT_EQ(wire_model(c, q, qd, w), Status::Ok);
  EXPECT_EQ(check_joint_limits(c, q, qd), Status::OutOfRange);
}

TEST(KinematicsPresets, NamesRoundTrip) {
  for (Preset p : kAllPresets) {
    Preset back = Preset::Ur5e;
    ASSERT_TRUE(preset_from_name(preset_name(p), back)) << preset_name(p);
    EXPECT_EQ(back, p);
  }
  Preset out = Preset::Ur10e;
  EXPECT_FALSE(preset_from_name("nope", out));
  EXPECT_FALSE(preset_from_name("", out));
  EXPECT_FALSE(preset_from_name("ur5", out));
  EXPECT_FALSE(preset_from_name("ur5e ", out));
  EXPECT_FALSE(preset_from_name(nullptr, out));
  EXPECT_EQ(out, Preset::Ur10e);
  EXPECT_STREQ(preset_name(Preset::ComauSmartSix), "comau_smartsix");
  EXPECT_STREQ(preset_name(Preset::KukaIiwa14), "kuka_iiwa14");
  EXPECT_STREQ(preset_name(static_cast<Preset>(99)), "unknown");
  Chain c;
  EXPECT_EQ(make_preset(static_cast<Preset>(99), c), Status::InvalidArgument);
}

TEST(KinematicsPresets, LimitTablesMatchRobotsMd) {
  const double deg = 3.14159265358979323846 / 180.0;
  const Chain co = preset(Preset::ComauSmartSix);
  EXPECT_EQ(co.n_joints, 6u);
  EXPECT_FALSE(co.has_flange);
  EXPECT_EQ(co.n_links(), 6u);
  EXPECT_NEAR(co.q_max[1], 2.705260340591211, 1e-15);  // 155 deg
  EXPECT_NEAR(co.q_min[1], -85 * deg, 1e-15);
  EXPECT_NEAR(co.q_max[5], 47.1238898038469, 1e-13);  // 2700 deg
  const double co_qd[6] = {2.443, 2.793, 2.967, 7.854, 6.545, 9.599};
  const double co_qdd[6] = {6.5, 8.5, 10, 15, 20, 20};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(co.qd_max[i], co_qd[i]);
    EXPECT_EQ(co.qdd_max[i], co_qdd[i]);
    EXPECT_EQ(co.clearance[i], 0.0);
  }
  EXPECT_EQ(kComauPaperBrakingTime, 0.2823);
  EXPECT_EQ(comau_paper_braking_time<float>(), 0.2823f);

  const Chain pa = preset(Preset::FrankaPanda);
  EXPECT_EQ(pa.convention, DhConvention::Modified);
  EXPECT_EQ(pa.n_joints, 7u);
  EXPECT_TRUE(pa.has_flange);
  EXPECT_EQ(pa.n_links(), 8u);
  EXPECT_EQ(pa.flange.d, 0.107);
  EXPECT_EQ(pa.q_max[3], -0.0698);
  EXPECT_EQ(pa.q_min[5], -0.0175);
  EXPECT_EQ(pa.q_max[5], 3.7525);
  EXPECT_EQ(pa.qd_max[4], 2.61);
  EXPECT_EQ(pa.qdd_max[1], 7.5);

  const Chain ku = preset(Preset::KukaIiwa14);
  EXPECT_EQ(ku.n_joints, 7u);
  EXPECT_FALSE(ku.has_flange);
  EXPECT_NEAR(ku.q_max[6], 175 * deg, 1e-15);
  EXPECT_NEAR(ku.q_min[3], -120 * deg, 1e-15);
  EXPECT_EQ(ku.qd_max[3], 1.3089);

  const Chain u10 = preset(Preset::Ur10e);
  EXPECT_EQ(u10.qd_max[0], 2.0944);
  EXPECT_EQ(u10.qd_max[2], 3.1416);
  EXPECT_NEAR(u10.q_max[0], 2 * 3.14159265358979323846, 1e-15);
  for (Preset p : kAllPresets) {
    const Chain c = preset(p);
    ASSERT_EQ(c.validate(), Status::Ok);
    for (std::size_t i = 0; i < c.n_joints; ++i) {
      // Assumed bounds are never above the speed bound per 1 s stop (docs/kinematics.md).
      if (p != Preset::ComauSmartSix && p != Preset::FrankaPanda) {
        EXPECT_LE(c.qdd_max[i], c.qd_max[i] / 1.0);
      }
    }
  }
}

// The float tables are narrowed by the compiler (preset_detail::Tables<S>): every field equals
// the double table narrowed at run time, bit for bit.
TEST(KinematicsPresets, FloatTablesAreTheDoubleTablesNarrowed) {
  for (Preset p : kAllPresets) {
    DhChain<double, kMaxJoints> d;
    DhChain<float, kMaxJoints> f;
    ASSERT_EQ(make_preset(p, d), Status::Ok);
    ASSERT_EQ(make_preset(p, f), Status::Ok);
    EXPECT_EQ(f.convention, d.convention);
    EXPECT_EQ(f.n_joints, d.n_joints);
    EXPECT_EQ(f.has_flange, d.has_flange);
    EXPECT_EQ(f.flange.d, float(d.flange.d));
    for (std::size_t i = 0; i < kMaxJoints; ++i) {
      EXPECT_EQ(f.row[i].d, float(d.row[i].d));
      EXPECT_EQ(f.row[i].a, float(d.row[i].a));
      EXPECT_EQ(f.row[i].alpha, float(d.row[i].alpha));
      EXPECT_EQ(f.row[i].theta_offset, float(d.row[i].theta_offset));
      EXPECT_EQ(f.q_min[i], float(d.q_min[i]));
      EXPECT_EQ(f.q_max[i], float(d.q_max[i]));
      EXPECT_EQ(f.qd_max[i], float(d.qd_max[i]));
      EXPECT_EQ(f.qdd_max[i], float(d.qdd_max[i]));
    }
  }
}

TEST(KinematicsLinks, ZeroLengthLinksAreKept) {
  const Chain c = preset(Preset::ComauSmartSix);
  std::mt19937_64 rng(5);
  for (int t = 0; t < 100; ++t) {
    JV q, qd;
    random_state(c, rng, q, qd);
    Wire w;
    ASSERT_EQ(wire_model(c, q, qd, w), Status::Ok);
    LinkState<double> links[kMaxJoints + 1];
    std::size_t n = 0;
    ASSERT_EQ(link_states(w, links, n), Status::Ok);
    ASSERT_EQ(n, 6u);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(links[i].r_a, w.origin[i]);
      EXPECT_EQ(links[i].r_b, w.origin[i + 1]);
      EXPECT_EQ(links[i].v_a, w.velocity[i]);
      EXPECT_EQ(links[i].v_b, w.velocity[i + 1]);
    }
    // Link 5 (O4 -> O5) has zero length: both ends and both velocities coincide exactly, so its
    // danger zone is a single ball.
    EXPECT_EQ(links[4].r_a, links[4].r_b);
    EXPECT_EQ(links[4].v_a, links[4].v_b);
    DangerZone<double> z;
    ASSERT_EQ(make_danger_zone(links[4], kComauPaperBrakingTime, 1.0, z), Status::Ok);
    EXPECT_EQ(z.o_a, z.o_b);
    EXPECT_EQ(z.R_a, z.R_b);
  }
  // Panda: O1 = O2 and O5 = O6 (links 2 and 6) are zero-length as well; the flange link exists.
  const Chain pa = preset(Preset::FrankaPanda);
  Wire w;
  JV q, qd;
  random_state(pa, rng, q, qd);
  ASSERT_EQ(wire_model(pa, q, qd, w), Status::Ok);
  LinkState<double> links[kMaxJoints + 1];
  std::size_t n = 0;
  ASSERT_EQ(link_states(w, links, n), Status::Ok);
  EXPECT_EQ(n, 8u);
  EXPECT_EQ(links[1].r_a, links[1].r_b);
  EXPECT_EQ(links[5].r_a, links[5].r_b);
  EXPECT_EQ(links[5].v_a, links[5].v_b);
  EXPECT_GT((links[7].r_b - links[7].r_a).norm(), 0.1069);  // flange d = 0.107
}

TEST(KinematicsLinks, LinkStatesRejectsBadWire) {
  Wire w;
  LinkState<double> links[kMaxJoints + 1];
  std::size_t n = 77;
  w.n_frames = 1;
  EXPECT_EQ(link_states(w, links, n), Status::InvalidArgument);
  w.n_frames = kMaxJoints + 3;
  EXPECT_EQ(link_states(w, links, n), Status::InvalidArgument);
  w.n_frames = 3;
  w.velocity[2].y() = kNaN;
  EXPECT_EQ(link_states(w, links, n), Status::NonFinite);
  EXPECT_EQ(n, 77u);
}

}  // namespace
}  // namespace dz
