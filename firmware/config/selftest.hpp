// SELFTEST (docs/firmware.md, "Self test"): the configuration CRC and its consistency rules, then
// known-answer tests of the computation units on fixed vectors, independent of the configuration:
//   FK        UR5e at q_kat: flange origin (reference: double, docs/kinematics.md tables)
//   zone      eq. 3 closed form of a link translating towards a point: product bound K = 1 exactly
//   GJK       sphere vs capsule, analytic distance 0.35 m: lower bound <= 0.35 <= distance
//   delta     delta_search (product entry) on a fixed UR5e scene vs the double reference value,
//             and channel 2 on the same scene not above it
// Any mismatch -> SelftestFail -> FAULT. The expected values were computed in double by the test
// FwSelftest.KnownAnswersMatchDoubleReference, which recomputes them.
#pragma once
#include <cstdint>

#include "firmware/channel2/channel2.hpp"
#include "firmware/config/config.hpp"
#include "safety/gjk/gjk.hpp"
#include "safety/search/closed_form_bounds.hpp"

namespace dz::fw {

enum class SelftestResult : std::uint8_t {
  Pass = 0, ConfigCrc = 1, ConfigInvalid = 2, KatFk = 3, KatZone = 4, KatGjk = 5, KatDelta = 6,
  KatChannel2 = 7,
};

namespace kat {
inline constexpr double kQ[6] = {0.1, -0.5, 0.7, -0.3, 0.2, 0.4};
inline constexpr double kQd[6] = {1.0, -0.8, 0.6, 0.5, -0.4, 0.3};
// UR5e flange origin O6 at kQ (m), double reference.
inline constexpr double kFlange[3] = {-0.76001200067794039, -0.30832958954250644, 0.1911112773631346};
inline constexpr double kFkTol = 1e-4;            // m (float FK error << this)
inline constexpr double kSphere[4] = {-0.66, -0.40, 0.36, 0.05};  // centre, radius (m)
inline constexpr double kDelta = 0.6561850244179368;       // delta_search, double reference
inline constexpr double kDeltaTol = 1.0 / 128;    // 2 x the KAT tolerance + float error
inline constexpr double kSearchTol = 1.0 / 256;

template <class S>
inline SafetyParamsSpec<S> spec() {
  SafetyParamsSpec<S> s;
  s.braking.mode = BrakingPolicy<S>::Constant;
  s.braking.Tb = S(0.2823);
  s.braking.Tr = S(0.01);
  s.control_period = S(0.002);
  return s;
}
}  // namespace kat

// set, ws and cover are scratch (overwritten, nothing carried in or out): the executive passes
// FwState's own (unused while in SELFTEST), so the image holds one obstacle set, not two.
template <class S>
inline SelftestResult run_known_answer_tests(ObstacleSet<S>& set, SearchWorkspace& ws, SphereCover<S>& cover) {
  DhChain<S, kMaxJoints> chain;
  if (make_preset(Preset::Ur5e, chain) != Status::Ok) return SelftestResult::KatFk;
  JointVector<S, kMaxJoints> q = JointVector<S, kMaxJoints>::Zero(), qd = q;
  for (std::size_t i = 0; i < 6; ++i) {  // bound: 6 KAT joints
    q[Eigen::Index(i)] = S(kat::kQ[i]);
    qd[Eigen::Index(i)] = S(kat::kQd[i]);
  }
  // FK
  WireModel<S, kMaxJoints> w;
  if (wire_model(chain, q, qd, w) != Status::Ok || w.n_frames != 7) return SelftestResult::KatFk;
  for (int k = 0; k < 3; ++k)  // bound: 3 coordinates
    if (!(std::fabs(w.origin[6][k] - S(kat::kFlange[k])) <= S(kat::kFkTol))) return SelftestResult::KatFk;
  S fk_err = S(0);
  if (fk_cross_check(chain, q.data(), w, S(kat::kFkTol), fk_err) != Status::Ok) return SelftestResult::KatFk;
  // Zone (eq. 3): link (0,0,0)-(0,0,1) moving at (1,0,0), point (1,0,0.5): K = min P/Q = 1.
  LinkState<S> l;
  l.r_b = Vec3<S>(S(0), S(0), S(1));
  l.v_a = l.v_b = Vec3<S>(S(1), S(0), S(0));
  S K = S(0);
  if (point_product_bound(l, Vec3<S>(S(1), S(0), S(0.5)), K) != Status::Ok ||
      !(std::fabs(K - S(1)) <= S(1e-5)))
    return SelftestResult::KatZone;
  // GJK: sphere (0,0,0) r 0.1 vs capsule x = 0.5, y in [-0.2, 0.2], r 0.05: distance 0.35.
  const Sphere<S> sa{Vec3<S>::Zero(), S(0.1)};
  const Capsule<S> cb{Vec3<S>(S(0.5), S(-0.2), S(0)), Vec3<S>(S(0.5), S(0.2), S(0)), S(0.05)};
  const GjkResult<S> g = gjk_distance<S>(sa, cb);
  if (g.status != GjkStatus::Separated || !(g.lower_bound <= S(0.35) + S(1e-5)) ||
      !(g.distance >= S(0.35) - S(1e-5)) || !(g.distance - S(0.35) <= S(1e-4)))
    return SelftestResult::KatGjk;
  // delta-search (product entry) and channel 2 on a fixed scene.
  SafetyParams<S> params;
  if (make_safety_params(kat::spec<S>(), params) != Status::Ok) return SelftestResult::KatDelta;
  set.clear();
  const Vec3<S> c = Vec3<S>(S(kat::kSphere[0]), S(kat::kSphere[1]), S(kat::kSphere[2]));
  if (set.add_sphere(c, S(kat::kSphere[3])) != Status::Ok) return SelftestResult::KatDelta;
  SearchConfig<S> sc;
  sc.tolerance = S(kat::kSearchTol);
  sc.compute_separation = false;
  const DeltaResult<S> d = delta_search(chain, q, qd, set, params, sc, ws);
  if (d.status != Status::Ok || !(std::fabs(d.delta - S(kat::kDelta)) <= S(kat::kDeltaTol)))
    return SelftestResult::KatDelta;
  HumanShape<S> h;
  h.a = c;
  h.b = c;
  h.r = S(kat::kSphere[3]);
  if (build_cover(&h, 1, S(0), cover) != Status::Ok) return SelftestResult::KatChannel2;
  const ClosedFormResult<S> c2 = channel2_delta(chain, q, qd, cover, params);
  if (c2.status != Status::Ok || !(c2.delta <= S(kat::kDelta) + S(kat::kDeltaTol)) ||
      !(c2.delta >= S(kat::kDelta) - S(4) * S(kat::kDeltaTol)))
    return SelftestResult::KatChannel2;
  return SelftestResult::Pass;
}

// CRC, then consistency, then the KATs (on the caller's scratch).
template <class S>
inline SelftestResult run_selftest(const FwConfig<S>& cfg, SafetyParams<S>& params_out, ObstacleSet<S>& set,
                                   SearchWorkspace& ws, SphereCover<S>& cover) {
  if (config_crc(cfg) != cfg.crc) return SelftestResult::ConfigCrc;
  if (validate_config(cfg, params_out) != Status::Ok) return SelftestResult::ConfigInvalid;
  return run_known_answer_tests<S>(set, ws, cover);
}

// The same with scratch of their own in static storage (~100 kB in float; tests and tools).
template <class S>
struct SelftestScratch {
  ObstacleSet<S> set;
  SearchWorkspace ws;
  SphereCover<S> cover;
  static SelftestScratch& instance() {
    static SelftestScratch s;
    return s;
  }
};
template <class S>
inline SelftestResult run_known_answer_tests() {
  SelftestScratch<S>& s = SelftestScratch<S>::instance();
  return run_known_answer_tests<S>(s.set, s.ws, s.cover);
}
template <class S>
inline SelftestResult run_selftest(const FwConfig<S>& cfg, SafetyParams<S>& params_out) {
  SelftestScratch<S>& s = SelftestScratch<S>::instance();
  return run_selftest(cfg, params_out, s.set, s.ws, s.cover);
}

}  // namespace dz::fw
