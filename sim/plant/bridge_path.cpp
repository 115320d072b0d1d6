#include "sim/plant/bridge_path.hpp"

#include <cmath>
#include <stdexcept>

namespace dz::sim {

namespace {
constexpr double kPiBridge = 3.14159265358979323846;
}

// length = 2 (h - r) + (w - 2 r) + pi r  =>  h = (length - w + 4 r - pi r) / 2
double BridgeGeometry::height() const {
  return 0.5 * (length() - y_span + 4 * corner - kPiBridge * corner);
}

CartesianPath bridge_curve(const BridgeGeometry& g) {
  const double h = g.height(), r = g.corner, w = g.y_span;
  if (!(r > 0) || !(h > r) || !(w > 2 * r))
    throw std::invalid_argument("bridge path: corner radius too large for its span or height");
  const double leg = h - r, arc = 0.5 * kPiBridge * r, top = w - 2 * r;
  const double y0 = -0.5 * w, z0 = g.z_low, x = g.x;
  CartesianPath p;
  p.length = 2 * leg + 2 * arc + top;
  p.point = [=](double s) -> Vec3<double> {
    if (s <= leg) return {x, y0, z0 + s};                                // up
    s -= leg;
    if (s <= arc) {                                                      // first corner
      const double a = s / r;  // from pointing -y (centre at (y0 + r, z0 + leg))
      return {x, y0 + r - r * std::cos(a), z0 + leg + r * std::sin(a)};
    }
    s -= arc;
    if (s <= top) return {x, y0 + r + s, z0 + h};                        // across
    s -= top;
    if (s <= arc) {                                                      // second corner
      const double a = s / r;
      return {x, y0 + w - r + r * std::sin(a), z0 + leg + r * std::cos(a)};
    }
    s -= arc;
    return {x, y0 + w, z0 + leg - std::fmin(s, leg)};                   // down
  };
  return p;
}

std::unique_ptr<CartesianPathTrajectory> make_bridge_trajectory(
    const DhChain<double, kMaxJoints>& comau, const BridgeGeometry& g) {
  JointVec seed = JointVec::Zero();
  // Elbow-up seed near the pick point: base towards it, shoulder forward, elbow bent.
  seed[0] = std::atan2(-0.5 * g.y_span, g.x);
  seed[1] = 0.3;
  seed[2] = -0.4;
  seed[4] = 0.6;
  return std::make_unique<CartesianPathTrajectory>(comau, bridge_curve(g), seed, g.T, g.t_acc);
}

}  // namespace dz::sim
