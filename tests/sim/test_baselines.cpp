// Baselines of the simulation study (sim/baselines): Zanchettin's closed form against a brute-force
// scan of its LP over delta, the zone inclusions DZ_p in DZ_Z, the referee bounds, Costanzo's map.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "safety/kinematics/presets.hpp"
#include "safety/kinematics/wire_model.hpp"
#include "safety/search/closed_form.hpp"
#include "sim/baselines/baselines.hpp"
#include "sim/baselines/limiting_pair.hpp"
#include "sim/baselines/triangle_baselines.hpp"

namespace dz::sim {
namespace {

struct Rig {
  Chain chain;
  std::mt19937_64 g{2823};
  std::uniform_real_distribution<double> u{0.0, 1.0};
  Rig() { EXPECT_EQ(make_preset(Preset::ComauSmartSix, chain), Status::Ok); }
  void state(JV& q, JV& qd) {
    q.setZero();
    qd.setZero();
    for (std::size_t j = 0; j < chain.n_joints; ++j) {
      const Eigen::Index k = Eigen::Index(j);
      q[k] = chain.q_min[j] + (chain.q_max[j] - chain.q_min[j]) * u(g);
      qd[k] = chain.qd_max[j] * (2 * u(g) - 1);
    }
  }
  V3 point() { return V3(3.2 * u(g) - 1.6, 3.2 * u(g) - 1.6, 2.0 * u(g)); }
  std::size_t links(const JV& q, const JV& qd, LinkState<double> (&l)[kMaxJoints + 1]) {
    WireModel<double, kMaxJoints> w;
    std::size_t nl = 0;
    EXPECT_EQ(wire_model(chain, q, qd, w), Status::Ok);
    EXPECT_EQ(link_states(w, l, nl), Status::Ok);
    return nl;
  }
};

// Eq. 8 as the LP it is: maximise delta s.t. delta T_b E_i qd_n <= f_i, by scanning delta.
double zanchettin_scan(const LinkState<double>& l, const V3& p, double Tb) {
  double d2 = 1e300;
  for (int k = 0; k <= 20000; ++k) {  // distance to the segment, brute force
    const double s = k / 20000.0;
    d2 = std::min(d2, (p - l.r(s)).squaredNorm());
  }
  const double e1 = (p - l.r_a).dot(l.v_a), e2 = (p - l.r_a).dot(l.v_b) - (l.r_b - l.r_a).dot(l.v_a);
  double best = 0;
  for (int k = 0; k <= 100000; ++k) {
    const double delta = k / 100000.0;
    if (delta * Tb * e1 <= d2 && delta * Tb * e2 <= d2) best = delta;
  }
  return best;
}

TEST(Baselines, ZanchettinClosedFormMatchesLpScan) {
  Rig r;
  int active = 0;
  for (int it = 0; it < 60; ++it) {
    JV q, qd;
    r.state(q, qd);
    LinkState<double> l[kMaxJoints + 1];
    const std::size_t nl = r.links(q, qd, l);
    for (std::size_t i = 1; i < nl; ++i) {
      // Points near the link so the constraint is active often.
      const V3 p = l[i].r(r.u(r.g)) + 0.3 * (r.point() - V3(0, 0, 1)) / 1.6;
      const double cf = zanchettin_link_delta(l[i], p, 0.2823);
      const double scan = zanchettin_scan(l[i], p, 0.2823);
      EXPECT_NEAR(cf, scan, 2e-5) << "state " << it << " link " << i;
      if (cf > 0 && cf < 1) ++active;
    }
  }
  EXPECT_GT(active, 30);  // the comparison exercised the active constraints
}

TEST(Baselines, ZoneInclusionAndRefereeBounds) {
  Rig r;
  BaselineParams prm;
  int inside_p = 0, inside_z_only = 0, scaled = 0;
  for (int it = 0; it < 200; ++it) {
    JV q, qd;
    r.state(q, qd);
    std::vector<V3> pts;
    for (int k = 0; k < 20; ++k) pts.push_back(r.point());
    const BaselineResult ref = referee_delta(Method::P, r.chain, q, qd, pts, prm);
    const BaselineResult refa = referee_delta(Method::PA, r.chain, q, qd, pts, prm);
    ASSERT_EQ(ref.status, Status::Ok);
    ASSERT_EQ(refa.status, Status::Ok);
    const BaselineResult p = method_delta(Method::P, r.chain, q, qd, pts, prm);
    const BaselineResult pa = method_delta(Method::PA, r.chain, q, qd, pts, prm);
    const BaselineResult z = method_delta(Method::Z, r.chain, q, qd, pts, prm);
    const BaselineResult c = method_delta(Method::C, r.chain, q, qd, pts, prm);
    ASSERT_EQ(p.status, Status::Ok);
    ASSERT_EQ(pa.status, Status::Ok);
    ASSERT_EQ(z.status, Status::Ok);
    ASSERT_EQ(c.status, Status::Ok);
    EXPECT_LE(p.delta, ref.delta * (1 + kRefereeSlack) + kRefereeSlack);
    EXPECT_LE(pa.delta, refa.delta * (1 + kRefereeSlack) + kRefereeSlack);
    EXPECT_LE(z.delta, ref.delta * (1 + kRefereeSlack) + kRefereeSlack);  // eq. 8 is sufficient
    EXPECT_GE(p.delta, z.delta - prm.tolerance);  // ours is the less conservative of the two
    if (ref.delta < 1) ++scaled;
    LinkState<double> l[kMaxJoints + 1];
    const std::size_t nl = r.links(q, qd, l);
    for (std::size_t i = 0; i < nl; ++i) {
      for (int k = 0; k < 50; ++k) {
        const V3 x = l[i].r(r.u(r.g)) + 0.5 * (r.point() - V3(0, 0, 1)) / 1.6;
        const bool in_p = in_zone_p(l[i], prm.Tb, x), in_z = in_zone_Z(l[i], prm.Tb, x);
        if (in_p) { ++inside_p; EXPECT_TRUE(in_z); }  // DZ_p subset of DZ_Z
        if (in_z && !in_p) ++inside_z_only;
        if (in_z) {  // inside the capsule bound of zanchettin_extent
          EXPECT_LT((x - l[i].r_a).norm(),
                    zanchettin_extent(l[i], prm.Tb) + (l[i].r_b - l[i].r_a).norm() + 1e-12);
        }
      }
    }
  }
  EXPECT_GT(scaled, 20);
  EXPECT_GT(inside_p, 100);
  EXPECT_GT(inside_z_only, 100);
}

// The referee prunes far points before the closed form: the result must equal the core's
// closed_form_delta on all points (constant and adaptive braking), exactly.
TEST(Baselines, RefereePruningIsExact) {
  Rig r;
  BaselineParams prm;
  int limited = 0;
  for (int it = 0; it < 300; ++it) {
    JV q, qd;
    r.state(q, qd);
    std::vector<V3> pts;
    for (int k = 0; k < 40; ++k) pts.push_back(r.point());
    for (Method m : {Method::P, Method::PA}) {
      BrakingPolicy<double> b;
      b.Tb = prm.Tb;
      if (m == Method::PA) {
        b.mode = BrakingPolicy<double>::Adaptive;
        b.n_joints = r.chain.n_joints;
        for (std::size_t i = 0; i < r.chain.n_joints; ++i) b.qdd_max[i] = prm.qdd_max[i];
      }
      ClosedFormObstacles<double> obs;
      obs.points = pts.data();
      obs.n_points = pts.size();
      const ClosedFormResult<double> full = closed_form_delta(r.chain, q, qd, obs, b);
      const BaselineResult ref = referee_delta(m, r.chain, q, qd, pts, prm);
      ASSERT_EQ(full.status, Status::Ok);
      ASSERT_EQ(ref.status, Status::Ok);
      EXPECT_EQ(ref.delta, full.delta) << it;
      if (full.delta < 1) ++limited;
    }
  }
  EXPECT_GT(limited, 100);
}

// Any number of points: the referee's chunks of kMaxShapes give the min over the parts.
TEST(Baselines, RefereeAcceptsMoreThanOneChunk) {
  Rig r;
  BaselineParams prm;
  int limited = 0;
  for (int it = 0; it < 20; ++it) {
    JV q, qd;
    r.state(q, qd);
    std::vector<V3> all, part[3];
    for (int k = 0; k < 3 * int(kMaxShapes); ++k) {
      all.push_back(r.point());
      part[k % 3].push_back(all.back());
    }
    const BaselineResult ref = referee_delta(Method::P, r.chain, q, qd, all, prm);
    ASSERT_EQ(ref.status, Status::Ok);
    double expect = 1;
    for (const auto& p : part) expect = std::min(expect, referee_delta(Method::P, r.chain, q, qd, p, prm).delta);
    EXPECT_EQ(ref.delta, expect) << it;
    limited += ref.delta < 1 ? 1 : 0;
  }
  EXPECT_GT(limited, 10);
}

// limiting_pair (the Part III analysis): its exact delta* is the core's closed form, method Z's
// delta is at most the pair's, and for the pair delta_Z / delta* = distance factor x speed factor.
TEST(LimitingPair, MatchesTheCoreAndTheFactorsMultiply) {
  Rig r;
  BaselineParams prm;
  int active = 0;
  for (int it = 0; it < 300; ++it) {
    JV q, qd;
    r.state(q, qd);
    LinkState<double> l[kMaxJoints + 1];
    const std::size_t nl = r.links(q, qd, l);
    std::vector<V3> pts;
    for (std::size_t k = 0; k < 30; ++k)  // points near a random link, so the constraints are active
      pts.push_back(l[1 + k % (nl - 1)].r(r.u(r.g)) + 0.4 * (r.point() - V3(0, 0, 1)) / 1.6);
    const LimitingPair lp = limiting_pair(r.chain, q, qd, pts, prm.Tb);
    ASSERT_EQ(lp.status, Status::Ok);
    const BaselineResult ref = referee_delta(Method::P, r.chain, q, qd, pts, prm);
    const BaselineResult z = method_delta(Method::Z, r.chain, q, qd, pts, prm);
    EXPECT_NEAR(lp.delta_exact, ref.delta, 1e-9 * (1 + ref.delta)) << it;
    if (!(lp.delta_exact > 0 && lp.delta_exact < 1)) continue;
    ++active;
    const PairRatio& pr = lp.pair;
    EXPECT_NEAR(pr.delta_Z, pr.delta_exact * pr.dist_factor * pr.speed_factor, 1e-9) << it;
    EXPECT_LE(pr.dist_factor, 1 + 1e-12);
    EXPECT_LE(pr.speed_factor, 1 + 1e-12);
    EXPECT_LE(z.delta, pr.delta_Z);  // Z's own delta: the min over all pairs
  }
  EXPECT_GT(active, 100);
}

// The mechanism behind Part III's sweep: joint 1 alone turns an arm whose links lie in one
// vertical plane through the joint-1 axis (q4 = q6 = 0), so every link point moves along the same
// horizontal direction at a speed proportional to its radius rho(s). Eq. 8's speed factor is then
// rho(s*) / rho(end), and for a point close to the link (d << L, d << rho) the distance factor
// is ~1.
TEST(LimitingPair, JointOneSweepLeavesOnlyTheRadiusRatio) {
  Rig r;
  const double Tb = 0.2823;
  int checked = 0, close = 0;
  for (int it = 0; it < 200; ++it) {
    JV q, qd;
    r.state(q, qd);
    q[3] = 0;
    q[5] = 0;
    qd.setZero();
    qd[0] = 2.0;
    LinkState<double> l[kMaxJoints + 1];
    const std::size_t nl = r.links(q, qd, l);
    for (std::size_t i = 1; i < nl; ++i) {
      const double L = (l[i].r_b - l[i].r_a).norm();
      if (L < 0.2) continue;
      // A point 3 cm from the middle of the link, on its moving side.
      const V3 v = l[i].v(0.5);
      if (v.norm() < 1e-6) continue;
      const V3 p = l[i].r(0.5) + 0.03 * v.normalized();
      const PairRatio pr = pair_ratio(l[i], p, Tb);
      ASSERT_GE(pr.s_star, 0.0);
      auto rho = [&](double s) { return l[i].r(s).head<2>().norm(); };
      EXPECT_NEAR(pr.speed_factor, rho(pr.s_star) / rho(double(pr.q_end)), 1e-6) << it << " " << i;
      ++checked;
      // Distance factor ~1 when the point is close compared with the link's length and radius.
      if (std::min(rho(0.0), rho(1.0)) < 0.3) continue;
      EXPECT_GT(pr.dist_factor, 0.99) << it << " " << i;
      ++close;
    }
  }
  EXPECT_GT(checked, 200);
  EXPECT_GT(close, 50);
}

// Segment-triangle distance against a dense sampling of both, and 0 for a crossing segment.
TEST(TriangleBaselines, SegmentTriangleDistance) {
  Rig r;
  for (int it = 0; it < 60; ++it) {
    Triangle t;
    for (auto& v : t.v) v = 0.3 * r.point();
    const V3 a = 0.3 * r.point(), b = 0.3 * r.point();
    double brute = 1e300;
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; i + j <= 40; ++j) {
        const V3 x = t.v[0] + (i / 40.0) * (t.v[1] - t.v[0]) + (j / 40.0) * (t.v[2] - t.v[0]);
        for (int k = 0; k <= 100; ++k) brute = std::min(brute, (a + (k / 100.0) * (b - a) - x).norm());
      }
    const double d = segment_triangle_distance(a, b, t);
    EXPECT_LE(d, brute + 1e-12) << it;          // never above a sampled pair
    EXPECT_GE(d, brute - 0.03) << it;           // and within the sampling resolution
  }
  Triangle t;
  t.v[0] = V3(0, 0, 0); t.v[1] = V3(1, 0, 0); t.v[2] = V3(0, 1, 0);
  EXPECT_EQ(segment_triangle_distance(V3(0.2, 0.2, -1), V3(0.2, 0.2, 1), t), 0.0);
  EXPECT_DOUBLE_EQ(segment_triangle_distance(V3(0.2, 0.2, 0.5), V3(0.3, 0.2, 0.5), t), 0.5);
}

// Z on triangles is sufficient: never above the exact delta* against points sampled on them,
// and never above Z on the triangles' vertices alone.
TEST(TriangleBaselines, ZOnTrianglesIsConservative) {
  Rig r;
  BaselineParams prm;
  int active = 0;
  for (int it = 0; it < 150; ++it) {
    JV q, qd;
    r.state(q, qd);
    LinkState<double> l[kMaxJoints + 1];
    const std::size_t nl = r.links(q, qd, l);
    std::vector<Triangle> tris;
    std::vector<V3> samples, verts;
    for (std::size_t k = 0; k < 6; ++k) {
      Triangle t;
      const V3 c = l[1 + k % (nl - 1)].r(r.u(r.g)) + 0.4 * (r.point() - V3(0, 0, 1)) / 1.6;
      for (auto& v : t.v) v = c + 0.1 * (r.point() - V3(0, 0, 1)) / 1.6;
      tris.push_back(t);
      for (const auto& v : t.v) verts.push_back(v);
      for (int i = 0; i <= 10; ++i)
        for (int j = 0; i + j <= 10; ++j)
          samples.push_back(t.v[0] + (i / 10.0) * (t.v[1] - t.v[0]) + (j / 10.0) * (t.v[2] - t.v[0]));
    }
    const BaselineResult zt = method_delta_triangles(Method::Z, r.chain, q, qd, tris, prm);
    const BaselineResult ct = method_delta_triangles(Method::C, r.chain, q, qd, tris, prm);
    ASSERT_EQ(zt.status, Status::Ok);
    ASSERT_EQ(ct.status, Status::Ok);
    const BaselineResult ref = referee_delta(Method::Z, r.chain, q, qd, samples, prm);
    const BaselineResult zv = method_delta(Method::Z, r.chain, q, qd, verts, prm);
    EXPECT_LE(zt.delta, ref.delta * (1 + kRefereeSlack) + kRefereeSlack) << it;
    EXPECT_LE(zt.delta, zv.delta + 1e-12) << it;
    active += zt.delta < 1 ? 1 : 0;
  }
  EXPECT_GT(active, 50);
  EXPECT_EQ(method_delta_triangles(Method::P, r.chain, JV::Zero(), JV::Zero(), {}, prm).status,
            Status::InvalidArgument);
}

TEST(Baselines, CostanzoMapBreakpoints) {
  EXPECT_EQ(costanzo_map(0.1, 0.2, 2.0), 0.0);
  EXPECT_EQ(costanzo_map(0.2, 0.2, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(costanzo_map(0.3, 0.2, 2.0), 0.5);
  EXPECT_EQ(costanzo_map(0.4, 0.2, 2.0), 1.0);
  EXPECT_EQ(costanzo_map(5.0, 0.0, 2.0), 1.0);  // link at rest
  // C1 at both breakpoints: one-sided slopes vanish.
  EXPECT_LT(costanzo_map(0.2 + 1e-6, 0.2, 2.0) / 1e-6, 1e-3);
  EXPECT_LT((1 - costanzo_map(0.4 - 1e-6, 0.2, 2.0)) / 1e-6, 1e-3);
}

TEST(Baselines, ScaleraCapsuleAndAdaptiveTb) {
  LinkState<double> l;
  l.r_a = V3(0, 0, 0); l.r_b = V3(1, 0, 0); l.v_a = V3(0, 1, 0); l.v_b = V3(0, 2, 0);
  EXPECT_DOUBLE_EQ(scalera_radius(l, 0.2823), 0.5 * 2 * 0.2823);
  EXPECT_TRUE(in_zone_S(l, 0.1, V3(0.5, 0.09, 0)));
  EXPECT_FALSE(in_zone_S(l, 0.1, V3(0.5, 0.11, 0)));
  BaselineParams prm;
  JV qd = JV::Zero();
  qd[0] = 1.3; qd[3] = -7.5;
  EXPECT_DOUBLE_EQ(adaptive_tb(qd, 6, prm), 7.5 / 15.0);
}

}  // namespace
}  // namespace dz::sim
