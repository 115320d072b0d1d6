// Forward kinematics against an INDEPENDENT reference: the raw tables of docs/kinematics.md are typed in
// again here and multiplied as elementary 4x4 homogeneous matrices (no library internals), plus
// literal frame origins computed by hand, so that a typo in a preset table is caught.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "kin_test_util.hpp"

namespace dz {
namespace {

using namespace kin_test;

constexpr double kPi = 3.14159265358979323846;

// ---- tiny independent 4x4 homogeneous algebra ----
struct M4 {
  double m[4][4];
};
M4 identity() {
  M4 r{};
  for (int i = 0; i < 4; ++i) r.m[i][i] = 1.0;
  return r;
}
M4 mul(const M4& x, const M4& y) {
  M4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) r.m[i][j] += x.m[i][k] * y.m[k][j];
  return r;
}
M4 rot_z(double t) {
  M4 r = identity();
  r.m[0][0] = std::cos(t);
  r.m[0][1] = -std::sin(t);
  r.m[1][0] = std::sin(t);
  r.m[1][1] = std::cos(t);
  return r;
}
M4 rot_x(double t) {
  M4 r = identity();
  r.m[1][1] = std::cos(t);
  r.m[1][2] = -std::sin(t);
  r.m[2][1] = std::sin(t);
  r.m[2][2] = std::cos(t);
  return r;
}
M4 trans(double x, double y, double z) {
  M4 r = identity();
  r.m[0][3] = x;
  r.m[1][3] = y;
  r.m[2][3] = z;
  return r;
}

struct RawRow {
  double d, a, alpha, theta;  // for modified tables: a = a(i-1), alpha = alpha(i-1)
};
struct RawRobot {
  bool modified;
  std::vector<RawRow> joints;
  bool flange;
  RawRow flange_row;
};

// Tables copied from docs/kinematics.md (the manufacturers' published tables).
RawRobot raw(Preset p) {
  const double h = kPi / 2;
  switch (p) {
    case Preset::ComauSmartSix:
      return {false,
              {{0.450, 0.150, -h, 0}, {0, 0.590, 0, -h}, {0, 0.130, -h, 0}, {0.64707, 0, h, 0},
               {0, 0, -h, 0}, {0.095, 0, 0, 0}},
              false, {}};
    case Preset::Ur5e:
      return {false,
              {{0.1625, 0, h, 0}, {0, -0.425, 0, 0}, {0, -0.3922, 0, 0}, {0.1333, 0, h, 0},
               {0.0997, 0, -h, 0}, {0.0996, 0, 0, 0}},
              false, {}};
    case Preset::Ur10e:
      return {false,
              {{0.1807, 0, h, 0}, {0, -0.6127, 0, 0}, {0, -0.57155, 0, 0}, {0.17415, 0, h, 0},
               {0.11985, 0, -h, 0}, {0.11655, 0, 0, 0}},
              false, {}};
    case Preset::FrankaPanda:
      return {true,
              {{0.333, 0, 0, 0}, {0, 0, -h, 0}, {0.316, 0, h, 0}, {0, 0.0825, h, 0},
               {0.384, -0.0825, -h, 0}, {0, 0, h, 0}, {0, 0.088, h, 0}},
              true, {0.107, 0, 0, 0}};
    case Preset::KukaIiwa14:
      return {false,
              {{0.36, 0, -h, 0}, {0, 0, h, 0}, {0.42, 0, h, 0}, {0, 0, -h, 0}, {0.40, 0, -h, 0},
               {0, 0, h, 0}, {0.126, 0, 0, 0}},
              false, {}};
  }
  return {};
}

M4 step(bool modified, const RawRow& r, double q) {
  if (modified)  // T_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(q_i) Tz(d_i)
    return mul(mul(mul(rot_x(r.alpha), trans(r.a, 0, 0)), rot_z(q + r.theta)), trans(0, 0, r.d));
  // T_i = Rz(q_i + theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)
  return mul(mul(mul(rot_z(q + r.theta), trans(0, 0, r.d)), trans(r.a, 0, 0)), rot_x(r.alpha));
}

std::vector<Vec3<double>> reference_origins(Preset p, const JV& q) {
  const RawRobot rr = raw(p);
  std::vector<Vec3<double>> o;
  M4 T = identity();
  o.emplace_back(0, 0, 0);
  for (std::size_t i = 0; i < rr.joints.size(); ++i) {
    T = mul(T, step(rr.modified, rr.joints[i], q[Eigen::Index(i)]));
    o.emplace_back(T.m[0][3], T.m[1][3], T.m[2][3]);
  }
  if (rr.flange) {
    T = mul(T, step(rr.modified, rr.flange_row, 0.0));
    o.emplace_back(T.m[0][3], T.m[1][3], T.m[2][3]);
  }
  return o;
}

void expect_matches_reference(Preset p, const JV& q) {
  const Chain c = preset(p);
  JV qd = JV::Zero();
  Wire w;
  ASSERT_EQ(wire_model(c, q, qd, w), Status::Ok);
  const std::vector<Vec3<double>> ref = reference_origins(p, q);
  ASSERT_EQ(w.n_frames, ref.size()) << preset_name(p);
  for (std::size_t k = 0; k < ref.size(); ++k) {
    EXPECT_LE((w.origin[k] - ref[k]).norm(), 1e-12)
        << preset_name(p) << " frame O" << k << " got " << w.origin[k].transpose() << " want "
        << ref[k].transpose();
  }
}

TEST(KinematicsFk, MatchesIndependentReferenceAtZero) {
  for (Preset p : kAllPresets) expect_matches_reference(p, JV::Zero());
}

TEST(KinematicsFk, MatchesIndependentReferenceAtFixedPoses) {
  for (Preset p : kAllPresets) {
    JV a, b;
    for (Eigen::Index i = 0; i < a.size(); ++i) {
      a[i] = 0.3 * double(i + 1) - 0.7;
      b[i] = (i % 2 == 0 ? 1.0 : -1.0) * 0.45 * double(i + 1) / 2.0;
    }
    expect_matches_reference(p, a);
    expect_matches_reference(p, b);
  }
}

TEST(KinematicsFk, MatchesIndependentReferenceAtRandomPoses) {
  std::mt19937_64 rng(12345);
  for (Preset p : kAllPresets) {
    const Chain c = preset(p);
    for (int t = 0; t < 50; ++t) {
      JV q, qd;
      random_state(c, rng, q, qd);
      expect_matches_reference(p, q);
    }
  }
}

void expect_origin(const Wire& w, std::size_t k, double x, double y, double z) {
  EXPECT_NEAR(w.origin[k].x(), x, 1e-12) << "O" << k;
  EXPECT_NEAR(w.origin[k].y(), y, 1e-12) << "O" << k;
  EXPECT_NEAR(w.origin[k].z(), z, 1e-12) << "O" << k;
}

Wire at_zero(Preset p) {
  Wire w;
  EXPECT_EQ(wire_model(preset(p), JV::Zero(), JV::Zero(), w), Status::Ok);
  return w;
}

TEST(KinematicsFk, ComauCalibrationPoseByHand) {
  // q = 0: base joint offset O1 = (a1, 0, d1); the upper arm is vertical (a2 = 0.59 up, thanks
  // to theta2 = -pi/2), the elbow offset a3 = 0.13 continues up, and the forearm d4 = 0.64707 is
  // horizontal along +x: wrist centre O4 = (0.15 + 0.64707, 0, 0.45 + 0.59 + 0.13)
  // = (0.79707, 0, 1.17); O5 = O4 (zero-length link); flange O6 = O4 + 0.095 x.
  const Wire w = at_zero(Preset::ComauSmartSix);
  ASSERT_EQ(w.n_frames, 7u);
  expect_origin(w, 0, 0, 0, 0);
  expect_origin(w, 1, 0.15, 0, 0.45);
  expect_origin(w, 2, 0.15, 0, 1.04);
  expect_origin(w, 3, 0.15, 0, 1.17);
  expect_origin(w, 4, 0.79707, 0, 1.17);
  expect_origin(w, 5, 0.79707, 0, 1.17);
  expect_origin(w, 6, 0.89207, 0, 1.17);
}

TEST(KinematicsFk, UrZeroPoseByHand) {
  // UR at q = 0 is stretched along -x: tool = (a2 + a3, -(d4 + d6), d1 - d5).
  const Wire w5 = at_zero(Preset::Ur5e);
  expect_origin(w5, 6, -0.425 - 0.3922, -(0.1333 + 0.0996), 0.1625 - 0.0997);
  const Wire w10 = at_zero(Preset::Ur10e);
  expect_origin(w10, 6, -0.6127 - 0.57155, -(0.17415 + 0.11655), 0.1807 - 0.11985);
}

TEST(KinematicsFk, PandaZeroPoseByHand) {
  // Panda at q = 0: flange = (a(3) - a(4) + a(6), 0, d1 + d3 + d5 - d_flange)
  //                        = (0.0825 - 0.0825 + 0.088, 0, 0.333 + 0.316 + 0.384 - 0.107).
  const Wire w = at_zero(Preset::FrankaPanda);
  ASSERT_EQ(w.n_frames, 9u);  // O0..O7 + flange
  expect_origin(w, 1, 0, 0, 0.333);
  expect_origin(w, 2, 0, 0, 0.333);  // O2 = O1: zero-length link
  expect_origin(w, 3, 0, 0, 0.649);
  expect_origin(w, 4, 0.0825, 0, 0.649);
  expect_origin(w, 5, 0, 0, 1.033);
  expect_origin(w, 8, 0.088, 0, 0.926);
}

TEST(KinematicsFk, IiwaZeroPoseByHand) {
  // iiwa at q = 0 stands straight up: flange z = 0.36 + 0.42 + 0.40 + 0.126 = 1.306.
  const Wire w = at_zero(Preset::KukaIiwa14);
  ASSERT_EQ(w.n_frames, 8u);
  expect_origin(w, 1, 0, 0, 0.36);
  expect_origin(w, 3, 0, 0, 0.78);
  expect_origin(w, 5, 0, 0, 1.18);
  expect_origin(w, 7, 0, 0, 1.306);
}

TEST(KinematicsFk, ComauElbowBentByHand) {
  JV q = JV::Zero();
  q[1] = kPi / 2;
  const Chain c = preset(Preset::ComauSmartSix);
  Wire w;
  ASSERT_EQ(wire_model(c, q, JV::Zero(), w), Status::Ok);
  // Joint 2 turns about z1 = (0, 1, 0) through O1. Rotating (0, 0, 0.59) by +90 deg about +y
  // gives (0.59, 0, 0): O2 = (0.74, 0, 0.45).
  expect_origin(w, 2, 0.74, 0, 0.45);
}

}  // namespace
}  // namespace dz
