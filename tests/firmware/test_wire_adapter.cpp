// The wire boundary of the cycle (firmware/io/wire_adapter.hpp): decoded RobotState and
// HumanFrame PDUs into the executive's inputs (every field, capacities refused), the
// SpeedCommand out (delta rounded down, a stop never carries delta > 0), timestamp unwrapping.
#include <gtest/gtest.h>

#include "firmware/io/wire_adapter.hpp"

namespace dz::fw {
namespace {

TEST(FwWireAdapter, RobotStateFieldsAndRange) {
  proto::RobotStatePdu p;
  p.joint_count = 6;
  p.status = proto::ControllerStatus::Running;
  p.applied_delta = proto::kDeltaOne / 2;
  for (int i = 0; i < 6; ++i) {
    p.q_urad[i] = (i - 3) * 1000000;
    p.qd_n_urad_s[i] = (i - 2) * 500000;
  }
  RobotStateIn<float> r;
  ASSERT_EQ(robot_from_wire(p, 77u, 123456u, r), proto::Reject::None);
  EXPECT_EQ(r.rx, RxVerdict::Accepted);
  EXPECT_EQ(r.seq, 77u);
  EXPECT_EQ(r.n_joints, 6u);
  EXPECT_EQ(r.robot_time_us, 123456u);
  EXPECT_FLOAT_EQ(r.q[0], -3.0f);
  EXPECT_GE(std::fabs(r.qd_n[4]), 1.0f);  // speeds round away from zero
  EXPECT_EQ(r.controller, ControllerStatus::Ok);
  EXPECT_NEAR(r.delta_applied, 0.5f, 1e-4f);
  p.status = proto::ControllerStatus::Fault;
  ASSERT_EQ(robot_from_wire(p, 78u, 0u, r), proto::Reject::None);
  EXPECT_EQ(r.controller, ControllerStatus::Fault);
  p.status = proto::ControllerStatus::Holding;
  ASSERT_EQ(robot_from_wire(p, 79u, 0u, r), proto::Reject::None);
  EXPECT_EQ(r.controller, ControllerStatus::Stopped);
  p.joint_count = 8;
  EXPECT_EQ(robot_from_wire(p, 80u, 0u, r), proto::Reject::FieldRange);
}

TEST(FwWireAdapter, HumanFrameShapesAndCapacities) {
  static proto::HumanFramePdu f;
  f = proto::HumanFramePdu{};
  f.latency_us = 20000;
  f.sensor_status = proto::SensorStatus::Degraded;
  const float sphere[1][3] = {{1.0f, 2.0f, 0.5f}};
  const float cap[2][3] = {{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};
  float box[8][3];
  for (int i = 0; i < 8; ++i) {
    box[i][0] = (i & 1) ? 0.1f : -0.1f;
    box[i][1] = (i & 2) ? 0.1f : -0.1f;
    box[i][2] = (i & 4) ? 1.1f : 0.9f;
  }
  ASSERT_EQ(proto::add_shape(f, proto::ShapeKind::Sphere, 1, 2, sphere, 1, 0.1f), proto::Reject::None);
  ASSERT_EQ(proto::add_shape(f, proto::ShapeKind::Capsule, 1, 3, cap, 2, 0.05f), proto::Reject::None);
  ASSERT_EQ(proto::add_shape(f, proto::ShapeKind::Polytope, 1, 4, box, 8, 0.01f), proto::Reject::None);
  static HumanFrameIn<float> v;
  ASSERT_EQ(vision_from_wire(f, 5u, v), proto::Reject::None);
  EXPECT_EQ(v.seq, 5u);
  EXPECT_EQ(v.latency_us, 20000u);
  EXPECT_EQ(v.status, SensorStatus::Degraded);
  ASSERT_EQ(v.n_shapes, 3u);
  EXPECT_EQ(v.shapes[0].kind, HumanShapeKind::Sphere);
  EXPECT_FLOAT_EQ(v.shapes[0].a.y(), 2.0f);
  EXPECT_GE(v.shapes[0].r, 0.1f);  // radii round up
  EXPECT_EQ(v.shapes[1].kind, HumanShapeKind::Capsule);
  EXPECT_FLOAT_EQ(v.shapes[1].b.z(), 1.0f);
  EXPECT_EQ(v.shapes[2].kind, HumanShapeKind::Polytope);
  EXPECT_EQ(v.shapes[2].n_vertices, 8);
  EXPECT_GE(v.shapes[2].r, 0.01f);
  EXPECT_EQ(v.shapes[2].part_id, 4);
  // More vertices than the firmware holds: refused as a whole.
  float many[kFwMaxPolytopeVertices + 1][3] = {};
  for (std::size_t i = 0; i <= kFwMaxPolytopeVertices; ++i) many[i][0] = 0.01f * float(i);
  ASSERT_EQ(proto::add_shape(f, proto::ShapeKind::Polytope, 1, 5, many, kFwMaxPolytopeVertices + 1, 0.0f), proto::Reject::None);
  EXPECT_EQ(vision_from_wire(f, 6u, v), proto::Reject::Capacity);
  // More shapes than the firmware holds.
  f = proto::HumanFramePdu{};
  for (std::size_t k = 0; k <= kFwMaxHumanShapes; ++k)
    ASSERT_EQ(proto::add_shape(f, proto::ShapeKind::Sphere, 1, 1, sphere, 1, 0.1f), proto::Reject::None);
  EXPECT_EQ(vision_from_wire(f, 7u, v), proto::Reject::Capacity);
}

TEST(FwWireAdapter, SpeedCommandRoundsDownAndAStopNeverMoves) {
  SpeedCommandOut<float> c;
  c.delta = 0.3f;
  c.stop_request = false;
  c.category = StopCategory::None;
  c.safety_state = 3;
  c.echo_robot_seq = 9;
  proto::SpeedCommandPdu p = command_to_wire(c);
  EXPECT_EQ(p.stop_request, 0);
  EXPECT_LE(double(p.delta) / proto::kDeltaOne, 0.3);
  EXPECT_GE(double(p.delta + 1) / proto::kDeltaOne, 0.3);
  EXPECT_EQ(p.safety_state, proto::SafetyState::Run);
  EXPECT_EQ(p.echo_robot_sequence, 9u);
  c.stop_request = true;
  c.delta = 0.7f;  // inconsistent on purpose: the stop wins
  c.category = StopCategory::Cat0;
  c.safety_state = 5;
  c.diag_code = 0x0584;
  p = command_to_wire(c);
  EXPECT_EQ(p.delta, 0);
  EXPECT_EQ(p.stop_request, 1);
  EXPECT_EQ(p.stop_category, 0);
  EXPECT_EQ(p.safety_state, proto::SafetyState::Fault);
  EXPECT_EQ(p.diagnostic_code, 0x0584);
  EXPECT_EQ(proto::validate(p), proto::Reject::None);
}

TEST(FwWireAdapter, TimestampUnwrap) {
  EXPECT_EQ(unwrap_us(0, 2000u), 2000u);
  const Micros near = 0xFFFFF000ull;
  EXPECT_EQ(unwrap_us(near, 0x00000800u), 0x100000800ull);  // across the 32-bit wrap
  EXPECT_EQ(unwrap_us(0x100000800ull, 0x00001000u), 0x100001000ull);
}

}  // namespace
}  // namespace dz::fw
