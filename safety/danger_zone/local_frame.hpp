// Local frame of a danger zone (Algorithm 1, lines 6-11): unit carrier n along o_a -> o_b and
// an orthonormal pair (s, t) spanning the plane normal to n, with (s, t, n) right-handed.
#pragma once
#include <Eigen/Geometry>

#include "safety/core/vec.hpp"

namespace dz {

template <class S>
constexpr S kPi = static_cast<S>(3.141592653589793238462643383279502884L);

template <class S>
struct LocalFrame {
  Vec3<S> n{Vec3<S>::UnitZ()};  // axis of the zone
  Vec3<S> s{Vec3<S>::UnitX()};  // first in-plane direction (the "s" of Fig. 3)
  Vec3<S> t{Vec3<S>::UnitY()};  // t = n x s
};

// n must be a unit vector. Line 8: s = (I - n n^T) e_x. Line 9: if s = 0 (n parallel to x) use
// e_y. The exact "s = 0" test is replaced by |s|^2 < 1/2, so s is never a rounding residue.
template <class S>
inline LocalFrame<S> local_frame(const Vec3<S>& n) {
  LocalFrame<S> f;
  f.n = n;
  Vec3<S> s = Vec3<S>::UnitX() - n.x() * n;  // line 8
  if (s.squaredNorm() < S(0.5)) {             // line 9: axis (almost) parallel to x
    s = Vec3<S>::UnitY() - n.y() * n;         // line 10
  }
  f.s = s / s.norm();  // line 11
  f.t = f.n.cross(f.s);
  return f;
}

}  // namespace dz
