// State of one thin link (wire model): endpoints r_a, r_b and their linear velocities.
#pragma once
#include "safety/core/status.hpp"
#include "safety/core/vec.hpp"

namespace dz {

template <class S>
struct LinkState {
  Vec3<S> r_a{Vec3<S>::Zero()};
  Vec3<S> r_b{Vec3<S>::Zero()};
  Vec3<S> v_a{Vec3<S>::Zero()};
  Vec3<S> v_b{Vec3<S>::Zero()};

  Status validate() const {
    return (is_finite(r_a) && is_finite(r_b) && is_finite(v_a) && is_finite(v_b)) ? Status::Ok
                                                                                  : Status::NonFinite;
  }
  // r_s = r_a + s (r_b - r_a), v_s = v_a + s (v_b - v_a)   (Section II)
  Vec3<S> r(S s) const { return r_a + s * (r_b - r_a); }
  Vec3<S> v(S s) const { return v_a + s * (v_b - v_a); }
};

}  // namespace dz
