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

template <class S>
inline bool is_finite(const Vec3<S>& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

// Machine epsilon of the scalar, as a named helper so numerics read like the review.
template <class S>
constexpr S eps() {
  return std::numeric_limits<S>::epsilon();
}

}  // namespace dz
