// Scratch state of one delta-search (delta_search.hpp), owned by the caller so that it is
// statically allocated instead of on the stack: the GJK warm-start tables (2 x kMaxShapes
// WarmEntry, 20 KiB), the candidate list of the broad phase (kMaxShapes indices, 1 KiB) and the
// certified per-pair bounds (5 x kMaxShapes floats, 10 KiB).
// The search overwrites every entry it reads (no initialisation, no state carried between
// queries): the result does not depend on the workspace's previous contents. One workspace per
// concurrent caller (not shared between threads / interrupt levels).
#pragma once
#include <cstdint>

#include "safety/core/capacities.hpp"
#include "safety/search/obstacle_set.hpp"
#include "safety/search/zone_policies.hpp"

namespace dz {

// A certified free bound of one (link, obstacle) pair: certified at zone scale kcert with
// distance lower bound d (minus rounding slack), the pair is free for k < kfree = kcert + d / G,
// and its distance is at least G (kfree - max(k, kcert)) for k < kfree (nested zones below kcert).
struct FreeBound {
  float kfree;  // -1: none
  float kcert;
};

struct SearchWorkspace {
  // [0] the link being searched, [1] the link with the smallest bisection result so far.
  WarmEntry warm[2][kMaxShapes];
  std::uint16_t cand[kMaxShapes];  // broad-phase candidates of the link being searched
  // Certified steps (delta_search.hpp, PairBounds): per pair j of the link being searched,
  // free[0][j] (proven free for zone scales k < kfree, certified at kcert) and kcoll[j] (proven
  // colliding for k >= kcoll); free[1] keeps the bounds of the link with the smallest result so
  // far (the separation pass prunes with them).
  FreeBound free[2][kMaxShapes];
  float kcoll[kMaxShapes];
  // Separation pass: the broad gap of each obstacle cluster (obstacle_set.hpp), rounded down.
  float cluster_gap[kMaxObstacleClusters];
};

}  // namespace dz
