// GJK-side working copy of a vertex-list shape (ConvexPolytope, SampledHull: shapes whose
// support is the argmax of d.v over a vertex list) for the duration of one GJK run: the vertices
// in structure-of-arrays layout, padded to whole SIMD blocks, so that every support call is one
// branch-free vector pass (d.v for 2 doubles / 4 floats per operation, running maximum) plus a
// search for the first vertex attaining the maximum (exact vector ==). Built once per run (one pass over the
// vertices); the shape's centre is taken as given.
//
// Exactness: d.v is evaluated as (d_x v_x + d_y v_y) + d_z v_z, the order of dot3() in
// shapes.hpp, so support(d) returns the very vertex the shape's own support(d) returns (argmax_dot: largest
// rounded d.v, lowest index on ties; padding lanes repeat vertex 0 and so never win a tie); tested
// bitwise in tests/gjk/test_gjk.cpp for both the vector and the scalar lane code.
// Non-finite d (or a NaN dot product) returns vertex 0, as argmax_dot does; GJK's finiteness
// checks then answer collision.
// Stack: 3 C' scalars for the copy plus C' per support call (C' = C rounded up to a block): 4 KiB
// double / 2 KiB float for a 128-vertex polytope, 14 KiB / 7 KiB for SampledHull435.
// WCET: the copy is O(n); each support call is 2 passes over ceil(n / block) blocks.
#pragma once
#include <cstddef>

#include "safety/core/vec.hpp"

namespace dz {
namespace gjk_detail {

// SIMD width in scalars (16-byte vectors: SSE2 on the host; GCC lowers them to scalar code on
// targets without vector units, so the arithmetic and its rounding are the same everywhere).
template <class S>
constexpr std::size_t lanes() {
  return 16 / sizeof(S);
}

#if defined(__GNUC__)
#define DZ_HAVE_VECTOR_EXT 1
template <class S>
struct VecOf;
template <>
struct VecOf<float> {
  typedef float type __attribute__((vector_size(16)));
};
template <>
struct VecOf<double> {
  typedef double type __attribute__((vector_size(16)));
};
#else
#define DZ_HAVE_VECTOR_EXT 0
#endif

template <class S, std::size_t C>
class PackedVertices {
 public:
  static constexpr std::size_t kLanes = lanes<S>();
  static constexpr std::size_t kBlock = 2 * kLanes;  // two vectors per step (independent chains)
  static constexpr std::size_t kPadded = (C + kBlock - 1) / kBlock * kBlock;

  // v[0..n) with n in [1, C] (checked by the caller, Prepared in support.hpp).
  PackedVertices(const Vec3<S>* v, std::size_t n, const Vec3<S>& center) : src_(v), c_(center) {
    n_ = n >= 1 && n <= C ? n : 0;
    const std::size_t padded = (n_ + kBlock - 1) / kBlock * kBlock;
    for (std::size_t i = 0; i < padded; ++i) {  // bound: kPadded
      const Vec3<S>& w = v[i < n_ ? i : 0];  // padding repeats vertex 0 (never wins a tie)
      x_[i] = w.x();
      y_[i] = w.y();
      z_[i] = w.z();
    }
    blocks_ = padded / kBlock;
  }

  Vec3<S> center() const { return c_; }

  Vec3<S> support(const Vec3<S>& d) const { return src_[argmax(d, true)]; }
  // The same answer from the plain scalar lane loop (tests compare both paths).
  Vec3<S> support_scalar(const Vec3<S>& d) const { return src_[argmax(d, false)]; }

 private:
  std::size_t argmax(const Vec3<S>& d, bool vector_path) const {
    const S dx = d.x(), dy = d.y(), dz = d.z();
    S t[kPadded];
    const S mx = vector_path ? max_vector(dx, dy, dz, t) : max_scalar(dx, dy, dz, t);
    // First block holding the maximum (branch-free test per block), then its first lane. A
    // padding lane equal to mx repeats vertex 0, which then attains mx at index 0 first.
    for (std::size_t b = 0; b < blocks_; ++b) {  // bound: kPadded / kBlock
      const S* tb = t + b * kBlock;
      const bool hit = vector_path ? block_hits_vector(tb, mx) : block_hits_scalar(tb, mx);
      if (hit)
        for (std::size_t l = 0; l < kBlock; ++l)  // bound: kBlock
          if (tb[l] == mx) return b * kBlock + l < n_ ? b * kBlock + l : 0;
    }
    return 0;  // NaN maximum (non-finite d): vertex 0, as ConvexPolytope::support
  }

  // Does block tb[0..kBlock) hold mx? (exact ==, so both forms give the same answer)
  static bool block_hits_scalar(const S* tb, S mx) {
    unsigned hit = 0;
    for (std::size_t l = 0; l < kBlock; ++l) hit |= tb[l] == mx ? 1u : 0u;  // bound: kBlock
    return hit != 0;
  }

  // Scalar reference of the vector loop: kBlock independent running maxima.
  S max_scalar(S dx, S dy, S dz, S* t) const {
    S m[kBlock];
    for (std::size_t l = 0; l < kBlock; ++l) m[l] = (dx * x_[l] + dy * y_[l]) + dz * z_[l];  // bound: kBlock
    for (std::size_t b = 0; b < blocks_; ++b)  // bound: kPadded / kBlock
      for (std::size_t l = 0; l < kBlock; ++l) {  // bound: kBlock
        const std::size_t i = b * kBlock + l;
        const S a = (dx * x_[i] + dy * y_[i]) + dz * z_[i];
        t[i] = a;
        m[l] = a > m[l] ? a : m[l];
      }
    S mx = m[0];
    for (std::size_t l = 1; l < kBlock; ++l) mx = m[l] > mx ? m[l] : mx;  // bound: kBlock
    return mx;
  }

#if DZ_HAVE_VECTOR_EXT
  S max_vector(S dx, S dy, S dz, S* t) const {
    using VS = typename VecOf<S>::type;
    VS X, Y, Z;
    for (std::size_t l = 0; l < kLanes; ++l) {  // bound: kLanes
      X[l] = dx;
      Y[l] = dy;
      Z[l] = dz;
    }
    VS m0 = (X * load(x_) + Y * load(y_)) + Z * load(z_);
    VS m1 = (X * load(x_ + kLanes) + Y * load(y_ + kLanes)) + Z * load(z_ + kLanes);
    for (std::size_t b = 0; b < blocks_; ++b) {  // bound: kPadded / kBlock
      const std::size_t i = b * kBlock, j = i + kLanes;
      const VS a0 = (X * load(x_ + i) + Y * load(y_ + i)) + Z * load(z_ + i);
      const VS a1 = (X * load(x_ + j) + Y * load(y_ + j)) + Z * load(z_ + j);
      store(t + i, a0);
      store(t + j, a1);
      m0 = a0 > m0 ? a0 : m0;  // lane-wise select: same rule as the scalar loop
      m1 = a1 > m1 ? a1 : m1;
    }
    S mx = m0[0];
    for (std::size_t l = 1; l < kLanes; ++l) mx = m0[l] > mx ? m0[l] : mx;  // bound: kLanes
    for (std::size_t l = 0; l < kLanes; ++l) mx = m1[l] > mx ? m1[l] : mx;  // bound: kLanes
    return mx;
  }
  // One vector compare per half block, lanes OR-ed as integers (no branch per lane).
  static bool block_hits_vector(const S* tb, S mx) {
    using VS = typename VecOf<S>::type;
    VS M;
    for (std::size_t l = 0; l < kLanes; ++l) M[l] = mx;  // bound: kLanes
    const auto e = (load(tb) == M) | (load(tb + kLanes) == M);  // lanes: 0 or -1
    auto any = e[0];
    for (std::size_t l = 1; l < kLanes; ++l) any |= e[l];  // bound: kLanes
    return any != 0;
  }
  static typename VecOf<S>::type load(const S* p) {
    typename VecOf<S>::type v;
    __builtin_memcpy(&v, p, sizeof(v));
    return v;
  }
  static void store(S* p, const typename VecOf<S>::type& v) { __builtin_memcpy(p, &v, sizeof(v)); }
#else
  S max_vector(S dx, S dy, S dz, S* t) const { return max_scalar(dx, dy, dz, t); }
  static bool block_hits_vector(const S* tb, S mx) { return block_hits_scalar(tb, mx); }
#endif

  const Vec3<S>* src_;
  alignas(16) S x_[kPadded];
  alignas(16) S y_[kPadded];
  alignas(16) S z_[kPadded];
  Vec3<S> c_;
  std::size_t n_{0};
  std::size_t blocks_{0};
};

}  // namespace gjk_detail
}  // namespace dz
