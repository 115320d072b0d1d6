// The reaction time T_r, the stopping time T_b and the perception age, each applied exactly once
// (ReactionTime.*), the validated parameter set and its escape hatch (SafetyParams.*) and the
// human margin (Margins.*). docs/braking-and-margins.md cites these tests.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <limits>

#include "safety/search/braking.hpp"
#include "safety/search/closed_form.hpp"
#include "safety/search/margins.hpp"
#include "safety/search/safety_params.hpp"

namespace dz {
namespace {

template <class S>
BrakingPolicy<S> constant_policy(S Tb, S Tr) {
  BrakingPolicy<S> p;
  p.mode = BrakingPolicy<S>::Constant;
  p.Tb = Tb;
  p.Tr = Tr;
  return p;
}

template <class S>
BrakingPolicy<S> comau_adaptive(S Tr) {
  BrakingPolicy<S> p;
  p.mode = BrakingPolicy<S>::Adaptive;
  p.Tr = Tr;
  const S qdd[6] = {S(6.5), S(8.5), S(10), S(15), S(20), S(20)};  // paper Section IV.A
  for (std::size_t i = 0; i < 6; ++i) p.qdd_max[i] = qdd[i];
  p.n_joints = 6;
  return p;
}

// max_i |qd_i| / qdd_max,i for kQd and the Comau bounds: max(0.2, 0.2, 0.05, 0.2, 0, 0.21).
template <class S>
const S kQd[6] = {S(1.3), S(-1.7), S(0.5), S(3.0), S(0.0), S(-4.2)};
constexpr double kM = 0.21;

template <class S>
SafetyParamsSpec<S> firmware_spec(const BrakingPolicy<S>& b) {
  SafetyParamsSpec<S> s;
  s.braking = b;
  s.control_period = S(0.002);
  return s;
}

template <class S>
class ReactionTime : public ::testing::Test {};
template <class S>
class SafetyParamsTyped : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ReactionTime, Scalars);
TYPED_TEST_SUITE(SafetyParamsTyped, Scalars);

template <class S>
S eps() {
  return S(8) * std::numeric_limits<S>::epsilon();
}

// Regression: Constant mode ignored Tr (c0 was Tb): the reaction travel was missing.
TYPED_TEST(ReactionTime, ConstantModeAddsTrToTbOnce) {
  using S = TypeParam;
  const S Tb = S(0.2823), Tr = S(0.05);
  BrakingLaw<S> law;
  ASSERT_EQ(make_braking_law(constant_policy(Tb, Tr), static_cast<const S*>(nullptr), 0, law),
            Status::Ok);
  EXPECT_EQ(law.c0, Tr + Tb);
  EXPECT_EQ(law.c1, S(0));
  BrakingLaw<S> law0;
  ASSERT_EQ(make_braking_law(constant_policy(Tb, S(0)), kQd<S>, 6, law0), Status::Ok);
  EXPECT_EQ(law0.c0, Tb);
  for (const S delta : {S(0.25), S(0.5), S(1)}) {
    S with = 0, without = 0;
    ASSERT_EQ(zone_scale(constant_policy(Tb, Tr), delta, kQd<S>, 6, with), Status::Ok);
    ASSERT_EQ(zone_scale(constant_policy(Tb, S(0)), delta, kQd<S>, 6, without), Status::Ok);
    EXPECT_NEAR(with, S(0.5) * delta * (Tr + Tb), eps<S>());
    EXPECT_NEAR(with - without, S(0.5) * delta * Tr, eps<S>());  // the reaction term alone
  }
  S T = 0, Ts = 0;
  ASSERT_EQ(zone_time(constant_policy(Tb, Tr), kQd<S>, 6, T), Status::Ok);
  ASSERT_EQ(stopping_time(constant_policy(Tb, Tr), kQd<S>, 6, Ts), Status::Ok);
  EXPECT_EQ(T, Tr + Tb);
  EXPECT_EQ(Ts, Tb);  // the stopping time alone
}

TYPED_TEST(ReactionTime, AdaptiveModeAddsTrToEq14Once) {
  using S = TypeParam;
  const S Tr = S(0.05);
  BrakingLaw<S> law;
  ASSERT_EQ(make_braking_law(comau_adaptive(Tr), kQd<S>, 6, law), Status::Ok);
  EXPECT_EQ(law.c0, Tr);
  EXPECT_NEAR(law.c1, S(kM), eps<S>());
  for (const S delta : {S(0.25), S(0.5), S(1)}) {
    S with = 0, without = 0;
    ASSERT_EQ(zone_scale(comau_adaptive(Tr), delta, kQd<S>, 6, with), Status::Ok);
    ASSERT_EQ(zone_scale(comau_adaptive(S(0)), delta, kQd<S>, 6, without), Status::Ok);
    // 1/2 delta (T_r + T_b(delta)), T_b(delta) = delta m (eq. 14 at qd = delta qd_n).
    EXPECT_NEAR(with, S(0.5) * delta * (Tr + delta * S(kM)), eps<S>());
    EXPECT_NEAR(with - without, S(0.5) * delta * Tr, eps<S>());
  }
  S T = 0, Ts = 0;
  ASSERT_EQ(zone_time(comau_adaptive(Tr), kQd<S>, 6, T), Status::Ok);
  ASSERT_EQ(stopping_time(comau_adaptive(Tr), kQd<S>, 6, Ts), Status::Ok);
  EXPECT_NEAR(T, Tr + S(kM), eps<S>());
  EXPECT_NEAR(Ts, S(kM), eps<S>());  // eq. 14 alone, without T_r
}

// A link translating along its own axis at speed w toward a point D ahead of its tip. The zone
// (eqs. 9-12) reaches T |v| ahead, so the optimal delta spends exactly the distance D on the
// reaction travel at the commanded speed plus the stopping bound: delta w (T_r + T_b(delta)) = D.
// Checked through the closed form (an independent oracle of eq. 3), both modes.
TEST(ReactionTime, ZoneReachIsReactionTravelPlusStoppingTravel) {
  const double w = 2.0, D = 0.3;
  LinkState<double> link;
  link.r_a = Vec3<double>(0, 0, 0);
  link.r_b = Vec3<double>(1, 0, 0);
  link.v_a = link.v_b = Vec3<double>(w, 0, 0);
  const Vec3<double> point(1.0 + D, 0, 0);
  ClosedFormObstacles<double> obs;
  obs.points = &point;
  obs.n_points = 1;
  const double clearance[1] = {0};
  auto delta_of = [&](const BrakingLaw<double>& law) {
    const ClosedFormResult<double> r = closed_form_delta(&link, 1, clearance, obs, law);
    EXPECT_EQ(r.status, Status::Ok);
    return r.delta;
  };
  const double Tb = 0.2823, Tr = 0.1;
  BrakingLaw<double> c;
  ASSERT_EQ(make_braking_law(constant_policy(Tb, Tr), static_cast<const double*>(nullptr), 0, c),
            Status::Ok);
  const double dc = delta_of(c);
  EXPECT_NEAR(dc, D / (w * (Tr + Tb)), 1e-12);
  EXPECT_NEAR(dc * w * Tr + dc * w * Tb, D, 1e-12);  // reaction travel + stopping travel = D
  ASSERT_EQ(make_braking_law(constant_policy(Tb, 0.0), static_cast<const double*>(nullptr), 0, c),
            Status::Ok);
  EXPECT_NEAR(delta_of(c), D / (w * Tb), 1e-12);  // without T_r: larger delta
  // Adaptive, m = 0.21: delta w (Tr + delta m) = D, the positive root.
  BrakingLaw<double> a;
  ASSERT_EQ(make_braking_law(comau_adaptive(Tr), kQd<double>, 6, a), Status::Ok);
  const double da = delta_of(a);
  EXPECT_NEAR(da, (-Tr + std::sqrt(Tr * Tr + 4.0 * kM * D / w)) / (2.0 * kM), 1e-12);
  EXPECT_NEAR(da * w * Tr + da * w * (da * kM), D, 1e-12);
}

// ---- the parameter set --------------------------------------------------------------------

TYPED_TEST(SafetyParamsTyped, StrictAcceptsTheFirmwareSet) {
  using S = TypeParam;
  for (const BrakingPolicy<S>& b :
       {constant_policy(S(0.2823), S(0.002)), comau_adaptive(S(0.002))}) {
    SafetyParams<S> p;
    EXPECT_FALSE(p.valid());
    ASSERT_EQ(make_safety_params(firmware_spec(b), p), Status::Ok);
    EXPECT_TRUE(p.valid());
    EXPECT_EQ(p.profile(), ParamsProfile::Strict);
    EXPECT_EQ(p.braking().mode, b.mode);
    EXPECT_EQ(p.braking().Tr, S(0.002));
    EXPECT_EQ(p.control_period(), S(0.002));
    EXPECT_EQ(p.margin().policy, MarginPolicy::IsoTs15066);
  }
}

// R1, T_r >= one control period, in both modes. Regression: adaptive with T_r = 0 passed the only
// check that was called (validate()).
TYPED_TEST(SafetyParamsTyped, StrictRejectsReactionBelowOneControlPeriod) {
  using S = TypeParam;
  const S below = std::nextafter(S(0.002), S(0));
  for (const BrakingPolicy<S>& b :
       {constant_policy(S(0.2823), below), constant_policy(S(0.2823), S(0)),
        comau_adaptive(below), comau_adaptive(S(0))}) {
    SafetyParams<S> p;
    EXPECT_EQ(make_safety_params(firmware_spec(b), p), Status::OutOfRange);
    EXPECT_FALSE(p.valid());  // untouched
  }
  SafetyParamsSpec<S> s = firmware_spec(comau_adaptive(S(0.004)));
  s.control_period = S(0.004);
  SafetyParams<S> p;
  EXPECT_EQ(make_safety_params(s, p), Status::Ok);  // boundary: T_r == period
  s.control_period = S(0.005);
  EXPECT_EQ(make_safety_params(s, p), Status::OutOfRange);
}

TYPED_TEST(SafetyParamsTyped, StrictRejectsThePaperMargin) {
  using S = TypeParam;
  SafetyParamsSpec<S> s = firmware_spec(constant_policy(S(0.2823), S(0.01)));
  s.margin = paper_margin_params<S>();
  SafetyParams<S> p;
  EXPECT_EQ(make_safety_params(s, p), Status::InvalidArgument);
  EXPECT_EQ(make_paper_reproduction_params(s, p), Status::Ok);
  EXPECT_EQ(p.profile(), ParamsProfile::PaperReproduction);
}

TYPED_TEST(SafetyParamsTyped, BothProfilesRejectValuesOutsideTheDomain) {
  using S = TypeParam;
  const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
  const S tmax = S(kMaxBrakingTime);
  struct Case {
    SafetyParamsSpec<S> spec;
    Status expected;
  };
  const SafetyParamsSpec<S> ok = firmware_spec(constant_policy(S(0.2823), S(0.01)));
  Case cases[22];
  std::size_t n = 0;
  auto add = [&](SafetyParamsSpec<S> s, Status e) { cases[n++] = Case{s, e}; };
  SafetyParamsSpec<S> s = ok;
  s.control_period = S(0); add(s, Status::OutOfRange);
  s.control_period = S(-0.002); add(s, Status::OutOfRange);
  s.control_period = nan; add(s, Status::NonFinite);
  s.control_period = inf; add(s, Status::NonFinite);
  s = ok; s.braking.Tb = S(0); add(s, Status::OutOfRange);
  s = ok; s.braking.Tb = -S(0.1); add(s, Status::OutOfRange);
  s = ok; s.braking.Tb = nan; add(s, Status::NonFinite);
  s = ok; s.braking.Tr = nan; add(s, Status::NonFinite);
  s = ok; s.braking.Tr = -S(0.01); add(s, Status::OutOfRange);
  s = ok; s.braking.Tb = tmax; add(s, Status::OutOfRange);  // T_r + T_b > kMaxBrakingTime
  s = ok; s.braking.Tb = tmax - S(0.5); add(s, Status::Ok);
  s = ok; s.braking = comau_adaptive(std::nextafter(tmax, inf)); add(s, Status::OutOfRange);
  s = ok; s.braking = comau_adaptive(S(0.01));
  s.braking.qdd_max[3] = S(0); add(s, Status::OutOfRange);
  s = ok; s.braking = comau_adaptive(S(0.01));
  s.braking.n_joints = 0; add(s, Status::InvalidArgument);
  s = ok; s.braking.mode = static_cast<typename BrakingPolicy<S>::Mode>(7);
  add(s, Status::InvalidArgument);
  s = ok; s.margin.C = -S(0.001); add(s, Status::OutOfRange);
  s = ok; s.margin.Z_d = nan; add(s, Status::NonFinite);
  s = ok; s.margin.Z_r = inf; add(s, Status::NonFinite);
  s = ok; s.margin.C = S(1); s.margin.Z_d = S(0.99); s.margin.Z_r = S(0.02);
  add(s, Status::OutOfRange);  // C + Z_d + Z_r > kMaxShapeRadius
  s = ok; s.margin.policy = static_cast<MarginPolicy>(9); add(s, Status::InvalidArgument);
  ASSERT_EQ(n, 20u);
  for (std::size_t i = 0; i < n; ++i) {
    SafetyParams<S> p;
    EXPECT_EQ(make_safety_params(cases[i].spec, p), cases[i].expected) << "case " << i;
    EXPECT_EQ(p.valid(), cases[i].expected == Status::Ok) << "case " << i;
    SafetyParams<S> q;
    EXPECT_EQ(make_paper_reproduction_params(cases[i].spec, q), cases[i].expected) << "case " << i;
  }
}

// The escape hatch: Tr = 0 (eq. 14 literally; a constant T_b without reaction) and the paper's
// margin, marked as a reproduction set.
TYPED_TEST(SafetyParamsTyped, PaperReproductionHatchAcceptsIdealisedValues) {
  using S = TypeParam;
  for (const BrakingPolicy<S>& b : {constant_policy(S(0.2823), S(0)), comau_adaptive(S(0))}) {
    SafetyParamsSpec<S> s = firmware_spec(b);
    s.margin = paper_margin_params<S>();
    SafetyParams<S> strict, paper;
    EXPECT_NE(make_safety_params(s, strict), Status::Ok);
    ASSERT_EQ(make_paper_reproduction_params(s, paper), Status::Ok);
    EXPECT_TRUE(paper.valid());
    EXPECT_EQ(paper.profile(), ParamsProfile::PaperReproduction);
    EXPECT_EQ(paper.braking().Tr, S(0));
  }
}

TYPED_TEST(SafetyParamsTyped, AnUnvalidatedSetGivesNoMargin) {
  using S = TypeParam;
  const SafetyParams<S> p;
  S m = S(-1);
  EXPECT_EQ(human_margin(p, S(0.03), kQd<S>, 6, S(1), m), Status::InvalidArgument);
  EXPECT_EQ(m, S(-1));
}

// ---- the human margin ---------------------------------------------------------------------

TEST(Margins, DefaultsAreTheDocumentedIsoTs15066Values) {
  const MarginParams<double> d;
  EXPECT_EQ(d.policy, MarginPolicy::IsoTs15066);
  EXPECT_EQ(kDefaultMarginPolicy, MarginPolicy::IsoTs15066);
  EXPECT_NEAR(d.C, 8.0 * (40.0 - 14.0) / 1000.0, 1e-15);  // ISO 13855, d = 40 mm
  EXPECT_DOUBLE_EQ(d.Z_d, 0.1);
  EXPECT_DOUBLE_EQ(d.Z_r, 0.01);
  const MarginParams<double> p = paper_margin_params<double>();
  EXPECT_EQ(p.policy, MarginPolicy::PaperReproduction);
  EXPECT_EQ(p.C + p.Z_d + p.Z_r, 0.0);
}

// S_h + C + Z_d + Z_r = K (age + T_r + T_b) + C + Z_d + Z_r, every term exactly once.
TEST(Margins, IsoTs15066ExactValueAndEachTermOnce) {
  MarginParams<double> mp;
  mp.C = 0.2;
  mp.Z_d = 0.05;
  mp.Z_r = 0.01;
  const double age = 0.03, P = 0.002, Tr = 0.02, Tb = 0.25, h = 0.01;
  for (const double sep : {3.0, 0.2}) {  // K = 1.6 far, 2.0 near
    const double K = sep > 1.0 ? 1.6 : 2.0;
    double m = -1;
    ASSERT_EQ(human_margin(mp, age, P, Tr, Tb, sep, m), Status::Ok);
    EXPECT_NEAR(m, K * (age + Tr + Tb) + 0.2 + 0.05 + 0.01, 1e-15);
    double b = 0;
    ASSERT_EQ(human_margin(mp, age + h, P, Tr, Tb, sep, b), Status::Ok);
    EXPECT_NEAR(b - m, K * h, 1e-15) << "age";
    ASSERT_EQ(human_margin(mp, age, P, Tr + h, Tb, sep, b), Status::Ok);
    EXPECT_NEAR(b - m, K * h, 1e-15) << "T_r";
    ASSERT_EQ(human_margin(mp, age, P, Tr, Tb + h, sep, b), Status::Ok);
    EXPECT_NEAR(b - m, K * h, 1e-15) << "T_b";
    ASSERT_EQ(human_margin(mp, age, P + h, Tr, Tb, sep, b), Status::Ok);
    EXPECT_EQ(b, m) << "the period is part of T_r, not added again";
    for (double MarginParams<double>::*f :
         {&MarginParams<double>::C, &MarginParams<double>::Z_d, &MarginParams<double>::Z_r}) {
      MarginParams<double> q = mp;
      q.*f += h;
      ASSERT_EQ(human_margin(q, age, P, Tr, Tb, sep, b), Status::Ok);
      EXPECT_NEAR(b - m, h, 1e-15);
    }
  }
}

TEST(Margins, ConservativeBoundaryIncludesEveryTerm) {
  MarginParams<double> mp;
  mp.C = 0.1;
  mp.Z_d = 0.05;
  mp.Z_r = 0.01;
  const double age = 0.03, Tr = 0.02, Tb = 0.25;
  const double t = age + Tr + Tb;            // 0.3 s
  const double walk = 1.6 * t + 0.16;         // 0.64 m
  double m = -1;
  // separation - walk just below 0.5 m -> 2.0 m/s; just above -> 1.6 m/s.
  ASSERT_EQ(human_margin(mp, age, 0.002, Tr, Tb, walk + 0.499, m), Status::Ok);
  EXPECT_NEAR(m, 2.0 * t + 0.16, 1e-15);
  ASSERT_EQ(human_margin(mp, age, 0.002, Tr, Tb, walk + 0.51, m), Status::Ok);
  EXPECT_NEAR(m, walk, 1e-15);
  const double inf = std::numeric_limits<double>::infinity();
  ASSERT_EQ(human_margin(mp, age, 0.002, Tr, Tb, inf, m), Status::Ok);
  EXPECT_NEAR(m, walk, 1e-15);
  ASSERT_EQ(human_margin(mp, age, 0.002, Tr, Tb, -0.1, m), Status::Ok);  // overlap
  EXPECT_NEAR(m, 2.0 * t + 0.16, 1e-15);
}

// Through the parameter set: T_r from the set, T_b the stopping time alone; with adaptive braking
// eq. 14 at delta = 1 (not T_r + (T_r + m)).
TEST(Margins, ParameterSetUsesAgeReactionAndStoppingTimeOnce) {
  const double age = 1.0 / 30.0, Tr = 0.01;
  SafetyParams<double> c, a;
  ASSERT_EQ(make_safety_params(firmware_spec(constant_policy(0.2823, Tr)), c), Status::Ok);
  ASSERT_EQ(make_safety_params(firmware_spec(comau_adaptive(Tr)), a), Status::Ok);
  const double fixed = 0.208 + 0.1 + 0.01;
  double m = -1;
  ASSERT_EQ(human_margin(c, age, static_cast<const double*>(nullptr), 0, 0.3, m), Status::Ok);
  EXPECT_NEAR(m, 2.0 * (age + Tr + 0.2823) + fixed, 1e-15);
  ASSERT_EQ(human_margin(a, age, kQd<double>, 6, 0.3, m), Status::Ok);
  EXPECT_NEAR(m, 2.0 * (age + Tr + kM) + fixed, 1e-15);
  Eigen::Matrix<double, 7, 1> v = Eigen::Matrix<double, 7, 1>::Zero();
  v[3] = -30.0;  // m = 30 / 15 = 2 s
  ASSERT_EQ(human_margin(a, age, v, 6, 0.3, m), Status::Ok);
  EXPECT_NEAR(m, 2.0 * (age + Tr + 2.0) + fixed, 1e-14);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double bad[6] = {1, 1, 1, 1, 1, nan};
  EXPECT_EQ(human_margin(a, age, bad, 6, 0.3, m), Status::NonFinite);
  EXPECT_EQ(human_margin(a, -0.001, kQd<double>, 6, 0.3, m), Status::OutOfRange);
}

// The paper's margin v_H (age + period) is about 6 cm; the human covers 1.6 (T_r + T_b) more
// during reaction and stopping (45 cm at T_b = 0.2823 s). Kept only for reproduction.
TEST(Margins, PaperReproductionValueIsNotWorstCaseTravel) {
  const MarginParams<double> paper = paper_margin_params<double>();
  MarginParams<double> iso;
  iso.C = iso.Z_d = iso.Z_r = 0.0;
  const double age = 1.0 / 30.0, P = 0.002, Tr = 0.002, Tb = 0.2823;
  double mp = -1, mi = -1;
  ASSERT_EQ(human_margin(paper, age, P, Tr, Tb, 3.0, mp), Status::Ok);
  EXPECT_NEAR(mp, 1.6 * (age + P), 1e-15);
  EXPECT_NEAR(mp, 0.0565, 1e-4);
  ASSERT_EQ(human_margin(iso, age, P, Tr, Tb, 3.0, mi), Status::Ok);
  EXPECT_NEAR(mi - mp, 1.6 * Tb, 1e-15);  // here T_r = one period
  EXPECT_GT(mi - mp, 0.45);
  MarginParams<double> withc = paper;
  withc.C = 0.1;
  ASSERT_EQ(human_margin(withc, age, P, Tr, Tb, 3.0, mi), Status::Ok);
  EXPECT_NEAR(mi - mp, 0.1, 1e-15);
}

TEST(Margins, RejectsBadInputs) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  double m = -7;
  for (const MarginParams<double>& p : {MarginParams<double>{}, paper_margin_params<double>()}) {
    EXPECT_EQ(human_margin(p, -0.001, 0.002, 0.0, 0.2, 1.0, m), Status::OutOfRange);
    EXPECT_EQ(human_margin(p, nan, 0.002, 0.0, 0.2, 1.0, m), Status::NonFinite);
    EXPECT_EQ(human_margin(p, inf, 0.002, 0.0, 0.2, 1.0, m), Status::NonFinite);
    EXPECT_EQ(human_margin(p, 0.01, -0.002, 0.0, 0.2, 1.0, m), Status::OutOfRange);
    EXPECT_EQ(human_margin(p, 0.01, 0.002, -1.0, 0.2, 1.0, m), Status::OutOfRange);
    EXPECT_EQ(human_margin(p, 0.01, 0.002, 0.0, -0.2, 1.0, m), Status::OutOfRange);
    EXPECT_EQ(human_margin(p, 0.01, 0.002, 0.0, nan, 1.0, m), Status::NonFinite);
    EXPECT_EQ(human_margin(p, 0.01, 0.002, 0.0, 0.2, nan, m), Status::NonFinite);
    EXPECT_EQ(human_margin(p, 0.01, 0.002, 0.0, 0.2, -inf, m), Status::NonFinite);
  }
  MarginParams<double> bad;
  bad.policy = static_cast<MarginPolicy>(9);
  EXPECT_EQ(human_margin(bad, 0.01, 0.002, 0.0, 0.2, 1.0, m), Status::InvalidArgument);
  bad = MarginParams<double>{};
  bad.Z_r = -0.01;
  EXPECT_EQ(human_margin(bad, 0.01, 0.002, 0.0, 0.2, 1.0, m), Status::OutOfRange);
  bad.Z_r = nan;
  EXPECT_EQ(human_margin(bad, 0.01, 0.002, 0.0, 0.2, 1.0, m), Status::NonFinite);
  EXPECT_DOUBLE_EQ(m, -7);  // untouched on error
}

TEST(Margins, FloatMatchesDouble) {
  SafetyParams<float> pf;
  SafetyParams<double> pd;
  ASSERT_EQ(make_safety_params(firmware_spec(comau_adaptive(0.01f)), pf), Status::Ok);
  ASSERT_EQ(make_safety_params(firmware_spec(comau_adaptive(0.01)), pd), Status::Ok);
  float mf = 0;
  double md = 0;
  ASSERT_EQ(human_margin(pf, 0.03f, kQd<float>, 6, 1.0f, mf), Status::Ok);
  ASSERT_EQ(human_margin(pd, 0.03, kQd<double>, 6, 1.0, md), Status::Ok);
  EXPECT_NEAR(double(mf), md, 1e-6);
  EXPECT_NEAR(md, 2.0 * (0.03 + 0.01 + kM) + 0.318, 1e-15);  // 2.0 m/s: 1.0 - 0.718 <= 0.5
  ASSERT_EQ(human_margin(pf, 0.03f, kQd<float>, 6, 1.3f, mf), Status::Ok);
  EXPECT_NEAR(mf, 1.6f * (0.03f + 0.01f + 0.21f) + 0.318f, 1e-6f);  // 1.6 m/s: 1.3 - 0.718 > 0.5
}

}  // namespace
}  // namespace dz
