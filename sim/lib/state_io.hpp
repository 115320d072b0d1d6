// STATE.json of `dz zone` (docs/state-format.md): robot, q (rad), qd (rad/s), Tb (s).
#pragma once
#include <string>
#include <vector>

#include "sim/lib/json_fields.hpp"
#include "sim/lib/robot_io.hpp"

namespace dz::sim {

struct StateSpec {
  RobotSpec robot;
  std::vector<double> q;   // rad, n_joints entries
  std::vector<double> qd;  // rad/s, n_joints entries
  double Tb{0};            // braking time, s, >= 0
};

// Validates the document; throws InputError naming the first bad field.
StateSpec parse_state(const Json& doc);
// parse_state(parse_json_text(read_text_file(path))).
StateSpec load_state_file(const std::string& path);

}  // namespace dz::sim
