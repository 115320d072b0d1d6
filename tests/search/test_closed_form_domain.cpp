// Input domain of the closed form (safety/search/closed_form.hpp, docs/safety-domain.md): inputs
// outside the delta-search's domain are rejected (status != Ok, delta = +0); in-domain extremes
// give a delta that satisfies condition (3) (P(s) - k Q(s) >= -eps, k = delta T_b(delta) / beta*)
// on densely sampled link points, evaluated in long double. Regression of the FAIL-UNSAFE report
// (`dz check`, method closed_form, constant T_b = 1e200 s, point at [1, 0, 0] gave delta = 1).
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "safety/search/closed_form.hpp"
#include "test_delta_search_util.hpp"

using namespace dz;
using namespace dz_test;

namespace {

using L = long double;

// One closed-form scene on explicit link states (the sim / diverse-channel entry point).
template <class S>
struct Scene {
  LinkState<S> links[kMaxJoints + 1];
  std::size_t n_links{0};
  S clearance[kMaxLinks]{};
  Vec3<S> point{S(1.2), S(0.3), S(1.2)};
  Sphere<S> sphere{};
  BrakingLaw<S> law{};
  bool has_sphere{true};
  Scene() {
    const Chain<S> c = comau<S>();
    JV<S> q, qd;
    nominal_state(q, qd);
    n_links = links_of(c, q, qd, links);
    // Obstacles just ahead of moving links (delta < 1 at the baseline): a point 0.1 m ahead of
    // link 5's midpoint, a sphere (r = 0.05) 0.2 m ahead of link 4's midpoint.
    point = ahead(links[5], S(0.1));
    sphere.c = ahead(links[4], S(0.2));
    sphere.r = S(0.05);
    law.c0 = S(0.2823);
    clearance[3] = S(0.05);  // one thick link
  }
  static Vec3<S> ahead(const LinkState<S>& l, S dist) {
    const Vec3<S> v = l.v(S(0.5));
    return l.r(S(0.5)) + dist * v / v.norm();
  }
  ClosedFormResult<S> run() const {
    ClosedFormObstacles<S> o;
    o.points = &point;
    o.n_points = 1;
    o.spheres = &sphere;
    o.n_spheres = has_sphere ? 1 : 0;
    return closed_form_delta(links, n_links, clearance, o, law);
  }
};

// Condition (3)/(18) for every obstacle and sampled link point: point P - k Q >= -eps, sphere
// A - k B >= -eps (docs/closed-form.md sections 1, 4), k = delta T_b(delta) / beta*, beta* from
// the true d_min (eq. 17). Long double on the scalar's own inputs.
template <class S>
bool condition3_holds(const Scene<S>& sc, S delta, L& worst) {
  if (!(delta > S(0))) return true;
  const L d = L(delta), k0 = d * (L(sc.law.c0) + L(sc.law.c1) * d);
  const Vec3<L> pt = sc.point.template cast<L>(), sc_c = sc.sphere.c.template cast<L>();
  const L rho = L(sc.sphere.r);
  constexpr int kSamples = 1000;
  for (std::size_t i = 0; i < sc.n_links; ++i) {
    const LinkState<S>& l = sc.links[i];
    const Vec3<L> ra = l.r_a.template cast<L>(), rb = l.r_b.template cast<L>();
    const Vec3<L> va = l.v_a.template cast<L>(), vb = l.v_b.template cast<L>();
    const L Delta = L(sc.clearance[i]);
    // At rest: never limits (a thick link spinning about its segment is not at rest).
    const bool spins = Delta > L(0) && l.omega.squaredNorm() > S(0);
    if (va.squaredNorm() == L(0) && vb.squaredNorm() == L(0) && !spins) continue;
    L k = k0;
    if (Delta > L(0)) {  // eq. 17 with the exact segment distance (projection, long double)
      auto seg_dist = [&](const Vec3<L>& p) {
        const Vec3<L> ab = rb - ra;
        const L L2 = ab.squaredNorm();
        L t = L2 > L(0) ? (p - ra).dot(ab) / L2 : L(0);
        t = t < L(0) ? L(0) : (t > L(1) ? L(1) : t);
        return (p - (ra + t * ab)).norm();
      };
      L dmin = seg_dist(pt);
      if (sc.has_sphere) dmin = std::fmin(dmin, std::fmax(L(0), seg_dist(sc_c) - rho));
      const L beta = L(1) - Delta / dmin;
      if (!(beta > L(0))) return false;  // inside the clearance: a moving link must rest
      k = k0 / beta;
    }
    for (int m = 0; m <= kSamples; ++m) {
      const L s = L(m) / L(kSamples);
      const Vec3<L> r = ra + s * (rb - ra), v = va + s * (vb - va);
      const Vec3<L> w = pt - r, ws = sc_c - r;
      const L P = w.squaredNorm(), Q = w.dot(v);
      const L A = ws.squaredNorm() - rho * rho, B = ws.dot(v) + rho * v.norm();
      const L ep = L(256) * L(eps<S>()) * (P + k * std::fabs(Q)) + L(1e-12);
      const L es = L(256) * L(eps<S>()) * (ws.squaredNorm() + k * std::fabs(B)) + L(1e-12);
      const L m1 = (P - k * Q) / (P + k * std::fabs(Q) + L(1e-30));
      const L m2 = (A - k * B) / (ws.squaredNorm() + k * std::fabs(B) + L(1e-30));
      if (!sc.has_sphere) {
        worst = std::fmin(worst, m1);
        if (P - k * Q < -ep) return false;
        continue;
      }
      worst = std::fmin(worst, std::fmin(m1, m2));
      if (P - k * Q < -ep || A - k * B < -es) {
        std::printf("condition (3) fails: link %zu s %.4Lf P-kQ %.3Le A-kB %.3Le k %.6Le\n", i, s,
                    P - k * Q, A - k * B, k);
        return false;
      }
    }
  }
  return true;
}

template <class S>
std::vector<S> extreme_values() {
  using NL = std::numeric_limits<S>;
  std::vector<S> v;
  const double mags[] = {1e-30, 1e-10, 1e-5, 0.01, 0.5, 1.0, 2.0, 7.99, 8.0, 9.0, 10.0, 11.0,
                         100.0, 101.0, 1e5, 1e30, 1e100, 1e200, 1e300};
  for (double m : mags) {
    v.push_back(static_cast<S>(m));  // float: 1e100.. become +inf (still a valid extreme)
    v.push_back(static_cast<S>(-m));
  }
  v.push_back(S(0));
  v.push_back(-S(0));
  v.push_back(NL::infinity());
  v.push_back(-NL::infinity());
  v.push_back(NL::quiet_NaN());
  v.push_back(NL::denorm_min());
  v.push_back(-NL::denorm_min());
  v.push_back(NL::min() / S(4));
  v.push_back(NL::max());
  v.push_back(-NL::max());
  return v;
}

// Pointers to every numeric input of the links-overload scene (label, address).
template <class S>
std::vector<std::pair<std::string, S*>> inputs(Scene<S>& sc) {
  std::vector<std::pair<std::string, S*>> in;
  const char* ax = "xyz";
  for (int a = 0; a < 3; ++a) {
    in.push_back({std::string("point.") + ax[a], &sc.point[a]});
    in.push_back({std::string("sphere.c.") + ax[a], &sc.sphere.c[a]});
    in.push_back({std::string("link3.r_a.") + ax[a], &sc.links[3].r_a[a]});
    in.push_back({std::string("link3.r_b.") + ax[a], &sc.links[3].r_b[a]});
    in.push_back({std::string("link4.v_a.") + ax[a], &sc.links[4].v_a[a]});
    in.push_back({std::string("link4.v_b.") + ax[a], &sc.links[4].v_b[a]});
  }
  in.push_back({"sphere.r", &sc.sphere.r});
  in.push_back({"clearance3", &sc.clearance[3]});
  in.push_back({"clearance5", &sc.clearance[5]});
  in.push_back({"law.c0", &sc.law.c0});
  in.push_back({"law.c1", &sc.law.c1});
  return in;
}

// Outcome rule: status != Ok with delta = +0 (and every per-link delta 0), or Ok with delta in
// [0, 1] satisfying condition (3) on the sampled link points.
template <class S>
bool outcome_safe(const Scene<S>& sc, const ClosedFormResult<S>& r, int& accepted, L& worst) {
  if (r.status != Status::Ok) {
    for (std::size_t i = 0; i < kMaxLinks; ++i)
      if (r.per_link_delta[i] != S(0)) return false;
    return r.delta == S(0) && !std::signbit(r.delta);
  }
  ++accepted;
  return std::isfinite(r.delta) && r.delta >= S(0) && r.delta <= S(1) &&
         r.delta_upper >= r.delta && condition3_holds(sc, r.delta, worst);
}

template <class S>
void sweep(const char* name) {
  const Scene<S> base;
  L worst = L(1);
  int accepted_base = 0;
  const ClosedFormResult<S> r0 = base.run();
  ASSERT_EQ(r0.status, Status::Ok);
  ASSERT_GT(r0.delta, S(0));
  ASSERT_LT(r0.delta, S(1));  // the baseline is constrained (the check is meaningful)
  ASSERT_TRUE(outcome_safe(base, r0, accepted_base, worst));
  int runs = 0, accepted = 0, constrained = 0, violations = 0;
  Scene<S> probe;
  const auto labels = inputs(probe);
  const std::vector<S> vals = extreme_values<S>();
  for (std::size_t in = 0; in < labels.size(); ++in) {
    for (S v : vals) {
      Scene<S> sc = base;
      *inputs(sc)[in].second = v;
      const ClosedFormResult<S> r = sc.run();
      ++runs;
      const int before = accepted;
      if (!outcome_safe(sc, r, accepted, worst)) {
        ++violations;
        ADD_FAILURE() << name << " " << labels[in].first << " = " << double(v) << " status "
                      << to_string(r.status) << " delta " << double(r.delta);
      }
      if (accepted > before && r.delta > S(0) && r.delta < S(1)) ++constrained;
    }
  }
  std::printf("[%s] %d runs, %d accepted (%d constrained), %d violations, worst relative margin %.3Le\n",
              name, runs, accepted, constrained, violations, worst);
  EXPECT_EQ(violations, 0);
  EXPECT_GT(accepted, runs / 4);  // the sweep exercises the oracle, not only the rejections
  EXPECT_LT(accepted, runs);
}

TEST(ClosedFormDomain, ExtremeValueSweepFloat) { sweep<float>("float"); }
TEST(ClosedFormDomain, ExtremeValueSweepDouble) { sweep<double>("double"); }

// The same sweep through the robot-level overload (the inputs of delta_search): q, qd_n, T_b,
// T_r, qdd_max, clearance, point coordinates; constant and adaptive braking.
template <class S>
void robot_sweep(const char* name) {
  const std::vector<S> vals = extreme_values<S>();
  int runs = 0, accepted = 0, violations = 0;
  L worst = L(1);
  for (int input = 0; input < 20; ++input) {
    for (S v : vals) {
      Chain<S> chain = comau<S>();
      JV<S> q, qd;
      nominal_state(q, qd);
      BrakingPolicy<S> bp = adaptive_config<S>(chain).braking;
      if (input < 10) bp = config<S>().braking;  // constant for the first half
      Vec3<S> pt = Scene<S>().point;
      chain.clearance[2] = S(0.05);
      const int j = input % 10;
      if (j < 3) q[j] = v;
      else if (j < 6) qd[j - 3] = v;
      else if (j == 6) (input < 10 ? bp.Tb : bp.Tr) = v;
      else if (j == 7) (input < 10 ? bp.Tr : bp.qdd_max[0]) = v;
      else if (j == 8) chain.clearance[2] = v;
      else pt[0] = v;
      ClosedFormObstacles<S> o;
      o.points = &pt;
      o.n_points = 1;
      const ClosedFormResult<S> r = closed_form_delta(chain, q, qd, o, bp);
      ++runs;
      bool ok;
      if (r.status != Status::Ok) {
        ok = r.delta == S(0) && !std::signbit(r.delta);
      } else {
        ++accepted;
        Scene<S> sc;  // re-express as a links scene with the same law (far sphere: no effect)
        WireModel<S, kMaxJoints> w;
        ok = wire_model(chain, q, qd, w) == Status::Ok &&
             link_states(w, sc.links, sc.n_links) == Status::Ok &&
             make_braking_law(bp, qd, chain.n_joints, sc.law) == Status::Ok;
        for (std::size_t i = 0; i < kMaxLinks; ++i) sc.clearance[i] = chain.clearance[i];
        sc.point = pt;
        sc.has_sphere = false;
        ok = ok && r.delta >= S(0) && r.delta <= S(1) && condition3_holds(sc, r.delta, worst);
      }
      if (!ok) {
        ++violations;
        ADD_FAILURE() << name << " input " << input << " = " << double(v) << " status "
                      << to_string(r.status) << " delta " << double(r.delta);
      }
    }
  }
  std::printf("[%s robot] %d runs, %d accepted, %d violations, worst relative margin %.3Le\n", name,
              runs, accepted, violations, worst);
  EXPECT_EQ(violations, 0);
  EXPECT_GT(accepted, runs / 4);
}

TEST(ClosedFormDomain, RobotOverloadSweepFloat) { robot_sweep<float>("float"); }
TEST(ClosedFormDomain, RobotOverloadSweepDouble) { robot_sweep<double>("double"); }

// The reported FAIL-UNSAFE case: constant T_b = 1e200 s, point at [1, 0, 0] (both overloads).
TEST(ClosedFormDomain, HugeBrakingTimeIsRejected) {
  const Chain<double> chain = comau<double>();
  JV<double> q, qd;
  nominal_state(q, qd);
  const Vec3<double> pt = Scene<double>().point;  // the report used [1, 0, 0]; both are tested
  ClosedFormObstacles<double> o;
  o.points = &pt;
  o.n_points = 1;
  const Vec3<double> p100(1, 0, 0);
  ClosedFormObstacles<double> o100;
  o100.points = &p100;
  o100.n_points = 1;
  for (double tb : {1e100, 1e200, 1e300, std::nextafter(10.0, 11.0)}) {
    BrakingPolicy<double> b = config<double>().braking;
    b.Tb = tb;
    const auto r100 = closed_form_delta(chain, q, qd, o100, b);
    EXPECT_EQ(r100.status, Status::OutOfRange) << tb;
    EXPECT_EQ(r100.delta, 0.0) << tb;
    BrakingPolicy<double> bp = config<double>().braking;
    bp.Tb = tb;
    const auto r = closed_form_delta(chain, q, qd, o, bp);
    EXPECT_EQ(r.status, Status::OutOfRange) << tb;
    EXPECT_EQ(r.delta, 0.0) << tb;
    Scene<double> sc;  // the sim path: links + law
    sc.law.c0 = tb;
    sc.point = pt;
    const auto r2 = sc.run();
    EXPECT_EQ(r2.status, Status::OutOfRange) << tb;
    EXPECT_EQ(r2.delta, 0.0) << tb;
  }
  BrakingPolicy<double> bp = config<double>().braking;
  bp.Tb = kMaxBrakingTime;  // at the limit: accepted and verified
  const auto r = closed_form_delta(chain, q, qd, o, bp);
  ASSERT_EQ(r.status, Status::Ok);
  EXPECT_GT(r.delta, 0.0);
  EXPECT_LT(r.delta, 0.1);  // 10 s instead of 0.28 s: a much smaller delta, verified below
  Scene<double> sc;
  sc.has_sphere = false;
  sc.law.c0 = kMaxBrakingTime;
  for (std::size_t i = 0; i < kMaxLinks; ++i) sc.clearance[i] = chain.clearance[i];
  L worst = L(1);
  EXPECT_TRUE(condition3_holds(sc, r.delta, worst));
}

// Edges: each limit value is accepted, the next representable value beyond it is rejected.
template <class S>
void edges() {
  const S up = std::numeric_limits<S>::infinity();
  auto beyond = [&](double lim) { return std::nextafter(static_cast<S>(lim), up); };
  // Link far from the robot's links: from (8, 0, 0) towards (7, 0, 0), moving with (0, 1, 0);
  // point and sphere ahead of it.
  auto make = [](Scene<S>& sc) {
    sc.n_links = 1;
    sc.links[0].r_a = Vec3<S>(S(7), S(0), S(0));
    sc.links[0].r_b = Vec3<S>(S(6), S(0), S(0));
    sc.links[0].v_a = Vec3<S>(S(0), S(1), S(0));
    sc.links[0].v_b = Vec3<S>(S(0), S(1), S(0));
    sc.clearance[0] = S(0);
    sc.point = Vec3<S>(S(6.5), S(1), S(0));
    sc.sphere.c = Vec3<S>(S(6.5), S(-3), S(0));
    sc.sphere.r = S(0.5);
  };
  struct Edge {
    const char* what;
    double limit;
    S* (*field)(Scene<S>&);
  };
  const Edge list[] = {
      {"point.x", kMaxCoordinate, [](Scene<S>& s) { return &s.point[0]; }},
      {"point.y", kMaxCoordinate, [](Scene<S>& s) { return &s.point[1]; }},
      {"point.z", kMaxCoordinate, [](Scene<S>& s) { return &s.point[2]; }},
      {"sphere.c.x", kMaxCoordinate, [](Scene<S>& s) { return &s.sphere.c[0]; }},
      {"sphere.c.y", kMaxCoordinate, [](Scene<S>& s) { return &s.sphere.c[1]; }},
      {"sphere.c.z", kMaxCoordinate, [](Scene<S>& s) { return &s.sphere.c[2]; }},
      {"sphere.r", kMaxShapeRadius, [](Scene<S>& s) { return &s.sphere.r; }},
      {"clearance", kMaxClearance, [](Scene<S>& s) { return &s.clearance[0]; }},
      {"law.c0", kMaxBrakingTime, [](Scene<S>& s) { return &s.law.c0; }},
      {"r_a.x", kMaxCoordinate, [](Scene<S>& s) { return &s.links[0].r_a[0]; }},
      {"r_b.x", kMaxCoordinate, [](Scene<S>& s) { return &s.links[0].r_b[0]; }},
      {"r_a.z", kMaxCoordinate, [](Scene<S>& s) { return &s.links[0].r_a[2]; }},
      {"v_a.y", kMaxLinkSpeed, [](Scene<S>& s) { return &s.links[0].v_a[1]; }},
      {"v_b.y", kMaxLinkSpeed, [](Scene<S>& s) { return &s.links[0].v_b[1]; }},
  };
  for (const Edge& e : list) {
    for (double sign : {1.0, -1.0}) {
      if (sign < 0 && (e.limit == kMaxShapeRadius || e.limit == kMaxClearance ||
                       e.limit == kMaxBrakingTime))
        continue;  // one-sided limits (negative values are OutOfRange anyway)
      Scene<S> at;
      make(at);
      *e.field(at) = static_cast<S>(sign * e.limit);
      const auto ra = at.run();
      EXPECT_EQ(ra.status, Status::Ok) << e.what << " at " << sign * e.limit;
      int acc = 0;
      L worst = L(1);
      EXPECT_TRUE(outcome_safe(at, ra, acc, worst)) << e.what;
      Scene<S> out;
      make(out);
      const S b = beyond(e.limit);
      *e.field(out) = sign > 0 ? b : -b;
      const auto rb = out.run();
      EXPECT_EQ(rb.status, Status::OutOfRange) << e.what << " beyond " << double(b);
      EXPECT_EQ(rb.delta, S(0));
    }
  }
  // Speed is a Euclidean norm: |(60, 80, 0)| = 100 exactly is accepted, a hair more is not.
  Scene<S> sp;
  make(sp);
  sp.links[0].v_a = Vec3<S>(S(60), S(80), S(0));
  EXPECT_EQ(sp.run().status, Status::Ok);
  sp.links[0].v_a[1] = std::nextafter(S(80), up);
  EXPECT_EQ(sp.run().status, Status::OutOfRange);
  // Adaptive law: T_b(1) = c0 + c1 = 2 + 8 = 10 accepted, c1 one ulp more rejected (8 and 10
  // share a binade, so 2 + next(8) = next(10) exactly; 4 + next(6) would round back to 10).
  Scene<S> ad;
  make(ad);
  ad.law.c0 = S(2);
  ad.law.c1 = S(8);
  EXPECT_EQ(ad.run().status, Status::Ok);
  ad.law.c1 = std::nextafter(S(8), up);
  EXPECT_EQ(ad.run().status, Status::OutOfRange);
  ad.law.c0 = S(0);
  ad.law.c1 = S(kMaxBrakingTime);
  EXPECT_EQ(ad.run().status, Status::Ok);
  // closed_form_link_delta applies the same limits on its own (it is public).
  Scene<S> l;
  make(l);
  l.point[0] = beyond(kMaxCoordinate);
  ClosedFormObstacles<S> o;
  o.points = &l.point;
  o.n_points = 1;
  S lo = S(1), hi = S(1);
  int lim = 0;
  EXPECT_EQ(closed_form_link_delta(l.links[0], o, l.law, S(0), S(1), lo, hi, lim),
            Status::OutOfRange);
  l.point[0] = S(6.5);
  EXPECT_EQ(closed_form_link_delta(l.links[0], o, l.law, beyond(kMaxClearance), S(1), lo, hi, lim),
            Status::OutOfRange);
  l.law.c0 = beyond(kMaxBrakingTime);
  EXPECT_EQ(closed_form_link_delta(l.links[0], o, l.law, S(0), S(1), lo, hi, lim),
            Status::OutOfRange);
}

TEST(ClosedFormDomain, LimitsAcceptedBeyondRejectedFloat) { edges<float>(); }
TEST(ClosedFormDomain, LimitsAcceptedBeyondRejectedDouble) { edges<double>(); }

// Non-finite intermediates are errors, never "unconstrained" (K = +inf would give delta = 1).
TEST(ClosedFormDomain, NonFiniteIntermediatesAreErrors) {
  Quadratic<double> N;
  double s_arg = 0;
  const double inf = std::numeric_limits<double>::infinity();
  const double K = cf_detail::ratio_min(
      [&](double) { return inf; }, [](double) { return 1.0; }, N, 0.0, 1.0, s_arg);
  EXPECT_TRUE(std::isnan(K));  // inf / 1 is not a constraint-free answer
  const double K2 = cf_detail::ratio_min(
      [](double) { return 1.0; }, [&](double) { return inf; }, N, 0.0, 1.0, s_arg);
  EXPECT_TRUE(std::isnan(K2));  // 1 / inf = 0 would be contact; still an error
  // The product bounds (no domain check of their own) on overflowing geometry: NonFinite.
  LinkState<double> l;
  // |r_ba|^2 and |r_oa|^2 overflow; every ratio used to be inf/1e200 = inf: K = +inf, delta = 1.
  l.r_b = Vec3<double>(1e200, 0, 0);
  l.v_a = l.v_b = Vec3<double>(0, 1, 0);
  double Kp = 0, Klo = 0, Khi = 0;
  EXPECT_EQ(point_product_bound(l, Vec3<double>(-1, 1e200, 0), Kp), Status::NonFinite);
  Sphere<double> sph;
  sph.c = Vec3<double>(-1, 1e200, 0);
  sph.r = 1.0;
  EXPECT_EQ(sphere_product_bound(l, sph, Klo, Khi), Status::NonFinite);
}

}  // namespace
