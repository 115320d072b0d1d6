// Cross-check over >= 1e5 random pairs (~50 % colliding) of all primitive types and the
// analytic danger zone, degenerate ones included: own GJK (double and float, distance and
// intersect), libccd GJK and MPR, against an independent reference (closed forms for
// point/sphere/capsule pairs and zone vs those; sampled separating-axis / common-point
// bounds otherwise, tests/gjk/sampled_reference.hpp). A disagreement is an answer that
// contradicts a reference certificate by more than the channel's tolerance band.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "safety/gjk/gjk.hpp"
#include "sim/lib/ccd_adapter.hpp"
#include "tests/gjk/reference.hpp"
#include "tests/gjk/sampled_reference.hpp"
#include "tests/gjk/shape_zoo.hpp"

namespace {

using zoo::Kind;
using zoo::Shape;
using V = dz::Vec3<double>;

#ifdef NDEBUG
constexpr int kPairs = 100000;  // Release (CI): the full 1e5 pairs, ~20 s on this machine
#else
constexpr int kPairs = 10000;   // Debug: same generator and checks, fewer pairs (~40 s)
#endif
constexpr int kMethods = 7;
const char* const kMethodName[kMethods] = {"own GJK double distance", "own GJK double intersect",
                                           "own GJK float distance",  "own GJK float intersect",
                                           "libccd GJK (double)",     "libccd MPR (double)",
                                           "libccd GJK or MPR"};
// Tolerance band of each channel (m): the documented touch tolerance, libccd: MPR tolerance.
const double kBand[kMethods] = {dz::gjk_touch_tolerance<double>(), dz::gjk_touch_tolerance<double>(),
                                double(dz::gjk_touch_tolerance<float>()),
                                double(dz::gjk_touch_tolerance<float>()), dz::sim::kCcdMprTolerance,
                                dz::sim::kCcdMprTolerance, dz::sim::kCcdMprTolerance};
// Liveness band: a pair separated by more than this must read free. Float GJK cannot resolve
// a gap d along a feature of length l once d < ~sqrt(eps) l (the direction of v is rounded
// to eps l / d): ~1e-3 m for metre-size features (docs/gjk.md).
const double kLive[kMethods] = {1e-9, 1e-9, 1e-3, 1e-3, 1e-5, 1e-5, 1e-5};

struct MethodStats {
  int unsafe = 0;        // says free, reference certifies overlap > band
  int false_alarm = 0;   // says collision, reference certifies separation > band
  int false_alarm_far = 0;  // ... by more than the liveness band
  int ambiguous = 0;     // reference interval meets [-band, band]
  int collide = 0;
  int cap = 0, degenerate = 0, uncertified = 0;
  std::uint64_t support_calls = 0;
};

struct Stats {
  std::array<MethodStats, kMethods> m{};
  int pairs = 0, exact = 0, ref_collide = 0, ref_free = 0, ref_unknown = 0;
  double max_dist_err = 0.0, max_dist_err_f = 0.0, max_witness_err = 0.0;
  int dist_beyond_tol = 0, lb_violations = 0, witness_outside = 0;
  std::uint32_t max_iter = 0;
};

template <class A, class B>
void run_pair(const Shape<double>& sa, const Shape<double>& sb, const A& a, const B& b,
              const Shape<float>& fa, const Shape<float>& fb, std::mt19937& rng, Stats& st) {
  const auto rd = dz::gjk_distance<double>(a, b);
  const auto ri = dz::gjk_intersect<double>(a, b);
  const std::pair<dz::GjkResult<float>, dz::GjkResult<float>> r_f = zoo::visit(fa, [&](const auto& x) {
    return zoo::visit(fb, [&](const auto& y) {
      return std::pair<dz::GjkResult<float>, dz::GjkResult<float>>(dz::gjk_distance<float>(x, y), dz::gjk_intersect<float>(x, y));
    });
  });
  const auto cg = dz::sim::ccd_intersect_gjk(a, b);
  const auto cm = dz::sim::ccd_intersect_mpr(a, b);

  // Reference interval [L, U] for sd.
  double L = -std::numeric_limits<double>::infinity(), U = std::numeric_limits<double>::infinity();
  bool exact = false;
  const bool ssv_a = sa.kind == Kind::Point || sa.kind == Kind::Sphere || sa.kind == Kind::Capsule;
  const bool ssv_b = sb.kind == Kind::Point || sb.kind == Kind::Sphere || sb.kind == Kind::Capsule;
  auto ssv_of = [](const Shape<double>& s) {
    return s.kind == Kind::Point ? ref::ssv(s.p) : s.kind == Kind::Sphere ? ref::ssv(s.s) : ref::ssv(s.c);
  };
  if (ssv_a && ssv_b) {
    L = U = ref::signed_dist(ssv_of(sa), ssv_of(sb));
    exact = true;
  } else {
    double zv = std::numeric_limits<double>::quiet_NaN();
    if (sa.kind == Kind::Zone && ssv_b) zv = ref::signed_dist(sa.z, ssv_of(sb));
    if (sb.kind == Kind::Zone && ssv_a) zv = ref::signed_dist(sb.z, ssv_of(sa));
    if (sa.kind == Kind::Zone && sb.kind == Kind::Zone) zv = ref::signed_dist(sa.z, sb.z);
    std::vector<V> dirs;
    if (!rd.collides()) dirs.push_back(rd.witness_b - rd.witness_a);
    if (!ri.collides()) dirs.push_back(ri.axis);
    const ref::Interval iv = ref::bounds(sa, sb, dirs, rng);
    L = iv.L;
    U = iv.U;
    if (zv == zv) {
      U = std::min(U, zv);
      if (zv > 0.0) { L = std::max(L, zv); exact = true; }
    }
  }
  st.pairs++;
  if (exact) st.exact++;
  if (U < 0.0) st.ref_collide++;
  else if (L > 0.0) st.ref_free++;
  else {
    st.ref_unknown++;
    if (std::getenv("GJK_XC_UNDECIDED"))
      std::printf("undecided %s-%s L %.3e U %.3e flat %d/%d\n", zoo::kind_name(sa.kind), zoo::kind_name(sb.kind), L, U,
                  int(sa.flat), int(sb.flat));
  }

  const bool says[kMethods] = {rd.collides(), ri.collides(), r_f.first.collides(),
                               r_f.second.collides(), cg.collides, cm.collides,
                               cg.collides || cm.collides};
  for (int k = 0; k < kMethods; ++k) {
    MethodStats& ms = st.m[std::size_t(k)];
    if (says[k]) ms.collide++;
    if (L > kBand[k]) {
      if (says[k]) {
        ms.false_alarm++;
        if (L > kLive[k]) ms.false_alarm_far++;
        if (std::getenv("GJK_XC_VERBOSE"))
          std::printf("false alarm %d: %s-%s L %.3e U %.3e st %d/%d\n", k, zoo::kind_name(sa.kind),
                      zoo::kind_name(sb.kind), L, U, int(r_f.first.status), int(r_f.second.status));
      }
    } else if (U < -kBand[k]) {
      if (!says[k]) {
        ms.unsafe++;
        if (std::getenv("GJK_XC_VERBOSE"))
          std::printf("unsafe %d: %s-%s L %.3e U %.3e flat %d/%d ccd iters %u\n", k, zoo::kind_name(sa.kind),
                      zoo::kind_name(sb.kind), L, U, int(sa.flat), int(sb.flat), cg.iterations);
      }
    } else {
      ms.ambiguous++;
    }
  }
  const dz::GjkStatus sts[4] = {rd.status, ri.status, r_f.first.status, r_f.second.status};
  const std::uint32_t calls[4] = {rd.support_calls, ri.support_calls, r_f.first.support_calls,
                                  r_f.second.support_calls};
  for (int k = 0; k < 4; ++k) {
    st.m[std::size_t(k)].cap += sts[k] == dz::GjkStatus::CapReached;
    st.m[std::size_t(k)].degenerate += sts[k] == dz::GjkStatus::Degenerate;
    st.m[std::size_t(k)].support_calls += calls[k];
  }
  st.m[4].cap += cg.cap_reached;
  st.m[5].cap += cm.cap_reached;
  st.m[4].support_calls += cg.support_calls;
  st.m[5].support_calls += cm.support_calls;
  st.m[6].support_calls += cg.support_calls + cm.support_calls;
  st.max_iter = std::max({st.max_iter, rd.iterations, ri.iterations, r_f.first.iterations,
                          r_f.second.iterations});

  // Every Separated answer is certified independently: its axis, evaluated with the double
  // supports, separates the shapes up to the band and by at least lower_bound - band.
  auto certify = [&](int k, bool sep, const V& axis, double lb) {
    if (!sep) return;
    const double g = axis.norm() > 0.0 ? ref::gap(sa, sb, axis.normalized()) : -1.0;
    if (g < -kBand[k] || g < lb - kBand[k]) st.m[std::size_t(k)].uncertified++;
  };
  certify(0, !rd.collides(), rd.axis, rd.lower_bound);
  certify(1, !ri.collides(), ri.axis, ri.lower_bound);
  certify(2, !r_f.first.collides(), r_f.first.axis.cast<double>(), double(r_f.first.lower_bound));
  certify(3, !r_f.second.collides(), r_f.second.axis.cast<double>(), double(r_f.second.lower_bound));

  // Distance mode (double): witness consistency, certified bounds, closed-form accuracy.
  if (!rd.collides()) {
    st.max_witness_err = std::max(st.max_witness_err, std::fabs((rd.witness_a - rd.witness_b).norm() - rd.distance));
    for (int i = 0; i < 8; ++i) {  // witnesses lie in their shapes: u.w <= h(u)
      const V u = V(std::cos(i), std::sin(1.7 * i), std::cos(2.3 * i + 1.0)).normalized();
      if (u.dot(rd.witness_a) > ref::h(sa, u) + 1e-12) st.witness_outside++;
      if (u.dot(rd.witness_b) > ref::h(sb, u) + 1e-12) st.witness_outside++;
    }
    if (exact) {
      const double sd = L;
      const double err = std::fabs(rd.distance - sd);
      st.max_dist_err = std::max(st.max_dist_err, err);
      if (err > dz::gjk_touch_tolerance<double>() + dz::gjk_rel_tolerance<double>() * sd) st.dist_beyond_tol++;
      if (rd.lower_bound > sd + 1e-12 || rd.distance < sd - 1e-12) st.lb_violations++;
      if (!r_f.first.collides()) {
        st.max_dist_err_f = std::max(st.max_dist_err_f, std::fabs(double(r_f.first.distance) - sd));
      }
    }
  }
}

Kind pick(zoo::Generator& g) { return static_cast<Kind>(g.uint(0, 5)); }

double bound_r(const Shape<double>& s) {
  return zoo::visit(s, [](const auto& x) { return x.bounding_sphere().r; });
}

TEST(GjkCrossCheck, HundredThousandRandomPairs) {
  zoo::Generator g(20261213u);
  std::mt19937 rng(99);
  Stats st;
  for (int i = 0; i < kPairs; ++i) {
    const Kind ka = pick(g), kb = pick(g);
    const V ca = g.in_ball(1.0);
    Shape<double> a = g.make(ka, ca, g.uni(0.05, 0.4));
    Shape<double> b0 = g.make(kb, V::Zero(), g.uni(0.05, 0.4));
    // Place B so that about half of the pairs collide.
    // (at least 5 cm, so that point-point pairs are not all coincident; ~1 % still are)
    const double reach = std::max(0.05, bound_r(a) + bound_r(b0));
    const V dir = g.unit();
    const double frac = g.coin(0.01) ? 0.0 : g.uni(0.0, 1.1);
    const V cb = ca + dir * reach * frac;
    Shape<double> b = b0;
    const V shift = zoo::rf(cb);
    b.p.p = zoo::rf(b.p.p + shift);
    b.s.c = zoo::rf(b.s.c + shift);
    b.c.a = zoo::rf(b.c.a + shift);
    b.c.b = zoo::rf(b.c.b + shift);
    for (auto& v : b.t.v) v = zoo::rf(v + shift);
    for (std::size_t k = 0; k < b.poly.n; ++k) b.poly.v[k] = zoo::rf(b.poly.v[k] + shift);
    b.z.o_a = zoo::rf(b.z.o_a + shift);
    b.z.o_b = zoo::rf(b.z.o_b + shift);
    const Shape<float> fa = zoo::to_float(a), fb = zoo::to_float(b);
    zoo::visit(a, [&](const auto& x) {
      zoo::visit(b, [&](const auto& y) { run_pair(a, b, x, y, fa, fb, rng, st); });
    });
  }
  std::printf("pairs %d (closed-form/exact reference %d); reference: collide %d, free %d, undecided %d\n",
              st.pairs, st.exact, st.ref_collide, st.ref_free, st.ref_unknown);
  std::printf("%-26s %8s %7s %7s %7s %9s %9s %5s %5s %7s %8s\n", "channel", "collide", "unsafe", "falseal",
              "fa>live", "band(m)", "live(m)", "cap", "degen", "uncert", "supp/q");
  for (int k = 0; k < kMethods; ++k) {
    const MethodStats& ms = st.m[std::size_t(k)];
    std::printf("%-26s %8d %7d %7d %7d %9.1e %9.1e %5d %5d %7d %8.2f   (ambiguous %d)\n", kMethodName[k],
                ms.collide, ms.unsafe, ms.false_alarm, ms.false_alarm_far, kBand[k], kLive[k], ms.cap,
                ms.degenerate, ms.uncertified, double(ms.support_calls) / st.pairs, ms.ambiguous);
  }
  std::printf("own double distance: max |d - d_exact| %.3e (beyond T + rel d: %d), lower-bound/upper-bound "
              "violations %d, max | |wa-wb| - d | %.3e, witness outside %d; float max err %.3e; max iterations %u\n",
              st.max_dist_err, st.dist_beyond_tol, st.lb_violations, st.max_witness_err, st.witness_outside,
              st.max_dist_err_f, st.max_iter);
  // About half collide.
  EXPECT_GT(st.ref_collide, kPairs * 35 / 100);
  EXPECT_GT(st.ref_free, kPairs * 35 / 100);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(st.m[std::size_t(k)].unsafe, 0) << kMethodName[k];
    EXPECT_EQ(st.m[std::size_t(k)].false_alarm_far, 0) << kMethodName[k];
    if (k < 2) {
      EXPECT_EQ(st.m[std::size_t(k)].false_alarm, 0) << kMethodName[k];
    }
    EXPECT_LT(st.m[std::size_t(k)].false_alarm, kPairs / 1000) << kMethodName[k];
    EXPECT_EQ(st.m[std::size_t(k)].uncertified, 0) << kMethodName[k];
    EXPECT_EQ(st.m[std::size_t(k)].cap, 0) << kMethodName[k];
  }
  // libccd: GJK alone answers "free" for some overlapping pairs even with the cap mitigation
  // (measured, docs/gjk.md); MPR, and the 1oo2 combination, never do outside the band.
  EXPECT_LT(st.m[4].unsafe, kPairs / 1000);
  EXPECT_EQ(st.m[5].unsafe, 0);
  EXPECT_EQ(st.m[6].unsafe, 0);
  EXPECT_EQ(st.lb_violations, 0);
  EXPECT_EQ(st.witness_outside, 0);
  EXPECT_LT(st.max_witness_err, 1e-12);
  EXPECT_EQ(st.dist_beyond_tol, 0);
}

}  // namespace
