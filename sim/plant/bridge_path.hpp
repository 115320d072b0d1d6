// The paper's "bridge" palletizing path (Section V.B): trapezoidal profile, 5 s, 1 s accel and
// 1 s decel, cruise 658 mm/s. The paper does not publish its geometry; ours (docs/simulator.md
// section 1.3) is a vertical-plane "bridge" of the Comau Smart SiX tool point in the plane
// x = kBridgeX of the base frame: up from the pick point, across at the top, down to the place
// point, with quarter-circle corners of radius kBridgeCorner. Its height is chosen so that the
// arc length equals the distance the paper's profile covers, 0.658 m/s * (5 s - 1 s) = 2.632 m.
#pragma once
#include <memory>

#include "sim/plant/trajectory.hpp"

namespace dz::sim {

struct BridgeGeometry {
  double x = 1.0;         // m, plane of the bridge (distance in front of the robot base)
  double y_span = 1.6;    // m, pick at y = -y_span/2, place at y = +y_span/2
  double z_low = 0.35;    // m, pick/place height (base frame, base at z = 0)
  double corner = 0.15;   // m, corner radius
  double T = 5.0;         // s, nominal duration (paper)
  double t_acc = 1.0;     // s, acceleration = deceleration time (paper)
  double cruise = 0.658;  // m/s, cruise speed (paper)
  // Height of the vertical legs so that the arc length is cruise (T - t_acc).
  double length() const { return cruise * (T - t_acc); }
  double height() const;  // z_top - z_low
};

// Arc-length parameterised bridge curve (m, base frame).
CartesianPath bridge_curve(const BridgeGeometry& g);

// The Comau Smart SiX on the bridge: wrist seed q4..q6 = (0, 0.6, 0) rad, elbow-up IK branch
// seeded at the pick point. Throws std::runtime_error if a point is out of reach.
std::unique_ptr<CartesianPathTrajectory> make_bridge_trajectory(
    const DhChain<double, kMaxJoints>& comau, const BridgeGeometry& g = BridgeGeometry{});

}  // namespace dz::sim
