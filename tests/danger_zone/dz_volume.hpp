// Volumes for the Table III study (test side): the formulas live in sim/studies/volumes.hpp and
// sim/campaign/hammersley.hpp, shared with `dz sim table3` / `dz sim part2`.
#pragma once
#include "dz_test_util.hpp"
#include "sim/campaign/hammersley.hpp"
#include "sim/studies/volumes.hpp"

namespace dzt {

using dz::sim::ball_volume;
using dz::sim::exact_dz_volume;
using dz::sim::kPiD;
using dz::sim::radical_inverse;
using dz::sim::round_cone_volume;

// Hammersley QMC volume of {p : inside(p)} within the box [lo, hi].
template <class Inside>
double hammersley_volume(const V3& lo, const V3& hi, unsigned n, Inside inside) {
  dz::sim::QmcBox box;
  box.lo = lo;
  box.hi = hi;
  return dz::sim::hammersley_volume(box, n, inside);
}

}  // namespace dzt
