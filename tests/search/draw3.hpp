// Three random draws in a fixed order. V(d(g), d(g), d(g)) leaves the order of the three calls
// unspecified (gcc: right to left, clang: left to right), so the two compilers would test
// different scenes from the same seed (docs/numerics.md).
#pragma once

namespace dz::test {
template <class V, class Dist, class Rng>
V draw3(Dist& d, Rng& g) {
  const auto x = d(g);
  const auto y = d(g);
  const auto z = d(g);
  return V(x, y, z);
}
}  // namespace dz::test
