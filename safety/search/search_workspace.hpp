// Scratch state of one delta-search (delta_search.hpp), owned by the caller so that it is
// statically allocated instead of on the stack: the GJK warm-start tables (2 x kMaxShapes
// WarmEntry, 20 KiB) and the candidate list of the broad phase (kMaxShapes indices, 1 KiB).
// The search overwrites every entry it reads (no initialisation, no state carried between
// queries): the result does not depend on the workspace's previous contents. One workspace per
// concurrent caller (not shared between threads / interrupt levels).
#pragma once
#include <cstdint>

#include "safety/core/capacities.hpp"
#include "safety/search/zone_policies.hpp"

namespace dz {

struct SearchWorkspace {
  // [0] the link being searched, [1] the link with the smallest bisection result so far.
  WarmEntry warm[2][kMaxShapes];
  std::uint16_t cand[kMaxShapes];  // broad-phase candidates of the link being searched
};

}  // namespace dz
