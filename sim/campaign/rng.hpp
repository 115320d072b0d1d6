// Per-run randomness of a campaign (docs/sim-output.md): run k of a campaign with seed S draws from
// RunRng(S, k) only, so any run replays alone (--only K) and the output does not depend on --jobs
// or --shard. SplitMix64 (Steele, Lea, Flood 2014): portable, the same stream on every platform
// (std:: distributions are implementation-defined, so they are not used).
#pragma once
#include <cstdint>

namespace dz::sim {

class RunRng {
 public:
  RunRng(std::uint64_t seed, std::uint64_t run) : s_(mix(seed ^ mix(run + 0x632BE59BD9B4E019ull))) {}
  std::uint64_t next() { return mix(s_ += 0x9E3779B97F4A7C15ull); }
  double u01() { return double(next() >> 11) * 0x1.0p-53; }            // [0, 1)
  double uniform(double a, double b) { return a + (b - a) * u01(); }  // [a, b)
  // Uniform integer in [a, b] (b - a < 2^32; the modulo bias is below 2^-32).
  long uniform_int(long a, long b) { return a + long(next() % std::uint64_t(b - a + 1)); }

 private:
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t s_;
};

}  // namespace dz::sim
