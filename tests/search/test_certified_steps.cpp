// Certified steps of the delta-search (delta_search.hpp, PairBounds; issue 12): conservative
// advancement in the zone scale k never crosses the true contact.
//  * Pair level: a certificate from one narrow-phase answer (closed form or GJK, double and
//    float) at k0 claims "free for k < kfree" (or "colliding for k >= kcoll"); an independent
//    reference (nested ternary searches on the round cone, in double) checks the claim at k0,
//    at 5 scales in between and just below kfree.
//  * Search level: on random Comau scenes the certified search returns the plain bisection's
//    delta, verified free by the reference and within the tolerance of its contact, and never
//    above the closed-form optimum of point obstacles (the round cone contains the exact zone).
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "safety/search/closed_form.hpp"
#include "test_delta_search_util.hpp"

using namespace dz;
using namespace dz_test;

namespace {


// Reference gap of the round cone of l at scale k to the stored capsule (radius incl. T).
template <class S>
double ref_gap(const LinkState<S>& l, double k, const ObstacleShape<S>& o) {
  const RefLink rl{l.r_a.template cast<double>(), l.r_b.template cast<double>(),
                   l.v_a.template cast<double>(), l.v_b.template cast<double>()};
  return cone_pair_gap(rl, k, o.a.template cast<double>(), o.b.template cast<double>(),
                       double(o.radius));
}

struct PairStats {
  int free_certs = 0, coll_certs = 0, checks = 0, violations = 0;
  double reach = 0;  // sum of (kfree - k0) / (k_contact - k0): how far the certificates reach
};

template <class S>
void pair_trials(bool closed_form, PairStats& st) {
  std::mt19937 rng(closed_form ? 31 : 32);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {  // ~1 ms per reference gap: kept small
    LinkState<S> l;
    l.r_a = v3<S>(u, rng, 0.5);
    l.r_b = l.r_a + v3<S>(u, rng, 0.4);
    l.v_a = v3<S>(u, rng, 1.5);
    l.v_b = v3<S>(u, rng, 2.5);
    auto set = std::make_unique<ObstacleSet<S>>(gjk_touch_tolerance<S>());
    const Vec3<S> a = (trial % 3 == 0 ? l.r_a : l.r_b) + v3<S>(u, rng, 0.6);
    const Vec3<S> b = a + v3<S>(u, rng, trial % 4 == 0 ? 0.0 : 0.3);
    ASSERT_EQ(set->add_capsule(a, b, S(0.02 + 0.05 * (u(rng) + 1))), Status::Ok);
    const ObstacleShape<S>& o = set->shape(0);
    const double k0 = 0.15 * (u(rng) + 1);
    AnalyticZone<S> z;
    z.closed_form = closed_form;
    if (z.prepare(l, S(k0)) != Status::Ok) continue;
    const S k0s = S(k0);
    search_detail::PairBounds<S> pb{nullptr, nullptr, AnalyticZone<S>::growth(l),
                                    S(2) * z.rounding_slack()};
    FreeBound fb;  // the search's "none" encoding: all-zero bytes (zero_entries)
    float kc = 1.0f;
    zero_entries(&fb, 1);
    zero_entries(&kc, 1);
    pb.free = &fb;
    pb.kcoll = &kc;
    std::uint32_t calls = 0;
    search_detail::PairCertificate<S> cert;
    const bool hit = z.collides(*set, 0, calls, cert);
    const double tol = double(set->touch_tolerance()) + 1e-12;
    if (!hit) {
      search_detail::certify_free(pb, 0, k0s, cert.lb);
      if (!(fb.kfree > 0.0f)) continue;
      ++st.free_certs;
      const double kf = double(fb.kfree);
      double kmax = kf;  // the reference's own contact scale, for the reach statistic
      for (int m = 0; m <= 6; ++m) {
        const double k = m == 6 ? std::nextafter(kf, 0.0) : k0 + (kf - k0) * m / 6.0;
        if (std::isinf(k)) continue;
        ++st.checks;
        // Free: the zone overlaps the inflated obstacle by at most T (the gjk.hpp contract).
        if (!(ref_gap(l, k, o) >= -tol)) {
          ++st.violations;
          ADD_FAILURE() << "trial " << trial << " k0 " << k0 << " kfree " << kf << " k " << k
                        << " gap " << ref_gap(l, k, o);
        }
      }
      if (std::isfinite(kf)) {
        double lo = kf, hi = kf + 10.0;
        if (ref_gap(l, hi, o) < 0) {
          for (int it = 0; it < 20; ++it) {
            const double mid = 0.5 * (lo + hi);
            (ref_gap(l, mid, o) < 0 ? hi : lo) = mid;
          }
          kmax = hi;
          st.reach += (kf - k0) / (kmax - k0);
        }
      }
    } else if (cert.depth > S(0)) {
      search_detail::certify_collision(pb, 0, k0s, cert.depth);
      if (kc == 0.0f) continue;  // none stored
      EXPECT_GE(kc, std::numeric_limits<float>::min());  // a stored bound is > 0 (0 is "none")
      if (!(double(kc) < k0)) continue;
      ++st.coll_certs;
      for (int m = 0; m <= 4; ++m) {
        const double k = double(kc) + (k0 - double(kc)) * m / 4.0;
        ++st.checks;
        if (!(ref_gap(l, k, o) <= tol)) {  // colliding (only the optimality relies on it)
          ++st.violations;
          ADD_FAILURE() << "trial " << trial << " kcoll " << kc << " k " << k;
        }
      }
    }
  }
}

template <class S>
void expect_pair_certificates(const char* name) {
  for (bool cf : {true, false}) {
    PairStats st;
    pair_trials<S>(cf, st);
    std::printf("%s %s: %d free and %d collision certificates, %d reference checks, %d "
                "violations; free certificates reach %.2f of the way to the contact on average\n",
                name, cf ? "closed form" : "GJK", st.free_certs, st.coll_certs, st.checks,
                st.violations, st.free_certs ? st.reach / st.free_certs : 0.0);
    EXPECT_EQ(st.violations, 0);
    EXPECT_GT(st.free_certs, 80);  // the trials exercise the certificates
    if (cf) {
      EXPECT_GT(st.coll_certs, 30);  // depth: closed form only
    }
  }
}

// The all-zero "none" encoding of the per-pair tables (search_workspace.hpp, zero_entries):
// a collision bound at or below 0 (a deep overlap: the pair collides at every scale) is stored as
// the smallest normal float, never as 0, which would read as "no certificate"; a larger bound
// replaces nothing; NaN is not stored; a free bound is stored only when positive.
TEST(CertifiedSteps, ZeroEncodingKeepsEveryStoredBoundPositive) {
  float kc = 1.0f;
  FreeBound fb{1.0f, 1.0f};
  zero_entries(&kc, 1);
  zero_entries(&fb, 1);
  EXPECT_EQ(kc, 0.0f);
  EXPECT_EQ(fb.kfree, 0.0f);
  search_detail::PairBounds<double> pb{&fb, &kc, 2.0, 1e-12};
  // A NaN depth extrapolates nothing: the bound is the scale where the pair collided.
  search_detail::certify_collision(pb, 0, 0.1, std::numeric_limits<double>::quiet_NaN());
  EXPECT_GE(double(kc), 0.1);
  EXPECT_LT(double(kc), 0.1001);
  search_detail::certify_collision(pb, 0, 0.1, 5.0);  // k - m / G = 0.1 - 2.5 < 0
  EXPECT_EQ(kc, std::numeric_limits<float>::min());
  search_detail::certify_collision(pb, 0, 0.1, 0.0);  // bound 0.1: weaker, not stored
  EXPECT_EQ(kc, std::numeric_limits<float>::min());
  search_detail::certify_free(pb, 0, 0.1, 0.5);  // free for k < 0.1 + 0.5 / 2
  EXPECT_GT(fb.kfree, 0.34f);
  EXPECT_LE(double(fb.kfree), 0.35);
  FreeBound none{0.0f, 0.0f};
  EXPECT_EQ(search_detail::certified_distance(none, 2.0, 0.1), 0.0);
}

// The link bound's one-multiplication minimum equals the minimum of certified_distance over the
// candidates, bit for bit, on random tables with every special entry (none, kcert above k, kfree
// = +inf or FLT_MAX, tiny and huge growth, 0 growth).
template <class S>
void expect_min_certified_distance(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  FreeBound t[64];
  std::uint16_t cand[64];
  int checked = 0, nonzero = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const std::size_t n = std::size_t(trial % 9);
    const S k = S(0.2 * u(rng));
    for (std::size_t c = 0; c < n; ++c) {
      const double r = u(rng);
      FreeBound f{float(0.2 * u(rng) + 0.01), float(0.2 * u(rng))};
      if (r < 0.03) f = FreeBound{0.0f, 0.0f};
      else if (r < 0.05) f.kfree = std::numeric_limits<float>::infinity();
      else if (r < 0.07) f.kfree = std::numeric_limits<float>::max();
      else if (r < 0.5) f.kfree = float(double(k) + 0.05 * u(rng));
      t[c + 3] = f;
      cand[c] = std::uint16_t(c + 3);
    }
    const double g = u(rng);
    const S growth = g < 0.05 ? S(0) : (g < 0.1 ? S(1e-30) : (g < 0.15 ? S(1e30) : S(10 * g)));
    S ref = std::numeric_limits<S>::infinity();
    for (std::size_t c = 0; c < n; ++c)
      ref = std::fmin(ref, search_detail::certified_distance(t[cand[c]], growth, k));
    const S got = search_detail::min_certified_distance(t, cand, n, growth, k);
    EXPECT_EQ(got, ref) << trial;
    ++checked;
    nonzero += (got > S(0) && got < std::numeric_limits<S>::infinity()) ? 1 : 0;
  }
  EXPECT_GT(nonzero, checked / 20);
}
TEST(CertifiedSteps, MinCertifiedDistanceEqualsTheMinimumOfItsTermsDouble) {
  expect_min_certified_distance<double>(5);
}
TEST(CertifiedSteps, MinCertifiedDistanceEqualsTheMinimumOfItsTermsFloat) {
  expect_min_certified_distance<float>(6);
}

TEST(CertifiedSteps, PairCertificatesNeverCrossTheContactDouble) {
  expect_pair_certificates<double>("double");
}
TEST(CertifiedSteps, PairCertificatesNeverCrossTheContactFloat) {
  expect_pair_certificates<float>("float");
}

// Search level, double, both narrow phases: certified == plain bisection, verified by the
// reference, optimal within the tolerance, never above the closed form of point obstacles.
TEST(CertifiedSteps, SearchEqualsBisectionAndNeverCrossesTheContact) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto chain = comau<double>();
  int same = 0, scenes = 0, scaled = 0;
  long certified = 0, calls_c = 0, calls_p = 0;
  for (int trial = 0; trial < 160; ++trial) {
    JV<double> q = JV<double>::Zero(), qd = JV<double>::Zero();
    for (int j = 0; j < 6; ++j) {
      q[j] = 1.2 * u(rng);
      qd[j] = 0.8 * u(rng) * chain.qd_max[j];
    }
    const bool points = trial % 4 == 0;
    auto set = std::make_unique<ObstacleSet<double>>(gjk_touch_tolerance<double>());
    Vec3<double> pts[8];
    for (int k = 0; k < 8; ++k) {
      const Vec3<double> c = v3<double>(u, rng, 0.9) + Vec3<double>(0, 0, 0.7);
      pts[k] = c;
      if (points)
        ASSERT_EQ(set->add_point(c), Status::Ok);
      else if (k % 2)
        ASSERT_EQ(set->add_sphere(c, 0.05 + 0.05 * (u(rng) + 1)), Status::Ok);
      else
        ASSERT_EQ(set->add_capsule(c, c + v3<double>(u, rng, 0.3), 0.06), Status::Ok);
    }
    SearchConfig<double> cfg = (trial % 2) ? config<double>() : adaptive_config<double>(chain);
    cfg.narrow = (trial / 2) % 2 ? NarrowPhase::Gjk : NarrowPhase::ClosedForm;
    SearchConfig<double> plain = cfg;
    plain.certified_steps = false;
    const auto rc = delta_search(chain, q, qd, *set, cfg);
    const auto rp = delta_search(chain, q, qd, *set, plain);
    ASSERT_EQ(rc.status, Status::Ok);
    ASSERT_EQ(rp.status, Status::Ok);
    ++scenes;
    same += rc.delta == rp.delta ? 1 : 0;
    certified += rc.certified_steps;
    EXPECT_EQ(rp.certified_steps, 0u);
    calls_c += rc.support_calls;
    calls_p += rp.support_calls;
    EXPECT_TRUE(ref_free_at(chain, q, qd, *set, cfg, rc.delta)) << trial;
    if (rc.delta < 1) {
      EXPECT_TRUE(ref_collides_at(chain, q, qd, *set, cfg, std::fmin(1.0, rc.delta + cfg.tolerance)))
          << trial;
    }
    if (rc.delta > 0 && rc.delta < 1) ++scaled;
    if (points) {
      ClosedFormObstacles<double> obs;
      obs.points = pts;
      obs.n_points = 8;
      const auto cf = closed_form_delta(chain, q, qd, obs, cfg.braking);
      ASSERT_EQ(cf.status, Status::Ok);
      EXPECT_LE(rc.delta, cf.delta_upper + 1e-12) << trial;  // round cone contains the exact DZ
    }
  }
  std::printf("certified vs plain bisection: same delta in %d/%d scenes (%d scale), %.2f "
              "certified steps per query, support calls %ld vs %ld\n",
              same, scenes, scaled, double(certified) / scenes, calls_c, calls_p);
  EXPECT_LT(calls_c, calls_p);
  EXPECT_GE(same, scenes - 2);
  EXPECT_GT(scaled, 40);
  EXPECT_GT(certified, 2 * scenes);
}

}  // namespace
