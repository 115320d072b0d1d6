// Analytic danger zone (representation (a)): conv(B(o_a,R_a) U B(o_b,R_b)), a "round cone".
// It contains the exact DZ = U_s B(o_s,R_s) (eq. 11) because R_s = Tb/2 |v_s| is convex in s
// and so R_s <= (1-s) R_a + s R_b (docs/geometry.md). Its support mapping is exact and O(1).
#pragma once
#include "safety/danger_zone/link_state.hpp"
#include "safety/geometry/shapes.hpp"

namespace dz {

template <class S>
struct DangerZone {
  Vec3<S> o_a{Vec3<S>::Zero()};
  Vec3<S> o_b{Vec3<S>::Zero()};
  S R_a{0};
  S R_b{0};

  // h(d) = max(o_a.d + R_a|d|, o_b.d + R_b|d|): return the maximiser.
  Vec3<S> support(const Vec3<S>& d) const {
    const S dn = d.norm();
    const S ha = o_a.dot(d) + R_a * dn;
    const S hb = o_b.dot(d) + R_b * dn;
    const Vec3<S> u = dn > S(0) ? Vec3<S>(d / dn) : Vec3<S>(Vec3<S>::Zero());
    return ha >= hb ? Vec3<S>(o_a + R_a * u) : Vec3<S>(o_b + R_b * u);
  }
  Vec3<S> center() const { return S(0.5) * (o_a + o_b); }
  BoundingSphere<S> bounding_sphere() const {
    const Vec3<S> c = center();
    const S h = S(0.5) * (o_b - o_a).norm();
    return {c, h + max_num(R_a, R_b)};
  }
  // True if one end ball contains the other (|R_a - R_b| >= L): eq. (13) does not apply.
  bool one_ball_contains_other() const { return std::fabs(R_a - R_b) >= (o_b - o_a).norm(); }
  Status validate() const {
    if (!is_finite(o_a) || !is_finite(o_b) || !is_finite(R_a) || !is_finite(R_b))
      return Status::NonFinite;
    return (R_a >= S(0) && R_b >= S(0)) ? Status::Ok : Status::OutOfRange;
  }
};

// o = r + delta Tb/2 v, R = delta Tb/2 |v|   (eqs. 10-12 with qd = delta qd_n)
template <class S>
inline Status make_danger_zone(const LinkState<S>& link, S Tb, S delta, DangerZone<S>& out) {
  const Status st = link.validate();
  if (st != Status::Ok) return st;
  if (!is_finite(Tb) || !is_finite(delta)) return Status::NonFinite;
  if (Tb < S(0) || delta < S(0) || delta > S(1)) return Status::OutOfRange;
  const S k = S(0.5) * Tb * delta;
  DangerZone<S> z;
  z.o_a = link.r_a + k * link.v_a;
  z.o_b = link.r_b + k * link.v_b;
  z.R_a = k * link.v_a.norm();
  z.R_b = k * link.v_b.norm();
  const Status zs = z.validate();  // overflow of huge velocities lands here
  if (zs != Status::Ok) return zs;
  out = z;
  return Status::Ok;
}

}  // namespace dz
