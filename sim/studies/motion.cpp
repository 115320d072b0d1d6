#include "sim/studies/motion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/studies/comau.hpp"
#include "sim/studies/volumes.hpp"

namespace dz::sim {

NominalMotion draw_nominal_motion(RunRng& rng, double t_min, double t_max, double min_tcp_distance) {
  const Chain& ch = comau_chain();
  NominalMotion m;
  m.T = rng.uniform(t_min, t_max);
  const JV zero = JV::Zero();
  LinkState<double> la[kMaxJoints + 1], lb[kMaxJoints + 1];
  for (int draws = 0; draws < kMaxDraws; ++draws) {  // bound: kMaxDraws
    m.q_s.setZero();
    m.q_g.setZero();
    bool ok = true;
    for (std::size_t j = 0; j < ch.n_joints; ++j) {
      const Eigen::Index k = Eigen::Index(j);
      const double lo = std::max(ch.q_min[j], -kPiD), hi = std::min(ch.q_max[j], kPiD);
      m.q_s[k] = rng.uniform(lo, hi);
      m.q_g[k] = rng.uniform(lo, hi);
      ok = ok && 1.875 * std::fabs(m.q_g[k] - m.q_s[k]) / m.T <= ch.qd_max[j];
    }
    if (!ok) continue;
    const std::size_t nl = comau_links(m.q_s, zero, la);
    comau_links(m.q_g, zero, lb);
    m.tcp_distance = (la[nl - 1].r_b - lb[nl - 1].r_b).norm();
    if (m.tcp_distance >= min_tcp_distance) return m;
  }
  throw std::runtime_error("no feasible (q_s, q_g) pair found");
}

}  // namespace dz::sim
