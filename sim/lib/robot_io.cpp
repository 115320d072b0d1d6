#include "sim/lib/robot_io.hpp"

#include <cmath>
#include <sstream>

#include "safety/kinematics/presets.hpp"

namespace dz::sim {

namespace {

std::string known_presets() {
  return "comau_smartsix, ur5e, ur10e, franka_panda, kuka_iiwa14";
}

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

DhRow<double> parse_row(const Json& v, const std::string& path) {
  const std::vector<double> r = to_numbers(v, path, 4);
  DhRow<double> row;
  row.d = r[0];
  row.a = r[1];
  row.alpha = r[2];
  row.theta_offset = r[3];
  return row;
}

void optional_limits(const Json& obj, const std::string& path, const char* key, std::size_t n,
                     double fallback, double (&out)[kMaxJoints]) {
  for (std::size_t i = 0; i < kMaxJoints; ++i) out[i] = i < n ? fallback : 0.0;
  const auto it = obj.find(key);
  if (it == obj.end()) return;
  const std::vector<double> x = to_numbers(*it, join(path, key), n);
  for (std::size_t i = 0; i < n; ++i) out[i] = x[i];
}

RobotSpec parse_inline(const Json& v, const std::string& path) {
  reject_unknown_keys(v, path,
                      {"convention", "dh", "flange", "q_min", "q_max", "qd_max", "qdd_max", "name"});
  RobotSpec spec;
  spec.name = "inline";
  if (v.contains("name")) spec.name = to_string_value(v["name"], join(path, "name"));
  DhChain<double, kMaxJoints> c;
  const std::string conv =
      to_string_value(require_key(v, path, "convention"), join(path, "convention"));
  if (conv == "standard") {
    c.convention = DhConvention::Standard;
  } else if (conv == "modified") {
    c.convention = DhConvention::Modified;
  } else {
    throw InputError(join(path, "convention"),
                     "expected \"standard\" or \"modified\", got " + describe(Json(conv)));
  }
  const std::string dh_path = join(path, "dh");
  const Json& dh = require_key(v, path, "dh");
  if (!dh.is_array() || dh.empty() || dh.size() > kMaxJoints)
    throw InputError(dh_path, "expected 1.." + std::to_string(kMaxJoints) +
                                  " rows [d, a, alpha, theta_offset], got " + describe(dh));
  c.n_joints = dh.size();
  for (std::size_t i = 0; i < dh.size(); ++i) c.row[i] = parse_row(dh[i], index(dh_path, i));
  if (v.contains("flange")) {
    c.has_flange = true;
    c.flange = parse_row(v["flange"], join(path, "flange"));
  }
  const std::size_t n = c.n_joints;
  optional_limits(v, path, "q_min", n, -kInlineDefaultQLimit, c.q_min);
  optional_limits(v, path, "q_max", n, kInlineDefaultQLimit, c.q_max);
  optional_limits(v, path, "qd_max", n, kInlineDefaultQdMax, c.qd_max);
  optional_limits(v, path, "qdd_max", n, kInlineDefaultQddMax, c.qdd_max);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(c.q_min[i] < c.q_max[i]))
      throw InputError(index(join(path, "q_min"), i), "must be below q_max[" + std::to_string(i) + "]");
    if (!(c.qd_max[i] > 0.0)) throw InputError(index(join(path, "qd_max"), i), "must be > 0");
    if (!(c.qdd_max[i] > 0.0)) throw InputError(index(join(path, "qdd_max"), i), "must be > 0");
  }
  for (std::size_t i = 0; i <= kMaxJoints; ++i) c.clearance[i] = 0.0;
  const Status st = c.validate();
  if (st != Status::Ok) throw InputError(path, std::string("invalid chain: ") + to_string(st));
  spec.chain = c;
  return spec;
}

}  // namespace

RobotSpec parse_robot(const Json& v, const std::string& path) {
  if (v.is_string()) {
    const std::string name = v.get<std::string>();
    Preset p{};
    if (!preset_from_name(name.c_str(), p))
      throw InputError(path, "unknown preset " + Json(name).dump() + " (known: " +
                                 known_presets() + ")");
    RobotSpec spec;
    spec.name = name;
    if (make_preset<double>(p, spec.chain) != Status::Ok)
      throw InputError(path, "preset " + name + " failed to build");
    return spec;
  }
  if (v.is_object()) return parse_inline(v, path);
  throw InputError(path, "expected a preset name or an inline DH object, got " + describe(v));
}

std::vector<double> parse_joint_positions(const Json& v, const std::string& path,
                                          const RobotSpec& robot) {
  const DhChain<double, kMaxJoints>& c = robot.chain;
  const std::vector<double> q = to_numbers(v, path, c.n_joints);
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q[i] < c.q_min[i] || q[i] > c.q_max[i])
      throw InputError(index(path, i), fmt(q[i]) + " rad is outside the joint range [" +
                                           fmt(c.q_min[i]) + ", " + fmt(c.q_max[i]) + "] of " +
                                           robot.name);
  }
  return q;
}

std::vector<double> parse_joint_velocities(const Json& v, const std::string& path,
                                           const RobotSpec& robot) {
  const DhChain<double, kMaxJoints>& c = robot.chain;
  const std::vector<double> qd = to_numbers(v, path, c.n_joints);
  for (std::size_t i = 0; i < qd.size(); ++i) {
    if (std::fabs(qd[i]) > c.qd_max[i])
      throw InputError(index(path, i), "|" + fmt(qd[i]) + "| rad/s exceeds qd_max " +
                                           fmt(c.qd_max[i]) + " of " + robot.name);
  }
  return qd;
}

template <class S>
DhChain<S, kMaxJoints> cast_chain(const DhChain<double, kMaxJoints>& c) {
  DhChain<S, kMaxJoints> o;
  o.convention = c.convention;
  o.n_joints = c.n_joints;
  o.has_flange = c.has_flange;
  auto row = [](const DhRow<double>& r) {
    DhRow<S> x;
    x.d = static_cast<S>(r.d);
    x.a = static_cast<S>(r.a);
    x.alpha = static_cast<S>(r.alpha);
    x.theta_offset = static_cast<S>(r.theta_offset);
    return x;
  };
  o.flange = row(c.flange);
  for (std::size_t i = 0; i < kMaxJoints; ++i) {
    o.row[i] = row(c.row[i]);
    o.q_min[i] = static_cast<S>(c.q_min[i]);
    o.q_max[i] = static_cast<S>(c.q_max[i]);
    o.qd_max[i] = static_cast<S>(c.qd_max[i]);
    o.qdd_max[i] = static_cast<S>(c.qdd_max[i]);
  }
  for (std::size_t i = 0; i <= kMaxJoints; ++i) o.clearance[i] = static_cast<S>(c.clearance[i]);
  if (o.validate() != Status::Ok)
    throw InputError("robot", "chain does not validate in the requested scalar type");
  return o;
}

template <class S>
JointVector<S, kMaxJoints> to_joint_vector(const std::vector<double>& x) {
  JointVector<S, kMaxJoints> v = JointVector<S, kMaxJoints>::Zero();
  for (std::size_t i = 0; i < x.size() && i < kMaxJoints; ++i)
    v[Eigen::Index(i)] = static_cast<S>(x[i]);
  return v;
}

template DhChain<float, kMaxJoints> cast_chain<float>(const DhChain<double, kMaxJoints>&);
template DhChain<double, kMaxJoints> cast_chain<double>(const DhChain<double, kMaxJoints>&);
template JointVector<float, kMaxJoints> to_joint_vector<float>(const std::vector<double>&);
template JointVector<double, kMaxJoints> to_joint_vector<double>(const std::vector<double>&);

}  // namespace dz::sim
