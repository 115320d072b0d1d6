// Zanchettin (eq. 8) and Costanzo against TRIANGLES (Part III, docs/reproduction.md): OUR
// extension of the point forms, not a reconstruction of [25]'s triangle handling.
//   Z: with d the distance of the link segment to the triangle and Q(r_o, s) = (r_o - r_s) . v_s,
//      Q is affine in r_o and (rigid link, r_ba . v_ba = 0) in s, so its maximum over the triangle
//      and the link is at a vertex and a link end; delta T_b Q_max <= d^2 implies eq. 3 for every
//      point of the triangle: delta_Z = min(1, d^2 / (T_b Q_max)) over Q_max > 0, 0 on contact.
//   C: Costanzo's map with d_sep = the segment-to-triangle distance.
#pragma once
#include <vector>

#include "sim/baselines/baselines.hpp"
#include "sim/human/human_model.hpp"

namespace dz::sim {

// Distance between the segment [a, b] and the triangle t (0 when they intersect).
double segment_triangle_distance(const V3& a, const V3& b, const Triangle& t);

// Method Z or C of baselines.hpp against triangles; any other method -> InvalidArgument.
BaselineResult method_delta_triangles(Method m, const Chain& chain, const JV& q, const JV& qd_n,
                                      const std::vector<Triangle>& tris, const BaselineParams& prm);

}  // namespace dz::sim
