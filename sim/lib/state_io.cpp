#include "sim/lib/state_io.hpp"

namespace dz::sim {

StateSpec parse_state(const Json& doc) {
  require_object(doc, "");
  reject_unknown_keys(doc, "", {"robot", "q", "qd", "Tb", "comment"});
  StateSpec s;
  s.robot = parse_robot(require_key(doc, "", "robot"), "robot");
  s.q = parse_joint_positions(require_key(doc, "", "q"), "q", s.robot);
  s.qd = parse_joint_velocities(require_key(doc, "", "qd"), "qd", s.robot);
  s.Tb = to_number(require_key(doc, "", "Tb"), "Tb");
  if (s.Tb < 0.0) throw InputError("Tb", "must be >= 0 s, got " + Json(s.Tb).dump());
  return s;
}

StateSpec load_state_file(const std::string& path) {
  return parse_state(parse_json_text(read_text_file(path)));
}

}  // namespace dz::sim
