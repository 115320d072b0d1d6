// GJK warm start (gjk.hpp): over 2e4 random pairs of all primitive kinds and the analytic zone,
// with good, random, opposite, tiny, huge, zero, NaN and Inf guesses, the warm-started
// intersect / distance give the same collides() answer as the cold ones (outside the touch
// band), every Separated answer carries a valid separating-plane certificate (checked with the
// shapes' own support functions), pairs the exact reference says overlap by more than T never
// read Separated, and the work counter stays within 2 kGjkMaxIterations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>

#include "safety/gjk/gjk.hpp"
#include "tests/gjk/reference.hpp"
#include "tests/gjk/shape_zoo.hpp"

namespace {

using zoo::Kind;
using zoo::Shape;
using V = dz::Vec3<double>;

constexpr int kPairs = 20000;
constexpr int kGuesses = 9;
constexpr double kBand = 1e-6;  // |distance| below this: both answers are admissible (touching)
// Double liveness band sqrt(kRoundings eps) L (L = 3 m bounds the zoo's coordinates, kRoundings = 8
// roundings in forming v, as in test_gjk's float band): below it the direction of v is known only to ~8 eps L / d, so the
// last support plane can lose ~d and a warm and a cold run (different simplex paths) may end on
// a rounding stall at different lower bounds (gjk.hpp: "unless a rounding stall ended the
// iteration"). The band is inside kBand, where even opposite collides() answers are admissible,
// so a Separated answer with any certified lower bound >= 0 is admissible there too.
const double kLiveBand = std::sqrt(8.0 * std::numeric_limits<double>::epsilon()) * 3.0;
// Rounding of the test's own plane gap (normalised axis, support, two dot products, |x| <= 3 m).
constexpr double kPlaneRound = 1e-12;

struct Stats {
  int pairs = 0, colliding = 0, disagree = 0, disagree_outside_band = 0, bad_certificate = 0;
  int unsafe = 0, over_cap = 0, exact = 0, warm_one_iter = 0, stall_in_band = 0;
  double deficit_pos = 0.0, deficit_zero = 0.0;  // worst lower_bound - plane gap (lb > 0 / lb == 0)
  long cold_calls = 0, warm_calls = 0;
};

// -h_A(n) - h_B(-n) for unit n: the gap between A and B along n (support-function certificate).
template <class A, class B>
double plane_gap(const A& a, const B& b, const V& axis) {
  const V n = axis.normalized();
  return n.dot(V(b.support(V(-n)))) - n.dot(V(a.support(n)));  // min_B n.x - max_A n.x
}

template <class A, class B>
void check_result(const A& a, const B& b, const dz::GjkResult<double>& r, Stats& st) {
  if (r.support_calls > 2u * dz::kGjkMaxIterations || r.iterations > dz::kGjkMaxIterations)
    ++st.over_cap;
  if (r.collides()) return;
  // Certificate: the plane with normal axis separates by >= lower_bound up to rounding. Where
  // GJK clamps a lower bound in (-T/2, 0] to 0 (stall, or convergence with v.w <= 0: then
  // v.w/|v| >= |v| - T/2 - rel |v| > -T/2), the plane certifies only an overlap below T/2,
  // inside the touch contract (Separated => overlap <= T). Measured: both deficits printed.
  const double gap = plane_gap(a, b, r.axis);
  const double deficit = r.lower_bound - gap;
  const double allowed =
      kPlaneRound + (r.lower_bound > 0.0 ? 0.0 : 0.5 * dz::gjk_touch_tolerance<double>());
  if (r.lower_bound > 0.0) st.deficit_pos = std::max(st.deficit_pos, deficit);
  else st.deficit_zero = std::max(st.deficit_zero, deficit);
  if (!(r.axis.squaredNorm() > 0.0) || !(deficit <= allowed) || !(r.lower_bound >= 0.0)) {
    ++st.bad_certificate;
    std::printf("bad certificate: st %d it %u lb %.6e gap %.6e axis %.3e\n", int(r.status), r.iterations,
                r.lower_bound, gap, r.axis.norm());
  }
}

ref::Ssv ssv_of(const Shape<double>& s) {
  return s.kind == Kind::Point ? ref::ssv(s.p) : s.kind == Kind::Sphere ? ref::ssv(s.s) : ref::ssv(s.c);
}

template <class A, class B>
void run_pair(const Shape<double>& sa, const Shape<double>& sb, const A& a, const B& b,
              zoo::Generator& g, Stats& st) {
  ++st.pairs;
  const auto ci = dz::gjk_intersect<double>(a, b);
  const auto cd = dz::gjk_distance<double>(a, b);
  std::printf("%s", "");
  check_result(a, b, ci, st);
  check_result(a, b, cd, st);
  st.cold_calls += ci.support_calls;
  if (ci.collides()) ++st.colliding;
  // Exact signed distance where a closed form exists.
  double sd = std::numeric_limits<double>::quiet_NaN();
  const bool ssv_a = sa.kind == Kind::Point || sa.kind == Kind::Sphere || sa.kind == Kind::Capsule;
  const bool ssv_b = sb.kind == Kind::Point || sb.kind == Kind::Sphere || sb.kind == Kind::Capsule;
  if (ssv_a && ssv_b) sd = ref::signed_dist(ssv_of(sa), ssv_of(sb));
  if (!std::isnan(sd)) ++st.exact;
  // Distance of the pair as far as cold GJK knows it (0 when it reports a collision).
  const double cold_d = cd.collides() ? 0.0 : cd.lower_bound;
  const double inf = std::numeric_limits<double>::infinity();
  const V good = ci.collides() ? V(cd.witness_b - cd.witness_a) : ci.axis;
  const V guesses[kGuesses] = {V::Zero(),
                               good,
                               V(-good),
                               g.unit(),
                               V(1e-150 * g.unit()),
                               V(1e150 * g.unit()),
                               V(std::numeric_limits<double>::quiet_NaN(), 0.0, 1.0),
                               V(inf, 0.0, 0.0),
                               V(a.center() - b.center())};
  for (int k = 0; k < kGuesses; ++k) {
    const auto wi = dz::gjk_intersect<double>(a, b, guesses[k]);
    const auto wd = dz::gjk_distance<double>(a, b, guesses[k], k % 2 == 0 ? 0.0 : 1e-4);
    st.warm_calls += wi.support_calls;
    if (wi.iterations == 1 && !wi.collides()) ++st.warm_one_iter;
    check_result(a, b, wi, st);
    check_result(a, b, wd, st);
    // Distance: lower_bound within stop_gap (+ T + rel d) of cold's, never above cold's upper bound.
    if (!wd.collides() && !cd.collides()) {
      const double sg = k % 2 == 0 ? 0.0 : 1e-4;
      const double tol = sg + 2.0 * dz::gjk_touch_tolerance<double>() + 2e-7 * cd.distance;
      // Inside the liveness band only "lower bound below the upper bound" is required.
      const bool near = !(cd.distance > kLiveBand);
      const bool close_lb = cd.lower_bound - wd.lower_bound <= tol;
      if (near && !close_lb) ++st.stall_in_band;
      if (!(wd.lower_bound <= cd.distance + tol) || !(close_lb || near)) {
        ++st.bad_certificate;
        std::printf("distance: warm lb %.9e cold [%.9e, %.9e] %s-%s guess %d it %u\n",
                    wd.lower_bound, cd.lower_bound, cd.distance, zoo::kind_name(sa.kind),
                    zoo::kind_name(sb.kind), k, wd.iterations);
      }
    }
    for (const auto* w : {&wi, &wd}) {
      if (w->collides() != ci.collides()) {
        ++st.disagree;
        const double warm_d = w->collides() ? 0.0 : w->lower_bound;
        if (std::max(cold_d, warm_d) > kBand) {
          ++st.disagree_outside_band;
          std::printf("disagree %s-%s guess %d cold %d warm %d (st %d) cold_d %.3e warm_d %.3e\n",
                      zoo::kind_name(sa.kind), zoo::kind_name(sb.kind), k, int(ci.collides()),
                      int(w->collides()), int(w->status), cold_d, warm_d);
        }
      }
      if (!std::isnan(sd) && sd < -dz::gjk_touch_tolerance<double>() && !w->collides()) {
        ++st.unsafe;
        std::printf("unsafe %s-%s guess %d sd %.3e lb %.3e cold %d\n", zoo::kind_name(sa.kind),
                    zoo::kind_name(sb.kind), k, sd, w->lower_bound, int(ci.collides()));
      }
    }
  }
}

double bound_r(const Shape<double>& s) {
  return zoo::visit(s, [](const auto& x) { return x.bounding_sphere().r; });
}

TEST(GjkWarmStart, SameAnswersAsColdOnRandomPairsAndAdversarialGuesses) {
  zoo::Generator g(424242u);
  Stats st;
  for (int i = 0; i < kPairs; ++i) {
    const Kind ka = static_cast<Kind>(g.uint(0, 5)), kb = static_cast<Kind>(g.uint(0, 5));
    const V ca = g.in_ball(1.0);
    const Shape<double> a = g.make(ka, ca, g.uni(0.05, 0.4));
    Shape<double> b = g.make(kb, V::Zero(), g.uni(0.05, 0.4));
    const double reach = std::max(0.05, bound_r(a) + bound_r(b));
    // One draw per statement: the operands of * are evaluated in an unspecified order (gcc and
    // clang differ), and both compilers must test the same pairs.
    const V dir = g.unit();
    const double frac = g.coin(0.01) ? 0.0 : g.uni(0.0, 1.1);
    const V shift = ca + dir * reach * frac;
    b.p.p += shift;
    b.s.c += shift;
    b.c.a += shift;
    b.c.b += shift;
    for (auto& v : b.t.v) v += shift;
    for (std::size_t k = 0; k < b.poly.n; ++k) b.poly.v[k] += shift;
    b.z.o_a += shift;
    b.z.o_b += shift;
    zoo::visit(a, [&](const auto& x) {
      zoo::visit(b, [&](const auto& y) { run_pair(a, b, x, y, g, st); });
    });
  }
  std::printf("pairs %d (colliding %d, exact reference %d); disagreements %d (outside the %.0e band "
              "%d); bad certificates %d; unsafe %d; over cap %d; warm 1-iteration exits %d; "
              "intersect support calls per query: cold %.2f, warm (all guesses) %.2f; "
              "plane deficit lb>0 %.3g lb=0 %.3g m; warm stalls in the %.2g m band %d\n",
              st.pairs, st.colliding, st.exact, st.disagree, kBand, st.disagree_outside_band,
              st.bad_certificate, st.unsafe, st.over_cap, st.warm_one_iter,
              double(st.cold_calls) / st.pairs, double(st.warm_calls) / (double(st.pairs) * kGuesses),
              st.deficit_pos, st.deficit_zero, kLiveBand, st.stall_in_band);
  EXPECT_EQ(st.pairs, kPairs);
  EXPECT_GT(st.colliding, kPairs / 5);           // a real mix of colliding ...
  EXPECT_LT(st.colliding, kPairs - kPairs / 5);  // ... and separated pairs
  EXPECT_GT(st.exact, 1000);
  EXPECT_EQ(st.disagree_outside_band, 0);
  EXPECT_EQ(st.bad_certificate, 0);
  EXPECT_LE(st.stall_in_band, kPairs / 1000);  // rare (1 measured): a broken warm start is not
  EXPECT_EQ(st.unsafe, 0);
  EXPECT_EQ(st.over_cap, 0);
  EXPECT_GT(st.warm_one_iter, st.pairs - st.colliding);  // the good guess exits at once
}

// Cap accounting: with a cap of 1 iteration the probe itself is the only work.
TEST(GjkWarmStart, ProbeCountsAsAnIteration) {
  const dz::Sphere<double> a{V(0, 0, 0), 0.5}, b{V(0.7, 0.1, 0), 0.5};  // overlapping
  const auto r = dz::gjk_intersect_capped<double, 1>(a, b, V(1, 0, 0));
  EXPECT_EQ(r.iterations, 1u);
  EXPECT_EQ(r.support_calls, 2u);
  EXPECT_TRUE(r.collides());  // cap reached = collision
  const dz::Sphere<double> c{V(3, 0, 0), 0.5};
  const auto s = dz::gjk_intersect_capped<double, 1>(a, c, V(1, 0, 0));  // guess separates
  EXPECT_FALSE(s.collides());
  EXPECT_NEAR(s.lower_bound, 2.0, 1e-12);
  const auto w = dz::gjk_intersect_capped<double, 1>(a, c, V(-1, 0, 0));  // wrong side
  EXPECT_TRUE(w.collides());
}

}  // namespace

// The delta-search with and without warm start / coarse separation (SearchConfig::warm_start,
// separation_precision) on random Comau states vs random capsule crowds: the same delta
// (answers differ only inside GJK's touch band, which these scenes do not hit), and the warm
// separation is a lower bound within separation_precision of the cold one.
#include "safety/kinematics/presets.hpp"
#include "safety/search/delta_search.hpp"

namespace {

TEST(GjkWarmStart, DeltaSearchSameDeltaAndSeparationWithinPrecision) {
  using D = double;
  dz::DhChain<D, dz::kMaxJoints> chain;
  ASSERT_EQ(dz::make_preset(dz::Preset::ComauSmartSix, chain), dz::Status::Ok);
  std::mt19937 rng(7);
  std::uniform_real_distribution<D> u(-1, 1);
  dz::SearchConfig<D> warm;
  warm.narrow = dz::NarrowPhase::Gjk;  // the GJK narrow phase (the default is the closed form)
  warm.braking.mode = dz::BrakingPolicy<D>::Constant;
  warm.braking.Tb = 0.2823;
  dz::SearchConfig<D> cold = warm;
  cold.warm_start = false;
  cold.separation_precision = 0.0;
  int same = 0, scaled = 0, n = 0;
  long calls_w = 0, calls_c = 0;
  for (int scene = 0; scene < 40; ++scene) {
    auto set = std::make_unique<dz::ObstacleSet<D>>(dz::gjk_touch_tolerance<D>());
    for (int k = 0; k < 15; ++k) {
      // One draw per statement: the order of function arguments is unspecified (gcc right to
      // left, clang left to right), and the two compilers must test the same scenes.
      const double ax = u(rng);
      const double ay = u(rng);
      const double az = u(rng);
      const V a(1.2 + 0.6 * ax, 0.8 * ay, 0.9 + 0.8 * az);
      const double bx = u(rng);
      const double by = u(rng);
      const double bz = u(rng);
      const V b = a + 0.3 * V(bx, by, bz);
      ASSERT_EQ(set->add_capsule(a, b, 0.05 + 0.05 * (u(rng) + 1), 0.05, k), dz::Status::Ok);
    }
    for (int s = 0; s < 10; ++s) {
      dz::JointVector<D, dz::kMaxJoints> q = dz::JointVector<D, dz::kMaxJoints>::Zero(), qd = q;
      for (int j = 0; j < 6; ++j) {
        q[j] = 0.8 * u(rng);
        qd[j] = 0.6 * u(rng) * chain.qd_max[j];
      }
      const auto rw = dz::delta_search(chain, q, qd, *set, warm);
      const auto rc = dz::delta_search(chain, q, qd, *set, cold);
      ASSERT_EQ(rw.status, dz::Status::Ok);
      ASSERT_EQ(rc.status, dz::Status::Ok);
      ++n;
      calls_w += rw.support_calls;
      calls_c += rc.support_calls;
      if (rc.delta > 0.0 && rc.delta < 1.0) ++scaled;
      if (rw.delta == rc.delta) {
        ++same;
        // Both are certified lower bounds; cold's is within T of the truth, warm's within
        // separation_precision + rel.
        EXPECT_LE(rw.separation, rc.separation + 2.0 * dz::gjk_touch_tolerance<D>()) << scene << " " << s;
        EXPECT_GE(rw.separation, rc.separation - warm.separation_precision - 1e-6) << scene << " " << s;
      }
    }
  }
  std::printf("delta-search: %d queries (%d scaled), same delta %d; support calls warm %.1f cold %.1f\n",
              n, scaled, same, double(calls_w) / n, double(calls_c) / n);
  EXPECT_GT(scaled, n / 4);
  EXPECT_EQ(same, n);
  EXPECT_LT(calls_w, calls_c);
}

}  // namespace
