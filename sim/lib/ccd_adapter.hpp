// Diverse collision channel (host only): the same support functions run through libccd 2.1
// (double precision) ccdGJKIntersect and ccdMPRIntersect. See docs/gjk.md.
//
// libccd quirks handled here (docs/references.md, libccd's measured behaviour):
//  * the support callback receives an unnormalised direction (our shapes accept any d);
//  * ccdGJKIntersect answers "no intersection" when it reaches max_iterations (fail-UNSAFE):
//    we count support calls (1 before the loop + 1 per iteration) and, when the count shows
//    the cap was reached, answer collision;
//  * ccdMPRIntersect's refinement loop has no cap at all: we count its support calls and
//    answer collision when they exceed kCcdMaxIterations (it cannot be stopped earlier).
// Float shapes are evaluated in float (the direction is rounded to float, the support point
// widened back to double).
#pragma once
#include <cstdint>
#include <type_traits>
#include <utility>

#include "safety/core/vec.hpp"

namespace dz {
namespace sim {

// libccd's GJK iteration cap (its default is ULONG_MAX: unbounded).
inline constexpr unsigned long kCcdMaxIterations = 100;
// MPR boundary tolerance (m): MPR may answer "no intersection" for overlaps below this
// (libccd's default is 1e-4 m).
inline constexpr double kCcdMprTolerance = 1e-6;

struct CcdResult {
  bool collides{true};        // fail safe default
  bool cap_reached{false};    // the call count shows libccd hit its iteration cap
  int raw{0};                 // libccd's own answer (1 = intersect) before the cap mitigation
  std::uint32_t support_calls{0};  // calls of A.support plus calls of B.support
  std::uint32_t iterations{0};     // GJK: loop iterations; MPR: support evaluations
};

// Type-erased shape: object pointer, support and centre in double, and a call counter.
struct CcdShape {
  const void* obj{nullptr};
  void (*support)(const void* obj, const double* dir, double* out){nullptr};
  void (*center)(const void* obj, double* out){nullptr};
  mutable std::uint32_t calls{0};
};

// max_iterations is libccd's GJK cap (tests pass a tiny one to exercise the mitigation).
CcdResult ccd_gjk(const CcdShape& a, const CcdShape& b, unsigned long max_iterations = kCcdMaxIterations);
CcdResult ccd_mpr(const CcdShape& a, const CcdShape& b);

namespace ccd_detail {
template <class T>
using scalar_of = typename std::decay_t<decltype(std::declval<const T&>().center())>::Scalar;

template <class T>
void support_tramp(const void* obj, const double* dir, double* out) {
  using S = scalar_of<T>;
  const Vec3<S> d(static_cast<S>(dir[0]), static_cast<S>(dir[1]), static_cast<S>(dir[2]));
  const Vec3<S> p = static_cast<const T*>(obj)->support(d);
  out[0] = static_cast<double>(p.x());
  out[1] = static_cast<double>(p.y());
  out[2] = static_cast<double>(p.z());
}

template <class T>
void center_tramp(const void* obj, double* out) {
  const auto p = static_cast<const T*>(obj)->center();
  out[0] = static_cast<double>(p.x());
  out[1] = static_cast<double>(p.y());
  out[2] = static_cast<double>(p.z());
}
}  // namespace ccd_detail

template <class T>
CcdShape make_ccd_shape(const T& shape) {
  CcdShape s;
  s.obj = &shape;
  s.support = &ccd_detail::support_tramp<T>;
  s.center = &ccd_detail::center_tramp<T>;
  return s;
}

template <class A, class B>
CcdResult ccd_intersect_gjk(const A& a, const B& b) {
  return ccd_gjk(make_ccd_shape(a), make_ccd_shape(b));
}

template <class A, class B>
CcdResult ccd_intersect_mpr(const A& a, const B& b) {
  return ccd_mpr(make_ccd_shape(a), make_ccd_shape(b));
}

}  // namespace sim
}  // namespace dz
