#include "sim/referee/segment_distance.hpp"

#include <algorithm>
#include <cmath>

#include "safety/kinematics/wire_model.hpp"

namespace dz::sim {

double segment_distance(const Vec3<double>& p1, const Vec3<double>& q1, const Vec3<double>& p2,
                        const Vec3<double>& q2) {
  const Vec3<double> d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kEps = 1e-18;
  double s = 0, t = 0;
  if (a <= kEps && e <= kEps) return r.norm();
  if (a <= kEps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kEps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), den = a * e - b * b;
      s = den > kEps ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) { t = 0; s = std::clamp(-c / a, 0.0, 1.0); }
      else if (t > 1) { t = 1; s = std::clamp((b - c) / a, 0.0, 1.0); }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

double robot_capsule_distance(const DhChain<double, kMaxJoints>& chain, const JointVec& q,
                              const std::vector<Capsule>& capsules) {
  WireModel<double, kMaxJoints> w;
  if (wire_model(chain, q, JointVec::Zero(), w) != Status::Ok) return 1e9;
  double d = 1e9;
  for (std::size_t i = 0; i + 1 < w.n_frames; ++i)
    for (const Capsule& c : capsules)
      d = std::min(d, segment_distance(w.origin[i], w.origin[i + 1], c.a, c.b) - c.r -
                          chain.clearance[i]);
  return d;
}

}  // namespace dz::sim
