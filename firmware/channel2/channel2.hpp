// The independent second channel (1oo2D in spirit; docs/firmware.md, "Channels").
// Channel 1 (the product entry delta_search, validated_search.hpp): analytic round-cone zones
// (eq. 11), bounded GJK against the core's inflated ObstacleSet, bisection (Algorithm 2).
// Channel 2 (here): the closed form of eq. 3 on the whole link segment (closed_form.hpp: exact
// zone, no GJK, no bisection) against a sphere COVER of the inflated shapes built independently
// from the decoded frame (cover.hpp), plus its own homogeneous-matrix FK checked against the
// wire model (fk_check.hpp). Both channels are conservative: channel 2's delta2_lo is below the
// exact optimum against the cover, hence against the shapes (the cover contains them).
// Decision (delta1 = channel 1's verified value, band = Channel2Config::agree_band):
//   channel 2 status != Ok, or delta1 not in [0, 1]   -> Fault     delta 0
//   FK cross-check mismatch                           -> Disagree  delta 0
//   delta1 <= delta2_lo                               -> Confirmed delta1
//   delta2_lo < delta1 <= delta2_lo + band            -> Limited   delta2_lo (< delta1)
//   delta1 > delta2_lo + band                         -> Disagree  delta 0
// The output never exceeds delta2_lo nor delta1; the zones are nested in delta (braking.hpp),
// so it is verified by BOTH channels. "Limited" is channel 2's expected coarseness (cover
// spheres stick out of capsules by <= 0.8 % of R, of polytopes by more); beyond the band the
// difference is treated as a fault of one channel.
#pragma once
#include <cstdint>

#include "firmware/channel2/cover.hpp"
#include "firmware/channel2/fk_check.hpp"
#include "firmware/channel2/prune.hpp"
#include "safety/search/validated_search.hpp"

namespace dz::fw {

template <class S>
struct Channel2Config {
  S agree_band{S(0.25)};  // delta units, [0, 1]
  S fk_tol{S(1e-4)};      // m, max-norm difference of frame origins
};

enum class C2Verdict : std::uint8_t { Confirmed = 0, Limited = 1, Disagree = 2, Fault = 3 };

template <class S>
struct C2Outcome {
  C2Verdict verdict{C2Verdict::Fault};
  Status status{Status::InvalidArgument};  // channel 2's own status (closed form or FK)
  S delta_out{0};
  S delta2_lo{0};
  S delta2_hi{0};
  S fk_error{0};  // m
};

// delta2 = closed_form_delta over the cover (product entry: strict parameter set only).
// delta_stop: see closed_form_link_delta (default 1: the full value; channel2_check passes delta1).
template <class S, std::size_t N>
inline ClosedFormResult<S> channel2_delta(const DhChain<S, N>& chain, const JointVector<S, N>& q,
                                          const JointVector<S, N>& qd_n,
                                          const SphereCover<S>& cover,
                                          const SafetyParams<S>& params, S delta_stop = S(1)) {
  ClosedFormObstacles<S> obs;
  obs.spheres = cover.s;
  obs.n_spheres = cover.n;
  return closed_form_delta(chain, q, qd_n, obs, params, delta_stop);
}

// Pure decision of the table above, from channel 1's delta and channel 2's result.
template <class S>
inline C2Outcome<S> channel2_decide(S delta1, const ClosedFormResult<S>& c2, Status fk_status,
                                    S fk_error, const Channel2Config<S>& cfg) {
  C2Outcome<S> o;
  o.status = c2.status;
  o.delta2_lo = c2.delta;
  o.delta2_hi = c2.delta_upper;
  o.fk_error = fk_error;
  if (c2.status != Status::Ok || !(delta1 >= S(0) && delta1 <= S(1)) ||
      !(c2.delta >= S(0) && c2.delta <= S(1)) || !(cfg.agree_band >= S(0))) {
    o.verdict = C2Verdict::Fault;
    if (o.status == Status::Ok) o.status = Status::InternalMismatch;
    return o;
  }
  if (fk_status != Status::Ok) {
    o.verdict = C2Verdict::Disagree;
    o.status = fk_status;
    return o;
  }
  if (delta1 <= c2.delta) {
    o.verdict = C2Verdict::Confirmed;
    o.delta_out = delta1;
  } else if (delta1 <= c2.delta + cfg.agree_band) {
    o.verdict = C2Verdict::Limited;
    o.delta_out = c2.delta;
  } else {
    o.verdict = C2Verdict::Disagree;
  }
  return o;
}

// channel2_delta over the spheres of `cover` that can reach a zone at delta_stop (prune.hpp);
// `scratch` holds them. `wire` is the wire model at (q, qd_n).
// delta_stop = 1 (default): the same result as the unpruned call.
// delta_stop = d in [0, 1) (a checker confirming d): a dropped sphere is clear of every zone at
// d, hence at every delta <= d (nested zones); whenever the result lies below d it is the value
// over the whole cover, otherwise the result is >= d (what closed_form_link_delta guarantees).
template <class S, std::size_t N>
inline ClosedFormResult<S> channel2_delta_pruned(const DhChain<S, N>& chain,
                                                 const JointVector<S, N>& q,
                                                 const JointVector<S, N>& qd_n,
                                                 const WireModel<S, N>& wire,
                                                 const SphereCover<S>& cover,
                                                 const SafetyParams<S>& params,
                                                 SphereCover<S>& scratch, S delta_stop = S(1)) {
  BrakingLaw<S> law;
  const Status ls = make_braking_law(params.braking(), qd_n.data(), chain.n_joints, law);
  if (ls != Status::Ok) return channel2_delta(chain, q, qd_n, cover, params);  // answers the error
  // Reach time k(d) = d T(d) (prune.hpp) at d = delta_stop within [0, 1]; NaN or above 1 -> 1.
  const S d = delta_stop >= S(0) && delta_stop < S(1) ? delta_stop : S(1);
  prune_cover(cover, wire, chain, law.product(d), scratch);
  return channel2_delta(chain, q, qd_n, scratch, params, delta_stop);
}

// Channel 2 complete: FK cross-check of `wire` (the wire model the executive computed with the
// core at q, qd_n), closed form over the cover pruned at delta1, decision. Channel 2 CHECKS
// delta1 rather than recomputing its own optimum: its value is exact wherever it lies below
// delta1 (Limited, Disagree) and only known to be >= delta1 otherwise (Confirmed), so the
// verdict and delta_out are those of the full computation; delta2_lo of a Confirmed cycle is a
// lower bound of channel 2's optimum that is >= delta1.
template <class S, std::size_t N>
inline C2Outcome<S> channel2_check(const DhChain<S, N>& chain, const JointVector<S, N>& q,
                                   const JointVector<S, N>& qd_n, const WireModel<S, N>& wire,
                                   const SphereCover<S>& cover, const SafetyParams<S>& params,
                                   S delta1, const Channel2Config<S>& cfg,
                                   SphereCover<S>& scratch) {
  S fk_err = S(0);
  const Status fk = fk_cross_check(chain, q.data(), wire, cfg.fk_tol, fk_err);
  const ClosedFormResult<S> c2 = channel2_delta_pruned(chain, q, qd_n, wire, cover, params, scratch,
                                                           delta1);
  return channel2_decide(delta1, c2, fk, fk_err, cfg);
}

}  // namespace dz::fw
