// OPTIMALITY of the delta-search against the closed form (issue 3 section 5), point obstacles,
// thin links, both braking modes:
//   * Exact method: never above the closed-form optimum, and not below the closed form of the
//     points grown by the documented residual of its 32-piece cover (zone_policies.hpp), minus
//     the tolerance.
//   * Analytic method: never above the closed-form optimum (its round cone contains the exact DZ)
//     and equal, within the tolerance, to the optimum of the round cone itself (computed here by
//     brute force from the hull's balls B(r_t + k/2 v_t, k/2 ((1-t)|v_a| + t|v_b|))).
// Plus the degenerate cases through both implementations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "safety/kinematics/presets.hpp"
#include "safety/search/closed_form.hpp"
#include "safety/search/delta_search.hpp"
#include "test_closed_form_bruteforce.hpp"
#include "test_safety_property_impl.hpp"

namespace dz {
namespace {

using JV = JointVector<double, kMaxJoints>;
using Chain = DhChain<double, kMaxJoints>;

// Largest product k with the point outside the round-cone ball at t (see header comment).
double hull_k_at(const LinkState<double>& l, const Vec3<double>& p, double t) {
  const Vec3<double> w = p - l.r(t), v = l.v(t);
  const double L = (1 - t) * l.v_a.norm() + t * l.v_b.norm();
  const double D = std::fmax(0.0, L * L - v.squaredNorm()), wv = w.dot(v), w2 = w.squaredNorm();
  const double den = wv + std::sqrt(wv * wv + D * w2);
  return den > 0 ? 2 * w2 / den : bf::kInf;
}

double hull_K(const LinkState<double>& l, const Vec3<double>& p) {
  double best = bf::kInf, bt = 0;
  const int n = 4000;
  for (int i = 0; i <= n; ++i) {
    const double t = double(i) / n, k = hull_k_at(l, p, t);
    if (k < best) { best = k; bt = t; }
  }
  double lo = std::fmax(0.0, bt - 1.0 / n), hi = std::fmin(1.0, bt + 1.0 / n);
  for (int it = 0; it < 80; ++it) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (hull_k_at(l, p, m1) < hull_k_at(l, p, m2)) hi = m2; else lo = m1;
  }
  return std::fmin(best, hull_k_at(l, p, 0.5 * (lo + hi)));
}

// bf::near_point draws inside unsequenced operands (l.r(P(rng)) + rand_vec(...), and rand_vec's
// Vec3(U(rng), U(rng), U(rng))): gcc evaluates them right to left, clang left to right, so the
// same seed gave different scenes per compiler (docs/numerics.md). Same distribution, fixed
// order (clang's former one), so every compiler tests the same 600 scenes.
Vec3<double> near_point(std::mt19937& rng, const LinkState<double>& l, double scale) {
  std::uniform_real_distribution<double> P(-0.2, 1.2), U(-1.0, 1.0);
  const double t = P(rng);
  const double x = U(rng);
  const double y = U(rng);
  const double z = U(rng);
  return l.r(t) + scale * Vec3<double>(x, y, z);
}

// Residual of the Exact method's cover (zone_policies.hpp): piece i of a link is the hull of
// B(o_s, k|v_s|) at s_i, s_i+1 (o_s linear in s), i.e. the balls with the same centres and the
// chord of k|v_s| as radius, so it lies at most k e outside the exact zone, e = the largest
// chord error of the convex f(s) = |v_s| over the pieces. zone_policies.hpp bounds e by
// |v_b - v_a| / (2 kExactPieces) (Lipschitz); e itself is found by ternary search (chord - f is
// concave on each piece). k = zone_scale(delta) for thin links (beta* = 1), increasing in delta.
double chord_error(const LinkState<double>& l) {
  const double h = 1.0 / double(kExactPieces);
  double e = 0.0;
  for (std::size_t i = 0; i < kExactPieces; ++i) {
    const double s0 = double(i) * h, f0 = l.v(s0).norm(), f1 = l.v(s0 + h).norm();
    auto err = [&](double t) { return (1 - t) * f0 + t * f1 - l.v(s0 + t * h).norm(); };
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 60; ++it) {
      const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
      if (err(m1) < err(m2)) lo = m1; else hi = m2;
    }
    e = std::fmax(e, err(0.5 * (lo + hi)));
  }
  EXPECT_LE(e, (l.v_b - l.v_a).norm() * h / 2 + 1e-12);  // the documented Lipschitz bound
  return e + 1e-12;  // + rounding of the ternary search's evaluations
}

// With rho_l = k(delta_max) e_l, for delta <= delta_max the cover of link l lies inside its exact
// DZ grown by rho_l, so it misses the T-inflated points while the exact DZ misses the spheres
// B(p, rho_l + T): the closed form of link l against those (its lower end, conservative) bounds
// the exact search of link l from below (up to the tolerance), and the robot's delta is the
// minimum over the links.
double grown_closed_form(const LinkState<double>* links, std::size_t nl, const Vec3<double>* pts,
                         int n, const BrakingLaw<double>& law, double delta_max, double& rho_max) {
  const double k = law.zone_scale(delta_max);
  double delta = 1.0;
  for (std::size_t i = 0; i < nl; ++i) {
    const double rho = k * chord_error(links[i]);
    rho_max = std::fmax(rho_max, rho);
    Sphere<double> grown[40];
    for (int j = 0; j < n; ++j) grown[j] = {pts[j], rho + gjk_touch_tolerance<double>()};
    const ClosedFormObstacles<double> og{nullptr, 0, grown, std::size_t(n)};
    const ClosedFormResult<double> cg =
        closed_form_delta(links + i, 1, static_cast<const double*>(nullptr), og, law);
    EXPECT_EQ(cg.status, Status::Ok);
    delta = std::fmin(delta, cg.status == Status::Ok ? cg.delta : 0.0);
  }
  return delta;
}

struct Scene {
  Chain c;
  JV q, qd;
  LinkState<double> links[kMaxJoints + 1];
  std::size_t nl = 0;
  Vec3<double> pts[40];
  int n = 0;
  SearchConfig<double> cfg;
  BrakingLaw<double> law;
};

void make_scene(std::mt19937& rng, Scene& s) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  s.c = dz_safety_prop::random_chain(rng);
  for (std::size_t i = 0; i <= kMaxJoints; ++i) s.c.clearance[i] = 0.0;  // thin links
  s.q.setZero();
  s.qd.setZero();
  for (std::size_t i = 0; i < s.c.n_joints; ++i) {
    const double lo = std::fmax(s.c.q_min[i], -3.0), hi = std::fmin(s.c.q_max[i], 3.0);
    s.q[Eigen::Index(i)] = lo + (hi - lo) * U(rng);
    s.qd[Eigen::Index(i)] = s.c.qd_max[i] * (2 * U(rng) - 1);
  }
  WireModel<double, kMaxJoints> w;
  ASSERT_EQ(wire_model(s.c, s.q, s.qd, w), Status::Ok);
  ASSERT_EQ(link_states(w, s.links, s.nl), Status::Ok);
  s.n = 1 + int(rng() % 30);
  for (int j = 0; j < s.n; ++j) {
    const std::size_t li = rng() % s.nl;
    s.pts[j] = near_point(rng, s.links[li], 0.8);
  }
  s.cfg.tolerance = 1e-4;
  s.cfg.compute_separation = false;
  if (U(rng) < 0.5) {
    s.cfg.braking.mode = BrakingPolicy<double>::Constant;
    s.cfg.braking.Tb = 0.05 + 0.45 * U(rng);
  } else {
    s.cfg.braking.mode = BrakingPolicy<double>::Adaptive;
    s.cfg.braking.Tr = 0.1 * U(rng);
    s.cfg.braking.n_joints = s.c.n_joints;
    for (std::size_t i = 0; i < s.c.n_joints; ++i) s.cfg.braking.qdd_max[i] = s.c.qdd_max[i];
  }
  ASSERT_EQ(make_braking_law(s.cfg.braking, s.qd, s.c.n_joints, s.law), Status::Ok);
}

TEST(ClosedFormVsSearch, ExactAndAnalyticAgainstClosedForm) {
  std::mt19937 rng(777);
  int constrained = 0;
  double worst_exact_gap = 0, worst_exact_above = -1, worst_an_above = -1, worst_an_hull = 0;
  double worst_residual_delta = 0, worst_vs_grown = -1, worst_rho = 0, worst_allowance = 0;
  int worst_trial = -1;
#ifdef NDEBUG
  const int kTrials = 600;
#else
  const int kTrials = 30;  // Debug builds (unoptimised Eigen is ~50x slower)
#endif
  for (int t = 0; t < kTrials; ++t) {
    Scene s;
    make_scene(rng, s);
    ObstacleSet<double> set(gjk_touch_tolerance<double>());
    for (int j = 0; j < s.n; ++j) ASSERT_EQ(set.add_point(s.pts[j]), Status::Ok);
    ClosedFormObstacles<double> obs{s.pts, std::size_t(s.n), nullptr, 0};
    const ClosedFormResult<double> cf =
        closed_form_delta(s.links, s.nl, static_cast<const double*>(nullptr), obs, s.law);
    ASSERT_EQ(cf.status, Status::Ok);
    EXPECT_EQ(cf.delta, cf.delta_upper);  // points: exact
    // Robot-level entry (same inputs as delta_search) gives the same answer.
    const ClosedFormResult<double> cr = closed_form_delta(s.c, s.q, s.qd, obs, s.cfg.braking);
    ASSERT_EQ(cr.status, Status::Ok);
    EXPECT_EQ(cr.delta, cf.delta);
    EXPECT_EQ(cr.limiting_link, cf.limiting_link);
    double rho = 0.0;  // largest per-link cover residual at cf.delta (m)
    const double grown = grown_closed_form(s.links, s.nl, s.pts, s.n, s.law, cf.delta, rho);
    SearchConfig<double> ce = s.cfg;
    ce.method = ZoneMethod::Exact;
    const DeltaResult<double> re = delta_search(s.c, s.q, s.qd, set, ce);
    ASSERT_EQ(re.status, Status::Ok);
    SearchConfig<double> ca = s.cfg;
    ca.method = ZoneMethod::Analytic;
    const DeltaResult<double> ra = delta_search(s.c, s.q, s.qd, set, ca);
    ASSERT_EQ(ra.status, Status::Ok);
    // Convex-hull optimum per link (links at rest do not limit).
    double hull = 1.0;
    for (std::size_t i = 0; i < s.nl; ++i) {
      const LinkState<double>& l = s.links[i];
      if (l.v_a.squaredNorm() == 0 && l.v_b.squaredNorm() == 0) continue;
      double K = bf::kInf;
      for (int j = 0; j < s.n; ++j) K = std::fmin(K, hull_K(l, s.pts[j]));
      hull = std::fmin(hull, bf::delta_of(s.law, K));
    }
    if (cf.delta < 1.0 && cf.delta > 0.0) ++constrained;
    worst_exact_above = std::fmax(worst_exact_above, re.delta - cf.delta);
    if (cf.delta - re.delta > worst_exact_gap) {  // the largest shortfall and its allowance
      worst_trial = t;
      worst_allowance = cf.delta - grown + ce.tolerance;
    }
    worst_exact_gap = std::fmax(worst_exact_gap, cf.delta - re.delta);
    worst_residual_delta = std::fmax(worst_residual_delta, cf.delta - grown);
    worst_vs_grown = std::fmax(worst_vs_grown, grown - re.delta);
    worst_rho = std::fmax(worst_rho, rho);
    worst_an_above = std::fmax(worst_an_above, ra.delta - cf.delta);
    worst_an_hull = std::fmax(worst_an_hull, std::fabs(ra.delta - hull));
    EXPECT_LE(re.delta, cf.delta + 1e-9) << "trial " << t;  // conservative
    EXPECT_LE(ra.delta, cf.delta + 1e-9) << "trial " << t;
    EXPECT_LE(ra.delta, re.delta + 1e-9) << "trial " << t;  // the hull contains the 32-piece cover
    EXPECT_LE(ra.delta, hull + 1e-9) << "trial " << t;
    EXPECT_GE(ra.delta, hull - ca.tolerance - 1e-6) << "trial " << t;  // optimal for its hull
    EXPECT_GE(re.delta, grown - ce.tolerance - 1e-12)  // the 32-piece residual, not more
        << "trial " << t << " cf " << cf.delta << " grown " << grown << " rho " << rho;
  }
  std::printf("optimality (%d trials, %d constrained): exact-cf above %.3g, below %.3g; analytic "
              "above cf %.3g; |analytic - hull optimum| %.3g; cover residual <= %.3g m = %.3g in "
              "delta; exact - grown closed form >= %.3g; largest shortfall (trial %d) against its "
              "allowance (residual + tolerance) %.3g\n",
              kTrials, constrained, worst_exact_above, worst_exact_gap, worst_an_above,
              worst_an_hull, worst_rho, worst_residual_delta, -worst_vs_grown, worst_trial,
              worst_allowance);
  EXPECT_GT(constrained, kTrials / 8);
}

TEST(ClosedFormVsSearch, DegenerateCasesAgree) {
  Chain c;
  ASSERT_EQ(make_preset(Preset::ComauSmartSix, c), Status::Ok);
  JV q = JV::Zero(), qd = JV::Zero();
  const double qq[6] = {0.3, 0.2, -0.4, 0.5, 0.6, 0.1}, vv[6] = {1.2, -0.9, 1.1, 1.5, -1.0, 2.0};
  for (int i = 0; i < 6; ++i) { q[i] = qq[i]; qd[i] = vv[i]; }
  for (std::size_t i = 0; i <= kMaxJoints; ++i) c.clearance[i] = 0.0;
  WireModel<double, kMaxJoints> w;
  ASSERT_EQ(wire_model(c, q, qd, w), Status::Ok);
  LinkState<double> links[kMaxJoints + 1];
  std::size_t nl = 0;
  ASSERT_EQ(link_states(w, links, nl), Status::Ok);
  SearchConfig<double> cfg;
  BrakingLaw<double> law;
  ASSERT_EQ(make_braking_law(cfg.braking, qd, 6, law), Status::Ok);
  // Obstacle on a moving link -> 0 in both.
  const Vec3<double> on = links[2].r(0.4);
  ASSERT_GT(links[2].v(0.4).norm(), 0.1);
  ObstacleSet<double> set(gjk_touch_tolerance<double>());
  ASSERT_EQ(set.add_point(on), Status::Ok);
  ClosedFormObstacles<double> o{&on, 1, nullptr, 0};
  EXPECT_EQ(delta_search(c, q, qd, set, cfg).delta, 0.0);
  EXPECT_EQ(closed_form_delta(links, nl, static_cast<const double*>(nullptr), o, law).delta, 0.0);
  // Zero velocity -> 1 in both.
  const JV zero = JV::Zero();
  ASSERT_EQ(wire_model(c, q, zero, w), Status::Ok);
  LinkState<double> rest[kMaxJoints + 1];
  ASSERT_EQ(link_states(w, rest, nl), Status::Ok);
  BrakingLaw<double> law0;
  ASSERT_EQ(make_braking_law(cfg.braking, zero, 6, law0), Status::Ok);
  const DeltaResult<double> r0 = delta_search(c, q, zero, set, cfg);
  EXPECT_EQ(r0.status, Status::Ok);
  EXPECT_EQ(r0.delta, 1.0);
  EXPECT_EQ(closed_form_delta(rest, nl, static_cast<const double*>(nullptr), o, law0).delta, 1.0);
  // NaN / Inf -> error and delta 0, never a number, in both.
  JV bad = qd;
  bad[1] = std::numeric_limits<double>::quiet_NaN();
  const DeltaResult<double> rb = delta_search(c, q, bad, set, cfg);
  EXPECT_NE(rb.status, Status::Ok);
  EXPECT_EQ(rb.delta, 0.0);
  Vec3<double> nanp(std::numeric_limits<double>::infinity(), 0, 0);
  ClosedFormObstacles<double> on_bad{&nanp, 1, nullptr, 0};
  const ClosedFormResult<double> cb =
      closed_form_delta(links, nl, static_cast<const double*>(nullptr), on_bad, law);
  EXPECT_EQ(cb.status, Status::NonFinite);
  EXPECT_EQ(cb.delta, 0.0);
  const ClosedFormResult<double> crb = closed_form_delta(c, q, bad, o, cfg.braking);
  EXPECT_NE(crb.status, Status::Ok);
  EXPECT_EQ(crb.delta, 0.0);
  ObstacleSet<double> bad_set;
  EXPECT_NE(bad_set.add_point(nanp), Status::Ok);  // rejected at the door
}

}  // namespace
}  // namespace dz
