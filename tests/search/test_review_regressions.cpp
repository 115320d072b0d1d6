// Regression tests of the independent core review (issue "core hardening", section 1): each
// suite failed on the code before its fix.
//   JointDomain.*         q outside the chain's limits / |qd_n| above qd_max reached the search;
//                         float FK lost 5.7e-4 m at q = 1e4 rad (argument rounding of q + theta).
//   StickyObstacleErrors.* a refused add left a valid but incomplete set (delta = 1 over it); a
//                         touch tolerance below GJK's was accepted.
//   SpinningThickLink.*   a thick link spinning about its own segment counted as at rest.
//   WarmStart.*           the documented warm-start contract (identical in double, a few
//                         cells in float, every answer checked against an exact reference).
#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>
#include <memory>
#include <random>

#include "safety/search/closed_form.hpp"
#include "safety/search/validated_search.hpp"
#include "test_delta_search_util.hpp"

namespace {
using namespace dz_test;

constexpr Preset kPresets[] = {Preset::ComauSmartSix, Preset::Ur5e, Preset::Ur10e,
                               Preset::FrankaPanda, Preset::KukaIiwa14};

template <class S>
SearchConfig<S> constant_cfg(ZoneMethod m, NarrowPhase np = NarrowPhase::Gjk) {
  SearchConfig<S> c = config<S>(m);  // constant T_b = 0.2823 s (the paper's Comau value)
  c.narrow = np;
  return c;
}

// Every method and narrow phase of the library entry.
struct MethodCase {
  ZoneMethod m;
  NarrowPhase np;
  bool warm;
  bool exact_per_link;
};
constexpr MethodCase kMethods[] = {
    {ZoneMethod::Analytic, NarrowPhase::Gjk, true, true},
    {ZoneMethod::Analytic, NarrowPhase::Gjk, false, false},
    {ZoneMethod::Analytic, NarrowPhase::ClosedForm, true, true},
    {ZoneMethod::Sampled, NarrowPhase::Gjk, true, true},
    {ZoneMethod::Exact, NarrowPhase::Gjk, true, true},
    {ZoneMethod::Exact, NarrowPhase::ClosedForm, true, false},
};

template <class S>
SearchConfig<S> cfg_of(const MethodCase& mc) {
  SearchConfig<S> c = constant_cfg<S>(mc.m, mc.np);
  c.warm_start = mc.warm;
  c.exact_per_link = mc.exact_per_link;
  return c;
}

// One far point, so that a search that runs returns Ok with delta = 1.
template <class S>
std::unique_ptr<ObstacleSet<S>> far_set() {
  auto set = std::make_unique<ObstacleSet<S>>();
  EXPECT_EQ(set->add_point(Vec3<S>(S(7), S(7), S(7))), Status::Ok);
  return set;
}

template <class S>
ClosedFormObstacles<S> cf_points(const Vec3<S>* p, std::size_t n) {
  ClosedFormObstacles<S> o;
  o.points = p;
  o.n_points = n;
  return o;
}

// ---------------------------------------------------------------------------------------------
// JointDomain
// ---------------------------------------------------------------------------------------------

template <class S>
void expect_out_of_range_everywhere(const Chain<S>& chain, const JV<S>& q, const JV<S>& qd,
                                    const char* what) {
  auto set = far_set<S>();
  for (const MethodCase& mc : kMethods) {
    const DeltaResult<S> r = delta_search(chain, q, qd, *set, cfg_of<S>(mc));
    EXPECT_EQ(r.status, Status::OutOfRange) << what << " method " << int(mc.m);
    EXPECT_EQ(r.delta, S(0)) << what;
  }
  const Vec3<S> p(S(7), S(7), S(7));
  const ClosedFormResult<S> cf =
      closed_form_delta(chain, q, qd, cf_points(&p, 1), constant_cfg<S>(ZoneMethod::Analytic).braking);
  EXPECT_EQ(cf.status, Status::OutOfRange) << what << " closed form";
  EXPECT_EQ(cf.delta, S(0)) << what;
}

template <class S>
void joint_limits_case() {
  std::mt19937 rng(11);
  int checked = 0;
  for (Preset p : kPresets) {
    Chain<S> chain;
    ASSERT_EQ(make_preset(p, chain), Status::Ok);
    for (std::size_t j = 0; j < chain.n_joints; ++j) {
      JV<S> q = JV<S>::Zero(), qd = JV<S>::Zero();
      for (std::size_t k = 0; k < chain.n_joints; ++k) {
        const Eigen::Index e = Eigen::Index(k);
        q[e] = S(0.5) * (chain.q_min[k] + chain.q_max[k]);
        qd[e] = S(0.3) * chain.qd_max[k];
      }
      const Eigen::Index e = Eigen::Index(j);
      // At the limits: accepted (the limits are inclusive).
      JV<S> qa = q;
      qa[e] = chain.q_max[j];
      JV<S> qda = qd;
      qda[e] = -chain.qd_max[j];
      auto set = far_set<S>();
      const DeltaResult<S> ok = delta_search(chain, qa, qda, *set, constant_cfg<S>(ZoneMethod::Analytic));
      EXPECT_EQ(ok.status, Status::Ok) << preset_name(p) << " joint " << j;
      // One representable step beyond each limit, and far beyond.
      JV<S> qb = q;
      qb[e] = std::nextafter(chain.q_max[j], S(1e9));
      expect_out_of_range_everywhere(chain, qb, qd, "q above q_max");
      qb[e] = std::nextafter(chain.q_min[j], S(-1e9));
      expect_out_of_range_everywhere(chain, qb, qd, "q below q_min");
      qb[e] = chain.q_max[j] + S(2) * S(preset_detail::kPi) * S(1000);  // the same angle mod 2 pi, far away
      expect_out_of_range_everywhere(chain, qb, qd, "q far above q_max");
      JV<S> qdb = qd;
      qdb[e] = std::nextafter(chain.qd_max[j], S(1e9));
      expect_out_of_range_everywhere(chain, q, qdb, "qd_n above qd_max");
      qdb[e] = -std::nextafter(chain.qd_max[j], S(1e9));
      expect_out_of_range_everywhere(chain, q, qdb, "qd_n below -qd_max");
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6 + 6 + 6 + 7 + 7);
}

TEST(JointDomain, OutsideLimitsIsOutOfRangeDouble) { joint_limits_case<double>(); }
TEST(JointDomain, OutsideLimitsIsOutOfRangeFloat) { joint_limits_case<float>(); }

// The review's example: Comau, float, q2 = 10000.25 rad.
TEST(JointDomain, ReviewExampleComauFloatHugeQ2) {
  Chain<float> chain;
  ASSERT_EQ(make_preset(Preset::ComauSmartSix, chain), Status::Ok);
  JV<float> q = JV<float>::Zero(), qd = JV<float>::Zero();
  q[1] = 10000.25f;
  qd[0] = 1.0f;
  expect_out_of_range_everywhere(chain, q, qd, "Comau q2 = 10000.25");
}

// A chain whose own limits exceed the FK domain +-kMaxJointAngle is refused as a whole.
template <class S>
void chain_domain_case() {
  Chain<S> chain;
  ASSERT_EQ(make_preset(Preset::Ur5e, chain), Status::Ok);
  chain.q_max[2] = S(kMaxJointAngle);
  chain.q_min[2] = -S(kMaxJointAngle);
  EXPECT_EQ(chain.validate(), Status::Ok);
  chain.q_max[2] = std::nextafter(S(kMaxJointAngle), S(1e9));
  EXPECT_EQ(chain.validate(), Status::OutOfRange);
  chain.q_max[2] = S(kMaxJointAngle);
  chain.q_min[2] = std::nextafter(-S(kMaxJointAngle), S(-1e9));
  EXPECT_EQ(chain.validate(), Status::OutOfRange);
  JV<S> q = JV<S>::Zero(), qd = JV<S>::Zero();
  qd[0] = S(1);
  expect_out_of_range_everywhere(chain, q, qd, "chain limits beyond kMaxJointAngle");
  EXPECT_EQ(check_joint_limits(chain, q, qd), Status::OutOfRange);
}
TEST(JointDomain, ChainLimitsBeyondFkDomainRefusedDouble) { chain_domain_case<double>(); }
TEST(JointDomain, ChainLimitsBeyondFkDomainRefusedFloat) { chain_domain_case<float>(); }

// Independent long-double FK (standard and modified DH, 4x4 products; no angle addition).
using LD = long double;
struct Frame {
  LD R[3][3];
  LD p[3];
};
Frame compose(const Frame& a, const Frame& b) {
  Frame c{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      LD s = 0;
      for (int k = 0; k < 3; ++k) s += a.R[i][k] * b.R[k][j];
      c.R[i][j] = s;
    }
    LD s = a.p[i];
    for (int k = 0; k < 3; ++k) s += a.R[i][k] * b.p[k];
    c.p[i] = s;
  }
  return c;
}
Frame rz(LD t, LD dz_) {
  return Frame{{{std::cos(t), -std::sin(t), 0}, {std::sin(t), std::cos(t), 0}, {0, 0, 1}}, {0, 0, dz_}};
}
Frame rx(LD t, LD dx) {
  return Frame{{{1, 0, 0}, {0, std::cos(t), -std::sin(t)}, {0, std::sin(t), std::cos(t)}}, {dx, 0, 0}};
}
template <class S>
std::size_t reference_origins(const Chain<S>& c, const JV<S>& q, LD (*o)[3]) {
  Frame f{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {0, 0, 0}};
  o[0][0] = o[0][1] = o[0][2] = 0;
  const std::size_t nr = c.n_joints + (c.has_flange ? 1 : 0);
  for (std::size_t i = 0; i < nr; ++i) {
    const DhRow<S>& r = i < c.n_joints ? c.row[i] : c.flange;
    const LD qi = i < c.n_joints ? LD(q[Eigen::Index(i)]) : LD(0);
    const LD th = qi + LD(r.theta_offset);
    if (c.convention == DhConvention::Standard)
      f = compose(compose(f, rz(th, LD(r.d))), rx(LD(r.alpha), LD(r.a)));
    else
      f = compose(compose(f, rx(LD(r.alpha), LD(r.a))), rz(th, LD(r.d)));
    for (int k = 0; k < 3; ++k) o[i + 1][k] = f.p[k];
  }
  return nr + 1;
}

// Float FK error at the edge of the joint domain, every preset's table with the limits widened
// to +-kMaxJointAngle: the angle-addition form keeps it at a few u times the levers. Budget
// (docs/safety-domain.md): 2e-6 m, 1/15 of the float GJK touch tolerance 3e-5 m; the naive sum
// fl(q + theta) gave ~1e-5 m at |q| = 64 rad and 5.7e-4 m at 1e4 rad (the reviewed defect).
TEST(JointDomain, FloatFkWithinBudgetUpToMaxJointAngle) {
  std::mt19937 rng(5);
  double worst = 0;
  for (Preset p : kPresets) {
    Chain<float> chain;
    ASSERT_EQ(make_preset(p, chain), Status::Ok);
    for (std::size_t j = 0; j < chain.n_joints; ++j) {
      chain.q_min[j] = -float(kMaxJointAngle);
      chain.q_max[j] = float(kMaxJointAngle);
    }
    ASSERT_EQ(chain.validate(), Status::Ok);
    std::uniform_real_distribution<float> uq(-float(kMaxJointAngle), float(kMaxJointAngle));
    for (int t = 0; t < 2000; ++t) {
      JV<float> q = JV<float>::Zero(), qd = JV<float>::Zero();
      for (std::size_t j = 0; j < chain.n_joints; ++j) {
        const float v = uq(rng);
        q[Eigen::Index(j)] = t % 4 == 0 ? (v < 0 ? -float(kMaxJointAngle) : float(kMaxJointAngle)) : v;
      }
      WireModel<float, kMaxJoints> w;
      ASSERT_EQ(wire_model(chain, q, qd, w), Status::Ok);
      LD ref[kMaxFrames][3];
      const std::size_t nf = reference_origins(chain, q, ref);
      ASSERT_EQ(nf, w.n_frames);
      for (std::size_t k = 0; k < nf; ++k)
        for (int c = 0; c < 3; ++c)
          worst = std::fmax(worst, double(std::fabs(LD(w.origin[k][c]) - ref[k][c])));
    }
  }
  std::printf("float FK at |q| <= %.0f rad: worst origin error %.3g m\n", kMaxJointAngle, worst);
  EXPECT_LE(worst, 2e-6);
  EXPECT_GT(worst, 0.0);  // float FK is not exact: the comparison is live
}

// ---------------------------------------------------------------------------------------------
// StickyObstacleErrors
// ---------------------------------------------------------------------------------------------

// A moving Comau and a point 0.2 mm inside the tip's zone would give delta < 1: a search over a
// poisoned set must not answer Ok whatever the stored shapes are.
template <class S>
void expect_poisoned(const ObstacleSet<S>& set, Status want, const char* what) {
  Chain<S> chain;
  ASSERT_EQ(make_preset(Preset::ComauSmartSix, chain), Status::Ok);
  JV<S> q = JV<S>::Zero(), qd = JV<S>::Zero();
  for (std::size_t j = 0; j < 6; ++j) qd[Eigen::Index(j)] = S(0.5) * chain.qd_max[j];
  EXPECT_EQ(set.status(), want) << what;
  EXPECT_EQ(set.validate(), want) << what;
  for (const MethodCase& mc : kMethods) {
    const DeltaResult<S> r = delta_search(chain, q, qd, set, cfg_of<S>(mc));
    EXPECT_EQ(r.status, want) << what << " method " << int(mc.m);
    EXPECT_EQ(r.delta, S(0)) << what;
  }
}

template <class S>
Vec3<S> comau_tip() {
  Chain<S> chain;
  EXPECT_EQ(make_preset(Preset::ComauSmartSix, chain), Status::Ok);
  JV<S> q = JV<S>::Zero(), qd = JV<S>::Zero();
  WireModel<S, kMaxJoints> w;
  EXPECT_EQ(wire_model(chain, q, qd, w), Status::Ok);
  return w.origin[w.n_frames - 1];
}

template <class S>
void capacity_case() {
  auto set = std::make_unique<ObstacleSet<S>>();
  for (std::size_t i = 0; i < kMaxShapes; ++i)
    ASSERT_EQ(set->add_point(Vec3<S>(S(7), S(-7), S(7) - S(0.01) * S(i % 100))), Status::Ok);
  EXPECT_EQ(set->add_point(comau_tip<S>()), Status::CapacityExceeded);
  EXPECT_EQ(set->size(), kMaxShapes);
  expect_poisoned(*set, Status::CapacityExceeded, "513th point");
  // clear() lifts the poison; the tip point alone then limits delta.
  set->clear();
  EXPECT_EQ(set->status(), Status::Ok);
  ASSERT_EQ(set->add_point(comau_tip<S>()), Status::Ok);
  Chain<S> chain;
  ASSERT_EQ(make_preset(Preset::ComauSmartSix, chain), Status::Ok);
  JV<S> q = JV<S>::Zero(), qd = JV<S>::Zero();
  qd[0] = S(1);
  const DeltaResult<S> r = delta_search(chain, q, qd, *set, constant_cfg<S>(ZoneMethod::Analytic));
  EXPECT_EQ(r.status, Status::Ok);
  EXPECT_EQ(r.delta, S(0));  // the point is on the moving tip
}
TEST(StickyObstacleErrors, CapacityExceededPoisonsUntilClearDouble) { capacity_case<double>(); }
TEST(StickyObstacleErrors, CapacityExceededPoisonsUntilClearFloat) { capacity_case<float>(); }

// Every kind of refusal, each on a fresh set holding one valid far point.
template <class S>
void every_refusal_case() {
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const Vec3<S> ok(S(0.5), S(0.5), S(0.5));
  const Vec3<S> out(S(kMaxCoordinate) * S(1.01), S(0), S(0));
  struct Case {
    const char* what;
    Status want;
    int kind;
  };
  const Case cases[] = {
      {"NaN point", Status::NonFinite, 0},
      {"point beyond kMaxCoordinate", Status::OutOfRange, 1},
      {"radius + margin beyond kMaxShapeRadius", Status::OutOfRange, 2},
      {"negative margin", Status::OutOfRange, 3},
      {"NaN capsule radius", Status::NonFinite, 4},
      {"triangle vertex beyond the domain", Status::OutOfRange, 5},
      {"empty polytope", Status::InvalidArgument, 6},
      {"NaN polytope vertex", Status::NonFinite, 7},
      {"vertex pool exhausted", Status::CapacityExceeded, 8},
  };
  for (const Case& c : cases) {
    auto set = far_set<S>();
    Status st = Status::Ok;
    switch (c.kind) {
      case 0: st = set->add_point(Vec3<S>(nan, S(0), S(0))); break;
      case 1: st = set->add_point(out); break;
      case 2: st = set->add_sphere(ok, S(kMaxShapeRadius) * S(0.75), S(kMaxShapeRadius) * S(0.3)); break;
      case 3: st = set->add_sphere(ok, S(0.1), S(-0.01)); break;
      case 4: st = set->add_capsule(ok, ok + Vec3<S>(S(0.1), S(0), S(0)), nan); break;
      case 5: st = set->add_triangle(ok, out, ok + Vec3<S>(S(0), S(0.1), S(0))); break;
      case 6: st = set->add_convex(&ok, 0); break;
      case 7: {
        const Vec3<S> v[3] = {ok, Vec3<S>(S(0), nan, S(0)), ok + Vec3<S>::UnitX()};
        st = set->add_convex(v, 3);
        break;
      }
      case 8: {
        Vec3<S> v[kMaxPolytopeVertices];
        for (std::size_t i = 0; i < kMaxPolytopeVertices; ++i)
          v[i] = Vec3<S>(S(6), S(6) + S(0.001) * S(i), S(6));
        for (std::size_t k = 0; k < kMaxObstacleVertices / kMaxPolytopeVertices; ++k)
          ASSERT_EQ(set->add_convex(v, kMaxPolytopeVertices), Status::Ok);
        st = set->add_convex(v, 1);
        break;
      }
      default: break;
    }
    EXPECT_EQ(st, c.want) << c.what;
    expect_poisoned(*set, c.want, c.what);
    // A later valid add is refused with the first status and stores nothing.
    const std::size_t n = set->size();
    EXPECT_EQ(set->add_point(ok), c.want) << c.what;
    EXPECT_EQ(set->size(), n) << c.what;
    set->clear();
    EXPECT_EQ(set->status(), Status::Ok) << c.what;
    EXPECT_EQ(set->add_point(ok), Status::Ok) << c.what;
  }
}
TEST(StickyObstacleErrors, EveryRefusedAddPoisonsDouble) { every_refusal_case<double>(); }
TEST(StickyObstacleErrors, EveryRefusedAddPoisonsFloat) { every_refusal_case<float>(); }

template <class S>
void touch_tolerance_case() {
  const S T = gjk_touch_tolerance<S>();
  {
    auto ok = std::make_unique<ObstacleSet<S>>(T);
    EXPECT_EQ(ok->status(), Status::Ok);
    auto big = std::make_unique<ObstacleSet<S>>(S(kMaxShapeRadius));
    EXPECT_EQ(big->status(), Status::Ok);
  }
  const S bad[] = {S(0), S(0.5) * T, std::nextafter(T, S(0)), S(-1),
                   std::nextafter(S(kMaxShapeRadius), S(10))};
  for (S t : bad) {
    auto set = std::make_unique<ObstacleSet<S>>(t);
    EXPECT_EQ(set->add_point(Vec3<S>(S(1), S(0), S(1))), Status::OutOfRange) << t;
    expect_poisoned(*set, Status::OutOfRange, "touch tolerance");
    set->clear();  // the tolerance cannot change: the poison stays
    EXPECT_EQ(set->status(), Status::OutOfRange) << t;
  }
  auto n = std::make_unique<ObstacleSet<S>>(std::numeric_limits<S>::quiet_NaN());
  expect_poisoned(*n, Status::NonFinite, "NaN touch tolerance");
}
TEST(StickyObstacleErrors, TouchToleranceBelowGjkRefusedDouble) { touch_tolerance_case<double>(); }
TEST(StickyObstacleErrors, TouchToleranceBelowGjkRefusedFloat) { touch_tolerance_case<float>(); }

// Corrupted storage (issue 12, sixth round): validate() has a fast per-shape conjunction; a NaN
// in ANY component of a stored vector must still be found. Eigen's lpNorm<Infinity>() drops a
// NaN in the second and third components ((1, NaN, 2) -> 2), so a domain test built on it would
// pass such a vertex; the shape is modified through its (non-const) storage.
template <class S>
void corrupted_component_case() {
  const S nan = std::numeric_limits<S>::quiet_NaN();
  EXPECT_FALSE(in_coordinate_domain(Vec3<S>(S(1), nan, S(2))));
  EXPECT_FALSE(in_coordinate_domain(Vec3<S>(S(1), S(2), nan)));
  int cases = 0;
  for (int field = 0; field < 4; ++field) {
    for (int comp = 0; comp < 3; ++comp) {
      auto set = std::make_unique<ObstacleSet<S>>();
      ASSERT_EQ(set->add_triangle(Vec3<S>(S(1), S(0), S(1)), Vec3<S>(S(1.2), S(0), S(1)),
                                  Vec3<S>(S(1), S(0.2), S(1)), S(0.01)),
                Status::Ok);
      ASSERT_EQ(set->add_capsule(Vec3<S>(S(0.5), S(0.5), S(1)), Vec3<S>(S(0.5), S(0.6), S(1)),
                                 S(0.1)),
                Status::Ok);
      ASSERT_EQ(set->validate(), Status::Ok);
      auto& sh = const_cast<ObstacleShape<S>&>(set->shape(std::size_t(field % 2)));
      Vec3<S>* v[4] = {&sh.a, &sh.b, &sh.c, &sh.bound.c};
      (*v[field])[comp] = nan;
      EXPECT_EQ(set->validate(), Status::NonFinite) << "field " << field << " component " << comp;
      Chain<S> chain;
      ASSERT_EQ(make_preset(Preset::ComauSmartSix, chain), Status::Ok);
      JV<S> q = JV<S>::Zero(), qd = JV<S>::Zero();
      qd[0] = S(1);
      const DeltaResult<S> r = delta_search(chain, q, qd, *set, constant_cfg<S>(ZoneMethod::Analytic));
      EXPECT_EQ(r.status, Status::NonFinite);
      EXPECT_EQ(r.delta, S(0));
      ++cases;
    }
  }
  EXPECT_EQ(cases, 12);
}
TEST(StickyObstacleErrors, NanInAnyStoredComponentIsFoundDouble) { corrupted_component_case<double>(); }
TEST(StickyObstacleErrors, NanInAnyStoredComponentIsFoundFloat) { corrupted_component_case<float>(); }

// Differential check of validate()'s fast conjunction: the previous validate() (one detailed
// check per shape, written out here from the public view of the set) and the current one give
// the same status after every single-field corruption of every shape kind: each coordinate,
// radius, inflation, bounding sphere, rounding scale, polytope range and kind, set to NaN, +-Inf,
// beyond the domain, negative and a harmless value.
template <class S>
Status reference_validate(const ObstacleSet<S>& set) {
  if (set.status() != Status::Ok) return set.status();
  const S cap = (S(kMaxShapeRadius) + set.touch_tolerance()) * (S(1) + S(4) * eps<S>());
  auto dom = [](const Vec3<S>& v) {
    return is_finite(v) && std::fabs(v.x()) <= S(kMaxCoordinate) &&
           std::fabs(v.y()) <= S(kMaxCoordinate) && std::fabs(v.z()) <= S(kMaxCoordinate);
  };
  for (std::size_t i = 0; i < set.size(); ++i) {
    const ObstacleShape<S>& s = set.shape(i);
    if (!is_finite(s.a) || !is_finite(s.b) || !is_finite(s.c) || !is_finite(s.radius) ||
        !is_finite(s.inflate) || !is_finite(s.bound.c) || !is_finite(s.bound.r))
      return Status::NonFinite;
    if (s.radius < S(0) || s.inflate < S(0) || s.bound.r < S(0)) return Status::OutOfRange;
    if (!(s.bound_scale == std::fmax(std::fabs(s.bound.c.x()),
                                     std::fmax(std::fabs(s.bound.c.y()), std::fabs(s.bound.c.z())))))
      return Status::InternalMismatch;
    if (!dom(s.a) || !dom(s.b) || !dom(s.c) || s.radius > cap || s.inflate > cap)
      return Status::OutOfRange;
    if (s.kind == ObstacleKind::Polytope) {
      if (s.count == 0 || s.count > kMaxPolytopeVertices ||
          std::size_t(s.first) + std::size_t(s.count) > set.vertex_count())
        return Status::InvalidArgument;
    } else if (s.kind != ObstacleKind::Point && s.kind != ObstacleKind::Sphere &&
               s.kind != ObstacleKind::Capsule && s.kind != ObstacleKind::Triangle) {
      return Status::InvalidArgument;
    }
  }
  return Status::Ok;  // the pool and the clusters are not corrupted by this test
}

template <class S>
void validate_differential_case() {
  const S inf = std::numeric_limits<S>::infinity();
  const S values[] = {std::numeric_limits<S>::quiet_NaN(), inf, -inf, S(1e6), S(-1e-3), S(0.25)};
  int cases = 0, refused = 0;
  for (int kind = 0; kind < 5; ++kind) {
    for (int field = 0; field < 19; ++field) {
      for (const S x : values) {
        auto set = std::make_unique<ObstacleSet<S>>();
        const Vec3<S> p(S(1), S(0.5), S(1));
        const Vec3<S> poly[4] = {p, p + Vec3<S>(S(0.1), S(0), S(0)), p + Vec3<S>(S(0), S(0.1), S(0)),
                                 p + Vec3<S>(S(0), S(0), S(0.1))};
        Status st = Status::Ok;
        switch (kind) {
          case 0: st = set->add_point(p, S(0.01)); break;
          case 1: st = set->add_sphere(p, S(0.1), S(0.01)); break;
          case 2: st = set->add_capsule(p, p + Vec3<S>(S(0.2), S(0), S(0)), S(0.1), S(0.01)); break;
          case 3: st = set->add_triangle(poly[0], poly[1], poly[2], S(0.01)); break;
          default: st = set->add_convex(poly, 4, S(0.01)); break;
        }
        ASSERT_EQ(st, Status::Ok);
        auto& sh = const_cast<ObstacleShape<S>&>(set->shape(0));
        if (field < 9) {
          Vec3<S>* v[3] = {&sh.a, &sh.b, &sh.c};
          (*v[field / 3])[field % 3] = x;
        } else if (field < 12) {
          sh.bound.c[field - 9] = x;
        } else if (field == 12) {
          sh.radius = x;
        } else if (field == 13) {
          sh.inflate = x;
        } else if (field == 14) {
          sh.bound.r = x;
        } else if (field == 15) {
          sh.bound_scale = x;
        } else if (field == 16) {
          sh.first = x > S(0) ? 3u : 0u;
        } else if (field == 17) {
          sh.count = x > S(1) ? 200u : (x > S(0) ? 0u : 5u);
        } else {
          sh.kind = static_cast<ObstacleKind>(x > S(0) ? 9 : 4);
        }
        const Status want = reference_validate(*set);
        EXPECT_EQ(set->validate(), want) << "kind " << kind << " field " << field << " value " << x;
        refused += want != Status::Ok ? 1 : 0;
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 5 * 19 * 6);
  EXPECT_GT(refused, 300);  // most corruptions are refused; the harmless ones are not
}
TEST(StickyObstacleErrors, ValidateFastPathMatchesTheDetailedCheckDouble) { validate_differential_case<double>(); }
TEST(StickyObstacleErrors, ValidateFastPathMatchesTheDetailedCheckFloat) { validate_differential_case<float>(); }

// ---------------------------------------------------------------------------------------------
// SpinningThickLink
// ---------------------------------------------------------------------------------------------

// Only joint 1 moves; link 0 (O0 -> O1) lies on joint 1's axis, so its end points are still.
// A point at `radial` from the column's axis at mid-height: inside the clearance -> delta = 0
// from every method and the closed form (beta* = 0, eqs. 17-18); outside -> delta = 1 (a capsule
// spinning about its own axis sweeps no new point).
template <class S>
void spinning_case(const Chain<S>& chain0, S clearance, S radial, S want, const char* what) {
  Chain<S> chain = chain0;
  chain.clearance[0] = clearance;
  JV<S> q = JV<S>::Zero(), qd = JV<S>::Zero();
  for (std::size_t j = 0; j < chain.n_joints; ++j)
    q[Eigen::Index(j)] = S(0.5) * (chain.q_min[j] + chain.q_max[j]);
  qd[0] = S(0.8) * chain.qd_max[0];
  WireModel<S, kMaxJoints> w;
  ASSERT_EQ(wire_model(chain, q, qd, w), Status::Ok);
  ASSERT_TRUE(w.velocity[0].isZero(S(0)) && w.velocity[1].isZero(S(0))) << what;
  const Vec3<S> a = w.origin[0], b = w.origin[1];
  Vec3<S> axis = b - a;
  ASSERT_GT(axis.norm(), S(0.05)) << what;
  axis.normalize();
  const Vec3<S> perp = std::fabs(axis.x()) < S(0.9) ? axis.cross(Vec3<S>::UnitX()).normalized()
                                                    : axis.cross(Vec3<S>::UnitY()).normalized();
  const Vec3<S> hand = S(0.5) * (a + b) + radial * perp;
  auto set = std::make_unique<ObstacleSet<S>>();
  ASSERT_EQ(set->add_point(hand), Status::Ok);
  for (const MethodCase& mc : kMethods) {
    const DeltaResult<S> r = delta_search(chain, q, qd, *set, cfg_of<S>(mc));
    ASSERT_EQ(r.status, Status::Ok) << what;
    EXPECT_EQ(r.delta, want) << what << " method " << int(mc.m) << " narrow " << int(mc.np);
    if (want == S(0)) {
      EXPECT_EQ(r.limiting_link, 0) << what;
    }
  }
  const ClosedFormResult<S> cf = closed_form_delta(chain, q, qd, cf_points(&hand, 1),
                                                   constant_cfg<S>(ZoneMethod::Analytic).braking);
  ASSERT_EQ(cf.status, Status::Ok) << what;
  EXPECT_EQ(cf.delta, want) << what << " closed form";
}

template <class S>
void spinning_presets() {
  for (Preset p : {Preset::Ur5e, Preset::Ur10e, Preset::KukaIiwa14, Preset::FrankaPanda}) {
    Chain<S> chain;
    ASSERT_EQ(make_preset(p, chain), Status::Ok);
    spinning_case(chain, S(0.08), S(0.05), S(0), preset_name(p));  // the review's example
    spinning_case(chain, S(0.08), S(0.20), S(1), preset_name(p));  // outside: spin sweeps nothing
    spinning_case(chain, S(0), S(0.05), S(1), preset_name(p));     // thin: the segment is still
  }
}
TEST(SpinningThickLink, ColumnOnJointAxisPresetsDouble) { spinning_presets<double>(); }
TEST(SpinningThickLink, ColumnOnJointAxisPresetsFloat) { spinning_presets<float>(); }

// Random chains of both conventions whose first link lies on joint 1's axis, random clearance,
// random point inside it: delta = 0 from every method.
template <class S>
void spinning_random() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  int n = 0;
  for (int t = 0; t < 60; ++t) {
    Chain<S> c;
    c.convention = t % 2 == 0 ? DhConvention::Standard : DhConvention::Modified;
    c.n_joints = 2 + std::size_t(t % 5);
    for (std::size_t j = 0; j < c.n_joints; ++j) {
      const double d = 0.1 + 0.4 * u(rng), a = 0.3 * u(rng), al = 3.0 * (u(rng) - 0.5);
      c.row[j].d = S(d);
      c.row[j].a = S(a);
      c.row[j].alpha = S(al);
      c.q_min[j] = S(-3);
      c.q_max[j] = S(3);
      c.qd_max[j] = S(2);
      c.qdd_max[j] = S(5);
    }
    c.row[0].a = S(0);   // standard: O1 on z0 (joint 1's axis)
    c.row[0].alpha = S(0);
    if (c.convention == DhConvention::Modified) c.row[1].a = S(0);  // unused by link 0 anyway
    const double cl = 0.02 + 0.15 * u(rng), rad = cl * (0.1 + 0.8 * u(rng));
    spinning_case(c, S(cl), S(rad), S(0), c.convention == DhConvention::Standard ? "std" : "mod");
    ++n;
  }
  EXPECT_EQ(n, 60);
}
TEST(SpinningThickLink, RandomChainsDouble) { spinning_random<double>(); }
TEST(SpinningThickLink, RandomChainsFloat) { spinning_random<float>(); }

// The angular velocity of the wire model: standard DH, link i turns with joints 0..i.
TEST(SpinningThickLink, LinkOmegaSumsTheDrivingJoints) {
  Chain<double> chain;
  ASSERT_EQ(make_preset(Preset::Ur5e, chain), Status::Ok);
  JV<double> q = JV<double>::Zero(), qd = JV<double>::Zero();
  qd[0] = 0.7;
  qd[2] = -0.4;
  WireModel<double, kMaxJoints> w;
  ASSERT_EQ(wire_model(chain, q, qd, w), Status::Ok);
  LinkState<double> links[kMaxJoints + 1];
  std::size_t nl = 0;
  ASSERT_EQ(link_states(w, links, nl), Status::Ok);
  for (std::size_t i = 0; i < nl; ++i) {
    Vec3<double> want = 0.7 * w.joint_axis[0];
    if (i >= 2) want += -0.4 * w.joint_axis[2];
    EXPECT_LE((links[i].omega - want).norm(), 1e-15) << i;
  }
  // link_moves: endpoints still but spinning only counts for a thick link.
  LinkState<double> l;
  l.r_b = Vec3<double>(0, 0, 1);
  l.omega = Vec3<double>(0, 0, 2);
  EXPECT_FALSE(link_moves(l, 0.0));
  EXPECT_TRUE(link_moves(l, 0.01));
  l.omega.setZero();
  EXPECT_FALSE(link_moves(l, 0.01));
}

// ---------------------------------------------------------------------------------------------
// WarmStart
// ---------------------------------------------------------------------------------------------

// The contract (delta_search.hpp, docs/gjk.md): the warm start never changes the guarantee, and
// in double it gave the same delta as the cold start on every scene; in float it may differ by a
// few bisection cells (a near-contact query inside float GJK's liveness band may certify on one
// start and not on the other, and the two bisections then part). Every answer, warm or cold, is checked against the exact closed form of the same
// sphere obstacles evaluated in double (delta_upper >= the true optimum).
template <class S>
void warm_case(int& same, int& differ, int& scaled) {
  Chain<S> chain;
  ASSERT_EQ(make_preset(Preset::ComauSmartSix, chain), Status::Ok);
  Chain<double> chain_d;
  ASSERT_EQ(make_preset(Preset::ComauSmartSix, chain_d), Status::Ok);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  SearchConfig<S> warm = constant_cfg<S>(ZoneMethod::Analytic);
  SearchConfig<S> cold = warm;
  cold.warm_start = false;
  const S cell = S(std::ldexp(1.0, -int(bisection_steps(warm.tolerance))));
  for (int scene = 0; scene < 400; ++scene) {
    auto set = std::make_unique<ObstacleSet<S>>();
    Sphere<double> sph[12];
    for (int k = 0; k < 12; ++k) {
      const double x = u(rng), y = u(rng), z = u(rng), r = u(rng);
      const Vec3<S> c(S(1.1 + 0.5 * x), S(0.8 * y), S(0.9 + 0.7 * z));
      const S rad = S(0.05 + 0.04 * (r + 1));
      ASSERT_EQ(set->add_sphere(c, rad), Status::Ok);
      // Reference sphere: the stored values, exactly, shrunk by the scalar's zone error e. A
      // Separated certificate against the set's sphere r + T means the computed zone overlaps it
      // by <= T, i.e. does not touch the sphere r; the computed zone is within e of the exact
      // one (float: FK budget 2e-6 m + zone rounding <= 2e-6 m, docs/safety-domain.md; double:
      // 1e-12 m), so the exact zone at the returned delta does not touch the sphere r - e.
      const double e = std::is_same<S, float>::value ? 4e-6 : 1e-12;
      sph[k] = Sphere<double>{Vec3<double>(double(c.x()), double(c.y()), double(c.z())),
                              double(rad) - e};
    }
    JV<S> q = JV<S>::Zero(), qd = JV<S>::Zero();
    JV<double> qq = JV<double>::Zero(), qqd = JV<double>::Zero();
    for (std::size_t j = 0; j < 6; ++j) {
      const double a = u(rng), b = u(rng);
      q[Eigen::Index(j)] = S(0.8 * a);
      qd[Eigen::Index(j)] = S(0.6 * b) * chain.qd_max[j];
      qq[Eigen::Index(j)] = double(q[Eigen::Index(j)]);
      qqd[Eigen::Index(j)] = double(qd[Eigen::Index(j)]);
    }
    const DeltaResult<S> rw = delta_search(chain, q, qd, *set, warm);
    const DeltaResult<S> rc = delta_search(chain, q, qd, *set, cold);
    ASSERT_EQ(rw.status, Status::Ok);
    ASSERT_EQ(rc.status, Status::Ok);
    ClosedFormObstacles<double> obs;
    obs.spheres = sph;
    obs.n_spheres = 12;
    BrakingPolicy<double> bp;
    bp.Tb = double(warm.braking.Tb);
    const ClosedFormResult<double> ex = closed_form_delta(chain_d, qq, qqd, obs, bp);
    ASSERT_EQ(ex.status, Status::Ok);
    // Safety of both answers: never above the exact optimum for the shrunk spheres (the closed
    // form's delta_upper, double; 1e-12 for its own rounding).
    EXPECT_LE(double(rw.delta), ex.delta_upper + 1e-12) << scene;
    EXPECT_LE(double(rc.delta), ex.delta_upper + 1e-12) << scene;
    if (rc.delta > S(0) && rc.delta < S(1)) ++scaled;
    if (rw.delta == rc.delta) {
      ++same;
    } else {
      ++differ;
      std::printf("scene %d warm %.6f cold %.6f exact %.6f\n", scene, double(rw.delta),
                  double(rc.delta), ex.delta_upper);
      // They part only where a query falls in float GJK's liveness band (gap <~ 1e-3 m reads
      // Degenerate = collision, docs/gjk.md). A band of 1e-3 m over a zone growing 1/2 T_b |v|
      // per unit delta (0.14 m at |v| = 1 m/s) is ~7e-3 in delta: asserted <= 8 cells of 2^-10
      // (an estimate, not a proof: the measured worst is 4 cells; safety is asserted above).
      EXPECT_LE(std::fabs(rw.delta - rc.delta), S(8) * cell * S(1.0001)) << scene;
    }
  }
}

TEST(WarmStart, DoubleIdenticalToColdAndSafe) {
  int same = 0, differ = 0, scaled = 0;
  warm_case<double>(same, differ, scaled);
  std::printf("double warm vs cold: same %d, differ %d, scaled %d\n", same, differ, scaled);
  EXPECT_EQ(differ, 0);
  EXPECT_GT(scaled, 100);
}

TEST(WarmStart, FloatWithinFewCellsOfColdAndSafe) {
  int same = 0, differ = 0, scaled = 0;
  warm_case<float>(same, differ, scaled);
  std::printf("float warm vs cold: same %d, differ %d, scaled %d\n", same, differ, scaled);
  EXPECT_GT(scaled, 100);
  EXPECT_GE(same, 380);  // rare: 10 of 400 measured (the review: 5 of 400 on its scenes); a
                         // broken warm start (a wrong axis kept) would part far more often
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// ValidatedEntry: the product entries take the braking policy from a strict parameter set only.
// ---------------------------------------------------------------------------------------------

template <class S>
void validated_entry_case() {
  Chain<S> chain;
  ASSERT_EQ(make_preset(Preset::ComauSmartSix, chain), Status::Ok);
  JV<S> q = JV<S>::Zero(), qd = JV<S>::Zero();
  nominal_state(q, qd);
  WireModel<S, kMaxJoints> w;
  ASSERT_EQ(wire_model(chain, q, qd, w), Status::Ok);
  // A point ahead of the tip: delta strictly inside (0, 1).
  const Vec3<S> tip = w.origin[w.n_frames - 1], v = w.velocity[w.n_frames - 1];
  const Vec3<S> p = tip + S(0.1) * v;
  auto set = std::make_unique<ObstacleSet<S>>();
  ASSERT_EQ(set->add_point(p), Status::Ok);
  SafetyParamsSpec<S> spec;
  spec.braking.mode = BrakingPolicy<S>::Constant;
  spec.braking.Tb = S(0.2823);
  spec.braking.Tr = S(0.004);
  SafetyParams<S> strict, repro, none;
  ASSERT_EQ(make_safety_params(spec, strict), Status::Ok);
  ASSERT_EQ(make_paper_reproduction_params(spec, repro), Status::Ok);
  SearchConfig<S> cfg = constant_cfg<S>(ZoneMethod::Analytic);
  cfg.braking.Tb = S(-1);  // garbage: the product entry must not read it
  SearchConfig<S> raw = constant_cfg<S>(ZoneMethod::Analytic);
  raw.braking = strict.braking();
  const DeltaResult<S> a = delta_search(chain, q, qd, *set, strict, cfg);
  const DeltaResult<S> b = delta_search(chain, q, qd, *set, raw);
  ASSERT_EQ(a.status, Status::Ok);
  EXPECT_GT(a.delta, S(0));
  EXPECT_LT(a.delta, S(1));
  EXPECT_EQ(a.delta, b.delta);
  for (const SafetyParams<S>* bad : {&repro, &none}) {
    const DeltaResult<S> r = delta_search(chain, q, qd, *set, *bad, cfg);
    EXPECT_EQ(r.status, Status::InvalidArgument);
    EXPECT_EQ(r.delta, S(0));
  }
  const ClosedFormResult<S> ca = closed_form_delta(chain, q, qd, cf_points(&p, 1), strict);
  const ClosedFormResult<S> cb = closed_form_delta(chain, q, qd, cf_points(&p, 1), strict.braking());
  ASSERT_EQ(ca.status, Status::Ok);
  EXPECT_EQ(ca.delta, cb.delta);
  EXPECT_GT(ca.delta, S(0));
  EXPECT_LT(ca.delta, S(1));
  for (const SafetyParams<S>* bad : {&repro, &none}) {
    const ClosedFormResult<S> r = closed_form_delta(chain, q, qd, cf_points(&p, 1), *bad);
    EXPECT_EQ(r.status, Status::InvalidArgument);
    EXPECT_EQ(r.delta, S(0));
  }
}
TEST(ValidatedEntry, StrictParamsOnlyDouble) { validated_entry_case<double>(); }
TEST(ValidatedEntry, StrictParamsOnlyFloat) { validated_entry_case<float>(); }

// ---------------------------------------------------------------------------------------------
// BisectionCap: a tolerance below 2^-kBisectionMaxSteps stops at the cap and still returns a
// VERIFIED delta (the last one certified free), never the colliding bracket end.
// ---------------------------------------------------------------------------------------------

TEST(BisectionCap, CappedSearchReturnsTheLastVerifiedDelta) {
  using D = double;
  Chain<D> chain;
  ASSERT_EQ(make_preset(Preset::ComauSmartSix, chain), Status::Ok);
  JV<D> q, qd;
  nominal_state(q, qd);
  WireModel<D, kMaxJoints> w;
  ASSERT_EQ(wire_model(chain, q, qd, w), Status::Ok);
  const Vec3<D> tip = w.origin[w.n_frames - 1], v = w.velocity[w.n_frames - 1];
  const Vec3<D> p = tip + 0.1 * v;
  auto set = std::make_unique<ObstacleSet<D>>();
  ASSERT_EQ(set->add_point(p), Status::Ok);
  SearchConfig<D> cfg = constant_cfg<D>(ZoneMethod::Analytic);
  cfg.tolerance = 1e-30;  // ceil(log2(1e30)) = 100 steps requested, capped at 32
  cfg.compute_separation = false;
  const DeltaResult<D> r = delta_search(chain, q, qd, *set, cfg);
  ASSERT_EQ(r.status, Status::Ok);
  EXPECT_EQ(bisection_steps(cfg.tolerance), kBisectionMaxSteps);
  EXPECT_LE(r.iterations, std::uint32_t(r.n_links) * kBisectionMaxSteps);
  EXPECT_GE(r.iterations, kBisectionMaxSteps - 1);  // the tip's link ran (nearly) to the cap
  // Independent checks: below the exact optimum (closed form, exact for a point), free at the
  // answer and colliding one capped cell pair above it (round-cone reference, no GJK): the
  // answer is the bracket's verified end, 2^-32 wide.
  const ClosedFormResult<D> ex = closed_form_delta(chain, q, qd, cf_points(&p, 1), cfg.braking);
  ASSERT_EQ(ex.status, Status::Ok);
  EXPECT_GT(r.delta, 0.0);
  EXPECT_LE(r.delta, ex.delta);
  EXPECT_TRUE(ref_free_at(chain, q, qd, *set, cfg, r.delta));
  EXPECT_TRUE(ref_collides_at(chain, q, qd, *set, cfg, r.delta + std::ldexp(1.0, -31)));
}
