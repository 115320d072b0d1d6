// Explicit instantiations of GJK for every pair of primitive shapes and the analytic danger
// zone, in float and double, so that all of them compile under the safety flags.
#include "safety/danger_zone/danger_zone.hpp"
#include "safety/geometry/shapes.hpp"
#include "safety/gjk/gjk.hpp"

namespace dz {

#define DZ_GJK_PAIR(S, A, B)                                                    \
  template GjkResult<S> gjk_distance<S, A<S>, B<S>>(const A<S>&, const B<S>&); \
  template GjkResult<S> gjk_intersect<S, A<S>, B<S>>(const A<S>&, const B<S>&);

#define DZ_GJK_ROW(S, A)            \
  DZ_GJK_PAIR(S, A, Point)          \
  DZ_GJK_PAIR(S, A, Sphere)         \
  DZ_GJK_PAIR(S, A, Capsule)        \
  DZ_GJK_PAIR(S, A, Triangle)       \
  DZ_GJK_PAIR(S, A, ConvexPolytope) \
  DZ_GJK_PAIR(S, A, DangerZone)

#define DZ_GJK_ALL(S)             \
  DZ_GJK_ROW(S, Point)            \
  DZ_GJK_ROW(S, Sphere)           \
  DZ_GJK_ROW(S, Capsule)          \
  DZ_GJK_ROW(S, Triangle)         \
  DZ_GJK_ROW(S, ConvexPolytope)   \
  DZ_GJK_ROW(S, DangerZone)

DZ_GJK_ALL(float)
DZ_GJK_ALL(double)

#undef DZ_GJK_ALL
#undef DZ_GJK_ROW
#undef DZ_GJK_PAIR

}  // namespace dz
