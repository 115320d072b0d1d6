// A human model sampled once on a fixed grid (default 120 Hz, the mocap rate) over [0, t_end]:
// joint positions at any t by linear interpolation between samples (clamped at the ends), and
// the largest displacement of every joint over a time window. Perception and the referee read
// the same track, so both see one truth.
#pragma once
#include <vector>

#include "sim/human/human_model.hpp"

namespace dz::sim {

class HumanTrack {
 public:
  HumanTrack(const HumanModel& model, double t_end, double rate_hz = 120.0);
  std::vector<Vec3<double>> joints(double t) const;
  // max over samples t_i in [t0, t1] (and t0, t1 themselves) of |p_j(t_i) - p_j(t0)|, per joint.
  // The track is piecewise linear, so this is the exact largest displacement of the track.
  std::vector<double> max_displacement(double t0, double t1) const;
  double t_end() const { return t_end_; }
  double sample_period() const { return dt_; }
  std::size_t n_joints() const { return n_; }

 private:
  double dt_, t_end_;
  std::size_t n_;
  std::vector<std::vector<Vec3<double>>> s_;
};

}  // namespace dz::sim
