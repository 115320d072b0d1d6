// Perception model (docs/simulator.md section 3): a depth camera that captures the TRUE human
// (a HumanTrack) at `rate_hz` (30 Hz, Section V.A), delivers each frame `latency` seconds after
// capture, drops frames with probability `drop_probability`, and displaces every reported joint
// by a noise vector drawn uniformly in a ball of radius `noise` (bounded: the margins' Z_d covers
// it when noise <= Z_d). Frame k is captured at k / rate_hz. Every draw derives from (seed, k),
// so a frame's content does not depend on when or how often it is queried.
#pragma once
#include <cstdint>
#include <vector>

#include "sim/human/human_track.hpp"

namespace dz::sim {

struct PerceptionConfig {
  double rate_hz{30.0};
  double latency{0.0};           // s, capture -> available to the safety function
  double noise{0.0};             // m, radius of the bounded position noise
  double drop_probability{0.0};  // in [0, 1)
  std::uint64_t seed{1};
};

struct PerceivedHuman {
  bool valid{false};       // false before the first delivered frame
  double capture_time{0};  // s
  std::uint64_t frame{0};
  std::vector<Vec3<double>> joints;
  // age at wall time t (s): t - capture_time (latency plus the time since delivery)
  double age(double t) const { return t > capture_time ? t - capture_time : 0.0; }
};

class Perception {
 public:
  Perception(const HumanTrack& truth, PerceptionConfig cfg);
  // The newest frame delivered at or before wall time t (cached; t must not decrease).
  const PerceivedHuman& at(double t);
  const PerceptionConfig& config() const { return cfg_; }
  std::uint64_t dropped() const { return dropped_; }

 private:
  bool dropped(std::uint64_t k) const;
  PerceivedHuman capture(std::uint64_t k) const;
  const HumanTrack& truth_;
  PerceptionConfig cfg_;
  PerceivedHuman cur_;
  std::uint64_t next_{0};  // next frame index to consider
  std::uint64_t dropped_{0};
};

}  // namespace dz::sim
