// Helpers of the delta-search tests: Comau chain, nominal states, link states, and an independent
// reference of the analytic zone for re-checks.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "safety/kinematics/presets.hpp"
#include "safety/search/delta_search.hpp"

namespace dz_test {
using namespace dz;

template <class S>
using Chain = DhChain<S, kMaxJoints>;
template <class S>
using JV = JointVector<S, kMaxJoints>;

template <class S>
inline Chain<S> comau() {
  Chain<S> c;
  EXPECT_EQ(make_preset(Preset::ComauSmartSix, c), Status::Ok);
  return c;
}

template <class S>
inline SearchConfig<S> config(ZoneMethod m = ZoneMethod::Analytic, S tol = S(1e-3)) {
  SearchConfig<S> c;
  c.method = m;
  c.tolerance = tol;
  c.braking.mode = BrakingPolicy<S>::Constant;
  c.braking.Tb = S(0.2823);
  return c;
}

template <class S>
inline SearchConfig<S> adaptive_config(const Chain<S>& chain, S Tr = S(0.05)) {
  SearchConfig<S> c = config<S>();
  c.braking.mode = BrakingPolicy<S>::Adaptive;
  c.braking.Tr = Tr;
  c.braking.n_joints = chain.n_joints;
  const double qdd[6] = {6.5, 8.5, 10, 15, 20, 20};
  for (std::size_t i = 0; i < 6; ++i) c.braking.qdd_max[i] = S(qdd[i]);
  return c;
}

// A mid-workspace pose and a brisk nominal velocity.
template <class S>
inline void nominal_state(JV<S>& q, JV<S>& qd) {
  q.setZero();
  qd.setZero();
  const double qq[6] = {0.3, 0.2, -0.4, 0.5, 0.6, 0.1};
  const double vv[6] = {1.2, -0.9, 1.1, 1.5, -1.0, 2.0};
  for (int i = 0; i < 6; ++i) {
    q[i] = S(qq[i]);
    qd[i] = S(vv[i]);
  }
}

// A random vector with components uniform in [-s, s] (u on [-1, 1]), drawn in x, y, z order.
template <class S>
inline Vec3<S> v3(std::uniform_real_distribution<double>& u, std::mt19937& rng, double s) {
  const double x = u(rng);
  const double y = u(rng);
  const double z = u(rng);
  return Vec3<S>(S(s * x), S(s * y), S(s * z));
}
template <class S>
inline std::size_t links_of(const Chain<S>& c, const JV<S>& q, const JV<S>& qd,
                            LinkState<S> (&links)[kMaxJoints + 1]) {
  WireModel<S, kMaxJoints> w;
  EXPECT_EQ(wire_model(c, q, qd, w), Status::Ok);
  std::size_t n = 0;
  EXPECT_EQ(link_states(w, links, n), Status::Ok);
  return n;
}

// Independent reference of the analytic zone (no GJK, no make_danger_zone): the round cone of
// eqs. 10-12, conv(B(o_a, R_a) U B(o_b, R_b)) with o = r + k v, R = k |v|, k = zone_scale(delta),
// is the union over t in [0, 1] of the balls B(c(t), rr(t)) with c, rr linear in t. The gap to a
// capsule [p(0), p(1)] of radius r is min over (t, u) of |c(t) - p(u)| - rr(t) - r: the norm of
// an affine map minus an affine function, jointly convex in (t, u), so nested ternary searches
// find it (to ~1e-13 m after 80 iterations each). Gap of every moving link against every stored
// swept obstacle (its radius includes the touch inflation T); +inf when nothing moves.
template <class F>
inline double ternary_min(F f) {
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 80; ++it) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (f(m1) < f(m2)) hi = m2; else lo = m1;
  }
  return std::fmin(f(0.5 * (lo + hi)), std::fmin(f(0.0), f(1.0)));
}

inline double ref_cone_capsule_gap(const Vec3<double>& oa, double Ra, const Vec3<double>& ob,
                                   double Rb, const Vec3<double>& pa, const Vec3<double>& pb,
                                   double r) {
  auto at_u = [&](double u) {
    const Vec3<double> p = pa + u * (pb - pa);
    return ternary_min([&](double t) { return (oa + t * (ob - oa) - p).norm() - (Ra + t * (Rb - Ra)); });
  };
  const double g = pa == pb ? at_u(0.0) : ternary_min(at_u);
  return g - r;
}

// Smallest pair_gap(link in double, k, obstacle) over every moving (thin) link and every stored
// swept obstacle (its radius includes the touch inflation T), with k = zone_scale(delta) of
// eqs. 10-12; +inf when nothing moves.
struct RefLink {
  Vec3<double> ra, rb, va, vb;
};
template <class S, class PairGap>
inline double ref_min_gap(const Chain<S>& c, const JV<S>& q, const JV<S>& qd,
                          const ObstacleSet<S>& set, const SearchConfig<S>& cfg, S delta,
                          PairGap pair_gap) {
  LinkState<S> links[kMaxJoints + 1];
  const std::size_t n = links_of(c, q, qd, links);
  BrakingLaw<S> law;
  EXPECT_EQ(make_braking_law(cfg.braking, qd, c.n_joints, law), Status::Ok);
  const double k = 0.5 * double(delta) * (double(law.c0) + double(law.c1) * double(delta));
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const LinkState<S>& l = links[i];
    if (l.v_a.isZero(S(0)) && l.v_b.isZero(S(0))) continue;
    EXPECT_EQ(c.clearance[i], S(0)) << "reference covers thin links only";
    const RefLink rl{l.r_a.template cast<double>(), l.r_b.template cast<double>(),
                     l.v_a.template cast<double>(), l.v_b.template cast<double>()};
    for (std::size_t j = 0; j < set.size(); ++j) {
      const ObstacleShape<S>& o = set.shape(j);
      EXPECT_TRUE(o.kind == ObstacleKind::Point || o.kind == ObstacleKind::Sphere ||
                  o.kind == ObstacleKind::Capsule) << "reference covers swept obstacles only";
      gap = std::fmin(gap, pair_gap(rl, k, o.a.template cast<double>(), o.b.template cast<double>(),
                                    double(o.radius)));
    }
  }
  return gap;
}

// Round cone (the analytic zone, ternary searches above) of one link at scale k.
inline double cone_pair_gap(const RefLink& l, double k, const Vec3<double>& a,
                            const Vec3<double>& b, double r) {
  return ref_cone_capsule_gap(l.ra + k * l.va, k * l.va.norm(), l.rb + k * l.vb, k * l.vb.norm(),
                              a, b, r);
}

// Exact danger zone of eq. 11 (the union over s of B(o_s, R_s), o_s = r_s + k v_s, R_s = k|v_s|)
// sampled at 401 values of s: an upper estimate of its gap, so a free check with it is a
// necessary condition for every method (each zone contains the exact DZ).
inline double point_segment_dist(const Vec3<double>& x, const Vec3<double>& a, const Vec3<double>& b) {
  const Vec3<double> ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::fmax(0.0, std::fmin(1.0, (x - a).dot(ab) / l2)) : 0.0;
  return (x - a - t * ab).norm();
}
inline double exact_dz_pair_gap(const RefLink& l, double k, const Vec3<double>& a,
                                const Vec3<double>& b, double r) {
  double g = std::numeric_limits<double>::infinity();
  for (int m = 0; m <= 400; ++m) {
    const double s = m / 400.0;
    const Vec3<double> rs = l.ra + s * (l.rb - l.ra), vs = l.va + s * (l.vb - l.va);
    g = std::fmin(g, point_segment_dist(rs + k * vs, a, b) - k * vs.norm() - r);
  }
  return g;
}

template <class S>
inline double ref_cone_gap(const Chain<S>& c, const JV<S>& q, const JV<S>& qd,
                           const ObstacleSet<S>& set, const SearchConfig<S>& cfg, S delta) {
  return ref_min_gap(c, q, qd, set, cfg, delta, cone_pair_gap);
}

// Verified free at delta: GJK's Separated means an overlap of at most T with the obstacle inflated
// by T (gjk.hpp contract), so the reference gap to the stored obstacle is >= -T (1e-12: the
// reference's own rounding). delta = 0 (stop) needs no verification.
template <class S>
inline bool ref_free_at(const Chain<S>& c, const JV<S>& q, const JV<S>& qd,
                        const ObstacleSet<S>& set, const SearchConfig<S>& cfg, S delta) {
  if (!(delta > S(0))) return true;
  return ref_cone_gap(c, q, qd, set, cfg, delta) >= -double(set.touch_tolerance()) - 1e-12;
}

// Colliding at delta (the bisection's upper end): "distance > T => Separated" (gjk.hpp), so a
// collision answer means a reference gap of at most T to the stored (inflated) obstacle.
template <class S>
inline bool ref_collides_at(const Chain<S>& c, const JV<S>& q, const JV<S>& qd,
                            const ObstacleSet<S>& set, const SearchConfig<S>& cfg, S delta) {
  return ref_cone_gap(c, q, qd, set, cfg, delta) <= double(set.touch_tolerance()) + 1e-12;
}

}  // namespace dz_test
