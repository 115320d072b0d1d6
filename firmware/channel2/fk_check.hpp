// Channel 2's own forward kinematics: the product of the four elementary homogeneous transforms
// of every DH row (standard: Rz(q + theta) Tz(d) Tx(a) Rx(alpha); modified: Rx(alpha) Tx(a)
// Rz(q + theta) Tz(d); docs/kinematics.md), written independently of the core's dh_step (which
// forms R and t in closed form with the angle-addition formula). Compared with the core's wire
// model frame origins: a difference above the tolerance is a channel disagreement.
#pragma once
#include <cmath>
#include <cstddef>

#include "safety/core/status.hpp"
#include "safety/core/vec.hpp"
#include "safety/kinematics/dh_chain.hpp"
#include "safety/kinematics/wire_model.hpp"

namespace dz::fw {

namespace fk_detail {
// Rotation by th in the plane of axes (i, j): (i, j) = (0, 1) is Rz, (1, 2) is Rx.
template <class S>
inline Mat4<S> rot(S th, Eigen::Index i, Eigen::Index j) {
  Mat4<S> m = Mat4<S>::Identity();
  m(i, i) = std::cos(th); m(i, j) = -std::sin(th);
  m(j, i) = std::sin(th); m(j, j) = std::cos(th);
  return m;
}
template <class S>
inline Mat4<S> rot_z(S th) { return rot(th, 0, 1); }
template <class S>
inline Mat4<S> rot_x(S al) { return rot(al, 1, 2); }
template <class S>
inline Mat4<S> trans(S x, S z) {
  Mat4<S> m = Mat4<S>::Identity();
  m(0, 3) = x;
  m(2, 3) = z;
  return m;
}
template <class S>
inline Mat4<S> row_transform(DhConvention conv, const DhRow<S>& r, S q) {
  const S th = q + r.theta_offset;
  if (conv == DhConvention::Standard) return rot_z(th) * trans(S(0), r.d) * trans(r.a, S(0)) * rot_x(r.alpha);
  return rot_x(r.alpha) * trans(r.a, S(0)) * rot_z(th) * trans(S(0), r.d);
}
}  // namespace fk_detail

// Frame origins O0..On of the chain at q (n = chain.n_frames()). InvalidArgument for an invalid
// chain, NonFinite for NaN/Inf.
template <class S, std::size_t N>
inline Status fk_homogeneous(const DhChain<S, N>& chain, const S* q, Vec3<S> (&origin)[N + 2],
                             std::size_t& n_frames) {
  if (chain.validate() != Status::Ok) return Status::InvalidArgument;
  Mat4<S> T = Mat4<S>::Identity();
  origin[0] = Vec3<S>::Zero();
  for (std::size_t i = 0; i < chain.n_joints; ++i) {  // bound: N
    if (!is_finite(q[i])) return Status::NonFinite;
    T = T * fk_detail::row_transform(chain.convention, chain.row[i], q[i]);
    origin[i + 1] = T.template block<3, 1>(0, 3);
  }
  n_frames = chain.n_joints + 1;
  if (chain.has_flange) {
    T = T * fk_detail::row_transform(chain.convention, chain.flange, S(0));
    origin[n_frames] = T.template block<3, 1>(0, 3);
    ++n_frames;
  }
  for (std::size_t k = 0; k < n_frames; ++k)  // bound: N + 2
    if (!is_finite(origin[k])) return Status::NonFinite;
  return Status::Ok;
}

// Ok if every frame origin of `wire` is within `tol` (m, max norm) of channel 2's own FK;
// InternalMismatch otherwise (or for a different frame count).
template <class S, std::size_t N>
inline Status fk_cross_check(const DhChain<S, N>& chain, const S* q, const WireModel<S, N>& wire,
                             S tol, S& worst) {
  Vec3<S> o[N + 2];
  std::size_t nf = 0;
  worst = S(0);
  const Status st = fk_homogeneous(chain, q, o, nf);
  if (st != Status::Ok) return st;
  if (nf != wire.n_frames) return Status::InternalMismatch;
  for (std::size_t k = 0; k < nf; ++k) {  // bound: N + 2
    if (!is_finite(wire.origin[k])) return Status::InternalMismatch;
    const S d = (o[k] - wire.origin[k]).template lpNorm<Eigen::Infinity>();
    if (!(d <= worst)) worst = d;  // NaN propagates as a mismatch below
  }
  return worst <= tol ? Status::Ok : Status::InternalMismatch;
}

}  // namespace dz::fw
