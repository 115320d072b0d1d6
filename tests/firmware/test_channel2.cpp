// Channel 2 (firmware/channel2): the sphere cover contains every inflated shape; channel 2's
// delta and the decided output keep the EXACT zone clear (independent sampled oracle); the
// decision table row by row; the diverse FK agrees with the core's and catches a corrupted model.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "firmware/channel2/channel2.hpp"
#include "fw_test_scene.hpp"
#include "safety/search/validated_search.hpp"

namespace dz::fw {
namespace {

using JV = JointVector<double, kMaxJoints>;

// A point of the inflated shape: a point of the shape plus an offset of length <= margin.
template <class S>
Vec3<double> point_in_inflated(std::mt19937& rng, const HumanShape<S>& h, double margin) {
  std::uniform_real_distribution<double> U(0, 1), N(-1, 1);
  Vec3<double> p;
  if (h.kind == HumanShapeKind::Polytope) {
    double w[kFwMaxPolytopeVertices], sum = 0;
    for (std::size_t i = 0; i < h.n_vertices; ++i) sum += (w[i] = -std::log(1 - U(rng)));
    p.setZero();
    for (std::size_t i = 0; i < h.n_vertices; ++i) p += (w[i] / sum) * h.v[i].template cast<double>();
  } else {
    p = h.a.template cast<double>() + U(rng) * (h.b - h.a).template cast<double>();
  }
  Vec3<double> d(N(rng), N(rng), N(rng));
  const double reach = double(h.r) + margin;
  // On the boundary half of the time (the worst case), inside otherwise.
  const double len = (U(rng) < 0.5 ? 1.0 : U(rng)) * reach;
  if (d.norm() > 0) p += len * d.normalized();
  return p;
}

template <class S>
void cover_contains(double tol) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> M(0.0, 0.9);
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    HumanShape<S> shapes[4];
    for (auto& s : shapes) s = test::random_shape<S>(rng, Vec3<double>(0.5, 0, 0.5), 0.5);
    const double margin = M(rng);
    SphereCover<S> cover;
    ASSERT_EQ(build_cover(shapes, 4, S(margin), cover), Status::Ok);
    for (const auto& h : shapes) {
      for (int k = 0; k < 50; ++k) {
        const Vec3<double> p = point_in_inflated(rng, h, margin);
        double best = 1e9;
        for (std::size_t i = 0; i < cover.n; ++i)
          best = std::min(best, (p - cover.s[i].c.template cast<double>()).norm() - double(cover.s[i].r));
        ASSERT_LE(best, tol) << "trial " << trial << " kind " << int(h.kind);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 400 * 4 * 50);
}

TEST(Channel2Cover, ContainsEveryInflatedShapeDouble) { cover_contains<double>(1e-12); }
TEST(Channel2Cover, ContainsEveryInflatedShapeFloat) { cover_contains<float>(2e-6); }

TEST(Channel2Cover, CapsuleSpheresStickOutByAtMostThePythagoreanBound) {
  HumanShape<double> h;
  h.kind = HumanShapeKind::Capsule;
  h.a = Vec3<double>(0, 0, 0);
  h.b = Vec3<double>(0.4, 0, 0);
  h.r = 0.1;
  SphereCover<double> c;
  ASSERT_EQ(build_cover(&h, 1, 0.1, c), Status::Ok);
  // R = 0.2, L = 0.4: ceil(4 * 0.4 / 0.2) + 1 = 9 centres, h = 0.05, radius sqrt(0.04 + 0.000625).
  ASSERT_EQ(c.n, 9u);
  EXPECT_NEAR(c.s[0].r, std::sqrt(0.04 + 0.000625), 1e-12);
  EXPECT_LE(c.s[0].r, 0.2 * 1.0078);
}

TEST(Channel2Cover, RefusesBadInput) {
  HumanShape<double> h;
  SphereCover<double> c;
  h.r = std::nan("");
  EXPECT_EQ(build_cover(&h, 1, 0.1, c), Status::NonFinite);
  h.r = -0.1;
  EXPECT_EQ(build_cover(&h, 1, 0.1, c), Status::OutOfRange);
  h.r = 0.1;
  EXPECT_EQ(build_cover(&h, 1, -0.1, c), Status::OutOfRange);
  h.kind = HumanShapeKind::Polytope;
  h.n_vertices = 0;
  EXPECT_EQ(build_cover(&h, 1, 0.1, c), Status::InvalidArgument);
  h.kind = static_cast<HumanShapeKind>(9);
  EXPECT_EQ(build_cover(&h, 1, 0.1, c), Status::InvalidArgument);
  EXPECT_EQ(build_cover(&h, kFwMaxHumanShapes + 1, 0.1, c), Status::CapacityExceeded);
  EXPECT_EQ(c.n, 0u);
}

// Whenever channel 2 confirms (and whatever it outputs), the exact zone is clear.
template <class S>
void output_keeps_exact_zone_clear(typename BrakingPolicy<S>::Mode mode, double tol) {
  const auto chain = test::ur5e<S>();
  const SafetyParams<S> params = test::strict_params<S>(mode);
  ASSERT_TRUE(params.valid());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1, 1), M(0.0, 0.6);
  int confirmed = 0, limited = 0, disagree = 0, positive = 0, pruned = 0, checked_early = 0,
      mid_confirmed = 0;
  static ObstacleSet<S> set;
  for (int trial = 0; trial < 300; ++trial) {
    JointVector<S, kMaxJoints> q = JointVector<S, kMaxJoints>::Zero(), qd = q;
    for (std::size_t i = 0; i < chain.n_joints; ++i) {
      q[Eigen::Index(i)] = S(2.5 * U(rng));
      qd[Eigen::Index(i)] = S(double(chain.qd_max[i]) * 0.8 * U(rng));
    }
    WireModel<S, kMaxJoints> w;
    ASSERT_EQ(wire_model(chain, q, qd, w), Status::Ok);
    const Vec3<double> near = w.origin[std::size_t(trial) % w.n_frames].template cast<double>();
    HumanShape<S> shapes[3];
    for (auto& s : shapes) s = test::random_shape<S>(rng, near, 1.2);
    const double margin = M(rng);
    SphereCover<S> cover;
    ASSERT_EQ(build_cover(shapes, 3, S(margin), cover), Status::Ok);
    // Channel 1 on the same inflated shapes.
    set.clear();
    for (const auto& h : shapes) {
      if (h.kind == HumanShapeKind::Polytope) ASSERT_EQ(set.add_convex(h.v, h.n_vertices, S(margin) + h.r), Status::Ok);
      else ASSERT_EQ(set.add_capsule(h.a, h.b, h.r, S(margin)), Status::Ok);
    }
    SearchConfig<S> sc;
    sc.compute_separation = false;
    const DeltaResult<S> d1 = delta_search(chain, q, qd, set, params, sc);
    ASSERT_EQ(d1.status, Status::Ok);
    static SphereCover<S> scratch;
    const C2Outcome<S> o = channel2_check(chain, q, qd, w, cover, params, d1.delta, Channel2Config<S>{}, scratch);
    // Channel 2 checks delta1 (pruned at delta1, refinement stopped once a sphere cannot hold
    // delta below delta1): the verdict and the output are those of the full closed form over the
    // whole cover (no pruning, every sphere refined: delta_stop = +inf), and its value is exact
    // below delta1 and >= delta1 otherwise.
    const ClosedFormResult<S> full =
        channel2_delta(chain, q, qd, cover, params, std::numeric_limits<S>::infinity());
    ASSERT_EQ(full.status, Status::Ok);
    S fk_err = S(0);
    const Status fk = fk_cross_check(chain, q.data(), w, Channel2Config<S>{}.fk_tol, fk_err);
    const C2Outcome<S> of = channel2_decide(d1.delta, full, fk, fk_err, Channel2Config<S>{});
    EXPECT_EQ(o.verdict, of.verdict) << "trial " << trial;
    EXPECT_EQ(o.delta_out, of.delta_out) << "trial " << trial;
    if (full.delta < d1.delta) {
      EXPECT_EQ(o.delta2_lo, full.delta) << "trial " << trial;
    } else {
      EXPECT_GE(o.delta2_lo, d1.delta) << "trial " << trial;
      EXPECT_LE(o.delta2_lo, full.delta) << "trial " << trial;  // a lower bound of the full value
    }
    // The default delta_stop = 1 changes nothing: bit-identical to the fully refined value.
    const ClosedFormResult<S> dflt = channel2_delta(chain, q, qd, cover, params);
    EXPECT_EQ(dflt.delta, full.delta) << "trial " << trial;
    EXPECT_EQ(dflt.delta_upper, full.delta_upper) << "trial " << trial;
    pruned += scratch.n < cover.n;
    checked_early += full.delta >= d1.delta && o.delta2_lo < full.delta;
    mid_confirmed += o.verdict == C2Verdict::Confirmed && d1.delta > 0 && d1.delta < 1;
    ASSERT_NE(o.verdict, C2Verdict::Fault);
    confirmed += o.verdict == C2Verdict::Confirmed;
    limited += o.verdict == C2Verdict::Limited;
    disagree += o.verdict == C2Verdict::Disagree;
    EXPECT_LE(o.delta_out, d1.delta);
    EXPECT_LE(o.delta_out, o.delta2_lo);
    if (o.delta2_lo > 0) {
      ++positive;
      EXPECT_GE(test::exact_zone_gap(chain, q, qd, params.braking(), double(o.delta2_lo), shapes, 3, margin), -tol)
          << "trial " << trial << " delta2 " << double(o.delta2_lo);
    }
    if (o.delta_out > 0) {
      EXPECT_GE(test::exact_zone_gap(chain, q, qd, params.braking(), double(o.delta_out), shapes, 3, margin), -tol)
          << "trial " << trial;
    }
  }
  std::printf("channel 2 verdicts over 300 scenes: confirmed %d, limited %d, disagree %d; delta2 > 0 in %d; "
              "spheres pruned in %d; value stopped early at delta1 in %d; confirmed with 0 < delta1 < 1 in %d\n",
              confirmed, limited, disagree, positive, pruned, checked_early, mid_confirmed);
  EXPECT_GT(pruned, 30);  // the pruning is exercised
  EXPECT_GT(mid_confirmed, 5);  // the check at delta1 is exercised where it matters
  EXPECT_GT(checked_early, 4);   // and it does stop early (the value differs from the full one)
  EXPECT_GT(positive, 100);  // the oracle is exercised on moving, unblocked scenes
  EXPECT_GT(confirmed + limited, 200);
}

TEST(Channel2Safety, OutputKeepsExactZoneClearConstantDouble) {
  output_keeps_exact_zone_clear<double>(BrakingPolicy<double>::Constant, 1e-9);
}
TEST(Channel2Safety, OutputKeepsExactZoneClearAdaptiveDouble) {
  output_keeps_exact_zone_clear<double>(BrakingPolicy<double>::Adaptive, 1e-9);
}
TEST(Channel2Safety, OutputKeepsExactZoneClearConstantFloat) {
  output_keeps_exact_zone_clear<float>(BrakingPolicy<float>::Constant, 1e-5);
}

TEST(Channel2Decide, EveryRowOfTheTable) {
  Channel2Config<double> cfg;
  cfg.agree_band = 0.1;
  ClosedFormResult<double> c2;
  c2.status = Status::Ok;
  c2.delta = 0.5;
  c2.delta_upper = 0.5;
  auto d = [&](double d1, Status fk = Status::Ok) { return channel2_decide(d1, c2, fk, 0.0, cfg); };
  EXPECT_EQ(d(0.4).verdict, C2Verdict::Confirmed);
  EXPECT_EQ(d(0.4).delta_out, 0.4);
  EXPECT_EQ(d(0.5).verdict, C2Verdict::Confirmed);
  EXPECT_EQ(d(0.55).verdict, C2Verdict::Limited);
  EXPECT_EQ(d(0.55).delta_out, 0.5);
  EXPECT_EQ(d(0.61).verdict, C2Verdict::Disagree);
  EXPECT_EQ(d(0.61).delta_out, 0.0);
  EXPECT_EQ(d(0.4, Status::InternalMismatch).verdict, C2Verdict::Disagree);
  EXPECT_EQ(d(0.4, Status::InternalMismatch).delta_out, 0.0);
  EXPECT_EQ(d(std::nan("")).verdict, C2Verdict::Fault);
  EXPECT_EQ(d(1.5).verdict, C2Verdict::Fault);
  c2.status = Status::OutOfRange;
  EXPECT_EQ(d(0.4).verdict, C2Verdict::Fault);
  EXPECT_EQ(d(0.4).delta_out, 0.0);
  c2.status = Status::Ok;
  c2.delta = std::nan("");
  EXPECT_EQ(d(0.4).verdict, C2Verdict::Fault);
}

template <class S>
void fk_agrees(double tol) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  for (Preset p : {Preset::ComauSmartSix, Preset::Ur5e, Preset::Ur10e, Preset::FrankaPanda, Preset::KukaIiwa14}) {
    DhChain<S, kMaxJoints> c;
    ASSERT_EQ(make_preset(p, c), Status::Ok);
    for (int t = 0; t < 200; ++t) {
      JointVector<S, kMaxJoints> q = JointVector<S, kMaxJoints>::Zero(), qd = q;
      for (std::size_t i = 0; i < c.n_joints; ++i)
        q[Eigen::Index(i)] = S(double(c.q_min[i]) + double(c.q_max[i] - c.q_min[i]) * 0.5 * (1 + U(rng)));
      WireModel<S, kMaxJoints> w;
      ASSERT_EQ(wire_model(c, q, qd, w), Status::Ok);
      S err = 0;
      ASSERT_EQ(fk_cross_check(c, q.data(), w, S(tol), err), Status::Ok) << preset_name(p) << " err " << double(err);
      // A corrupted origin (a flipped bit in the model) is caught.
      WireModel<S, kMaxJoints> bad = w;
      bad.origin[w.n_frames - 1].x() += S(10 * tol);
      EXPECT_EQ(fk_cross_check(c, q.data(), bad, S(tol), err), Status::InternalMismatch);
      bad = w;
      bad.origin[1].z() = std::numeric_limits<S>::quiet_NaN();
      EXPECT_EQ(fk_cross_check(c, q.data(), bad, S(tol), err), Status::InternalMismatch);
    }
  }
}

TEST(Channel2Fk, AgreesWithTheCoreOnEveryPresetDouble) { fk_agrees<double>(1e-12); }
TEST(Channel2Fk, AgreesWithTheCoreOnEveryPresetFloat) { fk_agrees<float>(1e-4); }

}  // namespace
}  // namespace dz::fw
