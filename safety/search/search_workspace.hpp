// Scratch state of one delta-search (delta_search.hpp), owned by the caller so that it is
// statically allocated instead of on the stack: the GJK warm-start tables (2 x kMaxShapes
// WarmEntry, 20 KiB), the candidate list of the broad phase (kMaxShapes indices, 1 KiB) and the
// certified per-pair bounds (5 x kMaxShapes floats, 10 KiB).
// The search overwrites every entry it reads (no initialisation, no state carried between
// queries): the result does not depend on the workspace's previous contents. One workspace per
// concurrent caller (not shared between threads / interrupt levels).
#pragma once
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "safety/core/capacities.hpp"
#include "safety/search/obstacle_set.hpp"
#include "safety/search/zone_policies.hpp"

namespace dz {

// A certified free bound of one (link, obstacle) pair: certified at zone scale kcert with
// distance lower bound d (minus rounding slack), the pair is free for k < kfree = kcert + d / G,
// and its distance is at least G (kfree - max(k, kcert)) for k < kfree (nested zones below kcert).
struct FreeBound {
  float kfree;  // 0: none (every zone scale searched is > 0); all-zero bytes reset the table
  float kcert;
};

// Resets n <= kMaxShapes entries of a per-shape table to all-zero bytes, which is the "none"
// value of every table here (IEEE +0.0f, stamp 0): memset instead of a loop per entry. In
// chunks of kZeroChunkBytes: below glibc's rep-stosb threshold (2 KiB) its memset stays on
// vector stores, which valgrind counts as the hardware executes them (it counts every
// iteration of a rep stosb as one instruction). Bound: kMaxShapes * sizeof(T) / kZeroChunkBytes.
inline constexpr std::size_t kZeroChunkBytes = 1024;
template <class T>
inline void zero_entries(T* p, std::size_t n) {
  static_assert(std::is_trivially_copyable<T>::value, "memset needs a trivially copyable type");
  unsigned char* b = reinterpret_cast<unsigned char*>(p);
  const std::size_t bytes = (n < kMaxShapes ? n : kMaxShapes) * sizeof(T);
  for (std::size_t off = 0; off < bytes; off += kZeroChunkBytes)  // bound: see above
    std::memset(b + off, 0, bytes - off < kZeroChunkBytes ? bytes - off : kZeroChunkBytes);
}

// Copies n <= kMaxShapes entries of a per-shape table (the same chunks as zero_entries).
template <class T>
inline void copy_entries(T* dst, const T* src, std::size_t n) {
  static_assert(std::is_trivially_copyable<T>::value, "memcpy needs a trivially copyable type");
  unsigned char* d = reinterpret_cast<unsigned char*>(dst);
  const unsigned char* s = reinterpret_cast<const unsigned char*>(src);
  const std::size_t bytes = (n < kMaxShapes ? n : kMaxShapes) * sizeof(T);
  for (std::size_t off = 0; off < bytes; off += kZeroChunkBytes)  // bound: as zero_entries
    std::memcpy(d + off, s + off, bytes - off < kZeroChunkBytes ? bytes - off : kZeroChunkBytes);
}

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
