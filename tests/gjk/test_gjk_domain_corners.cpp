// The touch-tolerance contract at the edge of the input domain (docs/gjk.md, "Tolerance
// contract"): float GJK on shapes whose coordinates reach the domain limits (|x_i| up to
// kMaxCoordinate + kMaxShapeRadius = 10 m, zone support points up to kMaxZoneExtent), so that
// Minkowski-difference points reach ~20 m per component. Near-touching pairs (|gap| <= 20 T):
// a Separated answer must never hide an overlap of more than T = gjk_touch_tolerance<float>().
// Reference: exact signed distance of a sphere to a round cone, in long double.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "safety/core/capacities.hpp"
#include "safety/danger_zone/danger_zone.hpp"
#include "safety/geometry/shapes.hpp"
#include "safety/gjk/gjk.hpp"

namespace {

using LD = long double;
struct P3 {
  LD x, y, z;
};
LD dot(const P3& a, const P3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
P3 sub(const P3& a, const P3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
P3 scale(const P3& a, LD s) { return {a.x * s, a.y * s, a.z * s}; }
template <class S>
P3 of(const dz::Vec3<S>& v) { return {LD(v.x()), LD(v.y()), LD(v.z())}; }

// Signed distance of p to conv(B(a, ra) U B(b, rb)) (round cone; exact up to long double).
LD round_cone_sdf(const P3& p, const P3& a, const P3& b, LD ra, LD rb) {
  const P3 ba = sub(b, a), pa = sub(p, a);
  const LD l2 = dot(ba, ba);
  const LD L = std::sqrt(l2);
  if (L <= std::fabs(ra - rb)) {  // one ball contains the other
    const bool big_a = ra >= rb;
    const P3 d = sub(p, big_a ? a : b);
    return std::sqrt(dot(d, d)) - (big_a ? ra : rb);
  }
  const LD rr = ra - rb, a2 = l2 - rr * rr, il2 = 1.0L / l2;
  const LD y = dot(pa, ba), z = y - l2;
  const P3 xv = sub(scale(pa, l2), scale(ba, y));
  const LD x2 = dot(xv, xv), y2 = y * y * l2, z2 = z * z * l2;
  const LD k = (rr > 0 ? 1.0L : (rr < 0 ? -1.0L : 0.0L)) * rr * rr * x2;
  if ((z > 0 ? 1.0L : (z < 0 ? -1.0L : 0.0L)) * a2 * z2 > k) return std::sqrt(x2 + z2) * il2 - rb;
  if ((y > 0 ? 1.0L : (y < 0 ? -1.0L : 0.0L)) * a2 * y2 < k) return std::sqrt(x2 + y2) * il2 - ra;
  return (std::sqrt(x2 * a2 * il2) + y * rr) * il2 - ra;
}

TEST(GjkDomainCorners, RoundConeSdfReference) {
  // Hand values: capsule-like cone along x, and a ball containing the other.
  const P3 a{0, 0, 0}, b{2, 0, 0};
  EXPECT_NEAR(double(round_cone_sdf({1, 3, 0}, a, b, 1, 1)), 2.0, 1e-15);
  EXPECT_NEAR(double(round_cone_sdf({-3, 0, 0}, a, b, 1, 1)), 2.0, 1e-15);
  EXPECT_NEAR(double(round_cone_sdf({1, 0, 0}, a, b, 1, 1)), -1.0, 1e-15);
  EXPECT_NEAR(double(round_cone_sdf({5, 0, 0}, a, b, 3, 0.5L)), 2.0, 1e-15);   // beyond cap b side of the big ball
  EXPECT_NEAR(double(round_cone_sdf({0, 7, 0}, a, {1, 0, 0}, 5, 1)), 2.0, 1e-15);  // ball a contains b
  // A true cone (r_b = 0): behind ball a, beyond the apex, and on the mantle's normal.
  const P3 c{4, 0, 0};
  EXPECT_NEAR(double(round_cone_sdf({-2, 0, 0}, a, c, 1, 0)), 1.0, 1e-15);
  EXPECT_NEAR(double(round_cone_sdf({6, 0, 0}, a, c, 1, 0)), 2.0, 1e-15);
  // Mantle: tangent point of ball a at angle phi with sin(phi) = 1/4 from the axis normal.
  const LD sp = 0.25L, cp = std::sqrt(1.0L - sp * sp);
  const P3 q{-sp + 0.5L * (-sp), cp + 0.5L * cp, 0};  // 0.5 outside the tangent point (-sp, cp)
  EXPECT_NEAR(double(round_cone_sdf(q, a, c, 1, 0)), 0.5, 1e-15);
}

template <class S>
void separated_never_hides_overlap() {
  const S T = dz::gjk_touch_tolerance<S>();
  std::mt19937 rng(20261214u);
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  auto gauss = [&] {
    const double x = g(rng);
    const double y = g(rng);
    const double w = g(rng);
    return dz::Vec3<double>(x, y, w);
  };
  std::size_t separated = 0, intersecting = 0, other = 0, hidden = 0, near_band = 0;
  LD worst = 1e9L;  // most negative signed distance among Separated answers
  const std::size_t trials = 200000;
  for (std::size_t t = 0; t < trials; ++t) {
    // Zone near a domain corner: axis end points within kMaxCoordinate per component.
    const double lim = dz::kMaxCoordinate;
    auto corner = [&] {
      const double sx = u(rng) < 0 ? -1.0 : 1.0, sy = u(rng) < 0 ? -1.0 : 1.0, sz = u(rng) < 0 ? -1.0 : 1.0;
      const double x = sx * (lim - 0.5 * u01(rng));  // one draw per statement (docs/numerics.md)
      const double y = sy * (lim - 0.5 * u01(rng));
      const double w = sz * (lim - 0.5 * u01(rng));
      return dz::Vec3<double>(x, y, w);
    };
    dz::DangerZone<S> z;
    const dz::Vec3<double> oa = corner();
    const dz::Vec3<double> ax = gauss();
    z.o_a = oa.cast<S>();
    z.o_b = (oa + 1.5 * u01(rng) * ax.normalized()).cast<S>();
    z.R_a = static_cast<S>(1.9 * u01(rng));
    z.R_b = static_cast<S>(1.9 * u01(rng));
    // Sphere obstacle placed at a target signed distance within +-20 T along a random direction:
    // centre = a point of the zone's surface pushed out by r + gap (reference recomputed below).
    const dz::Vec3<double> dir = gauss().normalized();
    const dz::Vec3<S> sp = z.support(dir.cast<S>());
    const double r = 2.0 * u01(rng);
    const double gap = 20.0 * double(T) * u(rng);
    dz::Sphere<S> s{(sp.template cast<double>() + (r + gap) * dir).template cast<S>(), static_cast<S>(r)};
    const LD sd = round_cone_sdf(of(s.c), of(z.o_a), of(z.o_b), LD(z.R_a), LD(z.R_b)) - LD(s.r);
    const auto res = dz::gjk_intersect<S>(z, s);
    if (std::fabs(double(sd)) <= 20.0 * double(T)) ++near_band;
    if (res.status == dz::GjkStatus::Separated) {
      ++separated;
      if (sd < worst) worst = sd;
      if (sd < -LD(T)) ++hidden;
    } else if (res.status == dz::GjkStatus::Intersecting) {
      ++intersecting;
    } else {
      ++other;
    }
  }
  std::printf("[domain corners, %s] %zu pairs (%zu with |signed distance| <= 20 T): %zu Separated, "
              "%zu Intersecting, %zu Degenerate/Cap; most negative signed distance of a Separated answer "
              "%.3g m (T = %.0e m); %zu beyond -T\n",
              sizeof(S) == 4 ? "float" : "double", trials, near_band, separated, intersecting, other, double(worst), double(T), hidden);
  EXPECT_EQ(hidden, 0u);
  // The set must exercise the band: both answers occur and most pairs are near touching.
  EXPECT_GT(separated, trials / 10);
  EXPECT_GT(intersecting, trials / 10);
  EXPECT_GT(near_band, trials / 2);
}

TEST(GjkDomainCorners, FloatSeparatedNeverHidesOverlapBeyondT) { separated_never_hides_overlap<float>(); }
TEST(GjkDomainCorners, DoubleSeparatedNeverHidesOverlapBeyondT) { separated_never_hides_overlap<double>(); }

}  // namespace
