// Proves wire_model, link_states, check_joint_limits and make_preset never allocate, in float
// and double, with the counting hook of tests/noheap (skipped when a sanitizer owns malloc).
#include <gtest/gtest.h>

#include "safety/kinematics/presets.hpp"
#include "safety/kinematics/wire_model.hpp"
#include "tests/noheap/alloc_counter.hpp"

namespace dz {
namespace {

// Returns the allocation count, or kFailed if a call did not return Ok.
constexpr std::size_t kFailed = 999;

template <class S>
std::size_t run_all(volatile S& sink) {
  const Preset all[] = {Preset::ComauSmartSix, Preset::Ur5e, Preset::Ur10e, Preset::FrankaPanda,
                        Preset::KukaIiwa14};
  for (Preset p : all) {
    DhChain<S, kMaxJoints> c;
    if (make_preset(p, c) != Status::Ok) return kFailed;
    JointVector<S, kMaxJoints> q = JointVector<S, kMaxJoints>::Zero();
    for (std::size_t i = 0; i < c.n_joints; ++i)
      q[Eigen::Index(i)] = S(0.5) * (c.q_min[i] + c.q_max[i]);  // inside every preset's limits
    JointVector<S, kMaxJoints> qd = JointVector<S, kMaxJoints>::Constant(S(0.2));
    WireModel<S, kMaxJoints> w;
    if (wire_model(c, q, qd, w) != Status::Ok) return kFailed;
    LinkState<S> links[kMaxJoints + 1];
    std::size_t n = 0;
    if (link_states(w, links, n) != Status::Ok) return kFailed;
    if (check_joint_limits(c, q, qd) != Status::Ok) return kFailed;
    Preset back;
    if (!preset_from_name(preset_name(p), back)) return kFailed;
    sink = sink + links[n - 1].v_b.x() + w.jacobian(n, 0).y();
  }
  return 0;
}

template <class S>
std::size_t exercise() {
  volatile S sink = S(0);
  test::arm_alloc_counter();
  const std::size_t failed = run_all<S>(sink);
  const std::size_t count = test::disarm_alloc_counter();
  return failed == kFailed ? kFailed : count;
}

TEST(KinematicsNoHeap, Double) {
  if (!test::alloc_hook_active()) GTEST_SKIP() << "allocation hook is inert under sanitizers";
  EXPECT_EQ(exercise<double>(), 0u);
}
TEST(KinematicsNoHeap, Float) {
  if (!test::alloc_hook_active()) GTEST_SKIP() << "allocation hook is inert under sanitizers";
  EXPECT_EQ(exercise<float>(), 0u);
}

}  // namespace
}  // namespace dz
