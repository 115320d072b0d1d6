// Table III (paper Section V) per random state: per Comau link, the volumes of the exact zone and
// of the convex representations (a) round cone, (b) circumscribed SampledHull200, (c) conservative
// exact mesh, at delta = 1, Tb = 0.2823 s. Header-only and shared by `dz sim table3`
// (sim/studies/table3.cpp) and the test tests/danger_zone/test_table3.cpp.
#pragma once
#include <cstddef>

#include "safety/danger_zone/exact_mesh.hpp"
#include "safety/danger_zone/sampled_hull.hpp"
#include "safety/kinematics/wire_model.hpp"
#include "sim/studies/volumes.hpp"

namespace dz::sim {

inline constexpr int kComauLinks = 6;
inline constexpr double kPaperTable3[kComauLinks] = {0.0, 3.9, 0.9, 6.5, 0.0, 0.7};  // percent
inline constexpr double kTable3MinVolume = 1e-12;  // m^3: below 1 mm^3 the ratio is rounding noise

// A random feasible state: q uniform within the joint limits, qd uniform in [-qd_max, qd_max],
// drawn joint by joint (q_j then qd_j) from u01() in [0, 1).
template <class U01>
void random_joint_state(const DhChain<double, kMaxJoints>& chain, U01&& u01,
                        JointVector<double, kMaxJoints>& q, JointVector<double, kMaxJoints>& qd) {
  q.setZero();
  qd.setZero();
  for (std::size_t j = 0; j < chain.n_joints; ++j) {
    const Eigen::Index k = static_cast<Eigen::Index>(j);
    q[k] = chain.q_min[j] + (chain.q_max[j] - chain.q_min[j]) * u01();
    qd[k] = chain.qd_max[j] * (2.0 * u01() - 1.0);
  }
}

struct LinkVolumes {
  bool used{false};  // exact zone above kTable3MinVolume
  double ve{0}, va{0}, vb{0}, vc{0};  // exact, (a), (b), (c) in m^3 (vb, vc = 0 without meshes)
};

// Fills out[0..5]; returns the number of status errors (0 on success).
inline int table3_state(const DhChain<double, kMaxJoints>& chain,
                        const JointVector<double, kMaxJoints>& q,
                        const JointVector<double, kMaxJoints>& qd, double Tb, bool meshes,
                        SampledHull200<double>& hull, ExactMeshDefault<double>& mesh,
                        LinkVolumes (&out)[kComauLinks]) {
  int errors = 0;
  WireModel<double, kMaxJoints> w;
  LinkState<double> links[kMaxJoints + 1];
  std::size_t nl = 0;
  if (wire_model(chain, q, qd, w) != Status::Ok || link_states(w, links, nl) != Status::Ok ||
      nl != std::size_t(kComauLinks))
    return 1;
  for (int i = 0; i < kComauLinks; ++i) {
    out[i] = LinkVolumes{};
    DangerZone<double> z;
    ExactDz<double> e;
    if (make_danger_zone(links[i], Tb, 1.0, z) != Status::Ok ||
        make_exact_dz(links[i], Tb, 1.0, e) != Status::Ok) {
      ++errors;
      continue;
    }
    out[i].ve = exact_dz_volume(e);
    if (!(out[i].ve > kTable3MinVolume)) continue;
    out[i].used = true;
    out[i].va = round_cone_volume(z);
    if (meshes) {
      if (hull.build(z) != Status::Ok || mesh.build(z, links[i], Tb, 1.0) != Status::Ok) {
        ++errors;
        out[i].used = false;
        continue;
      }
      out[i].vb = mesh_volume(hull);
      out[i].vc = mesh_volume(mesh);
    }
  }
  return errors;
}

}  // namespace dz::sim
