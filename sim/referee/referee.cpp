#include "sim/referee/referee.hpp"

#include <algorithm>
#include <cmath>

#include "safety/search/closed_form.hpp"
#include "sim/referee/segment_distance.hpp"

namespace dz::sim {

Referee::Referee(const DhChain<double, kMaxJoints>& chain, const HumanTrack& truth,
                 std::vector<std::pair<int, int>> bones, std::vector<double> radii,
                 const BrakingPolicy<double>& braking)
    : chain_(chain), truth_(truth), bones_(std::move(bones)), radii_(std::move(radii)),
      braking_(braking) {}

double Referee::separation(double t, const JointVec& q) const {
  const std::vector<Vec3<double>> p = truth_.joints(t);
  std::vector<Capsule> caps;
  for (std::size_t b = 0; b < bones_.size(); ++b)
    caps.push_back({p[std::size_t(bones_[b].first)], p[std::size_t(bones_[b].second)], radii_[b]});
  return robot_capsule_distance(chain_, q, caps);
}

namespace {
// Spheres covering capsules (a_b, b_b, r_b + grow_b): n = ceil(L / r) + 1 centres, spacing h,
// radius sqrt(r^2 + h^2 / 4) (a point within r of the axis is within that of a centre).
void cover(const std::vector<Vec3<double>>& p, const std::vector<std::pair<int, int>>& bones,
           const std::vector<double>& radii, const std::vector<double>& grow,
           std::vector<Sphere<double>>& out) {
  out.clear();
  for (std::size_t b = 0; b < bones.size(); ++b) {
    const std::size_t ia = std::size_t(bones[b].first), ib = std::size_t(bones[b].second);
    const double r = radii[b] + std::max(grow[ia], grow[ib]);
    const Vec3<double> a = p[ia], d = p[ib] - a;
    const double len = d.norm();
    const int n = std::max(1, int(std::ceil(len / r)));
    const double h = len / n, R = std::sqrt(r * r + 0.25 * h * h);
    for (int k = 0; k <= n; ++k) out.push_back({a + (double(k) / n) * d, R});
  }
}
}  // namespace

double Referee::delta_against(const std::vector<Sphere<double>>& spheres, const JointVec& q,
                              const JointVec& qd_n, Status& st) const {
  ClosedFormObstacles<double> obs;
  obs.spheres = spheres.data();
  obs.n_spheres = spheres.size();
  const ClosedFormResult<double> r = closed_form_delta(chain_, q, qd_n, obs, braking_);
  st = r.status;
  return r.status == Status::Ok ? r.delta : 0.0;
}

RefereeVerdict Referee::check(double t, const JointVec& q, const JointVec& qd_n, double s) const {
  RefereeVerdict v;
  BrakingLaw<double> law;
  v.status = make_braking_law(braking_, qd_n.data(), chain_.n_joints, law);
  if (v.status != Status::Ok) { v.violation = true; return v; }
  v.window = law.Tb(s);
  v.separation = separation(t, q);
  v.contact = v.separation <= 0;
  // Coarse: the capsules at t grown by their largest displacement over the window.
  std::vector<Sphere<double>> spheres;
  cover(truth_.joints(t), bones_, radii_, truth_.max_displacement(t, t + v.window), spheres);
  v.delta_ref = delta_against(spheres, q, qd_n, v.status);
  if (v.status != Status::Ok) { v.violation = s > 0; return v; }
  if (s > v.delta_ref + kRefereeTolerance) {
    // Sharp: the human at every track sample t_i of the window (and t, t + T), each capsule grown
    // by its displacement to the next sample (covers the linear motion between samples).
    const double step = truth_.sample_period();
    double best = 1;
    for (double ti = t; ti < t + v.window + step; ti += step) {
      const double t0 = std::min(ti, t + v.window), t1 = std::min(ti + step, t + v.window);
      cover(truth_.joints(t0), bones_, radii_, truth_.max_displacement(t0, t1), spheres);
      best = std::min(best, delta_against(spheres, q, qd_n, v.status));
      if (v.status != Status::Ok) { v.violation = s > 0; return v; }
    }
    v.delta_ref = best;
  }
  v.ok = true;
  v.violation = s > 0 && s > v.delta_ref + kRefereeTolerance;
  return v;
}

}  // namespace dz::sim
