// Fixed-size linear algebra used by the core. Only fixed-size Eigen types are allowed.
#pragma once
#ifndef EIGEN_NO_MALLOC
#define EIGEN_NO_MALLOC
#endif
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()
#include <cmath>
#include <limits>

namespace dz {
// Forces inlining where gcc's -O3 heuristics keep a small hot helper out of line (issue 12,
// eighth round: the candidate pass's two lambdas and the triangle closed form's `inside` test,
// measured by callgrind in docs/performance.md item 16). No effect on the values computed.
#if defined(__GNUC__)
#define DZ_HOT_INLINE __attribute__((always_inline))
#else
#define DZ_HOT_INLINE
#endif


template <class S>
using Vec3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Mat3 = Eigen::Matrix<S, 3, 3>;
template <class S>
using Mat4 = Eigen::Matrix<S, 4, 4>;

template <class S>
inline bool is_finite(S x) {
  return std::isfinite(x);
}

// x * 0 is +-0 for every finite x and NaN for +-inf and NaN, and a sum of +-0 is +-0 (no
// overflow is possible), so the sum below is 0 exactly when every component is finite. One
// comparison, no branch per component (the core checks vectors on every hot path). Needs IEEE
// arithmetic (no -ffast-math / -ffinite-math-only, which the build never uses).
template <class S>
inline S finite_probe(S x) {
  return x * S(0);
}
template <class S>
inline S finite_probe(const Vec3<S>& v) {
  return v.x() * S(0) + v.y() * S(0) + v.z() * S(0);
}
template <class S>
inline bool is_finite(const Vec3<S>& v) {
  return finite_probe(v) == S(0);
}
// Every argument finite (scalars and Vec3s): one comparison for all of them.
template <class S, class... T>
inline bool all_finite(const T&... v) {
  return (S(0) + ... + finite_probe<S>(v)) == S(0);
}

// |v|_inf inline: Eigen's lpNorm<Infinity>() is an out-of-line reduction in gcc 12's -O3 build
// (13 instructions and a call per vector; the slacks and broad tests compute it on every
// narrow-phase query). The same value for finite components, exactly (a max rounds nothing). A
// NaN component can give NaN or be dropped, as with Eigen's: callers test finiteness on their own.
template <class S>
inline S inf_norm(const Vec3<S>& v) {
  const S x = std::fabs(v.x()), y = std::fabs(v.y()), z = std::fabs(v.z());
  const S m = y > x ? y : x;
  return z > m ? z : m;
}

// std::fmin / std::fmax without the library call (glibc's x86-64 fmin is an out-of-line
// function; the core calls them on every hot path). The same rule: a NaN argument is ignored,
// NaN only if both are; for ordered arguments b < a ? b : a (fmax: b > a ? b : a), the same
// value as the library (CoreProbes.*). Of two equal arguments the first is returned, as glibc's
// x86-64 call does for +0 and -0 (C leaves that sign open; vminnm on the Cortex-M7 answers -0
// for both orders, as it did before); the core never depends on the sign of a zero min or max.
#if defined(__ARM_FEATURE_NUMERIC_MAXMIN) || (defined(__ARM_ARCH_7EM__) && defined(__ARM_FP) && __ARM_FP == 14)
// ARMv8, and the Cortex-M7 (ARMv7E-M with FPv5-D16, the only one with a double FPU): std::fmin /
// std::fmax are the single instructions vminnm / vmaxnm, the same value and NaN rule as below;
// kept (a compare and select costs more instructions there).
template <class S>
inline S min_num(S a, S b) {
  return std::fmin(a, b);
}
template <class S>
inline S max_num(S a, S b) {
  return std::fmax(a, b);
}
#else
template <class S>
inline S min_num(S a, S b) {
  if (b != b) return a;
  if (a != a) return b;
  return b < a ? b : a;
}
template <class S>
inline S max_num(S a, S b) {
  if (b != b) return a;
  if (a != a) return b;
  return b > a ? b : a;
}
#endif

// Machine epsilon of the scalar, as a named helper so numerics read like the review.
template <class S>
constexpr S eps() {
  return std::numeric_limits<S>::epsilon();
}

}  // namespace dz
