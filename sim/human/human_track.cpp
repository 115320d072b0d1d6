#include "sim/human/human_track.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dz::sim {

HumanTrack::HumanTrack(const HumanModel& model, double t_end, double rate_hz)
    : dt_(1.0 / rate_hz), t_end_(t_end) {
  if (!(rate_hz > 0) || !(t_end >= 0)) throw std::invalid_argument("human track: bad rate/end");
  const std::size_t m = std::size_t(std::ceil(t_end / dt_)) + 1;
  for (std::size_t i = 0; i < m; ++i) s_.push_back(model.joints(double(i) * dt_));
  n_ = s_[0].size();
}

std::vector<Vec3<double>> HumanTrack::joints(double t) const {
  const double x = std::clamp(t / dt_, 0.0, double(s_.size() - 1));
  const std::size_t i = std::min(std::size_t(x), s_.size() - 1);
  if (i + 1 >= s_.size()) return s_.back();
  const double u = x - double(i);
  std::vector<Vec3<double>> p = s_[i];
  for (std::size_t j = 0; j < n_; ++j) p[j] = (1 - u) * s_[i][j] + u * s_[i + 1][j];
  return p;
}

std::vector<double> HumanTrack::max_displacement(double t0, double t1) const {
  const std::vector<Vec3<double>> p0 = joints(t0), p1 = joints(t1);
  std::vector<double> d(n_, 0.0);
  for (std::size_t j = 0; j < n_; ++j) d[j] = (p1[j] - p0[j]).norm();
  const double a = std::max(0.0, t0 / dt_), b = std::min(double(s_.size() - 1), t1 / dt_);
  for (std::size_t i = std::size_t(std::ceil(a)); double(i) <= b; ++i)
    for (std::size_t j = 0; j < n_; ++j) d[j] = std::max(d[j], (s_[i][j] - p0[j]).norm());
  return d;
}

}  // namespace dz::sim
