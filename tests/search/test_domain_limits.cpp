// Input domain of the certified core (docs/safety-domain.md): out-of-domain inputs are rejected
// (status != Ok, delta = 0), in-domain extremes give a delta that is verified collision-free by
// direct evaluation of condition (3) on densely sampled link points, and a zone beyond
// kMaxZoneExtent counts as a collision. Regression of the FAIL-UNSAFE reports (Tb = 1e200 gave
// delta = 1; a float sphere at 1e30 containing the robot gave delta = 1 with 0 support calls).
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <vector>

#include "test_delta_search_util.hpp"

using namespace dz;
using namespace dz_test;

namespace {

using L = long double;

struct Ball {  // inflated obstacle of the oracle: centre + total radius (r + margin)
  Vec3<L> c;
  L r;
};

// Condition (3) for a ball obstacle, for every sampled link point s: the obstacle is outside
// B(r_s + k v_s, k |v_s|), k = delta T_b / 2 (eqs. 10-12), i.e. |r_o - o_s| >= R_s + r (with a
// tolerance). Evaluated in long double on the scalar's own link states.
template <class S>
bool oracle_free(const Chain<S>& chain, const JV<S>& q, const JV<S>& qd, const SearchConfig<S>& cfg,
                 const std::vector<Ball>& balls, S delta, L tol) {
  if (!(delta > S(0))) return true;
  LinkState<S> links[kMaxJoints + 1];
  WireModel<S, kMaxJoints> w;
  if (wire_model(chain, q, qd, w) != Status::Ok) return false;
  std::size_t n = 0;
  if (link_states(w, links, n) != Status::Ok) return false;
  BrakingLaw<S> law;
  if (make_braking_law(cfg.braking, qd, chain.n_joints, law) != Status::Ok) return false;
  const L d = L(delta);
  const L k = L(0.5) * d * (L(law.c0) + L(law.c1) * d);
  constexpr int kSamples = 200;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3<L> ra = links[i].r_a.template cast<L>(), rb = links[i].r_b.template cast<L>();
    const Vec3<L> va = links[i].v_a.template cast<L>(), vb = links[i].v_b.template cast<L>();
    for (int m = 0; m <= kSamples; ++m) {
      const L s = L(m) / L(kSamples);
      const Vec3<L> r = ra + s * (rb - ra), v = va + s * (vb - va);
      for (const Ball& b : balls) {
        // eq. 3 generalised to a ball: |r_o - r_s - k v_s| - k |v_s| >= r_obstacle - tol
        if ((b.c - r - k * v).norm() - k * v.norm() < b.r - tol) return false;
      }
    }
  }
  return true;
}

template <class S>
struct Case {
  Chain<S> chain = comau<S>();
  JV<S> q, qd;
  SearchConfig<S> cfg = config<S>();
  // Obstacles: a point and a sphere near the robot (delta < 1 at baseline).
  S p[3]{S(1.2), S(0.3), S(1.2)};
  S c[3]{S(1.3), S(-0.2), S(1.0)};
  S radius{S(0.05)}, margin_p{S(0.01)}, margin_s{S(0.02)};
  Case() { nominal_state(q, qd); }
};

template <class S>
struct Outcome {
  bool safe{true};
  Status status{Status::Ok};
  S delta{0};
};

// Runs one case through every method; returns false (and reports) on an unsafe outcome.
template <class S>
int run_case(const Case<S>& cs, const char* what, double value, int& accepted) {
  int violations = 0;
  auto set = std::make_unique<ObstacleSet<S>>();
  const Status s1 = set->add_point(Vec3<S>(cs.p[0], cs.p[1], cs.p[2]), cs.margin_p);
  const Status s2 = set->add_sphere(Vec3<S>(cs.c[0], cs.c[1], cs.c[2]), cs.radius, cs.margin_s);
  std::vector<Ball> balls;
  if (s1 == Status::Ok)
    balls.push_back({Vec3<L>(L(cs.p[0]), L(cs.p[1]), L(cs.p[2])), L(cs.margin_p)});
  if (s2 == Status::Ok)
    balls.push_back({Vec3<L>(L(cs.c[0]), L(cs.c[1]), L(cs.c[2])), L(cs.radius) + L(cs.margin_s)});
  // The set inflates by T and GJK's Separated allows an overlap of at most T with the inflated
  // shape (gjk.hpp), so the exact answer does not penetrate at all; what remains is the rounding
  // of the search's S-valued zone and obstacle (a few ulps of coordinates <= kMaxZoneExtent).
  const L tol = L(16) * L(eps<S>()) * L(1 + kMaxZoneExtent);
  const ZoneMethod methods[3] = {ZoneMethod::Analytic, ZoneMethod::Exact, ZoneMethod::Sampled};
  for (int mi = 0; mi < 4; ++mi) {
    SearchConfig<S> cfg = cs.cfg;
    cfg.method = methods[mi < 3 ? mi : 0];
    cfg.narrow = mi == 3 ? NarrowPhase::ClosedForm : NarrowPhase::Gjk;
    const DeltaResult<S> r = delta_search(cs.chain, cs.q, cs.qd, *set, cfg);
    bool ok;
    if (r.status != Status::Ok) {
      ok = r.delta == S(0) && !std::signbit(r.delta);
    } else {
      ++accepted;
      ok = std::isfinite(r.delta) && r.delta >= S(0) && r.delta <= S(1) &&
           oracle_free(cs.chain, cs.q, cs.qd, cfg, balls, r.delta, tol);
    }
    if (!ok) {
      ++violations;
      ADD_FAILURE() << what << " = " << value << " method " << mi << " status "
                    << to_string(r.status) << " delta " << r.delta;
    }
  }
  return violations;
}

template <class S>
std::vector<S> extreme_values() {
  using NL = std::numeric_limits<S>;
  std::vector<S> v;
  const double mags[] = {1e-30, 1e-10, 1e-5, 0.01, 0.5, 1.0, 2.0, 7.99, 8.0, 9.0, 10.0, 11.0,
                         100.0, 1e5, 1e30, 1e100, 1e200, 1e300};
  for (double m : mags) {
    const S x = S(m);  // float: 1e100.. become +inf (still a valid extreme)
    v.push_back(x);
    v.push_back(-x);
  }
  v.push_back(NL::infinity());
  v.push_back(-NL::infinity());
  v.push_back(NL::quiet_NaN());
  v.push_back(NL::denorm_min());
  v.push_back(NL::min() / S(4));
  v.push_back(-NL::denorm_min());
  v.push_back(S(0));
  v.push_back(-S(0));
  v.push_back(NL::max());
  v.push_back(NL::lowest());
  return v;
}

// Every numeric input of delta_search, one at a time, over the extreme values.
template <class S>
void sweep(int& total, int& accepted, int& violations) {
  const std::vector<S> vals = extreme_values<S>();
  for (int input = 0; input < 42; ++input) {
    for (const S x : vals) {
      Case<S> cs;
      const char* what = "?";
      if (input < 6) { cs.q[input] = x; what = "q"; }
      else if (input < 12) { cs.qd[input - 6] = x; what = "qd_n"; }
      else if (input == 12) { cs.cfg.braking.Tb = x; what = "Tb"; }
      else if (input < 20) {  // adaptive: Tr, qdd_max[0..5]
        cs.cfg = adaptive_config(cs.chain);
        if (input == 13) { cs.cfg.braking.Tr = x; what = "Tr"; }
        else { cs.cfg.braking.qdd_max[input - 14] = x; what = "qdd_max"; }
      } else if (input < 27) { cs.chain.clearance[input - 20] = x; what = "clearance"; }
      else if (input == 27) { cs.cfg.tolerance = x; what = "tolerance"; }
      else if (input < 31) { cs.p[input - 28] = x; what = "point coordinate"; }
      else if (input < 34) { cs.c[input - 31] = x; what = "sphere centre"; }
      else if (input == 34) { cs.radius = x; what = "sphere radius"; }
      else if (input == 35) { cs.margin_p = x; what = "point margin"; }
      else if (input == 36) { cs.margin_s = x; what = "sphere margin"; }
      else {  // in-domain extremes: the sphere sits next to the tip, big clearance/Tb combos
        cs.chain.clearance[5] = S(0.05);
        cs.c[0] = S(1.75); cs.c[1] = S(0.05); cs.c[2] = S(1.6);
        if (input == 37) { cs.cfg.braking.Tb = std::fabs(x); what = "Tb (thick tip)"; }
        else if (input == 38) { cs.chain.clearance[5] = std::fabs(x); what = "tip clearance"; }
        else if (input == 39) { cs.qd[0] = x; cs.cfg.braking.Tb = S(10); what = "qd0 at Tb=10"; }
        else if (input == 40) { cs.radius = std::fabs(x); what = "radius near tip"; }
        else { cs.cfg.tolerance = std::fabs(x); cs.cfg.braking.Tb = S(10); what = "tol at Tb=10"; }
      }
      total += 4;
      violations += run_case(cs, what, double(x), accepted);
    }
  }
}

template <class T>
class DomainSweep : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(DomainSweep, Scalars);

TYPED_TEST(DomainSweep, EveryExtremeInputIsRejectedOrVerifiedFree) {
  int total = 0, accepted = 0, violations = 0;
  sweep<TypeParam>(total, accepted, violations);
  std::printf("domain sweep (%s): %d searches, %d accepted and verified, %d violations\n",
              sizeof(TypeParam) == 4 ? "float" : "double", total, accepted, violations);
  EXPECT_EQ(violations, 0);
  EXPECT_GT(accepted, total / 4);        // the sweep exercised real searches, not only rejections
  EXPECT_LT(accepted, total - total / 4);  // ...and real rejections
}

// The oracle can fail: a point ahead of the tip at r_b + t v_b lies in the tip ball at delta
// iff t <= delta T_b (k = delta T_b / 2: the ball B(r_b + k v_b, k |v_b|) reaches r_b + 2k v_b).
TEST(DomainLimits, OracleDetectsACollision) {
  Case<double> cs;
  LinkState<double> links[kMaxJoints + 1];
  const std::size_t n = links_of(cs.chain, cs.q, cs.qd, links);
  const double Tb = cs.cfg.braking.Tb;
  const Vec3<double> p = links[n - 1].r_b + (0.5 * Tb) * links[n - 1].v_b;  // boundary at delta 0.5
  const std::vector<Ball> balls{{p.cast<L>(), 0}};
  EXPECT_FALSE(oracle_free(cs.chain, cs.q, cs.qd, cs.cfg, balls, 0.6, 1e-9L));
  EXPECT_FALSE(oracle_free(cs.chain, cs.q, cs.qd, cs.cfg, balls, 1.0, 1e-9L));
  auto set = std::make_unique<ObstacleSet<double>>();
  ASSERT_EQ(set->add_point(p), Status::Ok);
  const auto r = delta_search(cs.chain, cs.q, cs.qd, *set, cs.cfg);
  ASSERT_EQ(r.status, Status::Ok);
  EXPECT_LE(r.delta, 0.5);
  EXPECT_GT(r.delta, 0.0);
  EXPECT_TRUE(oracle_free(cs.chain, cs.q, cs.qd, cs.cfg, balls, r.delta, 1e-9L));
}

// Reported case 1: constant Tb = 1e200 s, point at [1, 0, 0] gave delta = 1 (analytic, exact).
TEST(DomainLimits, HugeBrakingTimeIsRejected) {
  Case<double> cs;
  auto set = std::make_unique<ObstacleSet<double>>();
  ASSERT_EQ(set->add_point(Vec3<double>(1, 0, 0)), Status::Ok);
  for (double tb : {1e100, 1e200, 1e300, 10.000001}) {
    for (ZoneMethod m : {ZoneMethod::Analytic, ZoneMethod::Exact, ZoneMethod::Sampled}) {
      for (NarrowPhase np : {NarrowPhase::Gjk, NarrowPhase::ClosedForm}) {
        SearchConfig<double> cfg = config<double>(m);
        cfg.narrow = np;
        cfg.braking.Tb = tb;
        const auto r = delta_search(cs.chain, cs.q, cs.qd, *set, cfg);
        EXPECT_EQ(r.status, Status::OutOfRange) << tb;
        EXPECT_EQ(r.delta, 0.0) << tb;
      }
    }
  }
  // At the limit the search runs; the zone beyond kMaxZoneExtent is a collision, so delta < 1
  // and verified free.
  SearchConfig<double> cfg = config<double>();
  cfg.braking.Tb = kMaxBrakingTime;
  const auto r = delta_search(cs.chain, cs.q, cs.qd, *set, cfg);
  ASSERT_EQ(r.status, Status::Ok);
  EXPECT_LT(r.delta, 1.0);  // the zone at delta = 1 (R = 5 s * |v| > 10 m) is beyond the domain
  EXPECT_TRUE(oracle_free(cs.chain, cs.q, cs.qd, cfg, {{Vec3<L>(1, 0, 0), 0}}, r.delta, 1e-9L));
}

// Reported case 2: float sphere centred at [1e30, 0, 0] with radius 1e30 (contains the robot)
// gave delta = 1 with 0 support calls. The set now rejects it; the broad phase never prunes on
// overflow.
TEST(DomainLimits, HugeFloatSphereIsRejectedAndBroadPhaseNeverPrunesOnOverflow) {
  ObstacleSet<float> set;
  EXPECT_EQ(set.add_sphere(Vec3<float>(1e30f, 0, 0), 1e30f), Status::OutOfRange);
  set.clear();  // a refusal poisons the set until clear()
  EXPECT_EQ(set.add_sphere(Vec3<float>(1e30f, 0, 0), 1.0f), Status::OutOfRange);
  set.clear();
  EXPECT_EQ(set.add_sphere(Vec3<float>(1, 0, 0), 1e30f), Status::OutOfRange);
  EXPECT_EQ(set.size(), 0u);
  set.clear();
  // The largest sphere in the domain that contains the whole robot: delta = 0.
  Case<float> cs;
  ASSERT_EQ(set.add_sphere(Vec3<float>(0, 0, 1), 1.9f, 0.1f), Status::Ok);
  const auto r = delta_search(cs.chain, cs.q, cs.qd, set, config<float>());
  ASSERT_EQ(r.status, Status::Ok);
  EXPECT_EQ(r.delta, 0.0f);
  EXPECT_GT(r.support_calls, 0u);
  // Broad phase with overflowing operands answers "may touch" and a zero gap.
  const BoundingSphere<float> big{Vec3<float>(1e30f, 0, 0), 1e30f};
  const Vec3<float> a(0, 0, 0), b(1, 0, 0);
  EXPECT_TRUE(search_detail::capsule_may_touch_sphere(a, b, 0.1f, big));
  EXPECT_EQ(search_detail::capsule_sphere_gap(a, b, 0.1f, big), 0.0f);
}

// A zone at every bisection step is checked: beyond kMaxZoneExtent (or non-finite) it collides.
TEST(DomainLimits, ZoneExtentLimitIsExact) {
  LinkState<double> l;
  l.r_a = l.r_b = Vec3<double>::Zero();
  l.v_a = l.v_b = Vec3<double>(1, 0, 0);
  DangerZone<double> z;
  EXPECT_EQ(search_detail::scaled_zone(l, 5.0, z), Status::Ok);  // |o| + R = 10
  EXPECT_EQ(search_detail::scaled_zone(l, std::nextafter(5.0, 6.0), z), Status::OutOfRange);
  EXPECT_NE(search_detail::scaled_zone(l, std::numeric_limits<double>::infinity(), z), Status::Ok);
  EXPECT_NE(search_detail::scaled_zone(l, -1.0, z), Status::Ok);
  AnalyticZone<double> az;
  EXPECT_NE(az.prepare(l, 1e200), Status::Ok);
  ExactZone<double> ez;
  EXPECT_NE(ez.prepare(l, 1e200), Status::Ok);
  SampledZone<double> sz;
  EXPECT_NE(sz.prepare(l, 1e200), Status::Ok);
}

// Thick link, beta* -> 0+: T_b* = T_b / beta* is huge; the search must give a verified delta
// (the zone beyond the domain collides), never reject it as an input error.
TEST(DomainLimits, ThickLinkNearHumanGivesVerifiedDelta) {
  Case<double> cs;
  LinkState<double> links[kMaxJoints + 1];
  const std::size_t n = links_of(cs.chain, cs.q, cs.qd, links);
  const Vec3<double> tip = links[n - 1].r_b;
  for (double gap : {1e-3, 1e-6, 1e-9, 1e-12}) {
    const double clearance = 0.1;
    cs.chain.clearance[n - 1] = clearance;
    auto set = std::make_unique<ObstacleSet<double>>();
    const Vec3<double> c = tip + (clearance + gap) * Vec3<double>(0, 0, 1);
    ASSERT_EQ(set->add_point(c), Status::Ok);
    for (ZoneMethod m : {ZoneMethod::Analytic, ZoneMethod::Exact}) {
      const auto r = delta_search(cs.chain, cs.q, cs.qd, *set, config<double>(m));
      ASSERT_EQ(r.status, Status::Ok) << gap;
      EXPECT_LT(r.delta, 1.0);
      EXPECT_TRUE(oracle_free(cs.chain, cs.q, cs.qd, config<double>(m),
                              {{c.cast<L>(), 0}}, r.delta, 1e-9L));
    }
  }
}

// Inputs exactly at each limit are accepted, the next representable value beyond is rejected.
template <class T>
class DomainEdges : public ::testing::Test {};
TYPED_TEST_SUITE(DomainEdges, Scalars);

// A default WireModel is the all-zero model whatever the memory held before: Eigen's fixed-size
// default constructor does not initialise, so `Vec3 origin[N + 2]{}` alone left O0, v0 and every
// frame beyond n_frames indeterminate (the edge test below read v0 = garbage under clang and
// rejected |v1| = kMaxLinkSpeed). Constructed over NaN bytes (0xff) to make the check deterministic.
TYPED_TEST(DomainEdges, DefaultWireModelIsZero) {
  using S = TypeParam;
  using W = WireModel<S, kMaxJoints>;
  alignas(W) unsigned char buf[sizeof(W)];
  std::memset(buf, 0xff, sizeof(buf));
  const W* w = ::new (static_cast<void*>(buf)) W;
  EXPECT_EQ(w->n_frames, 0u);
  EXPECT_EQ(w->n_joints, 0u);
  for (std::size_t k = 0; k < kMaxJoints + 2; ++k) {
    EXPECT_EQ(w->origin[k], Vec3<S>::Zero()) << k;
    EXPECT_EQ(w->velocity[k], Vec3<S>::Zero()) << k;
  }
  for (std::size_t j = 0; j < kMaxJoints; ++j) {
    EXPECT_EQ(w->joint_axis[j], Vec3<S>::Zero()) << j;
    EXPECT_EQ(w->joint_point[j], Vec3<S>::Zero()) << j;
  }
  w->~W();
}

TYPED_TEST(DomainEdges, AtLimitAcceptedJustBeyondRejected) {
  using S = TypeParam;
  const S inf = std::numeric_limits<S>::infinity();
  const S X = S(kMaxCoordinate), Xp = std::nextafter(X, inf);
  const S Rm = S(kMaxShapeRadius), Rp = std::nextafter(Rm, inf);
  {
    ObstacleSet<S> set;
    // A refusal poisons the set (sticky status) until clear(): check it, then lift it.
    auto refused = [&set](Status st) {
      EXPECT_EQ(st, Status::OutOfRange);
      EXPECT_EQ(set.status(), Status::OutOfRange);
      EXPECT_EQ(set.validate(), Status::OutOfRange);
      set.clear();
    };
    for (int k = 0; k < 3; ++k) {
      Vec3<S> p = Vec3<S>::Zero();
      p[k] = X;
      EXPECT_EQ(set.add_point(p), Status::Ok);
      p[k] = -X;
      EXPECT_EQ(set.add_point(p), Status::Ok);
      p[k] = Xp;
      refused(set.add_point(p));
      p[k] = -Xp;
      refused(set.add_point(p));
    }
    const Vec3<S> o = Vec3<S>::Zero(), e(X, -X, X), f(Xp, 0, 0);
    EXPECT_EQ(set.add_sphere(e, Rm), Status::Ok);
    refused(set.add_sphere(o, Rp));
    EXPECT_EQ(set.add_sphere(o, S(0), Rm), Status::Ok);
    refused(set.add_sphere(o, S(0), Rp));
    EXPECT_EQ(set.add_sphere(o, S(1), S(1)), Status::Ok);
    refused(set.add_sphere(o, S(1.5), S(1)));
    EXPECT_EQ(set.add_capsule(o, e, Rm), Status::Ok);
    refused(set.add_capsule(o, f, S(0)));
    EXPECT_EQ(set.add_triangle(o, e, -e), Status::Ok);
    refused(set.add_triangle(o, e, f));
    const Vec3<S> v_ok[2] = {o, e}, v_bad[2] = {o, f};
    EXPECT_EQ(set.add_convex(v_ok, 2), Status::Ok);
    refused(set.add_convex(v_bad, 2));
    EXPECT_EQ(set.validate(), Status::Ok);
    ObstacleSet<S> tol_ok(Rm), tol_bad(Rp);
    EXPECT_EQ(tol_ok.add_point(o), Status::Ok);
    EXPECT_EQ(tol_bad.add_point(o), Status::OutOfRange);
  }
  // Wire model domain: origins and speeds.
  {
    WireModel<S, kMaxJoints> w;
    w.n_frames = 2;
    w.origin[1] = Vec3<S>(X, 0, -X);
    w.velocity[1] = Vec3<S>(S(kMaxLinkSpeed), 0, 0);
    EXPECT_EQ(wire_in_domain(w), Status::Ok);
    w.velocity[1][0] = std::nextafter(S(kMaxLinkSpeed), inf);
    EXPECT_EQ(wire_in_domain(w), Status::OutOfRange);
    w.velocity[1][0] = S(kMaxLinkSpeed);
    w.origin[1][2] = -Xp;
    EXPECT_EQ(wire_in_domain(w), Status::OutOfRange);
  }
  // delta_search: Tb, Tr, adaptive T_b(1), clearance, link speed.
  Case<S> cs;
  auto set = std::make_unique<ObstacleSet<S>>();
  ASSERT_EQ(set->add_point(Vec3<S>(S(1.2), S(0.3), S(1.2))), Status::Ok);
  auto status = [&](const Case<S>& c) { return delta_search(c.chain, c.q, c.qd, *set, c.cfg).status; };
  const S T = S(kMaxBrakingTime), Tp = std::nextafter(T, inf);
  {
    Case<S> c = cs;
    c.cfg.braking.Tb = T;
    EXPECT_EQ(status(c), Status::Ok);
    c.cfg.braking.Tb = Tp;
    EXPECT_EQ(status(c), Status::OutOfRange);
  }
  {
    Case<S> c = cs;
    c.cfg = adaptive_config(c.chain);
    c.qd.setZero();
    c.cfg.braking.Tr = T;
    EXPECT_EQ(status(c), Status::Ok);
    c.cfg.braking.Tr = Tp;
    EXPECT_EQ(status(c), Status::OutOfRange);
    // T_b(1) = Tr + max |qd_i| / qdd_i = 2 + 2 / 0.25 = 10 exactly (|qd_0| <= qd_max = 2.443).
    c.cfg.braking.Tr = S(2);
    c.cfg.braking.qdd_max[0] = S(0.25);
    c.qd[0] = S(2);
    EXPECT_EQ(status(c), Status::Ok);
    c.qd[0] = std::nextafter(S(2), inf);
    EXPECT_EQ(status(c), Status::OutOfRange);
  }
  {
    Case<S> c = cs;
    c.chain.clearance[2] = S(kMaxClearance);
    EXPECT_EQ(status(c), Status::Ok);
    c.chain.clearance[2] = std::nextafter(S(kMaxClearance), inf);
    EXPECT_EQ(status(c), Status::OutOfRange);
  }
  {
    Case<S> c = cs;
    c.chain.qd_max[0] = S(1e4);  // a joint limit that admits it: wire_in_domain must refuse
    c.qd[0] = S(1e3);            // the tip moves at > 1 km/s
    EXPECT_EQ(check_joint_limits(c.chain, c.q, c.qd), Status::Ok);
    EXPECT_EQ(status(c), Status::OutOfRange);
  }
}

}  // namespace
