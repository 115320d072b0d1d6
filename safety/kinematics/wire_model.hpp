// Wire model of the manipulator (paper Section IV.A): frame origins O0..On and their linear
// velocities v_k = sum_j J_j(k) qd_j from the geometric Jacobian, J_j(k) = w_j x (O_k - p_j),
// where (w_j, p_j) is the axis of joint j: (z_{j-1}, O_{j-1}) in standard DH and (z_j, O_j) in
// modified DH. Links are the segments O(i-1)->O(i); zero-length links are kept (single ball).
#pragma once
#include <Eigen/Geometry>  // cross(); vec.hpp only includes Eigen/Core

#include "safety/core/trig.hpp"
#include "safety/danger_zone/link_state.hpp"
#include "safety/kinematics/dh_chain.hpp"

namespace dz {

template <class S, std::size_t N>
struct WireModel {
  std::size_t n_frames{0};             // n_links + 1 (O0 = base frame origin)
  Vec3<S> origin[N + 2]{};             // O0..On in the base frame (m)
  Vec3<S> velocity[N + 2]{};           // dO_k/dt (m/s)
  // Added members: the joint axes used for the Jacobian, so callers can form J without FK.
  std::size_t n_joints{0};
  Vec3<S> joint_axis[N]{};             // unit axis w_j of joint j (0-based)
  Vec3<S> joint_point[N]{};            // a point p_j on that axis
  // Angular velocity of link i (segment O_i -> O_{i+1}): sum of qd_j w_j over the joints j <= i
  // (every joint for the flange link). Standard DH: exactly the joints that rotate the segment.
  // Modified DH: those (j < i) plus joint i, whose axis z_{i+1} passes through O_{i+1}: the
  // physical link the segment stands for spins with it (the Panda's base column O0 -> O1 lies on
  // joint 1's axis), so the sum is conservative. A link spinning about its own segment has still
  // end points but a moving surface when it is thick (eqs. 15-18): link_moves(), link_state.hpp.
  Vec3<S> link_omega[N + 1]{};
  // Eigen's fixed-size default constructor leaves the coefficients UNINITIALISED, so the `{}`
  // above does not zero these arrays: a frame never written (k >= n_frames, or O0 / v0 of a
  // hand-built model) would hold indeterminate values, and reading them is undefined behaviour
  // (clang folded wire_in_domain's comparisons on them to OutOfRange; docs/numerics.md). Zero
  // every entry here so that a default WireModel is the all-zero model, on every compiler.
  WireModel() {
    for (std::size_t k = 0; k < N + 2; ++k) {  // bound: N + 2 (= kMaxFrames for the preset)
      origin[k].setZero();
      velocity[k].setZero();
    }
    for (std::size_t j = 0; j < N; ++j) {  // bound: N (= kMaxJoints for the preset)
      joint_axis[j].setZero();
      joint_point[j].setZero();
    }
    for (std::size_t i = 0; i < N + 1; ++i) link_omega[i].setZero();  // bound: N + 1
  }
  // Jacobian column of origin k w.r.t. joint j (0-based): zero if joint j does not move O_k.
  Vec3<S> jacobian(std::size_t k, std::size_t j) const {
    if (j >= n_joints || k >= n_frames || k < j + 1) return Vec3<S>::Zero();
    return joint_axis[j].cross(origin[k] - joint_point[j]);
  }
};

// The preset capacity matches the core's named capacities (per-link arrays of the δ-search).
static_assert(kMaxJoints + 2 == kMaxFrames, "WireModel<S, kMaxJoints> holds kMaxFrames origins");
static_assert(kMaxJoints + 1 == kMaxLinks, "link_states<S, kMaxJoints> yields <= kMaxLinks links");

namespace kin_detail {

// One DH step: rotation and translation of A_i expressed in the previous frame.
template <class S>
inline void dh_step(DhConvention conv, const DhRow<S>& r, S q, Mat3<S>& R, Vec3<S>& t) {
  // cos/sin(q + theta) by angle addition: the rounding of the sum q + theta (u |q + theta|, i.e.
  // 5.7e-4 m of frame error at q = 1e4 rad in float) never occurs; the error is a few u whatever
  // |q| <= kMaxJointAngle (capacities.hpp). theta = 0 gives cos q, sin q exactly.
  // core_sin_cos (safety/core/trig.hpp): the same bits on host and target in float.
  S cq, sq, co, so, ca, sa;
  core_sin_cos(q, sq, cq);
  core_sin_cos(r.theta_offset, so, co);
  const S ct = cq * co - sq * so, st = sq * co + cq * so;
  core_sin_cos(r.alpha, sa, ca);
  if (conv == DhConvention::Standard) {
    // Rz(th) Rx(alpha); t = (a cos th, a sin th, d)
    R << ct, -st * ca, st * sa,  //
        st, ct * ca, -ct * sa,   //
        S(0), sa, ca;
    t << r.a * ct, r.a * st, r.d;
  } else {
    // Rx(alpha) Rz(th); t = (a, -d sin alpha, d cos alpha)
    R << ct, -st, S(0),      //
        ca * st, ca * ct, -sa,  //
        sa * st, sa * ct, ca;
    t << r.a, -r.d * sa, r.d * ca;
  }
}

}  // namespace kin_detail

// FK + geometric-Jacobian velocities of all frame origins.
// InvalidArgument for an invalid chain, NonFinite for NaN/Inf in q/qd (or an overflowing result).
// `out` is written only on Ok.
template <class S, std::size_t N>
Status wire_model(const DhChain<S, N>& chain, const kin_detail::JointArg<S, N>& q,
                  const kin_detail::JointArg<S, N>& qd, WireModel<S, N>& out) {
  if (chain.validate() != Status::Ok) return Status::InvalidArgument;
  const std::size_t n = chain.n_joints;
  for (std::size_t i = 0; i < n; ++i) {  // bound: N
    const Eigen::Index k = Eigen::Index(i);
    if (!is_finite(q[k]) || !is_finite(qd[k])) return Status::NonFinite;
  }
  WireModel<S, N> w;
  w.n_frames = chain.n_frames();
  w.n_joints = n;
  Mat3<S> R = Mat3<S>::Identity();
  Vec3<S> p = Vec3<S>::Zero();
  w.origin[0] = p;
  Mat3<S> Ri;
  Vec3<S> ti;
  const bool standard = chain.convention == DhConvention::Standard;
  for (std::size_t i = 0; i < n; ++i) {  // bound: N
    if (standard) {  // joint i+1 turns about z_i through O_i (frame before the step)
      w.joint_axis[i] = R.col(2);
      w.joint_point[i] = p;
    }
    kin_detail::dh_step(chain.convention, chain.row[i], q[Eigen::Index(i)], Ri, ti);
    p = p + R * ti;
    R = R * Ri;
    w.origin[i + 1] = p;
    if (!standard) {  // joint i+1 turns about z_{i+1} through O_{i+1} (frame after the step)
      w.joint_axis[i] = R.col(2);
      w.joint_point[i] = p;
    }
  }
  if (chain.has_flange) {
    kin_detail::dh_step(chain.convention, chain.flange, S(0), Ri, ti);
    p = p + R * ti;
    w.origin[n + 1] = p;
  }
  // v_k = sum_{j < min(k, n)} w_j x (O_k - p_j) qd_j   (geometric Jacobian, Section IV.A)
  for (std::size_t k = 0; k < w.n_frames; ++k) {  // bound: N + 2
    Vec3<S> v = Vec3<S>::Zero();
    const std::size_t nj = k < n ? k : n;
    for (std::size_t j = 0; j < nj; ++j) {  // bound: N
      v += w.joint_axis[j].cross(w.origin[k] - w.joint_point[j]) * qd[Eigen::Index(j)];
    }
    w.velocity[k] = v;
  }
  // omega_i = sum qd_j w_j over the joints that rotate link i (see WireModel::link_omega).
  // Running sum: link i adds joint i (if any) to link i-1's sum, in the same order as before.
  Vec3<S> om = Vec3<S>::Zero();
  for (std::size_t i = 0; i + 1 < w.n_frames; ++i) {  // bound: N + 1
    if (i < n) om += w.joint_axis[i] * qd[Eigen::Index(i)];
    w.link_omega[i] = om;
  }
  for (std::size_t k = 0; k < w.n_frames; ++k) {  // bound: N + 2
    if (!is_finite(w.origin[k]) || !is_finite(w.velocity[k])) return Status::NonFinite;
  }
  for (std::size_t i = 0; i + 1 < w.n_frames; ++i) {  // bound: N + 1
    if (!is_finite(w.link_omega[i])) return Status::NonFinite;
  }
  out = w;
  return Status::Ok;
}

// Input domain of the delta-search (docs/safety-domain.md): every frame origin within
// kMaxCoordinate per component and every origin velocity |v_k| <= kMaxLinkSpeed. NonFinite for
// NaN/Inf, OutOfRange beyond the limits, InvalidArgument for a bad frame count.
template <class S, std::size_t N>
Status wire_in_domain(const WireModel<S, N>& wire) {
  if (wire.n_frames < 1 || wire.n_frames > N + 2) return Status::InvalidArgument;
  for (std::size_t k = 0; k < wire.n_frames; ++k) {  // bound: N + 2
    if (!is_finite(wire.origin[k]) || !is_finite(wire.velocity[k])) return Status::NonFinite;
    if (!(wire.origin[k].template lpNorm<Eigen::Infinity>() <= S(kMaxCoordinate)) ||
        !(wire.velocity[k].norm() <= S(kMaxLinkSpeed)))
      return Status::OutOfRange;
  }
  return Status::Ok;
}

// Link i (0-based) = segment O_i -> O_{i+1} with the end velocities. Zero-length links are kept.
// InvalidArgument if the wire model has fewer than 2 or more than N + 2 frames; NonFinite on NaN.
template <class S, std::size_t N>
Status link_states(const WireModel<S, N>& wire, LinkState<S> (&out)[N + 1], std::size_t& n_links) {
  if (wire.n_frames < 2 || wire.n_frames > N + 2) return Status::InvalidArgument;
  const std::size_t nl = wire.n_frames - 1;
  for (std::size_t k = 0; k < wire.n_frames; ++k) {  // bound: N + 2
    if (!is_finite(wire.origin[k]) || !is_finite(wire.velocity[k])) return Status::NonFinite;
  }
  for (std::size_t i = 0; i < nl; ++i) {  // bound: N + 1
    if (!is_finite(wire.link_omega[i])) return Status::NonFinite;
  }
  for (std::size_t i = 0; i < nl; ++i) {  // bound: N + 1
    out[i].r_a = wire.origin[i];
    out[i].r_b = wire.origin[i + 1];
    out[i].v_a = wire.velocity[i];
    out[i].v_b = wire.velocity[i + 1];
    out[i].omega = wire.link_omega[i];
  }
  n_links = nl;
  return Status::Ok;
}

}  // namespace dz
