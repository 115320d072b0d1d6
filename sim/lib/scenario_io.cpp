#include "sim/lib/scenario_io.hpp"

#include "safety/core/capacities.hpp"
#include "safety/search/margins.hpp"

namespace dz::sim {

bool check_method_from_name(const std::string& s, CheckMethod& out) {
  if (s == "analytic") { out = CheckMethod::Analytic; return true; }
  if (s == "sampled") { out = CheckMethod::Sampled; return true; }
  if (s == "sampled_libccd") { out = CheckMethod::SampledLibccd; return true; }
  if (s == "exact") { out = CheckMethod::Exact; return true; }
  if (s == "closed_form") { out = CheckMethod::ClosedForm; return true; }
  return false;
}

const char* check_method_name(CheckMethod m) {
  switch (m) {
    case CheckMethod::Analytic: return "analytic";
    case CheckMethod::Sampled: return "sampled";
    case CheckMethod::SampledLibccd: return "sampled_libccd";
    case CheckMethod::Exact: return "exact";
    case CheckMethod::ClosedForm: return "closed_form";
  }
  return "unknown";
}

namespace {

double non_negative(const Json& v, const std::string& path) {
  const double x = to_number(v, path);
  if (x < 0.0) throw InputError(path, "must be >= 0, got " + Json(x).dump());
  return x;
}

BrakingSpec parse_braking(const Json& v, const std::string& path, std::size_t n) {
  require_object(v, path);
  BrakingSpec b;
  const std::string mode = to_string_value(require_key(v, path, "mode"), join(path, "mode"));
  if (mode == "constant") {
    reject_unknown_keys(v, path, {"mode", "Tb", "Tr"});
    b.mode = BrakingSpec::Mode::Constant;
    b.Tb = to_number(require_key(v, path, "Tb"), join(path, "Tb"));
    if (!(b.Tb > 0.0))
      throw InputError(join(path, "Tb"), "must be > 0 s, got " + Json(b.Tb).dump());
    b.Tr = non_negative(require_key(v, path, "Tr"), join(path, "Tr"));
  } else if (mode == "adaptive") {
    reject_unknown_keys(v, path, {"mode", "qdd_max", "Tr"});
    b.mode = BrakingSpec::Mode::Adaptive;
    const std::string qp = join(path, "qdd_max");
    b.qdd_max = to_numbers(require_key(v, path, "qdd_max"), qp, n);
    for (std::size_t i = 0; i < n; ++i)
      if (!(b.qdd_max[i] > 0.0)) throw InputError(index(qp, i), "must be > 0 rad/s^2");
    b.Tr = non_negative(require_key(v, path, "Tr"), join(path, "Tr"));
  } else {
    throw InputError(join(path, "mode"),
                     "expected \"constant\" or \"adaptive\", got " + describe(Json(mode)));
  }
  return b;
}

// The optional margin terms default to the core's defaults of the policy (MarginParams).
MarginSpec parse_margin(const Json& v, const std::string& path) {
  require_object(v, path);
  reject_unknown_keys(v, path, {"policy", "age", "C", "Z_d", "Z_r"});
  MarginSpec m;
  m.present = true;
  const std::string pol = to_string_value(require_key(v, path, "policy"), join(path, "policy"));
  MarginParams<double> d;
  if (pol == "iso_ts_15066") {
    m.policy = MarginSpec::Policy::IsoTs15066;
  } else if (pol == "paper_reproduction") {
    m.policy = MarginSpec::Policy::PaperReproduction;
    d = paper_margin_params<double>();
  } else {
    throw InputError(join(path, "policy"),
                     "expected \"iso_ts_15066\" or \"paper_reproduction\", got " +
                         describe(Json(pol)));
  }
  m.age = non_negative(require_key(v, path, "age"), join(path, "age"));
  m.C = v.contains("C") ? non_negative(v["C"], join(path, "C")) : d.C;
  m.Z_d = v.contains("Z_d") ? non_negative(v["Z_d"], join(path, "Z_d")) : d.Z_d;
  m.Z_r = v.contains("Z_r") ? non_negative(v["Z_r"], join(path, "Z_r")) : d.Z_r;
  return m;
}

ObstacleSpec parse_obstacle(const Json& v, const std::string& path) {
  require_object(v, path);
  ObstacleSpec o;
  const std::string type = to_string_value(require_key(v, path, "type"), join(path, "type"));
  if (type == "point") {
    reject_unknown_keys(v, path, {"type", "p"});
    o.type = ObstacleSpec::Type::Point;
    o.p = to_vec3(require_key(v, path, "p"), join(path, "p"));
  } else if (type == "sphere") {
    reject_unknown_keys(v, path, {"type", "c", "r"});
    o.type = ObstacleSpec::Type::Sphere;
    o.p = to_vec3(require_key(v, path, "c"), join(path, "c"));
    o.r = non_negative(require_key(v, path, "r"), join(path, "r"));
  } else if (type == "capsule") {
    reject_unknown_keys(v, path, {"type", "a", "b", "r"});
    o.type = ObstacleSpec::Type::Capsule;
    o.p = to_vec3(require_key(v, path, "a"), join(path, "a"));
    o.b = to_vec3(require_key(v, path, "b"), join(path, "b"));
    o.r = non_negative(require_key(v, path, "r"), join(path, "r"));
  } else if (type == "convex") {
    reject_unknown_keys(v, path, {"type", "vertices"});
    o.type = ObstacleSpec::Type::Convex;
    const std::string vp = join(path, "vertices");
    const Json& vs = require_key(v, path, "vertices");
    if (!vs.is_array() || vs.empty() || vs.size() > kMaxPolytopeVertices)
      throw InputError(vp, "expected 1.." + std::to_string(kMaxPolytopeVertices) +
                               " points [x, y, z], got " + describe(vs));
    for (std::size_t i = 0; i < vs.size(); ++i) o.vertices.push_back(to_vec3(vs[i], index(vp, i)));
  } else {
    throw InputError(join(path, "type"),
                     "expected \"point\", \"sphere\", \"capsule\" or \"convex\", got " +
                         describe(Json(type)));
  }
  return o;
}

}  // namespace

ScenarioSpec parse_scenario(const Json& doc) {
  require_object(doc, "");
  reject_unknown_keys(doc, "", {"robot", "q", "qd_nominal", "braking", "parameters",
                                "control_period", "margin", "clearance", "obstacles", "method",
                                "tolerance", "scalar", "repeat", "id", "comment"});
  ScenarioSpec s;
  if (doc.contains("id")) s.id = doc["id"];
  s.robot = parse_robot(require_key(doc, "", "robot"), "robot");
  const std::size_t n = s.robot.chain.n_joints;
  const std::size_t n_links = s.robot.chain.n_links();
  s.q = parse_joint_positions(require_key(doc, "", "q"), "q", s.robot);
  s.qd_nominal = parse_joint_velocities(require_key(doc, "", "qd_nominal"), "qd_nominal", s.robot);
  s.braking = parse_braking(require_key(doc, "", "braking"), "braking", n);
  if (doc.contains("parameters")) {
    const std::string p = to_string_value(doc["parameters"], "parameters");
    if (p == "strict") s.parameters = ParametersProfile::Strict;
    else if (p == "paper_reproduction") s.parameters = ParametersProfile::PaperReproduction;
    else throw InputError("parameters", "expected \"strict\" or \"paper_reproduction\", got " +
                                            describe(Json(p)));
  }
  if (doc.contains("control_period")) {
    s.control_period = to_number(doc["control_period"], "control_period");
    if (!(s.control_period > 0.0))
      throw InputError("control_period", "must be > 0 s, got " + Json(s.control_period).dump());
  }
  if (doc.contains("margin")) s.margin = parse_margin(doc["margin"], "margin");

  s.clearance.assign(n_links, 0.0);
  if (doc.contains("clearance")) {
    const Json& c = doc["clearance"];
    if (c.is_number()) {
      s.clearance.assign(n_links, non_negative(c, "clearance"));
    } else {
      s.clearance = to_numbers(c, "clearance", n_links);
      for (std::size_t i = 0; i < n_links; ++i) (void)non_negative(c[i], index("clearance", i));
    }
  }
  for (std::size_t i = 0; i < n_links; ++i) s.robot.chain.clearance[i] = s.clearance[i];

  const Json& obs = require_key(doc, "", "obstacles");
  if (!obs.is_array())
    throw InputError("obstacles", "expected an array of obstacles, got " + describe(obs));
  if (obs.size() > kMaxShapes)
    throw InputError("obstacles", "at most " + std::to_string(kMaxShapes) + " obstacles, got " +
                                      std::to_string(obs.size()));
  for (std::size_t i = 0; i < obs.size(); ++i)
    s.obstacles.push_back(parse_obstacle(obs[i], index("obstacles", i)));

  if (doc.contains("method")) {
    const std::string m = to_string_value(doc["method"], "method");
    if (!check_method_from_name(m, s.method))
      throw InputError("method", "expected analytic, sampled, sampled_libccd, exact or closed_form, got " +
                                     describe(Json(m)));
  }
  if (s.method == CheckMethod::ClosedForm) {
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      const ObstacleSpec::Type t = s.obstacles[i].type;
      if (t != ObstacleSpec::Type::Point && t != ObstacleSpec::Type::Sphere)
        throw InputError(join(index("obstacles", i), "type"),
                         "method closed_form accepts only points and spheres");
    }
  }
  if (doc.contains("tolerance")) {
    s.tolerance = to_number(doc["tolerance"], "tolerance");
    if (!(s.tolerance > 0.0 && s.tolerance < 1.0))
      throw InputError("tolerance", "must be in (0, 1), got " + Json(s.tolerance).dump());
  }
  if (doc.contains("scalar")) {
    const std::string sc = to_string_value(doc["scalar"], "scalar");
    if (sc == "float") s.scalar = ScalarType::Float;
    else if (sc == "double") s.scalar = ScalarType::Double;
    else throw InputError("scalar", "expected \"float\" or \"double\", got " + describe(Json(sc)));
  }
  if (doc.contains("repeat")) s.repeat = to_integer(doc["repeat"], "repeat", 1, kMaxRepeat);
  return s;
}

}  // namespace dz::sim
