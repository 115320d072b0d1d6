// SAFETY PROPERTY of the delta-search (issue 3 section 5), one shard per binary.
// Random scenarios: presets and random DH chains, 1-200 obstacles of every kind (points, spheres,
// capsules, triangles, convex polytopes) near the robot, random clearances and margins, both
// braking modes, both scalars, all three zone methods (Analytic, Exact, Sampled). At the
// returned delta, for densely sampled link points s and every obstacle:
//   * ball check (exact worst surface point): the open ball B(o_s, R_s) of eqs. 10-12, at the
//     apparent braking time T_b* = T_b / beta*_true (eq. 18, beta* from the TRUE d_min), does not
//     meet the obstacle (+ its margin). For a point this is condition (3); for a sphere/capsule it
//     is condition (3) at its worst surface point (distance from o_s to the shape >= R_s).
//     Triangles and polytopes (oriented boxes given as 8 corners plus 2 interior points, so that
//     not every vertex is extreme) use exact closest-point formulas of their own, not GJK.
//   * condition (15) itself for thick links at the closest and sampled surface points.
// Violations are counted; the shard asserts zero.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Geometry>

#include "safety/kinematics/presets.hpp"
#include "safety/search/clearance.hpp"
#include "safety/search/closed_form.hpp"
#include "safety/search/delta_search.hpp"
#include "tests/search/draw3.hpp"

namespace dz_safety_prop {
using namespace dz;

constexpr double kPi = 3.14159265358979323846;

struct Obs {
  int kind;  // 0 point, 1 sphere, 2 capsule, 3 triangle, 4 polytope (oriented box)
  Vec3<double> a, b, c;  // segment [a, b]; triangle (a, b, c); box centre a
  Vec3<double> u[3];     // box: orthonormal axes
  double h[3];           // box: half extents
  double r;       // core radius
  double margin;  // human margin (inflation)
};

inline double seg_dist(const Vec3<double>& p, const Vec3<double>& a, const Vec3<double>& b) {
  const Vec3<double> ab = b - a;
  const double l2 = ab.squaredNorm();
  double t = l2 > 0 ? (p - a).dot(ab) / l2 : 0.0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  return (p - (a + t * ab)).norm();
}

// Distance between segments [p0,p1] and [q0,q1] (dense + polish; test only).
inline double seg_seg_dist(const Vec3<double>& p0, const Vec3<double>& p1, const Vec3<double>& q0,
                           const Vec3<double>& q1) {
  double best = 1e300, bt = 0;
  for (int i = 0; i <= 64; ++i) {
    const double t = i / 64.0;
    const double d = seg_dist(p0 + t * (p1 - p0), q0, q1);
    if (d < best) { best = d; bt = t; }
  }
  double lo = std::fmax(0.0, bt - 1.0 / 64), hi = std::fmin(1.0, bt + 1.0 / 64);
  for (int it = 0; it < 60; ++it) {  // the distance is convex in t: ternary search
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (seg_dist(p0 + m1 * (p1 - p0), q0, q1) < seg_dist(p0 + m2 * (p1 - p0), q0, q1)) hi = m2;
    else lo = m1;
  }
  return std::fmin(best, seg_dist(p0 + 0.5 * (lo + hi) * (p1 - p0), q0, q1));
}

// Closest point of triangle (a, b, c) to p (Ericson, Real-Time Collision Detection, 5.1.5).
inline Vec3<double> tri_closest(const Vec3<double>& p, const Vec3<double>& a,
                                const Vec3<double>& b, const Vec3<double>& c) {
  const Vec3<double> ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3<double> bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3<double> cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double den = 1.0 / (va + vb + vc);
  return a + (vb * den) * ab + (vc * den) * ac;
}

// Closest point of the obstacle's core (segment, triangle or box, without r and margin) to x.
inline Vec3<double> core_closest(const Obs& o, const Vec3<double>& x) {
  if (o.kind == 3) return tri_closest(x, o.a, o.b, o.c);
  if (o.kind == 4) {
    Vec3<double> p = o.a;
    for (int i = 0; i < 3; ++i) p += std::fmax(-o.h[i], std::fmin(o.h[i], (x - o.a).dot(o.u[i]))) * o.u[i];
    return p;
  }
  const Vec3<double> ab = o.b - o.a;
  const double l2 = ab.squaredNorm();
  double t = l2 > 0 ? (x - o.a).dot(ab) / l2 : 0.0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  return o.a + t * ab;
}

// Distance from x to the (margin-inflated) obstacle (0 - R inside a box core).
inline double obs_dist(const Obs& o, const Vec3<double>& x) {
  return (x - core_closest(o, x)).norm() - o.r - o.margin;
}

// Distance from segment [p0, p1] to the inflated obstacle: the distance to a convex set is convex
// along the segment, so dense samples + a ternary polish find its minimum (test only).
inline double seg_obs_dist(const Vec3<double>& p0, const Vec3<double>& p1, const Obs& o) {
  if (o.kind <= 2) return seg_seg_dist(p0, p1, o.a, o.b) - o.r - o.margin;
  auto f = [&](double t) { return obs_dist(o, p0 + t * (p1 - p0)); };
  double best = 1e300, bt = 0;
  for (int i = 0; i <= 64; ++i) {
    const double d = f(i / 64.0);
    if (d < best) { best = d; bt = i / 64.0; }
  }
  double lo = std::fmax(0.0, bt - 1.0 / 64), hi = std::fmin(1.0, bt + 1.0 / 64);
  for (int it = 0; it < 60; ++it) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (f(m1) < f(m2)) hi = m2; else lo = m1;
  }
  return std::fmin(best, f(0.5 * (lo + hi)));
}

// Vertices of a triangle (3) or box (8) obstacle's core; 0 for the swept kinds.
inline int core_vertices(const Obs& o, Vec3<double> (&v)[8]) {
  if (o.kind == 3) {
    v[0] = o.a; v[1] = o.b; v[2] = o.c;
    return 3;
  }
  if (o.kind != 4) return 0;
  for (int k = 0; k < 8; ++k) {
    v[k] = o.a;
    for (int i = 0; i < 3; ++i) v[k] += (((k >> i) & 1) ? o.h[i] : -o.h[i]) * o.u[i];
  }
  return 8;
}

// Closest point of the inflated obstacle to x, and a few other points of it (condition (15)
// holds for every human point): its core vertices, and with a radius the sphere around c.
inline int surface_points(const Obs& o, const Vec3<double>& x, const Vec3<double>& v,
                          Vec3<double> (&out)[32]) {
  const Vec3<double> c = core_closest(o, x);
  const double R = o.r + o.margin;
  int n = 0;
  Vec3<double> u = x - c;
  u = u.norm() > 0 ? Vec3<double>(u / u.norm()) : Vec3<double>(1, 0, 0);
  out[n++] = c + R * u;
  Vec3<double> cv[8];
  const int nv = core_vertices(o, cv);
  for (int k = 0; k < nv; ++k) {
    const Vec3<double> e = x - cv[k];  // the vertex's inflated point nearest x
    out[n++] = cv[k] + (e.norm() > 0 ? Vec3<double>(R * e / e.norm()) : Vec3<double>::Zero());
  }
  if (R <= 0) return n;
  const Vec3<double> vn = v.norm() > 0 ? Vec3<double>(v / v.norm()) : Vec3<double>(0, 0, 1);
  out[n++] = c - R * vn;  // the point the link moves towards most directly
  for (int k = 0; k < 14; ++k) {  // Fibonacci sphere
    const double z = 1.0 - (2.0 * k + 1.0) / 14.0, rr = std::sqrt(std::fmax(0.0, 1 - z * z));
    const double ph = k * 2.399963229728653;
    out[n++] = c + R * Vec3<double>(rr * std::cos(ph), rr * std::sin(ph), z);
  }
  return n;
}

inline DhChain<double, kMaxJoints> random_chain(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  DhChain<double, kMaxJoints> c;
  if (U(rng) < 0.5) {
    const Preset presets[5] = {Preset::ComauSmartSix, Preset::Ur5e, Preset::Ur10e,
                               Preset::FrankaPanda, Preset::KukaIiwa14};
    EXPECT_EQ(make_preset(presets[rng() % 5], c), Status::Ok);
  } else {
    c.convention = U(rng) < 0.5 ? DhConvention::Standard : DhConvention::Modified;
    c.n_joints = 2 + rng() % 6;
    const double alphas[4] = {0.0, kPi / 2, -kPi / 2, kPi};
    for (std::size_t i = 0; i < c.n_joints; ++i) {
      c.row[i].d = U(rng) < 0.4 ? 0.0 : 0.8 * (U(rng) - 0.5);
      c.row[i].a = U(rng) < 0.4 ? 0.0 : 1.0 * (U(rng) - 0.5);
      c.row[i].alpha = U(rng) < 0.7 ? alphas[rng() % 4] : 2 * kPi * (U(rng) - 0.5);
      c.row[i].theta_offset = U(rng) < 0.5 ? 0.0 : 2 * kPi * (U(rng) - 0.5);
      c.q_min[i] = -kPi;
      c.q_max[i] = kPi;
      c.qd_max[i] = 1.0 + 2.0 * U(rng);
      c.qdd_max[i] = 5.0 + 15.0 * U(rng);
    }
    c.has_flange = U(rng) < 0.3;
    if (c.has_flange) c.flange.d = 0.2 * U(rng);
  }
  const bool thick = U(rng) < 0.5;
  for (std::size_t i = 0; i <= kMaxJoints; ++i) c.clearance[i] = thick ? 0.12 * U(rng) : 0.0;
  EXPECT_EQ(c.validate(), Status::Ok);
  return c;
}

struct ShardStats {
  long scenarios = 0, constrained = 0, zero = 0, one = 0, checks = 0, violations = 0, errors = 0;
  long cf_scenarios = 0, cf_checks = 0, cf_violations = 0, cf_exceeded = 0;  // closed form
  long method_constrained[3] = {0, 0, 0};  // constrained scenarios per ZoneMethod
  long kind_constrained[5] = {0, 0, 0, 0, 0};  // obstacles of each kind in constrained scenarios
  long kind_violations[5] = {0, 0, 0, 0, 0};   // violations per obstacle kind (search)
  double worst = 1e300;  // smallest (obstacle distance - R_s) seen over all checks (m)
};

// The property at one delta: ball check (exact worst surface point, T_b* with the true beta*)
// and condition (15) at sampled surface points for thick links.
inline void check_delta(const LinkState<double>* links, std::size_t nl, const double* clearance,
                        const Obs* obs, int n_obs, const BrakingLaw<double>& law, double delta,
                        double slack, long& checks, long& violations, double& worst,
                        long* kind_violations = nullptr) {
  if (!(delta > 0)) return;  // a stop is always safe
  const double Tb = law.Tb(delta);
  constexpr int kS = 96;  // link samples
  for (std::size_t i = 0; i < nl; ++i) {
    const LinkState<double>& l = links[i];
    // At rest for all delta. End speeds <= 1e-12 m/s (the FK rounding of a point on its joint's
    // axis, ~eps |w| |r| = 1e-17 m/s; the float search computes exactly 0 there) move the link by
    // < 1e-11 m within kMaxBrakingTime = 10 s, far below every touch tolerance: at rest too.
    // A THICK link spinning about its own segment (omega != 0, still ends) is not at rest: its
    // surface moves, so beta* = 0 must still give delta = 0 (link_moves, link_state.hpp).
    const double Delta = clearance[i];
    const bool spins = Delta > 0 && l.omega.norm() > 1e-12;
    if (std::fmax(l.v_a.norm(), l.v_b.norm()) <= 1e-12 && !spins) continue;
    double d_min = 1e300;
    for (int j = 0; j < n_obs; ++j) {
      const Obs& o = obs[j];
      d_min = std::fmin(d_min, seg_obs_dist(l.r_a, l.r_b, o));
    }
    double beta = 1;
    ASSERT_EQ(beta_star(Delta, d_min, beta), Status::Ok);
    if (!(beta > 0)) {  // inside the clearance: a moving link must rest
      ++checks;
      ++violations;
      continue;
    }
    const double k = 0.5 * delta * Tb / beta;  // eqs. 10-12 with T_b* (eq. 18)
    for (int si = 0; si <= kS; ++si) {
      const double s = double(si) / kS;
      const Vec3<double> rs = l.r(s), vn = l.v(s);
      const Vec3<double> o_s = rs + k * vn;
      const double R_s = k * vn.norm();
      for (int j = 0; j < n_obs; ++j) {
        const Obs& o = obs[j];
        if (R_s > 0) {
          ++checks;
          const double m = obs_dist(o, o_s) - R_s;
          worst = std::fmin(worst, m);
          if (m < -slack * (1 + R_s)) {
            ++violations;
            if (kind_violations) ++kind_violations[o.kind];
          }
        }
        if (Delta > 0 && si % 4 == 0) {  // condition (15) directly at surface points
          Vec3<double> pts[32];
          const int np = surface_points(o, rs, vn, pts);
          for (int p = 0; p < np; ++p) {
            ++checks;
            const Vec3<double> r_os = pts[p] - rs;
            const double d = r_os.norm(), gap = std::fmax(0.0, d - Delta);
            if (Tb * r_os.dot(delta * vn) > d * gap + slack * (1 + d)) {
              ++violations;
              if (kind_violations) ++kind_violations[o.kind];
            }
          }
        }
      }
    }
  }
}

template <class S>
void run_scenario(std::mt19937& rng, ShardStats& st) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  using Chain = DhChain<double, kMaxJoints>;
  const Chain cd = random_chain(rng);
  JointVector<double, kMaxJoints> q, qd;
  q.setZero();
  qd.setZero();
  for (std::size_t i = 0; i < cd.n_joints; ++i) {
    const double lo = std::fmax(cd.q_min[i], -kPi), hi = std::fmin(cd.q_max[i], kPi);
    q[Eigen::Index(i)] = lo + (hi - lo) * U(rng);
    qd[Eigen::Index(i)] = cd.qd_max[i] * (2 * U(rng) - 1);
  }
  // Scalar S versions of everything the search sees; the check runs in double on the S values.
  DhChain<S, kMaxJoints> cs;
  cs.convention = cd.convention;
  cs.n_joints = cd.n_joints;
  cs.has_flange = cd.has_flange;
  cs.flange = {S(cd.flange.d), S(cd.flange.a), S(cd.flange.alpha), S(cd.flange.theta_offset)};
  for (std::size_t i = 0; i < kMaxJoints; ++i) {
    cs.row[i] = {S(cd.row[i].d), S(cd.row[i].a), S(cd.row[i].alpha), S(cd.row[i].theta_offset)};
    cs.q_min[i] = S(cd.q_min[i]); cs.q_max[i] = S(cd.q_max[i]);
    cs.qd_max[i] = S(cd.qd_max[i]); cs.qdd_max[i] = S(cd.qdd_max[i]);
  }
  for (std::size_t i = 0; i <= kMaxJoints; ++i) cs.clearance[i] = S(cd.clearance[i]);
  const JointVector<S, kMaxJoints> qs = q.cast<S>(), qds = qd.cast<S>();
  // Link states for placing obstacles (double, from the S inputs).
  WireModel<double, kMaxJoints> w;
  ASSERT_EQ(wire_model(cd, qs.template cast<double>().eval(), qds.template cast<double>().eval(), w), Status::Ok);
  LinkState<double> links[kMaxJoints + 1];
  std::size_t nl = 0;
  ASSERT_EQ(link_states(w, links, nl), Status::Ok);

  // Obstacles near random link points.
  const double pick = U(rng);
  const int n_obs = pick < 0.7 ? 1 + int(rng() % 8) : (pick < 0.95 ? 9 + int(rng() % 32)
                                                                   : 41 + int(rng() % 160));
  Obs obs[200];
  ObstacleSet<S> set(gjk_touch_tolerance<S>());
  const double margin_scale = U(rng) < 0.3 ? 0.05 : 0.0;
  const unsigned n_kinds = U(rng) < 0.5 ? 3u : 5u;  // half the scenes: the swept kinds only
  for (int j = 0; j < n_obs; ++j) {
    Obs& o = obs[j];
    o.kind = int(rng() % n_kinds);
    const LinkState<double>& l = links[rng() % nl];
    Vec3<double> dir = 2.0 * dz::test::draw3<Vec3<double>>(U, rng) - Vec3<double>(1, 1, 1);
    dir = dir.norm() > 0 ? Vec3<double>(dir / dir.norm()) : Vec3<double>(1, 0, 0);
    const double s_a = -0.2 + 1.4 * U(rng);  // one draw per statement (docs/numerics.md)
    const double t_a = 0.1 + 1.4 * U(rng);
    o.a = l.r(s_a) + t_a * dir;
    o.b = o.a;
    o.r = 0;
    o.margin = margin_scale * U(rng);
    if (o.kind == 1) o.r = 0.2 * U(rng);
    if (o.kind == 2 || o.kind == 3) {
      o.b = o.a + 0.4 * (2.0 * dz::test::draw3<Vec3<double>>(U, rng) - Vec3<double>(1, 1, 1));
      o.r = o.kind == 2 ? 0.15 * U(rng) : 0.0;
    }
    o.c = o.kind == 3 ? Vec3<double>(o.a + 0.4 * (2.0 * dz::test::draw3<Vec3<double>>(U, rng) -
                                                  Vec3<double>(1, 1, 1)))
                      : o.a;
    if (o.kind == 4) {  // oriented box: random rotation, half extents 1-16 cm
      Vec3<double> ax = 2.0 * dz::test::draw3<Vec3<double>>(U, rng) - Vec3<double>(1, 1, 1);
      ax = ax.norm() > 0 ? Vec3<double>(ax / ax.norm()) : Vec3<double>(0, 0, 1);
      const double ang = 2 * kPi * U(rng);
      const Eigen::Matrix3d R = Eigen::AngleAxisd(ang, ax).toRotationMatrix();
      for (int i = 0; i < 3; ++i) {
        o.u[i] = R.col(i);
        o.h[i] = 0.01 + 0.15 * U(rng);
      }
    }
    // Round-trip through S so the check sees exactly the search's obstacle (the box corners of a
    // float search are rounded by <= 1e-7 m, far inside the float slack of 2e-5 m).
    o.a = o.a.cast<S>().template cast<double>();
    o.b = o.b.cast<S>().template cast<double>();
    o.c = o.c.cast<S>().template cast<double>();
    o.r = double(S(o.r));
    o.margin = double(S(o.margin));
    Status as = Status::Ok;
    if (o.kind == 0) as = set.add_point(o.a.cast<S>(), S(o.margin));
    if (o.kind == 1) as = set.add_sphere(o.a.cast<S>(), S(o.r), S(o.margin));
    if (o.kind == 2) as = set.add_capsule(o.a.cast<S>(), o.b.cast<S>(), S(o.r), S(o.margin));
    if (o.kind == 3)
      as = set.add_triangle(o.a.cast<S>(), o.b.cast<S>(), o.c.cast<S>(), S(o.margin));
    if (o.kind == 4) {
      Vec3<double> cv[8];
      (void)core_vertices(o, cv);
      Vec3<S> vs[10];
      for (int k = 0; k < 8; ++k) vs[k] = cv[k].cast<S>();
      vs[8] = o.a.cast<S>();                                     // interior, not extreme
      vs[9] = (0.5 * (o.a + cv[(j * 3) % 8])).cast<S>();         // interior, not extreme
      as = set.add_convex(vs, 10, S(o.margin));
    }
    ASSERT_EQ(as, Status::Ok);
  }
  SearchConfig<S> cfg;
  const double mpick = U(rng);
  cfg.method = ZoneMethod::Analytic;
  if (n_obs <= 12 && mpick < 0.12) cfg.method = ZoneMethod::Exact;
  if (n_obs <= 12 && mpick > 0.88) cfg.method = ZoneMethod::Sampled;
  cfg.tolerance = U(rng) < 0.5 ? S(1e-3) : S(1e-2);
  cfg.compute_separation = false;
  if (U(rng) < 0.5) {
    cfg.braking.mode = BrakingPolicy<S>::Constant;
    cfg.braking.Tb = S(0.05 + 0.45 * U(rng));
    cfg.braking.Tr = U(rng) < 0.5 ? S(0) : S(0.1 * U(rng));  // reaction time counts here too
  } else {
    cfg.braking.mode = BrakingPolicy<S>::Adaptive;
    cfg.braking.Tr = S(0.1 * U(rng));
    cfg.braking.n_joints = cs.n_joints;
    for (std::size_t i = 0; i < cs.n_joints; ++i) cfg.braking.qdd_max[i] = cs.qdd_max[i];
  }
  const DeltaResult<S> r = delta_search(cs, qs, qds, set, cfg);
  ++st.scenarios;
  if (r.status != Status::Ok) { ++st.errors; return; }
#ifndef DZ_SAFETY_PROP_MUTATE
#define DZ_SAFETY_PROP_MUTATE 1.0  // > 1 only to prove the check can fail (not in CI)
#endif
  const double delta = std::fmin(1.0, double(r.delta) * DZ_SAFETY_PROP_MUTATE);
  if (delta <= 0) ++st.zero; else if (delta >= 1) ++st.one; else ++st.constrained;
  if (delta > 0 && delta < 1) {
    ++st.method_constrained[int(cfg.method)];
    for (int j = 0; j < n_obs; ++j) ++st.kind_constrained[obs[j].kind];
  }

  // Braking time at delta, in double from the S policy.
  BrakingPolicy<double> bp;
  bp.mode = cfg.braking.mode == BrakingPolicy<S>::Constant ? BrakingPolicy<double>::Constant
                                                           : BrakingPolicy<double>::Adaptive;
  bp.Tb = double(cfg.braking.Tb);
  bp.Tr = double(cfg.braking.Tr);
  bp.n_joints = cfg.braking.n_joints;
  for (std::size_t i = 0; i < kMaxJoints; ++i) bp.qdd_max[i] = double(cfg.braking.qdd_max[i]);
  const JointVector<double, kMaxJoints> qdd = qds.template cast<double>();
  // The zone time T(delta) = T_r + T_b(delta) computed here, not by the code under test
  // (docs/braking-and-margins.md): Constant T_r + T_b; Adaptive T_r + delta max_i |qd_i|/qdd_i.
  BrakingLaw<double> law;
  law.c0 = bp.Tr + (bp.mode == BrakingPolicy<double>::Constant ? bp.Tb : 0.0);
  law.c1 = 0.0;
  if (bp.mode == BrakingPolicy<double>::Adaptive)
    for (std::size_t i = 0; i < cd.n_joints; ++i)
      law.c1 = std::fmax(law.c1, std::fabs(qdd[Eigen::Index(i)]) / bp.qdd_max[i]);
  const double slack = std::is_same<S, float>::value ? 2e-5 : 1e-9;
  double clear_d[kMaxJoints + 1];
  for (std::size_t i = 0; i <= kMaxJoints; ++i) clear_d[i] = double(cs.clearance[i]);
  check_delta(links, nl, clear_d, obs, n_obs, law, delta, slack, st.checks, st.violations,
              st.worst, st.kind_violations);
  // The closed form (points and spheres only) must satisfy the same property, and the search
  // must never exceed its upper end (double only: the oracle is the double reference).
  bool other_kind = false;
  for (int j = 0; j < n_obs; ++j) other_kind = other_kind || obs[j].kind >= 2;
  if (std::is_same<S, double>::value && !other_kind) {
    Vec3<double> pts[200];
    Sphere<double> sph[200];
    std::size_t np = 0, ns = 0;
    for (int j = 0; j < n_obs; ++j) {
      const double R = obs[j].r + obs[j].margin;
      if (R == 0) pts[np++] = obs[j].a; else sph[ns++] = Sphere<double>{obs[j].a, R};
    }
    const ClosedFormResult<double> cf =
        closed_form_delta(links, nl, clear_d, ClosedFormObstacles<double>{pts, np, sph, ns}, law);
    ++st.cf_scenarios;
    if (cf.status != Status::Ok) { ++st.errors; return; }
    if (double(r.delta) > cf.delta_upper + 1e-9) ++st.cf_exceeded;
    check_delta(links, nl, clear_d, obs, n_obs, law, cf.delta, slack, st.cf_checks,
                st.cf_violations, st.worst);
  }
}

inline void run_shard(unsigned seed, int n_double, int n_float) {
  std::mt19937 rng(seed);
  ShardStats sd, sf;
  for (int i = 0; i < n_double; ++i) run_scenario<double>(rng, sd);
  for (int i = 0; i < n_float; ++i) run_scenario<float>(rng, sf);
  for (int k = 0; k < 2; ++k) {
    const ShardStats& s = k == 0 ? sd : sf;
    std::printf("%s: scenarios %ld (constrained %ld, delta=0 %ld, delta=1 %ld, errors %ld), "
                "checks %ld, violations %ld, worst margin %.3g m\n",
                k == 0 ? "double" : "float", s.scenarios, s.constrained, s.zero, s.one, s.errors,
                s.checks, s.violations, s.worst);
    if (k == 0) {
      std::printf("closed form: scenarios %ld, checks %ld, violations %ld, search above its "
                  "upper end %ld\n", s.cf_scenarios, s.cf_checks, s.cf_violations, s.cf_exceeded);
      EXPECT_EQ(s.cf_violations, 0);
      EXPECT_EQ(s.cf_exceeded, 0);
      EXPECT_GT(s.cf_scenarios, s.scenarios / 20);
    }
    EXPECT_EQ(s.violations, 0);
    EXPECT_EQ(s.errors, 0);
    EXPECT_GT(s.constrained, s.scenarios / 10);  // not vacuous
    std::printf("constrained per method (analytic, sampled, exact): %ld %ld %ld; obstacles per "
                "kind (point, sphere, capsule, triangle, polytope): %ld %ld %ld %ld %ld\n",
                s.method_constrained[0], s.method_constrained[1], s.method_constrained[2],
                s.kind_constrained[0], s.kind_constrained[1], s.kind_constrained[2],
                s.kind_constrained[3], s.kind_constrained[4]);
    std::printf("violations per kind: %ld %ld %ld %ld %ld\n", s.kind_violations[0],
                s.kind_violations[1], s.kind_violations[2], s.kind_violations[3],
                s.kind_violations[4]);
    for (long m : s.method_constrained) EXPECT_GT(m, s.scenarios / 100);  // every method ran
    for (long m : s.kind_constrained) EXPECT_GT(m, s.scenarios / 100);    // every obstacle kind
  }
}

}  // namespace dz_safety_prop
