// Non-preset chains with capacities other than kMaxJoints: an analytic planar 2R arm (velocities
// known in closed form), a standard-DH chain with a flange row, and capacity/active-count mixes.
#include <gtest/gtest.h>

#include <cmath>

#include "safety/kinematics/wire_model.hpp"

namespace dz {
namespace {

template <class S, std::size_t N>
DhChain<S, N> planar(std::size_t n_joints, S L1, S L2) {
  DhChain<S, N> c;
  c.convention = DhConvention::Standard;
  c.n_joints = n_joints;
  for (std::size_t i = 0; i < N; ++i) {
    c.q_min[i] = S(-3);
    c.q_max[i] = S(3);
    c.qd_max[i] = S(2);
    c.qdd_max[i] = S(5);
  }
  c.row[0].a = L1;
  if (N > 1) c.row[1].a = L2;
  return c;
}

TEST(KinematicsGeneric, Planar2RMatchesClosedForm) {
  const double L1 = 0.7, L2 = 0.4;
  const DhChain<double, 3> c = planar<double, 3>(2, L1, L2);  // capacity 3, 2 active joints
  ASSERT_EQ(c.validate(), Status::Ok);
  for (int t = 0; t < 20; ++t) {
    const double q1 = -2.5 + 0.25 * t, q2 = 1.9 - 0.2 * t, w1 = 0.3 - 0.05 * t, w2 = -1.1 + 0.1 * t;
    JointVector<double, 3> q(q1, q2, 0.0), qd(w1, w2, 0.0);
    WireModel<double, 3> w;
    ASSERT_EQ(wire_model(c, q, qd, w), Status::Ok);
    ASSERT_EQ(w.n_frames, 3u);
    // O2 = (L1 c1 + L2 c12, L1 s1 + L2 s12, 0); v2 = d/dt O2.
    const double c1 = std::cos(q1), s1 = std::sin(q1), c12 = std::cos(q1 + q2),
                 s12 = std::sin(q1 + q2);
    EXPECT_NEAR((w.origin[1] - Vec3<double>(L1 * c1, L1 * s1, 0)).norm(), 0, 1e-15);
    EXPECT_NEAR((w.origin[2] - Vec3<double>(L1 * c1 + L2 * c12, L1 * s1 + L2 * s12, 0)).norm(), 0,
                1e-15);
    const Vec3<double> v1(-L1 * s1 * w1, L1 * c1 * w1, 0);
    const Vec3<double> v2(-L1 * s1 * w1 - L2 * s12 * (w1 + w2), L1 * c1 * w1 + L2 * c12 * (w1 + w2),
                          0);
    EXPECT_NEAR((w.velocity[1] - v1).norm(), 0, 1e-15);
    EXPECT_NEAR((w.velocity[2] - v2).norm(), 0, 1e-15);
  }
}

TEST(KinematicsGeneric, StandardFlangeRowAddsOneFixedLink) {
  DhChain<double, 2> c = planar<double, 2>(2, 0.5, 0.3);
  c.has_flange = true;
  c.flange.a = 0.1;  // fixed step along x2
  c.flange.theta_offset = 0.5 * 3.14159265358979323846;  // then turns +90 deg: lands along y2
  ASSERT_EQ(c.n_links(), 3u);
  JointVector<double, 2> q(0.0, 0.0), qd(1.0, 0.0);
  WireModel<double, 2> w;
  ASSERT_EQ(wire_model(c, q, qd, w), Status::Ok);
  ASSERT_EQ(w.n_frames, 4u);
  // Flange: Rz(pi/2) Tx(0.1) from O2 = (0.8, 0, 0): (0.8, 0.1, 0).
  EXPECT_NEAR((w.origin[3] - Vec3<double>(0.8, 0.1, 0)).norm(), 0, 1e-15);
  // Joint 1 at unit speed: v = z x O3 = (-0.1, 0.8, 0).
  EXPECT_NEAR((w.velocity[3] - Vec3<double>(-0.1, 0.8, 0)).norm(), 0, 1e-15);
  LinkState<double> links[3];
  std::size_t n = 0;
  ASSERT_EQ(link_states(w, links, n), Status::Ok);
  EXPECT_EQ(n, 3u);
  EXPECT_EQ(links[2].r_b, w.origin[3]);
}

TEST(KinematicsGeneric, SingleJointCapacityOneInFloat) {
  DhChain<float, 1> c = planar<float, 1>(1, 0.5f, 0.0f);
  JointVector<float, 1> q, qd;
  q << 0.0f;
  qd << 2.0f;
  WireModel<float, 1> w;
  ASSERT_EQ(wire_model(c, q, qd, w), Status::Ok);
  EXPECT_EQ(w.n_frames, 2u);
  EXPECT_FLOAT_EQ(w.velocity[1].y(), 1.0f);
  EXPECT_EQ(check_joint_limits(c, q, qd), Status::Ok);
  qd << 2.5f;
  EXPECT_EQ(check_joint_limits(c, q, qd), Status::OutOfRange);
  c.n_joints = 2;
  EXPECT_EQ(c.validate(), Status::InvalidArgument);
  EXPECT_EQ(wire_model(c, q, qd, w), Status::InvalidArgument);
}

}  // namespace
}  // namespace dz
