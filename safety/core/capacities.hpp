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
// Shared vertex pool of all polytope obstacles of one query (search/obstacle_set.hpp).
// WCET: a whole pass over the set (validate, broad-phase setup) is O(kMaxShapes + this).
inline constexpr std::size_t kMaxObstacleVertices = 2048;
// Round-cone pieces of the Exact zone method (search/zone_policies.hpp, residual bound there).
// WCET: every exact zone query is this many GJK calls.
inline constexpr std::size_t kExactPieces = 32;

// GJK iteration cap. Hitting it answers "collision" (GjkStatus::CapReached).
inline constexpr std::uint32_t kGjkMaxIterations = 64;

// Bisection steps of the delta-search. ceil(log2(1/tol)) is capped by this.
inline constexpr std::uint32_t kBisectionMaxSteps = 32;

// ---- Input domain of the certified core (docs/safety-domain.md). ----------------------------
// Every input of the delta-search is checked against these; outside -> Status::OutOfRange and
// delta = 0. Every intermediate danger zone is checked against kMaxZoneExtent; outside (or
// NaN/Inf) -> that zone COLLIDES (never "free"). The values keep every operand that GJK sees
// inside its tolerance contract ("coordinates within 10 m", safety/gjk/gjk.hpp), and keep all
// squared norms far from overflow in float (10^2 << 3.4e38) and rounding far below the touch
// tolerance.

// m. Absolute value of every coordinate (per component, base frame) of an obstacle point,
// centre, capsule end, triangle or polytope vertex, and of every robot frame origin O_k.
// Protects: GJK's 10 m contract (with kMaxShapeRadius, every obstacle support point is within
// kMaxCoordinate + kMaxShapeRadius = 10 m) and the broad phase's squared distances.
// 8 m exceeds the reach of every supported robot (<= 3 m) plus the shared workspace around it.
inline constexpr double kMaxCoordinate = 8.0;
// m. Obstacle radius + human margin (r + margin of ObstacleSet::add_*), and separately the set's
// GJK touch tolerance. A human body part is < 0.5 m in radius; 2 m also allows a whole-body
// sphere with a large margin. Protects: support points within 10 m (see kMaxCoordinate).
inline constexpr double kMaxShapeRadius = 2.0;
// m. Clearance Delta_i of a thick link (eqs. 15-18). Same order as kMaxShapeRadius.
inline constexpr double kMaxClearance = 2.0;
// s. Constant T_b, reaction time T_r, and the adaptive T_b(1) = T_r + max_i |qd_n,i|/qdd_max,i
// (eq. 14). Real stops take < 2 s; 10 s leaves margin. Protects: the zone scale delta*T_b/2 and
// products like T_b (r_o - r_s).v_s from overflow (the 1e200 s bug).
inline constexpr double kMaxBrakingTime = 10.0;
// rad. |q_i| of every joint value and every joint limit (DhChain::validate: q_min >= -this,
// q_max <= this); the delta-search also refuses q outside the chain's own [q_min, q_max] and
// |qd_n,i| > qd_max,i (check_joint_limits). 64 rad (10.2 turns) covers every supported robot
// (the Comau's +-2700 deg joint 6 is 47.1 rad). Protects: the FK error budget. dh_step forms
// cos/sin(q + theta) by the angle-addition formula, so the argument rounding u |q + theta| of the
// naive sum (5.7e-4 m at q = 1e4 rad in float) never enters; what remains is the accuracy of
// sin/cos at |q| <= 64 rad, verified by tests/search/test_review_regressions.cpp (JointDomain.*)
// against long double, and the float FK error there (docs/safety-domain.md, "FK error budget").
inline constexpr double kMaxJointAngle = 64.0;
// m/s. Euclidean norm |v| of every frame-origin velocity at the nominal qd_n (delta = 1).
// Cobots move < 2 m/s, industrial arms < 10 m/s. Protects: k |v| and |v|^2 from overflow.
inline constexpr double kMaxLinkSpeed = 100.0;
// m. Danger-zone extent: for every zone (and Exact piece) at every bisection step, each support
// point must satisfy |x_i| <= |o_i| + R <= kMaxZoneExtent. A zone beyond this is NOT an input
// error (it is the legitimate consequence of a large T_b* = T_b / beta* when a thick link is
// near the human, or of a large T_b |v|): it counts as a COLLISION, so the bisection returns the
// largest delta whose zone is inside the domain and verified free. 10 m = GJK's contract.
inline constexpr double kMaxZoneExtent = 10.0;
static_assert(kMaxCoordinate + kMaxShapeRadius <= kMaxZoneExtent,
              "obstacle support points must lie inside the GJK domain");
static_assert(kMaxCoordinate < kMaxZoneExtent, "a resting link's zone must be inside the domain");

}  // namespace dz
