// Broad phase of channel 2: the cover spheres that can reach some link's EXACT zone at some
// delta in [0, d]. The zone of link point s is the ball B(r_s + k v_s, k |v_s|) with
// k = delta T(delta) / 2 <= d T(d) / 2 (eq. 3, braking.hpp; k is increasing), so it lies within
// t |v_s| <= t max(|v_a|, |v_b|) of r_s (|v_s| is convex in s) with the reach time
// t = d T(d) (= T(1) for d = 1). A sphere farther than that from every link segment can never
// hold delta below d and is dropped (the closed form accepts any subset of the
// human containing the spheres it is applied to, docs/braking-and-margins.md). Thick links
// (clearance > 0, eqs. 15-18) scale the zone by 1/beta*: nothing is pruned then. Distances are
// compared with an outward slack of 1e-3 relative + 1 mm, so rounding never drops a sphere.
#pragma once
#include <cmath>

#include "firmware/channel2/cover.hpp"
#include "safety/kinematics/wire_model.hpp"
#include "safety/search/closed_form_bounds.hpp"

namespace dz::fw {

template <class S, std::size_t N>
inline void prune_cover(const SphereCover<S>& in, const WireModel<S, N>& w,
                        const DhChain<S, N>& chain, S reach_time, SphereCover<S>& out) {
  const std::size_t nl = w.n_frames >= 2 && w.n_frames <= N + 2 ? w.n_frames - 1 : 0;
  bool thick = false;
  for (std::size_t i = 0; i < nl; ++i) thick = thick || !(chain.clearance[i] == S(0));  // bound: N + 1
  out.n = 0;
  for (std::size_t j = 0; j < in.n && j < kMaxCoverSpheres; ++j) {  // bound: kMaxCoverSpheres
    bool keep = thick || nl == 0 || !(reach_time >= S(0)) || !is_finite(reach_time);  // NaN: keep everything
    for (std::size_t i = 0; i < nl && !keep; ++i) {  // bound: N + 1
      const S vmax = std::fmax(w.velocity[i].norm(), w.velocity[i + 1].norm());
      const S reach = reach_time * vmax;
      S d2 = S(0);
      (void)cf_detail::segment_closest(w.origin[i], w.origin[i + 1], in.s[j].c, d2);
      const S gap = std::sqrt(d2) - in.s[j].r;
      keep = !(gap > reach * S(1.001) + S(1e-3));  // NaN keeps
    }
    if (keep) out.s[out.n++] = in.s[j];
  }
}

}  // namespace dz::fw
