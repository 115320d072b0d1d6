// The product entries of the delta-search and of the closed form: they take the braking policy
// only from a validated, STRICT parameter set (safety_params.hpp), so an unvalidated or idealised
// BrakingPolicy (e.g. T_r = 0) cannot reach them. cfg.braking is ignored and replaced by
// params.braking(). An unbuilt set or a PaperReproduction set answers InvalidArgument, delta = 0.
// The raw overloads (delta_search.hpp, closed_form.hpp) stay for reproduction studies and tests.
#pragma once
#include <cstddef>

#include "safety/search/closed_form.hpp"
#include "safety/search/delta_search.hpp"
#include "safety/search/safety_params.hpp"

namespace dz {

template <class S>
inline bool is_product_params(const SafetyParams<S>& params) {
  return params.valid() && params.profile() == ParamsProfile::Strict;
}

// ws: the caller's scratch state (search_workspace.hpp), statically allocated on the target.
template <class S, std::size_t N>
DeltaResult<S> delta_search(const DhChain<S, N>& chain, const JointVector<S, N>& q,
                            const JointVector<S, N>& qd_n, const ObstacleSet<S>& obstacles,
                            const SafetyParams<S>& params, const SearchConfig<S>& cfg,
                            SearchWorkspace& ws) {
  if (!is_product_params(params)) {
    DeltaResult<S> r;  // InvalidArgument, delta 0
    return r;
  }
  SearchConfig<S> c = cfg;
  c.braking = params.braking();
  return delta_search(chain, q, qd_n, obstacles, c, ws);
}
// Same, workspace on the stack (about 21 KiB): host tools and tests.
template <class S, std::size_t N>
DeltaResult<S> delta_search(const DhChain<S, N>& chain, const JointVector<S, N>& q,
                            const JointVector<S, N>& qd_n, const ObstacleSet<S>& obstacles,
                            const SafetyParams<S>& params, const SearchConfig<S>& cfg) {
  SearchWorkspace ws;
  return delta_search(chain, q, qd_n, obstacles, params, cfg, ws);
}

template <class S, std::size_t N>
ClosedFormResult<S> closed_form_delta(const DhChain<S, N>& chain,
                                      const kin_detail::JointArg<S, N>& q,
                                      const kin_detail::JointArg<S, N>& qd_n,
                                      const ClosedFormObstacles<S>& obs,
                                      const SafetyParams<S>& params, S delta_stop = S(1)) {
  if (!is_product_params(params)) {
    ClosedFormResult<S> r;  // InvalidArgument, delta 0
    return r;
  }
  return closed_form_delta(chain, q, qd_n, obs, params.braking(), delta_stop);
}

}  // namespace dz
