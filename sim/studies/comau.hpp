// The Comau Smart SiX chain of the studies and its link states (internal to sim/studies).
#pragma once
#include <stdexcept>

#include "safety/kinematics/presets.hpp"
#include "safety/kinematics/wire_model.hpp"
#include "sim/baselines/baselines.hpp"

namespace dz::sim {

inline const Chain& comau_chain() {
  static const Chain c = [] {
    Chain ch;
    if (make_preset(Preset::ComauSmartSix, ch) != Status::Ok)
      throw std::runtime_error("Comau preset failed");
    return ch;
  }();
  return c;
}

// Link states at (q, qd); throws on a kinematics error (an internal failure of a study).
inline std::size_t comau_links(const JV& q, const JV& qd, LinkState<double> (&links)[kMaxJoints + 1]) {
  WireModel<double, kMaxJoints> w;
  std::size_t nl = 0;
  if (wire_model(comau_chain(), q, qd, w) != Status::Ok || link_states(w, links, nl) != Status::Ok)
    throw std::runtime_error("wire model failed");
  return nl;
}

}  // namespace dz::sim
