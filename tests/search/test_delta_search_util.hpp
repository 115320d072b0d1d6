// Helpers of the delta-search tests: Comau chain, nominal states, link states, re-checks.
#pragma once
#include <gtest/gtest.h>

#include <random>

#include "safety/kinematics/presets.hpp"
#include "safety/search/delta_search.hpp"

namespace dz_test {
using namespace dz;

template <class S>
using Chain = DhChain<S, kMaxJoints>;
template <class S>
using JV = JointVector<S, kMaxJoints>;

template <class S>
inline Chain<S> comau() {
  Chain<S> c;
  EXPECT_EQ(make_preset(Preset::ComauSmartSix, c), Status::Ok);
  return c;
}

template <class S>
inline SearchConfig<S> config(ZoneMethod m = ZoneMethod::Analytic, S tol = S(1e-3)) {
  SearchConfig<S> c;
  c.method = m;
  c.tolerance = tol;
  c.braking.mode = BrakingPolicy<S>::Constant;
  c.braking.Tb = S(0.2823);
  return c;
}

template <class S>
inline SearchConfig<S> adaptive_config(const Chain<S>& chain, S Tr = S(0.05)) {
  SearchConfig<S> c = config<S>();
  c.braking.mode = BrakingPolicy<S>::Adaptive;
  c.braking.Tr = Tr;
  c.braking.n_joints = chain.n_joints;
  const double qdd[6] = {6.5, 8.5, 10, 15, 20, 20};
  for (std::size_t i = 0; i < 6; ++i) c.braking.qdd_max[i] = S(qdd[i]);
  return c;
}

// A mid-workspace pose and a brisk nominal velocity.
template <class S>
inline void nominal_state(JV<S>& q, JV<S>& qd) {
  q.setZero();
  qd.setZero();
  const double qq[6] = {0.3, 0.2, -0.4, 0.5, 0.6, 0.1};
  const double vv[6] = {1.2, -0.9, 1.1, 1.5, -1.0, 2.0};
  for (int i = 0; i < 6; ++i) {
    q[i] = S(qq[i]);
    qd[i] = S(vv[i]);
  }
}

template <class S>
inline std::size_t links_of(const Chain<S>& c, const JV<S>& q, const JV<S>& qd,
                            LinkState<S> (&links)[kMaxJoints + 1]) {
  WireModel<S, kMaxJoints> w;
  EXPECT_EQ(wire_model(c, q, qd, w), Status::Ok);
  std::size_t n = 0;
  EXPECT_EQ(link_states(w, links, n), Status::Ok);
  return n;
}

// Direct re-check: does any analytic zone at delta collide with any obstacle?
template <class S>
inline bool analytic_collides_at(const Chain<S>& c, const JV<S>& q, const JV<S>& qd,
                                 const ObstacleSet<S>& set, const SearchConfig<S>& cfg, S delta) {
  if (!(delta > S(0))) return false;  // delta = 0: stop, nothing to verify
  LinkState<S> links[kMaxJoints + 1];
  const std::size_t n = links_of(c, q, qd, links);
  BrakingLaw<S> law;
  EXPECT_EQ(make_braking_law(cfg.braking, qd, c.n_joints, law), Status::Ok);
  for (std::size_t i = 0; i < n; ++i) {
    if (links[i].v_a.isZero(S(0)) && links[i].v_b.isZero(S(0))) continue;
    DangerZone<S> z;
    EXPECT_EQ(make_danger_zone(links[i], S(2) * law.zone_scale(delta) / delta, delta, z),
              Status::Ok);
    for (std::size_t j = 0; j < set.size(); ++j)
      if (gjk_intersect<S>(z, ObstacleView<S>{&set, j}).collides()) return true;
  }
  return false;
}

}  // namespace dz_test
