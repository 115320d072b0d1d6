// Explicit float/double instantiations of the braking, clearance, margin, parameter-set and
// closed-form templates, compiled with the safety flags so that both scalars are proven
// warning-free.
#include "safety/search/braking.hpp"
#include "safety/search/clearance.hpp"
#include "safety/search/closed_form.hpp"
#include "safety/search/margins.hpp"
#include "safety/search/safety_params.hpp"

namespace dz {

#define DZ_POLICIES_INSTANTIATE(S)                                                              \
  template struct BrakingPolicy<S>;                                                             \
  template struct BrakingLaw<S>;                                                                \
  template Status make_braking_law<S>(const BrakingPolicy<S>&, const S*, std::size_t,           \
                                      BrakingLaw<S>&);                                          \
  template Status make_braking_law<S, int(kMaxJoints)>(                                         \
      const BrakingPolicy<S>&, const Eigen::Matrix<S, int(kMaxJoints), 1>&, std::size_t,        \
      BrakingLaw<S>&);                                                                          \
  template Status zone_time<S>(const BrakingPolicy<S>&, const S*, std::size_t, S&);             \
  template Status zone_time<S, int(kMaxJoints)>(                                                \
      const BrakingPolicy<S>&, const Eigen::Matrix<S, int(kMaxJoints), 1>&, std::size_t, S&);   \
  template Status stopping_time<S>(const BrakingPolicy<S>&, const S*, std::size_t, S&);         \
  template Status zone_scale<S>(const BrakingPolicy<S>&, S, const S*, std::size_t, S&);         \
  template Status braking_time_estimate<S>(S, S, S, S&);                                        \
  template Status beta_star<S>(S, S, S&);                                                       \
  template struct ApparentBraking<S>;                                                           \
  template Status apparent_braking_time<S>(S, S, ApparentBraking<S>&);                          \
  template bool condition_15_holds<S>(const Vec3<S>&, const Vec3<S>&, S, S);                    \
  template struct MarginParams<S>;                                                              \
  template Status human_margin<S>(const MarginParams<S>&, S, S, S, S, S, S&);                   \
  template struct SafetyParamsSpec<S>;                                                          \
  template class SafetyParams<S>;                                                               \
  template Status make_safety_params<S>(const SafetyParamsSpec<S>&, SafetyParams<S>&);          \
  template Status make_paper_reproduction_params<S>(const SafetyParamsSpec<S>&,                 \
                                                    SafetyParams<S>&);                          \
  template Status human_margin<S>(const SafetyParams<S>&, S, const S*, std::size_t, S, S&);     \
  template Status human_margin<S, int(kMaxJoints)>(const SafetyParams<S>&, S,                   \
                                                   const Eigen::Matrix<S, int(kMaxJoints), 1>&, \
                                                   std::size_t, S, S&);                         \
  template struct Quadratic<S>;                                                                 \
  template Status point_product_bound<S>(const LinkState<S>&, const Vec3<S>&, S&);              \
  template Status sphere_product_bound<S>(const LinkState<S>&, const Sphere<S>&, S&, S&, S);    \
  template struct ClosedFormObstacles<S>;                                                       \
  template struct ClosedFormResult<S>;                                                          \
  template S segment_obstacle_distance<S>(const LinkState<S>&, const ClosedFormObstacles<S>&, int*); \
  template Status closed_form_link_delta<S>(const LinkState<S>&, const ClosedFormObstacles<S>&, \
                                            const BrakingLaw<S>&, S, S, S&, S&, int&, S);       \
  template ClosedFormResult<S> closed_form_delta<S>(const LinkState<S>*, std::size_t, const S*, \
                                                    const ClosedFormObstacles<S>&,              \
                                                    const BrakingLaw<S>&, S);                   \
  template ClosedFormResult<S> closed_form_delta<S, kMaxJoints>(                                \
      const DhChain<S, kMaxJoints>&, const JointVector<S, kMaxJoints>&,                         \
      const JointVector<S, kMaxJoints>&, const ClosedFormObstacles<S>&, const BrakingPolicy<S>&, S);

DZ_POLICIES_INSTANTIATE(float)
DZ_POLICIES_INSTANTIATE(double)

#undef DZ_POLICIES_INSTANTIATE

}  // namespace dz
