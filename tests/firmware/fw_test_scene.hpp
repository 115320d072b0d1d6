// Shared helpers of the firmware tests: a strict parameter set, a UR5e, random human shapes near
// the robot, and an independent oracle of the EXACT danger zone (eq. 3 sampled densely along each
// link: the zone of point s is the ball B(r_s + k v_s / 2, k |v_s| / 2), k = delta T(delta)).
#pragma once
#include <algorithm>
#include <cmath>
#include <random>

#include "firmware/io/inputs.hpp"
#include "safety/kinematics/presets.hpp"
#include "safety/kinematics/wire_model.hpp"
#include "safety/search/safety_params.hpp"

namespace dz::fw::test {

template <class S>
SafetyParams<S> strict_params(typename BrakingPolicy<S>::Mode mode = BrakingPolicy<S>::Constant) {
  SafetyParamsSpec<S> spec;
  spec.braking.mode = mode;
  spec.braking.Tb = S(0.2823);
  spec.braking.Tr = S(0.01);
  DhChain<S, kMaxJoints> c;
  (void)make_preset(Preset::Ur5e, c);
  spec.braking.n_joints = c.n_joints;
  for (std::size_t i = 0; i < c.n_joints; ++i) spec.braking.qdd_max[i] = c.qdd_max[i];
  SafetyParams<S> p;
  (void)make_safety_params(spec, p);
  return p;
}

template <class S>
DhChain<S, kMaxJoints> ur5e() {
  DhChain<S, kMaxJoints> c;
  (void)make_preset(Preset::Ur5e, c);
  return c;
}

// Distance from p to segment a-b (double, independent of the core).
inline double seg_dist(const Vec3<double>& a, const Vec3<double>& b, const Vec3<double>& p) {
  const Vec3<double> ab = b - a;
  const double L2 = ab.squaredNorm();
  const double t = L2 > 0 ? std::clamp((p - a).dot(ab) / L2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Signed distance from p to an axis-aligned box [lo, hi] (outside > 0).
inline double box_dist(const Vec3<double>& lo, const Vec3<double>& hi, const Vec3<double>& p) {
  Vec3<double> d;
  for (int i = 0; i < 3; ++i) d[i] = std::max({lo[i] - p[i], 0.0, p[i] - hi[i]});
  return d.norm();
}

// Distance from p to the UNINFLATED shape (boxes only for polytopes: the test draws boxes).
template <class S>
double shape_dist(const HumanShape<S>& h, const Vec3<double>& p) {
  const Vec3<double> a = h.a.template cast<double>(), b = h.b.template cast<double>();
  switch (h.kind) {
    case HumanShapeKind::Sphere: return (p - a).norm() - double(h.r);
    case HumanShapeKind::Capsule: return seg_dist(a, b, p) - double(h.r);
    case HumanShapeKind::Polytope: {
      Vec3<double> lo = h.v[0].template cast<double>(), hi = lo;
      for (std::size_t i = 1; i < h.n_vertices; ++i) {
        lo = lo.cwiseMin(h.v[i].template cast<double>());
        hi = hi.cwiseMax(h.v[i].template cast<double>());
      }
      return box_dist(lo, hi, p) - double(h.r);
    }
  }
  return -1;
}

template <class S>
HumanShape<S> make_box(const Vec3<double>& c, const Vec3<double>& half) {
  HumanShape<S> h;
  h.kind = HumanShapeKind::Polytope;
  h.n_vertices = 8;
  for (int i = 0; i < 8; ++i) {
    const Vec3<double> s((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
    h.v[i] = (c + s.cwiseProduct(half)).template cast<S>();
  }
  return h;
}

// Random human shape near point `near` (within ~`spread` m).
template <class S>
HumanShape<S> random_shape(std::mt19937& rng, const Vec3<double>& near, double spread) {
  std::uniform_real_distribution<double> U(-1, 1), R(0.03, 0.15);
  std::uniform_int_distribution<int> K(0, 2);
  const Vec3<double> c = near + spread * Vec3<double>(U(rng), U(rng), U(rng));
  const int kind = K(rng);
  if (kind == 2) {
    HumanShape<S> b = make_box<S>(c, Vec3<double>(R(rng), R(rng), R(rng)));
    b.r = S(0.3 * (R(rng) - 0.03));  // the polytope's own inflation (0 .. 0.036 m)
    return b;
  }
  HumanShape<S> h;
  h.kind = kind == 0 ? HumanShapeKind::Sphere : HumanShapeKind::Capsule;
  h.a = c.template cast<S>();
  h.b = (c + 0.3 * Vec3<double>(U(rng), U(rng), U(rng))).template cast<S>();
  if (kind == 0) h.b = h.a;
  h.r = S(R(rng));
  return h;
}

// Exact-zone oracle: smallest (distance to shape - margin - zone ball radius) over kSamples points
// per link; >= -tol means the exact zone at delta is clear of the inflated shapes.
template <class S>
double exact_zone_gap(const DhChain<S, kMaxJoints>& chain, const JointVector<S, kMaxJoints>& q,
                      const JointVector<S, kMaxJoints>& qd_n, const BrakingPolicy<S>& braking,
                      double delta, const HumanShape<S>* shapes, std::size_t n, double margin) {
  DhChain<double, kMaxJoints> cd;
  cd.convention = chain.convention;
  cd.n_joints = chain.n_joints;
  cd.has_flange = chain.has_flange;
  cd.flange = {double(chain.flange.d), double(chain.flange.a), double(chain.flange.alpha),
               double(chain.flange.theta_offset)};
  for (std::size_t i = 0; i < kMaxJoints; ++i) {
    cd.row[i] = {double(chain.row[i].d), double(chain.row[i].a), double(chain.row[i].alpha),
                 double(chain.row[i].theta_offset)};
    cd.q_min[i] = double(chain.q_min[i]); cd.q_max[i] = double(chain.q_max[i]);
    cd.qd_max[i] = double(chain.qd_max[i]); cd.qdd_max[i] = double(chain.qdd_max[i]);
  }
  const JointVector<double, kMaxJoints> qq = q.template cast<double>(), qn = qd_n.template cast<double>();
  WireModel<double, kMaxJoints> w;
  if (wire_model(cd, qq, qn, w) != Status::Ok) return -1e9;
  double T = double(braking.Tr) + double(braking.Tb);  // constant policy
  if (braking.mode == BrakingPolicy<S>::Adaptive) {
    double m = 0;
    for (std::size_t i = 0; i < chain.n_joints; ++i) m = std::max(m, std::fabs(qn[Eigen::Index(i)]) / double(braking.qdd_max[i]));
    T = double(braking.Tr) + delta * m;
  }
  const double k = delta * T;
  double worst = 1e9;
  const int kSamples = 200;
  for (std::size_t l = 0; l + 1 < w.n_frames; ++l) {
    // A link at rest cannot violate eq. (1) (clearance 0 here): the core never limits it.
    if (w.velocity[l].isZero(0) && w.velocity[l + 1].isZero(0)) continue;
    for (int i = 0; i <= kSamples; ++i) {
      const double s = double(i) / kSamples;
      const Vec3<double> r = w.origin[l] + s * (w.origin[l + 1] - w.origin[l]);
      const Vec3<double> v = w.velocity[l] + s * (w.velocity[l + 1] - w.velocity[l]);
      const Vec3<double> ctr = r + 0.5 * k * v;
      const double rad = 0.5 * k * v.norm();
      for (std::size_t j = 0; j < n; ++j)
        worst = std::min(worst, shape_dist(shapes[j], ctr) - margin - rad);
    }
  }
  return worst;
}

}  // namespace dz::fw::test
