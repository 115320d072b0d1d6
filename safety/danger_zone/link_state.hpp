// State of one link (wire model): endpoints r_a, r_b, their linear velocities, and the angular
// velocity omega of the link's body (needed for thick links only, see link_moves).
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
  // rad/s. Zero for a hand-built state: a caller that builds LinkState itself for a thick link
  // must set it (link_states() does), otherwise a link spinning about its segment reads at rest.
  Vec3<S> omega{Vec3<S>::Zero()};

  Status validate() const {
    return (is_finite(r_a) && is_finite(r_b) && is_finite(v_a) && is_finite(v_b) &&
            is_finite(omega))
               ? Status::Ok
               : Status::NonFinite;
  }
  // r_s = r_a + s (r_b - r_a), v_s = v_a + s (v_b - v_a)   (Section II)
  Vec3<S> r(S s) const { return r_a + s * (r_b - r_a); }
  Vec3<S> v(S s) const { return v_a + s * (v_b - v_a); }
};

// Whether a link can move at all (a link at rest cannot violate eq. (1) and never limits delta).
// A segment moves iff an end point moves (a rigid segment's point velocities interpolate its end
// velocities). A THICK link (clearance > 0) also moves when it only spins about its own segment:
// its end points stay, its surface does not. Then beta* = 0 (a human inside the clearance) must
// still give delta = 0 (eqs. 17-18). Every method of the search and the closed form use this.
template <class S>
inline bool link_moves(const LinkState<S>& l, S clearance) {
  if (!(l.v_a.isZero(S(0)) && l.v_b.isZero(S(0)))) return true;
  return clearance > S(0) && !l.omega.isZero(S(0));
}

}  // namespace dz
