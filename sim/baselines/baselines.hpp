// Speed-scaling methods compared in the paper's simulation study (Section IV), host side, double.
//   p   ours, constant T_b: the certified delta-search (analytic round cone, delta_search.hpp)
//   pa  ours, adaptive T_b (eq. 14, qdd_max of the paper): the same search, Adaptive braking
//   Z   Zanchettin et al. eq. 8: the endpoint-linearised LP, solved in closed form
//   C   Costanzo et al. (Fig. 8 mapping, eq. 19 reduced to B): a RECONSTRUCTION, see CostanzoParams
//   S   Scalera et al. dynamic safety zones (volumes only): a RECONSTRUCTION, see scalera_radius
//   referee  the exact delta* for point obstacles (closed_form.hpp), for the braking law that the
//            checked method assumes (constant T_b for p, Z, C; eq. 14 for pa)
// Every function takes the nominal state (q, qd_n) of a chain and POINT obstacles; docs/sim-output.md.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "safety/core/status.hpp"
#include "safety/danger_zone/link_state.hpp"
#include "safety/kinematics/dh_chain.hpp"
#include "safety/search/obstacle_set.hpp"

namespace dz::sim {

using Chain = DhChain<double, kMaxJoints>;
using JV = JointVector<double, kMaxJoints>;
using V3 = Vec3<double>;

enum class Method { P, PA, Z, C };
inline constexpr Method kPart1Methods[] = {Method::P, Method::PA, Method::Z, Method::C};
const char* method_name(Method m);  // "p", "pa", "Z", "C"

// Costanzo et al. [24] as the paper implemented it (Section IV.A): per link S_i = B_i =
// b_factor * v_i,max * T_b (v_i,max = the larger endpoint speed at the nominal velocity), then
// delta_i = 0 for d_sep <= S_i, 1 for d_sep >= nu S_i and the C1 cubic 3x^2 - 2x^3,
// x = (d - S) / ((nu - 1) S), in between (Fig. 8); delta = min_i delta_i. The breakpoints of
// Fig. 8 are not published: S and nu S are OUR reading, configurable here.
// Which link speed enters B_i: the paper says "the maximum velocity of the i-th link". Scaled
// (default): the speed the robot will actually run at, delta v_i,max^n, so B_i shrinks as the
// robot slows down and delta is the largest fixed point delta <= min_i map(d_i, delta S_i^n)
// (found by bisection); Nominal: the nominal speed v_i,max^n, which stalls the robot for good once
// d_sep <= S_i (delta = 0 does not change S_i).
enum class CostanzoSpeed { Scaled, Nominal };
struct CostanzoParams {
  double nu{2.0};        // upper breakpoint factor (the paper: nu = 2, "as in [24]")
  double b_factor{0.5};  // B_i = b_factor v_i,max T_b (the paper: 1/2)
  CostanzoSpeed speed{CostanzoSpeed::Scaled};
};
inline constexpr int kCostanzoBisection = 40;  // fixed-point bisection steps (2^-40 in delta)

struct BaselineParams {
  double Tb{0.2823};  // s, constant braking time (Section IV.A)
  double qdd_max[kMaxJoints]{6.5, 8.5, 10.0, 15.0, 20.0, 20.0, 0.0};  // rad/s^2 (eq. 14, pa)
  double tolerance{1e-3};  // bisection tolerance of p and pa (delta_search.hpp)
  CostanzoParams costanzo{};
};

struct BaselineResult {
  Status status{Status::InvalidArgument};
  double delta{0.0};
  int limiting_link{-1};
};

// The wire model's link states at the nominal state (joint limits checked first).
Status links_of(const Chain& chain, const JV& q, const JV& qd_n, LinkState<double> (&links)[kMaxJoints + 1],
                std::size_t& nl);

// Scaling factor of method m at the nominal state; any error -> status != Ok, delta = 0.
BaselineResult method_delta(Method m, const Chain& chain, const JV& q, const JV& qd_n,
                            const std::vector<V3>& points, const BaselineParams& prm);
// p or pa over any obstacle set of the core (points, triangles, ...): the certified delta-search
// (analytic round cone, GJK for triangles), no reaction time, braking law of m.
BaselineResult search_delta(Method m, const Chain& chain, const JV& q, const JV& qd_n,
                            const ObstacleSet<double>& set, const BaselineParams& prm);
// The referee: exact delta* for the braking law of method m (Adaptive for pa, constant T_b
// otherwise), closed_form_delta of the core (docs/closed-form.md). A method is SAFE at a step iff
// its delta <= referee_delta(m, ...) (up to kRefereeSlack). Any number of points.
BaselineResult referee_delta(Method m, const Chain& chain, const JV& q, const JV& qd_n,
                             const std::vector<V3>& points, const BaselineParams& prm);
inline constexpr double kRefereeSlack = 1e-9;  // relative + absolute rounding allowance

// Zanchettin eq. 8 for one link and one point, closed form: with d the distance of the point to
// the segment and Q(s) = (r_o - r_s) . v_s, the constraints delta T_b Q(s) <= d^2 at s = 0, 1.
// delta_Z = min(1, min over Q > 0 of d^2 / (T_b Q)), 0 on contact. (Q is affine in s for a
// rigid link, r_ba . v_ba = 0, so the endpoint constraints cover the whole link.)
double zanchettin_link_delta(const LinkState<double>& l, const V3& p, double Tb);
// Costanzo's Fig. 8 mapping for one link at the nominal speed: d_sep = distance of the segment to
// the nearest point, S = b_factor v_i,max^n T_b scaled by `speed_scale` (1 = nominal).
double costanzo_link_delta(const LinkState<double>& l, double d_sep, double Tb,
                           const CostanzoParams& c, double speed_scale = 1.0);
double costanzo_map(double d_sep, double S, double nu);  // Fig. 8
// Method C's delta for one moving link at separation d_sep (the fixed point for Scaled speed).
double costanzo_delta_at(const LinkState<double>& l, double d_sep, const BaselineParams& prm);

// ---- Zones for volumes (Part II), at delta = 1 ----
// T_b of eq. 14 at qd (no reaction time): max_i |qd_i| / qdd_max_i.
double adaptive_tb(const JV& qd, std::size_t n_joints, const BaselineParams& prm);
// x inside the exact DZ of eqs. 10-11 with braking time T: exists s with |r_os|^2 < T Q(s).
bool in_zone_p(const LinkState<double>& l, double T, const V3& x);
// x inside Zanchettin's region to avoid: d^2 < T_b max(Q(0), Q(1)).
bool in_zone_Z(const LinkState<double>& l, double Tb, const V3& x);
// Scalera et al. [28], [29] dynamic safety zone (RECONSTRUCTION, no dynamic model): a capsule
// around the link segment of radius = braking distance B_i = b_factor v_i,max T (reaction time,
// human speed and uncertainties zero, as the paper did; T = T_b).
double scalera_radius(const LinkState<double>& l, double T, double b_factor = 0.5);
bool in_zone_S(const LinkState<double>& l, double radius, const V3& x);
// Radius of a capsule around the segment containing the Z zone (d^2 < T v (d + L)).
double zanchettin_extent(const LinkState<double>& l, double Tb);

}  // namespace dz::sim
