// Distance between two segments (Ericson, Real-Time Collision Detection, 5.1.9), host double.
#pragma once
#include <vector>

#include "safety/core/vec.hpp"
#include "safety/kinematics/dh_chain.hpp"
#include "sim/human/human_model.hpp"
#include "sim/plant/trajectory.hpp"

namespace dz::sim {

double segment_distance(const Vec3<double>& p1, const Vec3<double>& q1, const Vec3<double>& p2,
                        const Vec3<double>& q2);

// Distance between the robot's links at q (segments O_i O_{i+1} minus their clearance) and a set
// of capsules (m; negative when they overlap; 1e9 for an empty set or a failed FK).
double robot_capsule_distance(const DhChain<double, kMaxJoints>& chain, const JointVec& q,
                              const std::vector<Capsule>& capsules);

}  // namespace dz::sim
