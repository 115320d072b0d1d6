// Named loop bounds of the danger-zone module (what I would add to safety/core/capacities.hpp).
#pragma once
#include <cstddef>

namespace dz {

// exact_dz_distance(): coarse cells of s in [0, 1]. WCET: kDzDistanceCells + 1 evaluations of
// |x - o_s| - R_s (one sqrt each, two with R_s) before refinement.
inline constexpr std::size_t kDzDistanceCells = 64;
// Sub-cells of every coarse cell whose Lipschitz lower bound is below the best value found.
// WCET: at most kDzDistanceCells * kDzDistanceRefine further evaluations (1024).
inline constexpr std::size_t kDzDistanceRefine = 16;
// Golden-section polish of the best sub-cell. WCET: kDzGoldenSteps evaluations.
inline constexpr std::size_t kDzGoldenSteps = 48;

}  // namespace dz
