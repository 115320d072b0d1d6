// Compile-time capacities of the certified core. Every loop in safety/ is bounded by one
// of these names; docs/wcet.md gives each one's worst-case-execution-time consequence.
// Reaching a bound is the UNSAFE outcome: it yields delta = 0 / collision, never "free".
#pragma once
#include <cstddef>
#include <cstdint>

namespace dz {

// Kinematics. WCET: FK and Jacobian are O(kMaxJoints^2) 3-vector operations.
inline constexpr std::size_t kMaxJoints = 7;
// A chain may carry one fixed flange/tool row after the last joint (Panda).
inline constexpr std::size_t kMaxDhRows = kMaxJoints + 1;
// Frame origins O0..On (wire model), n <= kMaxDhRows.
inline constexpr std::size_t kMaxFrames = kMaxDhRows + 1;
// Links are segments O(i-1)->O(i).
inline constexpr std::size_t kMaxLinks = kMaxDhRows;

// Obstacles (human geometry) in one query. WCET: delta-search is linear in this.
inline constexpr std::size_t kMaxShapes = 512;
// Vertices of one convex polytope obstacle. WCET: one support call is O(this).
inline constexpr std::size_t kMaxPolytopeVertices = 128;

// GJK iteration cap. Hitting it answers "collision" (GjkStatus::CapReached).
inline constexpr std::uint32_t kGjkMaxIterations = 64;

// Bisection steps of the delta-search. ceil(log2(1/tol)) is capped by this.
inline constexpr std::uint32_t kBisectionMaxSteps = 32;

}  // namespace dz
