// Configuration and SELFTEST (firmware/config): the CRC covers every field (a flip of any byte
// of any field is detected), the consistency rules refuse each bad value, the known-answer
// tests pass in float and double and their expected values are the double reference.
#include <gtest/gtest.h>

#include <cstring>

#include "firmware/config/selftest.hpp"
#include "safety/search/validated_search.hpp"

namespace dz::fw {
namespace {

template <class S>
void default_passes() {
  const FwConfig<S> c = default_config<S>();
  SafetyParams<S> p;
  EXPECT_EQ(config_crc(c), c.crc);
  EXPECT_EQ(validate_config(c, p), Status::Ok);
  EXPECT_TRUE(p.valid());
  EXPECT_EQ(run_selftest(c, p), SelftestResult::Pass);
}
TEST(FwConfig, DefaultPassesSelftestFloat) { default_passes<float>(); }
TEST(FwConfig, DefaultPassesSelftestDouble) { default_passes<double>(); }

TEST(FwConfig, CrcDetectsAChangeOfEveryField) {
  const FwConfig<float> base = default_config<float>();
  SafetyParams<float> p;
  int detected = 0, total = 0;
  // Perturb each field in turn (through a lambda list), the CRC must differ.
  std::vector<void (*)(FwConfig<float>&)> edits = {
      [](FwConfig<float>& c) { c.version++; },
      [](FwConfig<float>& c) { c.chain.row[3].d += 1e-6f; },
      [](FwConfig<float>& c) { c.chain.q_max[5] -= 1e-6f; },
      [](FwConfig<float>& c) { c.chain.clearance[2] = 0.01f; },
      [](FwConfig<float>& c) { c.safety.braking.Tb += 1e-6f; },
      [](FwConfig<float>& c) { c.safety.braking.Tr += 1e-6f; },
      [](FwConfig<float>& c) { c.safety.margin.Z_d += 1e-6f; },
      [](FwConfig<float>& c) { c.search_tolerance *= 0.5f; },
      [](FwConfig<float>& c) { c.channel2.agree_band += 0.01f; },
      [](FwConfig<float>& c) { c.vision_margin.degraded_extra += 0.01f; },
      [](FwConfig<float>& c) { c.cycle_budget_us++; },
      [](FwConfig<float>& c) { c.vision_max_age_us++; },
      [](FwConfig<float>& c) { c.robot_watchdog_us++; },
      [](FwConfig<float>& c) { c.hold_us[4]++; },
      [](FwConfig<float>& c) { c.obey_tol[2] += 1e-6f; },
      [](FwConfig<float>& c) { c.obey_trip_cycles++; },
      [](FwConfig<float>& c) { c.stop_escalation_us++; },
      [](FwConfig<float>& c) { c.diag_period_cycles++; },
      [](FwConfig<float>& c) { c.max_vision_gap++; },
      [](FwConfig<float>& c) { c.crc_reject_limit++; },
      [](FwConfig<float>& c) { c.crc_window_us++; },
      [](FwConfig<float>& c) { c.hold_us[12]++; },
  };
  for (auto e : edits) {
    FwConfig<float> c = base;
    e(c);
    ++total;
    detected += config_crc(c) != base.crc;
    EXPECT_EQ(run_selftest(c, p), SelftestResult::ConfigCrc);
  }
  EXPECT_EQ(detected, total);
}

TEST(FwConfig, ConsistencyRulesRefuseBadValues) {
  SafetyParams<double> p;
  auto refused = [&](void (*e)(FwConfig<double>&)) {
    FwConfig<double> c = default_config<double>();
    e(c);
    seal_config(c);
    return validate_config(c, p) != Status::Ok && run_selftest(c, p) == SelftestResult::ConfigInvalid;
  };
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.version = 9; }));
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.cap_shapes = 8; }));
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.chain.n_joints = 0; }));
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.safety.braking.Tr = 0.0; }));          // strict R1
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.safety.margin.policy = MarginPolicy::PaperReproduction; }));
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.period_us = 4000; }));                 // != control period
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.cycle_budget_us = 3000; }));           // > period
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.search_tolerance = 0.5; }));
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.channel2.agree_band = -0.1; }));
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.channel2.fk_tol = 0; }));
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.vision_max_age_us = 100; }));
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.robot_watchdog_us = 1000; }));
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.hold_us[0] = 100000000; }));
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.obey_tol[0] = -1; }));
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.obey_trip_cycles = 0; }));
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.standstill_tol = 0; }));
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.diag_period_cycles = 0; }));
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.crc_reject_limit = kMaxCrcRejectLimit + 1; }));
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.crc_window_us = 999999; }));           // < 1 s
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.crc_window_us = 86400000001ull; }));   // > 24 h
  EXPECT_TRUE(refused([](FwConfig<double>& c) { c.safety.braking.Tr = 0.2; }));           // > hold ring
  EXPECT_TRUE(refused([](FwConfig<double>& c) {
    c.safety.braking.mode = BrakingPolicy<double>::Adaptive;
    c.safety.braking.n_joints = 3;
  }));
}

// The KAT constants are the double reference: recompute them here.
TEST(FwSelftest, KnownAnswersMatchDoubleReference) {
  DhChain<double, kMaxJoints> chain;
  ASSERT_EQ(make_preset(Preset::Ur5e, chain), Status::Ok);
  JointVector<double, kMaxJoints> q = JointVector<double, kMaxJoints>::Zero(), qd = q;
  for (int i = 0; i < 6; ++i) { q[i] = kat::kQ[i]; qd[i] = kat::kQd[i]; }
  WireModel<double, kMaxJoints> w;
  ASSERT_EQ(wire_model(chain, q, qd, w), Status::Ok);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(w.origin[6][k], kat::kFlange[k], 1e-12);
  SafetyParams<double> p;
  ASSERT_EQ(make_safety_params(kat::spec<double>(), p), Status::Ok);
  static ObstacleSet<double> set;
  ASSERT_EQ(set.add_sphere(Vec3<double>(kat::kSphere[0], kat::kSphere[1], kat::kSphere[2]), kat::kSphere[3]), Status::Ok);
  SearchConfig<double> sc;
  sc.tolerance = 1e-9;
  sc.compute_separation = false;
  const DeltaResult<double> d = delta_search(chain, q, qd, set, p, sc);
  ASSERT_EQ(d.status, Status::Ok);
  EXPECT_NEAR(d.delta, kat::kDelta, 1e-8);
  EXPECT_GT(d.delta, 0.1);  // a limiting scene, not a trivial delta = 1
  EXPECT_LT(d.delta, 0.9);
  EXPECT_EQ(run_known_answer_tests<float>(), SelftestResult::Pass);
  EXPECT_EQ(run_known_answer_tests<double>(), SelftestResult::Pass);
}

// The executive runs SELFTEST on FwState's own obstacle set, workspace and cover (no second
// copy in the image): whatever they held before (a full set of other obstacles, a cover of
// another human), the KATs give the same verdict, and a bad table is still refused.
TEST(FwSelftest, KnownAnswerTestsDoNotDependOnTheScratchContents) {
  static ObstacleSet<float> set;
  static SearchWorkspace ws;
  static SphereCover<float> cover;
  set.clear();
  for (std::size_t k = 0; k < 20; ++k)
    ASSERT_EQ(set.add_sphere(Vec3<float>(-0.66f, -0.4f + 0.01f * float(k), 0.36f), 0.3f), Status::Ok);
  HumanShape<float> h;
  h.a = h.b = Vec3<float>(-0.66f, -0.40f, 0.36f);
  h.r = 0.4f;
  ASSERT_EQ(build_cover(&h, 1, 0.2f, cover), Status::Ok);
  std::memset(static_cast<void*>(&ws), 0x5A, sizeof ws);
  EXPECT_EQ(run_known_answer_tests<float>(set, ws, cover), SelftestResult::Pass);
  const FwConfig<float> c = default_config<float>();
  SafetyParams<float> p;
  EXPECT_EQ(run_selftest(c, p, set, ws, cover), SelftestResult::Pass);
  FwConfig<float> bad = c;
  bad.crc ^= 1u;
  EXPECT_EQ(run_selftest(bad, p, set, ws, cover), SelftestResult::ConfigCrc);
}

}  // namespace
}  // namespace dz::fw
