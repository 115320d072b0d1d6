// Zero-length links (delta_search.hpp, is_end_ball_of; issue 12, seventh round). A link whose
// segment is one point with one velocity, at the end point of the previous link with the same
// velocity (the Comau's wrist link between joints 4 and 5), has that link's end ball as its zone:
// it inherits the previous link's free bounds and its verified result.
//  * Detection: exactly the Comau's wrist link (link 4 after link 3), no link of the UR5e, and
//    not after a one-ulp change of the point or the velocity; the count of every preset.
//  * Mechanism: no narrow-phase test of the wrist link at a zone scale at or below the scale of
//    the forearm's verified result (the plain bisection makes such tests in most scenes).
//  * Results: every per-link delta equals the plain bisection's (all but a rounding-level few),
//    each link's delta is verified free for that link by the reference, and the wrist link's is
//    never below the forearm's (its zone lies inside the forearm's).
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "test_delta_search_util.hpp"

using namespace dz;
using namespace dz_test;

namespace {

// AnalyticZone that records the zone scale of every narrow-phase test of a zero-length link.
template <class S>
struct CountingZone : AnalyticZone<S> {
  std::vector<double>* ball_tests{nullptr};
  bool on_ball{false};
  S k_now{0};
  Status prepare(const LinkState<S>& l, S k) {
    on_ball = l.r_a == l.r_b && l.v_a == l.v_b;
    k_now = k;
    return AnalyticZone<S>::prepare(l, k);
  }
  void note() const {
    if (on_ball && ball_tests != nullptr) ball_tests->push_back(double(k_now));
  }
  bool collides(const ObstacleSet<S>& set, std::size_t j, std::uint32_t& calls) const {
    note();
    return AnalyticZone<S>::collides(set, j, calls);
  }
  bool collides(const ObstacleSet<S>& set, std::size_t j, std::uint32_t& calls,
                search_detail::PairCertificate<S>& cert) const {
    note();
    return AnalyticZone<S>::collides(set, j, calls, cert);
  }
};

// A random Comau state and 6 swept obstacles around its wrist (so that the forearm and the wrist
// link limit); false if the state is outside the search's domain.
template <class S>
bool wrist_scene(std::mt19937& rng, const Chain<S>& chain, JV<S>& q, JV<S>& qd,
                 ObstacleSet<S>& set) {
  std::uniform_real_distribution<double> u(-1, 1);
  q.setZero();
  qd.setZero();
  for (int j = 0; j < 6; ++j) {
    q[j] = S(1.2 * u(rng));
    qd[j] = S(0.8 * u(rng) * double(chain.qd_max[j]));
  }
  LinkState<S> links[kMaxJoints + 1];
  links_of(chain, q, qd, links);
  const Vec3<S> wrist = links[4].r_a;
  for (int k = 0; k < 6; ++k) {
    const Vec3<S> c = wrist + v3<S>(u, rng, 0.3);
    Status st;
    if (k % 3 == 0)
      st = set.add_point(c);
    else if (k % 3 == 1)
      st = set.add_sphere(c, S(0.03 + 0.03 * (u(rng) + 1)));
    else
      st = set.add_capsule(c, c + v3<S>(u, rng, 0.2), S(0.04));
    if (st != Status::Ok) return false;
  }
  return true;
}

// The configuration of a trial (constant or adaptive braking) and its plain-bisection twin.
template <class S>
SearchConfig<S> trial_config(int trial, const Chain<S>& chain, SearchConfig<S>& plain) {
  SearchConfig<S> cfg = (trial % 2) ? config<S>() : adaptive_config<S>(chain);
  plain = cfg;
  plain.certified_steps = false;
  return cfg;
}

TEST(ZeroLengthLinks, DetectsExactlyTheWristLink) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto comau_chain = comau<double>();
  Chain<double> ur;
  ASSERT_EQ(make_preset(Preset::Ur5e, ur), Status::Ok);
  for (int trial = 0; trial < 50; ++trial) {
    JV<double> q = JV<double>::Zero(), qd = JV<double>::Zero();
    for (int j = 0; j < 6; ++j) {
      q[j] = 1.2 * u(rng);
      qd[j] = 0.8 * u(rng) * comau_chain.qd_max[j];
    }
    LinkState<double> links[kMaxJoints + 1];
    const std::size_t n = links_of(comau_chain, q, qd, links);
    for (std::size_t i = 1; i < n; ++i)
      EXPECT_EQ(search_detail::is_end_ball_of(links[i], links[i - 1]), i == 4) << trial << " " << i;
    LinkState<double> moved = links[4];
    moved.r_a.x() = std::nextafter(moved.r_a.x(), 10.0);
    moved.r_b = moved.r_a;
    EXPECT_FALSE(search_detail::is_end_ball_of(moved, links[3]));
    moved = links[4];
    moved.v_a.y() = std::nextafter(moved.v_a.y(), 10.0);
    moved.v_b = moved.v_a;
    EXPECT_FALSE(search_detail::is_end_ball_of(moved, links[3]));
    const std::size_t nu = links_of(ur, q, qd, links);
    for (std::size_t i = 1; i < nu; ++i)
      EXPECT_FALSE(search_detail::is_end_ball_of(links[i], links[i - 1])) << trial << " " << i;
  }
}

// Zero-length links of each preset in random states (docs/wcet.md): the Comau has one, the
// Franka Panda two, the KUKA iiwa three, the UR e-series none.
TEST(ZeroLengthLinks, CountPerPreset) {
  const Preset presets[] = {Preset::ComauSmartSix, Preset::Ur5e, Preset::Ur10e,
                            Preset::FrankaPanda, Preset::KukaIiwa14};
  const char* names[] = {"comau", "ur5e", "ur10e", "franka", "iiwa"};
  for (int p = 0; p < 5; ++p) {
    Chain<double> c;
    ASSERT_EQ(make_preset(presets[p], c), Status::Ok);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    int min_count = 1000, max_count = 0;
    for (int trial = 0; trial < 20; ++trial) {
      JV<double> q = JV<double>::Zero(), qd = JV<double>::Zero();
      for (std::size_t j = 0; j < c.n_joints; ++j) {
        const Eigen::Index e = static_cast<Eigen::Index>(j);
        q[e] = 0.5 * (c.q_min[j] + c.q_max[j]) + 0.4 * u(rng) * (c.q_max[j] - c.q_min[j]);
        qd[e] = 0.8 * u(rng) * c.qd_max[j];
      }
      LinkState<double> links[kMaxJoints + 1];
      const std::size_t n = links_of(c, q, qd, links);
      int count = 0;
      for (std::size_t i = 1; i < n; ++i)
        count += search_detail::is_end_ball_of(links[i], links[i - 1]) ? 1 : 0;
      min_count = std::min(min_count, count);
      max_count = std::max(max_count, count);
    }
    std::printf("zero-length links of %s: %d to %d\n", names[p], min_count, max_count);
    const int expected[] = {1, 0, 0, 2, 3};  // a link between two intersecting axes
    EXPECT_EQ(min_count, expected[p]) << names[p];
    EXPECT_EQ(max_count, expected[p]) << names[p];
  }
}

// No narrow-phase test of the wrist link at or below the forearm's verified scale; the plain
// bisection (no certified steps, hence no inheritance) makes such tests.
TEST(ZeroLengthLinks, WristLinkTestsNothingBelowTheForearmsResult) {
  std::mt19937 rng(11);
  const auto chain = comau<double>();
  int scenes = 0, inherited = 0, plain_below = 0;
  for (int trial = 0; trial < 120; ++trial) {
    JV<double> q, qd;
    auto set = std::make_unique<ObstacleSet<double>>();
    if (!wrist_scene(rng, chain, q, qd, *set)) continue;
    SearchConfig<double> plain;
    const SearchConfig<double> cfg = trial_config(trial, chain, plain);
    BrakingLaw<double> law;
    ASSERT_EQ(make_braking_law(cfg.braking, qd, chain.n_joints, law), Status::Ok);
    std::vector<double> ks, ks_plain;
    SearchWorkspace ws;
    CountingZone<double> z;
    z.closed_form = true;
    z.ball_tests = &ks;
    const auto r = search_detail::run_search(chain, q, qd, *set, cfg, z, ws);
    CountingZone<double> zp;
    zp.closed_form = true;
    zp.ball_tests = &ks_plain;
    const auto rp = search_detail::run_search(chain, q, qd, *set, plain, zp, ws);
    ASSERT_EQ(r.status, Status::Ok);
    ASSERT_EQ(rp.status, Status::Ok);
    ++scenes;
    const double d3 = r.per_link_delta[3];
    if (!(d3 > 0 && d3 < 1)) continue;  // scaled: the forearm bisected
    ++inherited;
    const double k3 = law.zone_scale(d3);  // thin links: beta* = 1
    for (double k : ks) EXPECT_GT(k, k3) << trial;
    bool below = false;
    for (double k : ks_plain) below = below || k <= k3;
    plain_below += below ? 1 : 0;
  }
  std::printf("zero-length links: %d scenes, %d with a scaled forearm, plain bisection tests "
              "the wrist below it in %d\n", scenes, inherited, plain_below);
  EXPECT_GT(scenes, 100);
  EXPECT_GT(inherited, 30);
  EXPECT_GT(plain_below, inherited / 5);
}

// Per-link results equal the plain bisection's, and each thin link is verified free for itself
// at its own delta by the reference. Variants (the outside review of the seventh round):
//  * Thin: every link thin; the wrist link's delta is never below the forearm's.
//  * Thick: the forearm (and every other trial the upper arm) thick, with clearances that put it
//    inside its clearance (beta* = 0: the link rests and is skipped) or below 1, while the wrist
//    stays thin: the wrist then inherits nothing (another beta*, or no searched parent); a stale
//    parent from the link two back would be caught by the wrist's reference check. In every
//    fourth trial the wrist is thick after a thin forearm instead (beta* < 1: its zone at a
//    delta is larger than the forearm's end ball there): inheriting would exceed the plain
//    bisection's result.
//  * Shared: exact_per_link = false (each link starts at the current minimum): the same delta as
//    the plain bisection, and every per-link result verified.
enum class Variant { Thin, Thick, Shared };
template <class S>
void expect_results(unsigned seed, Variant v) {
  std::mt19937 rng(seed);
  int pairs = 0, same = 0, scenes = 0, resting_forearm = 0;
  for (int trial = 0; trial < 120; ++trial) {
    auto chain = comau<S>();
    if (v == Variant::Thick) {
      const double c3[3] = {0.1, 0.3, 0.6};
      chain.clearance[3] = S(c3[trial % 3]);
      chain.clearance[2] = trial % 2 ? S(0.1) : S(0);
      if (trial % 4 == 3) {  // a thick wrist after a thin forearm: a larger scale than its parent's
        chain.clearance[3] = S(0);
        chain.clearance[4] = S(0.05);
      }
    }
    JV<S> q, qd;
    auto set = std::make_unique<ObstacleSet<S>>();
    if (!wrist_scene(rng, chain, q, qd, *set)) continue;
    SearchConfig<S> plain;
    SearchConfig<S> cfg = trial_config(trial, chain, plain);
    cfg.narrow = plain.narrow = (trial / 2) % 3 == 2 ? NarrowPhase::Gjk : NarrowPhase::ClosedForm;
    if (v == Variant::Shared) cfg.exact_per_link = plain.exact_per_link = false;
    const auto r = delta_search(chain, q, qd, *set, cfg);
    const auto rp = delta_search(chain, q, qd, *set, plain);
    ASSERT_EQ(r.status, Status::Ok);
    ASSERT_EQ(rp.status, Status::Ok);
    ++scenes;
    if (v == Variant::Shared) {
      ++pairs;
      same += r.delta == rp.delta ? 1 : 0;
    } else {
      for (std::size_t i = 0; i < r.n_links; ++i) {
        ++pairs;
        same += r.per_link_delta[i] == rp.per_link_delta[i] ? 1 : 0;
      }
    }
    if (v == Variant::Thin) {
      EXPECT_GE(r.per_link_delta[4], r.per_link_delta[3]) << trial;
    }
    if (v == Variant::Thick && r.per_link_delta[3] == S(0) && r.per_link_delta[4] > S(0))
      ++resting_forearm;
    // The reference gap of each thin link alone at its own delta (the wrist link's inherited).
    LinkState<S> links[kMaxJoints + 1];
    links_of(chain, q, qd, links);
    BrakingLaw<S> law;
    ASSERT_EQ(make_braking_law(cfg.braking, qd, chain.n_joints, law), Status::Ok);
    for (std::size_t i = 0; i < r.n_links; ++i) {
      const double d = double(r.per_link_delta[i]);
      if (!(d > 0) || chain.clearance[i] != S(0)) continue;  // the reference covers thin links
      const double k = 0.5 * d * (double(law.c0) + double(law.c1) * d);
      const LinkState<S>& l = links[i];
      const RefLink rl{l.r_a.template cast<double>(), l.r_b.template cast<double>(),
                       l.v_a.template cast<double>(), l.v_b.template cast<double>()};
      double gap = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < set->size(); ++j) {
        const ObstacleShape<S>& o = set->shape(j);
        gap = std::fmin(gap, cone_pair_gap(rl, k, o.a.template cast<double>(),
                                           o.b.template cast<double>(), double(o.radius)));
      }
      EXPECT_GE(gap, -double(set->touch_tolerance()) - 1e-12) << trial << " link " << i;
    }
  }
  EXPECT_GT(scenes, 100);
  EXPECT_GE(same, pairs - 2);
  if (v == Variant::Thick) {
    EXPECT_GT(resting_forearm, 10);
  }
}

TEST(ZeroLengthLinks, PerLinkResultsEqualThePlainBisectionDouble) {
  expect_results<double>(21, Variant::Thin);
}
TEST(ZeroLengthLinks, PerLinkResultsEqualThePlainBisectionFloat) {
  expect_results<float>(22, Variant::Thin);
}
TEST(ZeroLengthLinks, ThickNeighboursDouble) { expect_results<double>(23, Variant::Thick); }
TEST(ZeroLengthLinks, ThickNeighboursFloat) { expect_results<float>(24, Variant::Thick); }
TEST(ZeroLengthLinks, SharedUpperBoundDouble) { expect_results<double>(25, Variant::Shared); }
TEST(ZeroLengthLinks, SharedUpperBoundFloat) { expect_results<float>(26, Variant::Shared); }

}  // namespace
