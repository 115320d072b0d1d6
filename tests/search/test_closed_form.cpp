// Unit tests of closed_form.hpp: hand-computed cases, degenerate cases, and the closed form against
// dense brute-force sampling of s and delta (double): never above, and within 1e-6 below.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "safety/search/closed_form.hpp"
#include "test_closed_form_bruteforce.hpp"

namespace dz {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
#ifdef NDEBUG
constexpr int kRandomTrials = 20000;
#else
constexpr int kRandomTrials = 500;  // Debug builds (unoptimised Eigen is ~50x slower)
#endif
constexpr double kInf = std::numeric_limits<double>::infinity();

LinkState<double> translating_link() {  // (0,0,0)-(1,0,0) moving with (0,1,0)
  LinkState<double> l;
  l.r_a = {0, 0, 0};
  l.r_b = {1, 0, 0};
  l.v_a = {0, 1, 0};
  l.v_b = {0, 1, 0};
  return l;
}

BrakingLaw<double> constant(double Tb) {
  BrakingLaw<double> law;
  law.c0 = Tb;
  return law;
}

double link_delta(const LinkState<double>& l, const ClosedFormObstacles<double>& o,
                  const BrakingLaw<double>& law, double Delta = 0.0) {
  double lo = -1, hi = -1;
  int lim = -2;
  const double d_min = segment_obstacle_distance(l, o);
  EXPECT_EQ(closed_form_link_delta(l, o, law, Delta, d_min, lo, hi, lim), Status::Ok);
  EXPECT_LE(lo, hi);
  return lo;
}

TEST(ClosedForm, CriticalNumeratorHasNoCubicTerm) {
  // P'Q - PQ' expanded by hand vs the helper at random s: the helper keeps degree 2 only.
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-2, 2);
  for (int t = 0; t < 1000; ++t) {
    Quadratic<double> P{U(rng), U(rng), U(rng)}, Q{U(rng), U(rng), U(rng)};
    const Quadratic<double> N = cf_detail::ratio_critical(P, Q);
    const double s = U(rng);
    const double dP = P.a1 + 2 * P.a2 * s, dQ = Q.a1 + 2 * Q.a2 * s;
    EXPECT_NEAR(N(s), dP * Q(s) - P(s) * dQ, 1e-11);
  }
}

TEST(ClosedForm, HandComputedPoint) {
  const LinkState<double> l = translating_link();
  const Vec3<double> p(0.5, 1, 0);  // P(s) = (0.5-s)^2 + 1, Q = 1: K = 1 at s = 0.5
  double K = 0;
  ASSERT_EQ(point_product_bound(l, p, K), Status::Ok);
  EXPECT_NEAR(K, 1.0, 1e-15);
  ClosedFormObstacles<double> o{&p, 1, nullptr, 0};
  EXPECT_DOUBLE_EQ(link_delta(l, o, constant(0.5)), 1.0);
  EXPECT_NEAR(link_delta(l, o, constant(2.0)), 0.5, 1e-15);
  BrakingLaw<double> ad;  // delta (0.5 + 1.5 delta) = 1 -> delta = 2/3
  ad.c0 = 0.5;
  ad.c1 = 1.5;
  EXPECT_NEAR(link_delta(l, o, ad), 2.0 / 3.0, 1e-15);
  // Thick link: Delta = 0.5, d_min = 1 -> beta* = 0.5, K_eff = 0.5 -> delta = 0.25 with Tb = 2.
  EXPECT_NEAR(link_delta(l, o, constant(2.0), 0.5), 0.25, 1e-15);
  // Behind the link (moving away): unconstrained.
  const Vec3<double> q(0.5, -1, 0);
  ClosedFormObstacles<double> ob{&q, 1, nullptr, 0};
  EXPECT_DOUBLE_EQ(link_delta(l, ob, constant(10.0)), 1.0);  // 10 s = kMaxBrakingTime
}

TEST(ClosedForm, HandComputedSphere) {
  const LinkState<double> l = translating_link();
  Sphere<double> s;
  s.c = {0.5, 1, 0};
  s.r = 0.5;  // A = (0.5-s)^2 + 0.75, B = 1 + 0.5: K = 0.5
  double lo = 0, hi = 0;
  ASSERT_EQ(sphere_product_bound(l, s, lo, hi), Status::Ok);
  EXPECT_NEAR(lo, 0.5, 1e-12);
  EXPECT_NEAR(hi, 0.5, 1e-12);
  ClosedFormObstacles<double> o{nullptr, 0, &s, 1};
  EXPECT_NEAR(link_delta(l, o, constant(1.0)), 0.5, 1e-12);
  // rho = 0 is a point.
  s.r = 0;
  ASSERT_EQ(sphere_product_bound(l, s, lo, hi), Status::Ok);
  EXPECT_NEAR(lo, 1.0, 1e-12);
}

TEST(ClosedForm, Degenerate) {
  LinkState<double> l = translating_link();
  double K = -1, lo = -1, hi = -1;
  // Obstacle point on the link: contact -> 0, whatever the velocity.
  ASSERT_EQ(point_product_bound(l, Vec3<double>(0.3, 0, 0), K), Status::Ok);
  EXPECT_EQ(K, 0.0);
  LinkState<double> rest = l;
  rest.v_a.setZero();
  rest.v_b.setZero();
  ASSERT_EQ(point_product_bound(rest, Vec3<double>(0.3, 0, 0), K), Status::Ok);
  EXPECT_EQ(K, 0.0);
  // ... but a link at rest stays at rest for every delta: it does not limit delta.
  const Vec3<double> on(0.3, 0, 0);
  ClosedFormObstacles<double> oon{&on, 1, nullptr, 0};
  EXPECT_EQ(link_delta(l, oon, constant(0.3)), 0.0);
  EXPECT_EQ(link_delta(rest, oon, constant(0.3)), 1.0);
  // On the line but beyond the end: not contact.
  ASSERT_EQ(point_product_bound(l, Vec3<double>(1.5, 0, 0), K), Status::Ok);
  EXPECT_GT(K, 0.0);
  // Zero velocity: unconstrained (K = +inf -> delta = 1).
  ASSERT_EQ(point_product_bound(rest, Vec3<double>(0.3, 0.01, 0), K), Status::Ok);
  EXPECT_TRUE(std::isinf(K));
  const Vec3<double> p(0.3, 0.01, 0);
  ClosedFormObstacles<double> o{&p, 1, nullptr, 0};
  EXPECT_DOUBLE_EQ(link_delta(rest, o, constant(0.3)), 1.0);
  // Zero-length link (a single moving point): K = |r_o - r_a|^2 / (r_oa . v_a).
  LinkState<double> z = l;
  z.r_b = z.r_a;
  z.v_b = z.v_a;
  ASSERT_EQ(point_product_bound(z, Vec3<double>(0, 2, 0), K), Status::Ok);
  EXPECT_NEAR(K, 2.0, 1e-15);
  // Zero-length link with distinct endpoint velocities (linear Q): min at an end.
  z.v_b = {0, 3, 0};
  ASSERT_EQ(point_product_bound(z, Vec3<double>(0, 2, 0), K), Status::Ok);
  EXPECT_NEAR(K, 4.0 / 6.0, 1e-15);
  // Sphere containing part of the link, or touching it: 0 even at rest.
  Sphere<double> s;
  s.c = {0.5, 0.1, 0};
  s.r = 0.2;
  ASSERT_EQ(sphere_product_bound(rest, s, lo, hi), Status::Ok);
  EXPECT_EQ(lo, 0.0);
  s.r = 0.1;  // touching
  ASSERT_EQ(sphere_product_bound(l, s, lo, hi), Status::Ok);
  EXPECT_EQ(lo, 0.0);
  // Inside the clearance (beta* = 0): moving link -> 0, link at rest -> 1.
  const Vec3<double> q(0.5, 0.2, 0);
  ClosedFormObstacles<double> oq{&q, 1, nullptr, 0};
  EXPECT_EQ(link_delta(l, oq, constant(0.3), 0.25), 0.0);
  EXPECT_EQ(link_delta(rest, oq, constant(0.3), 0.25), 1.0);
  // No obstacles at all -> 1.
  ClosedFormObstacles<double> none;
  EXPECT_EQ(link_delta(l, none, constant(0.3)), 1.0);
}

TEST(ClosedForm, RejectsNonFiniteAndBadArguments) {
  LinkState<double> l = translating_link();
  double K = 7, lo = 7, hi = 7;
  EXPECT_EQ(point_product_bound(l, Vec3<double>(kNaN, 0, 0), K), Status::NonFinite);
  EXPECT_EQ(point_product_bound(l, Vec3<double>(kInf, 0, 0), K), Status::NonFinite);
  EXPECT_EQ(K, 7);
  Sphere<double> s;
  s.c = {0, 1, 0};
  s.r = -0.1;
  EXPECT_EQ(sphere_product_bound(l, s, lo, hi), Status::OutOfRange);
  s.r = kNaN;
  EXPECT_EQ(sphere_product_bound(l, s, lo, hi), Status::NonFinite);
  LinkState<double> bad = l;
  bad.v_b.y() = kNaN;
  EXPECT_EQ(point_product_bound(bad, Vec3<double>(0, 1, 0), K), Status::NonFinite);
  const Vec3<double> p(0, 1, 0);
  ClosedFormObstacles<double> o{&p, 1, nullptr, 0};
  ClosedFormResult<double> r = closed_form_delta(&bad, 1, static_cast<const double*>(nullptr), o,
                                                 constant(0.3));
  EXPECT_EQ(r.status, Status::NonFinite);
  EXPECT_EQ(r.delta, 0.0);  // never a number on error
  r = closed_form_delta(&l, 1, static_cast<const double*>(nullptr), o, constant(kNaN));
  EXPECT_EQ(r.status, Status::NonFinite);
  r = closed_form_delta(&l, 1, static_cast<const double*>(nullptr), o, constant(-0.3));
  EXPECT_EQ(r.status, Status::OutOfRange);
  r = closed_form_delta(&l, 0, static_cast<const double*>(nullptr), o, constant(0.3));
  EXPECT_EQ(r.status, Status::InvalidArgument);
  ClosedFormObstacles<double> huge{&p, kMaxShapes + 1, nullptr, 0};
  r = closed_form_delta(&l, 1, static_cast<const double*>(nullptr), huge, constant(0.3));
  EXPECT_EQ(r.status, Status::CapacityExceeded);
  ClosedFormObstacles<double> dangling{nullptr, 3, nullptr, 0};
  r = closed_form_delta(&l, 1, static_cast<const double*>(nullptr), dangling, constant(0.3));
  EXPECT_EQ(r.status, Status::InvalidArgument);
  const double neg_clear = -0.1;
  r = closed_form_delta(&l, 1, &neg_clear, o, constant(0.3));
  EXPECT_EQ(r.status, Status::OutOfRange);
}

// The closed form vs brute force for random links/points, both braking laws.
TEST(ClosedForm, PointMatchesBruteForce) {
  std::mt19937 rng(2024);
  int constrained = 0;
  double worst_above = 0, worst_below = 0;
  for (int t = 0; t < kRandomTrials; ++t) {
    const LinkState<double> l = bf::rand_link(rng);
    const Vec3<double> p = bf::near_point(rng, l, 0.6);
    const BrakingLaw<double> law = bf::rand_law(rng);
    double K = 0;
    ASSERT_EQ(point_product_bound(l, p, K), Status::Ok);
    const double Kb = bf::point_K(l, p);
    ClosedFormObstacles<double> o{&p, 1, nullptr, 0};
    const double d = link_delta(l, o, law);
    const double db = bf::delta_of(law, Kb);
    if (db < 1.0) ++constrained;
    worst_above = std::fmax(worst_above, d - db);
    worst_below = std::fmax(worst_below, db - d);
    ASSERT_LE(d, db + 1e-9) << "trial " << t;
    ASSERT_GE(d, db - 1e-6) << "trial " << t;
    if (std::isfinite(Kb)) {
      ASSERT_LE(K, Kb * (1 + 1e-12) + 1e-15);
    }
  }
  std::printf("point: constrained %d/%d, worst above %.3g, worst below %.3g\n", constrained, kRandomTrials,
              worst_above, worst_below);
  EXPECT_GT(constrained, kRandomTrials / 4);  // not vacuous
}

// Sphere: conservative (never above brute force) and the bracket [lo, hi] contains it.
TEST(ClosedForm, SphereIsConservativeWithSmallGap) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> P(0.0, 1.0);
  int constrained = 0;
  double worst_gap = 0, worst_above = 0;
  for (int t = 0; t < kRandomTrials; ++t) {
    const LinkState<double> l = bf::rand_link(rng);
    Sphere<double> s;
    s.c = bf::near_point(rng, l, 0.8);
    s.r = 0.3 * P(rng);
    const BrakingLaw<double> law = bf::rand_law(rng);
    double lo = 0, hi = 0;
    ASSERT_EQ(sphere_product_bound(l, s, lo, hi), Status::Ok);
    ASSERT_LE(lo, hi);
    const double Kb = bf::sphere_K(l, s.c, s.r);
    double dist2 = 0;
    (void)cf_detail::segment_closest(l.r_a, l.r_b, s.c, dist2);
    if (std::sqrt(dist2) <= s.r) {
      EXPECT_EQ(lo, 0.0);
      continue;
    }
    if (std::isfinite(Kb)) {
      ASSERT_LE(lo, Kb * (1 + 1e-12) + 1e-15) << "trial " << t;
      ASSERT_GE(hi, Kb * (1 - 1e-9) - 1e-12) << "trial " << t;
    }
    const double d = bf::delta_of(law, lo), dh = bf::delta_of(law, hi), db = bf::delta_of(law, Kb);
    if (db < 1.0) ++constrained;
    worst_above = std::fmax(worst_above, d - db);
    worst_gap = std::fmax(worst_gap, db - d);
    ASSERT_LE(d, db + 1e-9);
    ASSERT_GE(dh, db - 1e-9);
    ASSERT_LE(db - d, 1e-6) << "trial " << t;  // documented gap (docs/closed-form.md)
  }
  std::printf("sphere: constrained %d/%d, worst above %.3g, worst gap below %.3g\n", constrained, kRandomTrials,
              worst_above, worst_gap);
  EXPECT_GT(constrained, kRandomTrials / 4);
}

// Whole robot: min over links, limiting link/obstacle reported; float close to double.
TEST(ClosedForm, MultiLinkAndFloat) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> P(0.0, 1.0);
  double worst_float = 0;
  for (int t = 0; t < 300; ++t) {
    LinkState<double> links[4];
    for (auto& l : links) l = bf::rand_link(rng);
    Vec3<double> pts[10];
    for (auto& p : pts) p = bf::rand_vec(rng, 1.5);
    Sphere<double> sph[3];
    for (auto& s : sph) { s.c = bf::rand_vec(rng, 1.5); s.r = 0.2 * P(rng); }
    const double clear[4] = {0.0, 0.02, 0.05, 0.0};
    ClosedFormObstacles<double> o{pts, 10, sph, 3};
    const BrakingLaw<double> law = bf::rand_law(rng);
    const ClosedFormResult<double> r = closed_form_delta(links, 4, clear, o, law);
    ASSERT_EQ(r.status, Status::Ok);
    double mn = 1.0;
    for (std::size_t i = 0; i < 4; ++i) mn = std::fmin(mn, r.per_link_delta[i]);
    EXPECT_EQ(r.delta, mn);
    EXPECT_LE(r.delta, r.delta_upper);
    if (r.delta < 1.0) {
      ASSERT_GE(r.limiting_link, 0);
      EXPECT_EQ(r.per_link_delta[r.limiting_link], r.delta);
      EXPECT_GE(r.limiting_obstacle, 0);
    }
    // Float version.
    LinkState<float> lf[4];
    for (std::size_t i = 0; i < 4; ++i) {
      lf[i].r_a = links[i].r_a.cast<float>(); lf[i].r_b = links[i].r_b.cast<float>();
      lf[i].v_a = links[i].v_a.cast<float>(); lf[i].v_b = links[i].v_b.cast<float>();
    }
    Vec3<float> pf[10];
    for (std::size_t i = 0; i < 10; ++i) pf[i] = pts[i].cast<float>();
    Sphere<float> sf[3];
    for (std::size_t i = 0; i < 3; ++i) { sf[i].c = sph[i].c.cast<float>(); sf[i].r = float(sph[i].r); }
    const float cf[4] = {0.0f, 0.02f, 0.05f, 0.0f};
    BrakingLaw<float> lawf;
    lawf.c0 = float(law.c0);
    lawf.c1 = float(law.c1);
    ClosedFormObstacles<float> of{pf, 10, sf, 3};
    const ClosedFormResult<float> rf = closed_form_delta(lf, 4, cf, of, lawf);
    ASSERT_EQ(rf.status, Status::Ok);
    worst_float = std::fmax(worst_float, std::fabs(double(rf.delta) - r.delta));
  }
  std::printf("float vs double: worst |delta_f - delta_d| = %.3g\n", worst_float);
  EXPECT_LT(worst_float, 1e-3);
}


// K_stop of sphere_product_bound: the bracket stays valid (K_lo <= K <= K_hi against brute
// force), and either K_lo >= K_stop or the bound is the fully refined one, bit for bit.
TEST(ClosedFormStop, SphereBoundWithStopKeepsTheBracket) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> P(0.0, 1.0);
  int stopped = 0, far = 0, identical = 0;
  for (int t = 0; t < kRandomTrials; ++t) {
    const LinkState<double> l = bf::rand_link(rng);
    Sphere<double> s;
    s.c = bf::near_point(rng, l, 0.8);
    s.r = 0.3 * P(rng);
    double lo = 0, hi = 0, flo = 0, fhi = 0;
    ASSERT_EQ(sphere_product_bound(l, s, flo, fhi), Status::Ok);
    // Stops around the true value: below, at and above it, and 0.
    const double pick[4] = {0.0, flo * 0.5, flo * (1 + 1e-6), std::isfinite(flo) ? flo * 2 : 1.0};
    const double K_stop = pick[t % 4];
    ASSERT_EQ(sphere_product_bound(l, s, lo, hi, K_stop), Status::Ok);
    double dist2 = 0;
    (void)cf_detail::segment_closest(l.r_a, l.r_b, s.c, dist2);
    if (std::sqrt(dist2) <= s.r) {  // contact: K = 0 whatever K_stop
      EXPECT_EQ(lo, 0.0);
      EXPECT_EQ(hi, 0.0);
      continue;
    }
    const double Kb = bf::sphere_K(l, s.c, s.r);
    if (std::isfinite(Kb)) {
      ASSERT_LE(lo, Kb * (1 + 1e-12) + 1e-15) << "trial " << t;
      ASSERT_GE(hi, Kb * (1 - 1e-9) - 1e-12) << "trial " << t;
    }
    ASSERT_LE(lo, hi);
    ASSERT_LE(lo, flo) << "trial " << t;  // never above the fully refined bound
    if (lo == flo && hi == fhi) {
      ++identical;
    } else {
      ASSERT_GE(lo, K_stop) << "trial " << t;  // stopped only once K >= K_stop is proven
      ++stopped;
      far += std::isinf(hi);
    }
  }
  std::printf("sphere K_stop: identical %d, stopped early %d (answered without pieces %d)\n", identical,
              stopped, far);
  EXPECT_GT(stopped, kRandomTrials / 10);  // both paths are exercised
  EXPECT_GT(far, kRandomTrials / 100);
  EXPECT_GT(identical, kRandomTrials / 10);
}

// delta_stop of closed_form_delta: conservative against the full value (delta_stop = +inf),
// identical to it wherever it lies below delta_stop, >= delta_stop otherwise; the default (1)
// is bit-identical to the full value. Thin and thick links, double and float.
template <class S>
void delta_stop_contract(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> P(0.0, 1.0);
  const S inf = std::numeric_limits<S>::infinity();
  int below = 0, above = 0;
  for (int t = 0; t < 600; ++t) {
    LinkState<S> links[4];
    for (auto& l : links) {
      const LinkState<double> d = bf::rand_link(rng);
      l.r_a = d.r_a.cast<S>(); l.r_b = d.r_b.cast<S>(); l.v_a = d.v_a.cast<S>(); l.v_b = d.v_b.cast<S>();
    }
    Vec3<S> pts[3];
    for (auto& p : pts) p = bf::rand_vec(rng, 1.5).cast<S>();
    Sphere<S> sph[12];
    for (auto& sp : sph) { sp.c = bf::rand_vec(rng, 1.5).cast<S>(); sp.r = S(0.2 * P(rng)); }
    const S thin[4] = {S(0), S(0), S(0), S(0)}, thick[4] = {S(0), S(0.02), S(0.05), S(0)};
    const S* clear = t % 2 ? thick : thin;
    ClosedFormObstacles<S> o{pts, std::size_t(t % 3 == 0 ? 3 : 0), sph, 12};
    const BrakingLaw<double> ld = bf::rand_law(rng);
    BrakingLaw<S> law;
    law.c0 = S(ld.c0);
    law.c1 = S(ld.c1);
    const ClosedFormResult<S> full = closed_form_delta(links, 4, clear, o, law, inf);
    ASSERT_EQ(full.status, Status::Ok);
    const ClosedFormResult<S> dflt = closed_form_delta(links, 4, clear, o, law);
    EXPECT_EQ(dflt.delta, full.delta) << "trial " << t;
    EXPECT_EQ(dflt.delta_upper, full.delta_upper) << "trial " << t;
    EXPECT_EQ(dflt.limiting_link, full.limiting_link) << "trial " << t;
    EXPECT_EQ(dflt.limiting_obstacle, full.limiting_obstacle) << "trial " << t;
    const S picks[4] = {S(0), S(P(rng)), full.delta, std::fmin(S(1), full.delta * S(1.01))};
    const S ds = picks[t % 4];
    const ClosedFormResult<S> r = closed_form_delta(links, 4, clear, o, law, ds);
    ASSERT_EQ(r.status, Status::Ok);
    EXPECT_LE(r.delta, full.delta) << "trial " << t;  // conservative: never above the full value
    EXPECT_GE(r.delta_upper, full.delta) << "trial " << t;
    if (full.delta < ds) {
      ++below;
      EXPECT_EQ(r.delta, full.delta) << "trial " << t;
      EXPECT_EQ(r.limiting_link, full.limiting_link) << "trial " << t;
      for (std::size_t i = 0; i < 4; ++i)
        if (full.per_link_delta[i] < ds) {
          EXPECT_EQ(r.per_link_delta[i], full.per_link_delta[i]);
        }
    } else {
      ++above;
      EXPECT_GE(r.delta, ds) << "trial " << t;
    }
  }
  EXPECT_GT(below, 60);
  EXPECT_GT(above, 60);
}

TEST(ClosedFormStop, DeltaStopContractDouble) { delta_stop_contract<double>(31); }
TEST(ClosedFormStop, DeltaStopContractFloat) { delta_stop_contract<float>(32); }

}  // namespace
}  // namespace dz
