#include "sim/perception/perception.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

namespace dz::sim {

namespace {
// SplitMix64 of (seed, k, stream): independent, reproducible per-frame streams.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
std::uint64_t frame_seed(std::uint64_t seed, std::uint64_t k, std::uint64_t stream) {
  return mix(mix(mix(seed) ^ k) ^ stream);
}
}  // namespace

Perception::Perception(const HumanTrack& truth, PerceptionConfig cfg) : truth_(truth), cfg_(cfg) {
  if (!(cfg.rate_hz > 0) || !(cfg.latency >= 0) || !(cfg.noise >= 0) ||
      !(cfg.drop_probability >= 0 && cfg.drop_probability < 1))
    throw std::invalid_argument(
        "perception: need rate > 0, latency >= 0, noise >= 0, 0 <= drop probability < 1");
}

bool Perception::dropped(std::uint64_t k) const {
  if (cfg_.drop_probability <= 0) return false;
  std::mt19937_64 g(frame_seed(cfg_.seed, k, 1));
  return std::uniform_real_distribution<double>(0, 1)(g) < cfg_.drop_probability;
}

PerceivedHuman Perception::capture(std::uint64_t k) const {
  PerceivedHuman p;
  p.valid = true;
  p.frame = k;
  p.capture_time = double(k) / cfg_.rate_hz;
  p.joints = truth_.joints(p.capture_time);
  if (cfg_.noise > 0) {
    std::mt19937_64 g(frame_seed(cfg_.seed, k, 2));
    std::uniform_real_distribution<double> u(-1, 1);
    for (auto& x : p.joints) {
      Vec3<double> n;
      do { n = Vec3<double>(u(g), u(g), u(g)); } while (n.squaredNorm() > 1);  // in the ball
      x += cfg_.noise * n;
    }
  }
  return p;
}

const PerceivedHuman& Perception::at(double t) {
  // Frames delivered by t: k / rate + latency <= t.
  for (;;) {
    const double avail = double(next_) / cfg_.rate_hz + cfg_.latency;
    if (avail > t + 1e-12) break;
    if (dropped(next_)) ++dropped_;
    else cur_ = capture(next_);
    ++next_;
  }
  return cur_;
}

}  // namespace dz::sim
