// SCENARIO validation (sim/lib/scenario_io) and the δ computation behind `dz check`
// (sim/lib/check_run): every bad field is named; results obey the method relations
// (round cone <= exact point oracle, float ~ double, libccd pipeline == sampled hull).
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>

#include "sim/lib/check_run.hpp"
#include "sim/lib/scenario_io.hpp"

namespace {

using dz::sim::InputError;
using dz::sim::Json;
using dz::sim::parse_json_text;
using dz::sim::parse_scenario;
using dz::sim::run_check;

Json base() {
  return parse_json_text(R"({
    "robot": "comau_smartsix",
    "q": [0, 0.3, -0.4, 0, 0.5, 0],
    "qd_nominal": [1.0, -0.8, 0.9, 1.5, -1.2, 2.0],
    "braking": {"mode": "constant", "Tb": 0.2823, "Tr": 0.002},
    "obstacles": [
      {"type": "sphere", "c": [1.15, -0.12, 1.05], "r": 0.05},
      {"type": "point", "p": [0.2, 0.9, 0.2]},
      {"type": "point", "p": [1.05, 0.15, 1.25]}
    ]})");
}

Json check(Json d, const std::string& method) {
  d["method"] = method;
  return run_check(parse_scenario(d));
}

void expect_error(const Json& doc, const std::string& field, const std::string& needle) {
  try {
    (void)run_check(parse_scenario(doc));
    ADD_FAILURE() << "accepted: " << doc.dump() << " (expected error on " << field << ")";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(Scenario, DefaultsAndParsedValues) {
  const dz::sim::ScenarioSpec s = parse_scenario(base());
  EXPECT_EQ(s.method, dz::sim::CheckMethod::Analytic);
  EXPECT_DOUBLE_EQ(s.tolerance, 1e-3);
  EXPECT_EQ(s.scalar, dz::sim::ScalarType::Double);
  EXPECT_EQ(s.repeat, 1);
  ASSERT_EQ(s.clearance.size(), 6u);
  EXPECT_DOUBLE_EQ(s.clearance[3], 0.0);
  ASSERT_EQ(s.obstacles.size(), 3u);
  EXPECT_EQ(s.obstacles[0].type, dz::sim::ObstacleSpec::Type::Sphere);
  EXPECT_DOUBLE_EQ(s.obstacles[0].r, 0.05);
  EXPECT_DOUBLE_EQ(s.braking.Tb, 0.2823);
  EXPECT_TRUE(s.id.is_null());
  Json d = base();
  d["clearance"] = 0.05;
  EXPECT_DOUBLE_EQ(parse_scenario(d).robot.chain.clearance[5], 0.05);
  d["clearance"] = {0, 0, 0, 0, 0, 0.1};
  EXPECT_DOUBLE_EQ(parse_scenario(d).robot.chain.clearance[5], 0.1);
  d["braking"] = {{"mode", "adaptive"}, {"qdd_max", {6.5, 8.5, 10, 15, 20, 20}}, {"Tr", 0.01}};
  EXPECT_EQ(parse_scenario(d).braking.mode, dz::sim::BrakingSpec::Mode::Adaptive);
  d["repeat"] = 3.0;
  EXPECT_EQ(parse_scenario(d).repeat, 3);
}

TEST(Scenario, BadFieldsAreNamed) {
  for (const char* f : {"robot", "q", "qd_nominal", "braking", "obstacles"}) {
    Json d = base();
    d.erase(f);
    expect_error(d, f, "missing");
  }
  Json d = base();
  d["qd_nominal"] = {1, 2, 3};
  expect_error(d, "qd_nominal", "expected 6 numbers, got 3");
  d = base();
  d["qd_nominal"][4] = "nan";
  expect_error(d, "qd_nominal[4]", "finite number");
  d = base();
  d["braking"] = {{"mode", "emergency"}};
  expect_error(d, "braking.mode", "expected \"constant\" or \"adaptive\"");
  d["braking"] = {{"mode", "constant"}, {"Tb", 0}};
  expect_error(d, "braking.Tb", "> 0");
  d["braking"] = {{"mode", "constant"}};
  expect_error(d, "braking.Tb", "missing");
  d["braking"] = {{"mode", "constant"}, {"Tb", 0.2823}};
  expect_error(d, "braking.Tr", "missing");  // a reaction time is never defaulted
  d["braking"] = {{"mode", "constant"}, {"Tb", 0.2823}, {"Tr", -0.001}};
  expect_error(d, "braking.Tr", ">= 0");
  d["braking"] = {{"mode", "adaptive"}, {"qdd_max", {1, 2}}, {"Tr", 0}};
  expect_error(d, "braking.qdd_max", "expected 6 numbers, got 2");
  d["braking"] = {{"mode", "adaptive"}, {"qdd_max", {1, 2, 3, 4, 5, -6}}, {"Tr", 0}};
  expect_error(d, "braking.qdd_max[5]", "> 0");
  d["braking"] = {{"mode", "adaptive"}, {"qdd_max", {1, 2, 3, 4, 5, 6}}, {"Tr", -0.1}};
  expect_error(d, "braking.Tr", ">= 0");
  d = base();
  d["clearance"] = {0, 0, 0};
  expect_error(d, "clearance", "expected 6 numbers, got 3");
  d["clearance"] = -0.01;
  expect_error(d, "clearance", ">= 0");
  d["clearance"] = {0, 0, 0, 0, -1, 0};
  expect_error(d, "clearance[4]", ">= 0");
  d = base();
  d["obstacles"][1]["type"] = "cylinder";
  expect_error(d, "obstacles[1].type", "expected \"point\"");
  d = base();
  d["obstacles"][0]["r"] = -0.1;
  expect_error(d, "obstacles[0].r", ">= 0");
  d = base();
  d["obstacles"][0]["c"] = {1, 2};
  expect_error(d, "obstacles[0].c", "expected 3 numbers, got 2");
  d = base();
  d["obstacles"][2] = {{"type", "point"}, {"p", {0, 0, nullptr}}};
  expect_error(d, "obstacles[2].p[2]", "got null");
  d = base();
  d["obstacles"][2] = {{"type", "convex"}, {"vertices", Json::array()}};
  expect_error(d, "obstacles[2].vertices", "expected 1..128 points");
  d = base();
  d["obstacles"][2] = {{"type", "capsule"}, {"a", {0, 0, 0}}, {"b", {0, 0, 1}}};
  expect_error(d, "obstacles[2].r", "missing");
  d = base();
  d["obstacles"] = Json::object();
  expect_error(d, "obstacles", "expected an array");
  d = base();
  d["method"] = "fcl";
  expect_error(d, "method", "expected analytic, sampled");
  d = base();
  d["obstacles"][1] = {{"type", "capsule"}, {"a", {0, 0, 0}}, {"b", {0, 0, 1}}, {"r", 0.1}};
  d["method"] = "closed_form";
  expect_error(d, "obstacles[1].type", "closed_form accepts only points and spheres");
  d = base();
  d["tolerance"] = 0;
  expect_error(d, "tolerance", "(0, 1)");
  d["tolerance"] = 1;
  expect_error(d, "tolerance", "(0, 1)");
  d = base();
  d["scalar"] = "half";
  expect_error(d, "scalar", "expected \"float\" or \"double\"");
  d = base();
  d["repeat"] = 0;
  expect_error(d, "repeat", "integer in [1, 100000]");
  d["repeat"] = 2.5;
  expect_error(d, "repeat", "integer");
  d["repeat"] = "3";
  expect_error(d, "repeat", "integer");
  d = base();
  d["obstacle"] = Json::array();
  expect_error(d, "obstacle", "unknown field");
  d = base();
  d["obstacles"][0]["radius"] = 1;
  expect_error(d, "obstacles[0].radius", "unknown field");
}

// A value beyond float's range is not an input error: it is beyond the coordinate domain in any
// scalar, so the obstacle set refuses it and the answer is out_of_range with delta 0, as in double.
TEST(Scenario, FloatOverflowIsOutOfRangeLikeDouble) {
  Json d = base();
  d["obstacles"][0]["c"] = {1e300, 0, 0};
  for (const char* scalar : {"float", "double"}) {
    d["scalar"] = scalar;
    const Json out = run_check(parse_scenario(d));
    EXPECT_EQ(out["status"], "out_of_range") << out.dump();
    EXPECT_EQ(out["delta"], 0.0) << out.dump();
    EXPECT_EQ(out["rejected_obstacle"], 0) << out.dump();
  }
}

TEST(Scenario, OutputHasEveryContractField) {
  Json d = base();
  d["id"] = "abc";
  d["repeat"] = 3;
  const Json out = run_check(parse_scenario(d));
  for (const char* k : {"id", "status", "method", "scalar", "delta", "per_link_delta", "limiting_link",
                        "limiting_obstacle", "iterations", "support_calls", "separation",
                        "compute_ns", "repeat"})
    EXPECT_TRUE(out.contains(k)) << k << " missing in " << out.dump();
  EXPECT_EQ(out["id"], "abc");
  EXPECT_EQ(out["status"], "ok");
  EXPECT_EQ(out["repeat"], 3);
  EXPECT_EQ(out["per_link_delta"].size(), 6u);
  EXPECT_GE(out["compute_ns"].get<long long>(), 0);
  EXPECT_GT(out["iterations"].get<long long>(), 0);
  EXPECT_GT(out["support_calls"].get<long long>(), 0);
}

TEST(Scenario, RoundConeIsBelowTheExactPointOracle) {
  // The analytic zone contains the exact DZ, so its delta can only be smaller (up to the
  // bisection tolerance, it must also be close: the zones touch the same point obstacle).
  const Json a = check(base(), "analytic");
  const Json c = check(base(), "closed_form");
  const double da = a["delta"], dc = c["delta"];
  EXPECT_GT(dc, 0.1);
  EXPECT_LT(dc, 0.9);
  EXPECT_LE(da, dc + 1e-12);
  EXPECT_GE(da, dc - 0.02);
  EXPECT_EQ(a["limiting_link"], c["limiting_link"]);
  // limiting_obstacle is the INPUT index (the closed form orders points before spheres).
  EXPECT_EQ(a["limiting_obstacle"], 2);
  EXPECT_EQ(c["limiting_obstacle"], 2);
  EXPECT_TRUE(c["separation"].is_null());
  EXPECT_EQ(c["iterations"], 0);
  EXPECT_GE(c["delta_upper"].get<double>(), dc);
  for (const Json& x : a["per_link_delta"]) {
    EXPECT_GE(x.get<double>(), 0.0);
    EXPECT_LE(x.get<double>(), 1.0);
  }
  EXPECT_EQ(a["delta"], a["per_link_delta"][5]);
}

TEST(Scenario, AllMethodsAgreeWithinTheirApproximation) {
  const double da = check(base(), "analytic")["delta"];
  const double ds = check(base(), "sampled")["delta"];
  const double dl = check(base(), "sampled_libccd")["delta"];
  const double de = check(base(), "exact")["delta"];
  const double dc = check(base(), "closed_form")["delta"];
  // Sampled hull contains the round cone: never more permissive.
  EXPECT_LE(ds, da + 1e-12);
  // Same hull, same bisection: libccd and the certified GJK give the same answer.
  EXPECT_NEAR(dl, ds, 1e-3);
  // Exact union of pieces is inside the round cone and contains the exact zone.
  EXPECT_GE(de, da - 1e-3);
  EXPECT_LE(de, dc + 1e-3);
}

TEST(Scenario, FloatAgreesWithDouble) {
  Json d = base();
  d["scalar"] = "float";
  const Json f = run_check(parse_scenario(d));
  EXPECT_EQ(f["scalar"], "float");
  EXPECT_NEAR(f["delta"].get<double>(), check(base(), "analytic")["delta"].get<double>(), 2e-3);
}

TEST(Scenario, NoObstaclesAndContact) {
  Json d = base();
  d["obstacles"] = Json::array();
  Json out = run_check(parse_scenario(d));
  EXPECT_EQ(out["delta"], 1.0);
  EXPECT_EQ(out["limiting_link"], -1);
  EXPECT_EQ(out["limiting_obstacle"], -1);
  EXPECT_TRUE(out["separation"].is_null());  // +inf has no JSON spelling
  d = base();
  // ~0.1 mm from the wrist centre O4 (FK rounded to 0.1 mm): delta is (almost) 0 for every method.
  d["obstacles"] = {{{"type", "point"}, {"p", {0.9552, 0.0, 1.2076}}}};
  for (const char* m : {"analytic", "sampled", "sampled_libccd", "exact", "closed_form"}) {
    out = check(d, m);
    EXPECT_EQ(out["status"], "ok") << m;
    EXPECT_LE(out["delta"].get<double>(), 1e-3) << m << ": " << out.dump();
    EXPECT_GE(out["delta"].get<double>(), 0.0) << m;
    EXPECT_EQ(out["limiting_obstacle"], 0) << m;
  }
}

TEST(Scenario, AdaptiveWithInstantDecelerationEqualsConstant) {
  // Eq. 14 + Tr with qdd_max -> inf: T(delta) = Tr, i.e. the constant policy whose reaction plus
  // stopping time Tr + Tb = 0.002 + 0.2823 equals it.
  Json d = base();
  d["braking"] = {
      {"mode", "adaptive"}, {"qdd_max", {1e9, 1e9, 1e9, 1e9, 1e9, 1e9}}, {"Tr", 0.2843}};
  EXPECT_NEAR(run_check(parse_scenario(d))["delta"].get<double>(),
              check(base(), "analytic")["delta"].get<double>(), 1e-3);
  // The paper's Comau deceleration bounds with eq. 14 literally (Tr = 0): only through the
  // named reproduction hatch; the strict parameter set refuses Tr below one control period.
  d["braking"] = {{"mode", "adaptive"}, {"qdd_max", {6.5, 8.5, 10, 15, 20, 20}}, {"Tr", 0.0}};
  Json out = run_check(parse_scenario(d));
  EXPECT_EQ(out["status"], "out_of_range");
  EXPECT_EQ(out["delta"], 0.0);
  EXPECT_EQ(out["parameters"], "strict");
  d["parameters"] = "paper_reproduction";
  out = run_check(parse_scenario(d));
  EXPECT_EQ(out["status"], "ok");
  EXPECT_EQ(out["parameters"], "paper_reproduction");
  EXPECT_GT(out["delta"].get<double>(), 0.0);
  EXPECT_LE(out["delta"].get<double>(), 1.0);
}

// R1 of make_safety_params: Tr >= control_period, in constant mode too.
TEST(Scenario, StrictParametersNeedOneControlPeriodOfReaction) {
  for (const char* m : {"analytic", "closed_form"}) {
    Json d = base();
    d["braking"]["Tr"] = 0.001;
    Json out = check(d, m);
    EXPECT_EQ(out["status"], "out_of_range") << m;
    EXPECT_EQ(out["delta"], 0.0) << m;
    d["control_period"] = 0.001;  // the boundary Tr == control_period is accepted
    EXPECT_EQ(check(d, m)["status"], "ok") << m;
    d["control_period"] = 0.002;
    d["parameters"] = "paper_reproduction";
    EXPECT_EQ(check(d, m)["status"], "ok") << m;
  }
  Json d = base();
  d["control_period"] = 0;
  expect_error(d, "control_period", "> 0");
  d = base();
  d["parameters"] = "lenient";
  expect_error(d, "parameters", "expected \"strict\" or \"paper_reproduction\"");
}

// Constant mode: T = Tr + Tb, and for points and spheres delta * T is fixed, so the exact
// closed form scales as 1 / (Tr + Tb). Before, constant mode ignored Tr.
TEST(Scenario, ReactionTimeEntersTheZoneInConstantMode) {
  Json d = base();
  const double d0 = check(d, "closed_form")["delta"];
  d["braking"]["Tr"] = 0.1;
  const double d1 = check(d, "closed_form")["delta"];
  ASSERT_GT(d0, 0.0);
  ASSERT_LT(d0, 1.0);
  EXPECT_NEAR(d1 / d0, (0.002 + 0.2823) / (0.1 + 0.2823), 1e-9);
}

// The margin K (age + Tr + Tb) + C + Z_d + Z_r inflates every obstacle (K = 2.0 m/s: dz check
// does not measure the separation), exactly as spheres grown by hand.
TEST(Scenario, MarginInflatesEveryObstacle) {
  Json d = base();
  d["obstacles"] = parse_json_text(R"([{"type": "sphere", "c": [1.2, -0.3, 1.8], "r": 0.05},
                                        {"type": "point", "p": [1.5, 0.6, 1.2]}])");
  Json with = d;
  with["margin"] = {{"policy", "iso_ts_15066"}, {"age", 0.02}, {"C", 0.01}, {"Z_d", 0.02},
                    {"Z_r", 0.005}};
  const double m = 2.0 * (0.02 + 0.002 + 0.2823) + 0.035;
  Json byhand = d;
  byhand["obstacles"] = {{{"type", "sphere"}, {"c", {1.2, -0.3, 1.8}}, {"r", 0.05 + m}},
                         {{"type", "sphere"}, {"c", {1.5, 0.6, 1.2}}, {"r", m}}};
  for (const char* method : {"closed_form", "analytic"}) {
    const Json a = check(with, method), b = check(byhand, method);
    ASSERT_EQ(a["status"], "ok") << method;
    EXPECT_NEAR(a["margin"].get<double>(), m, 1e-15) << method;
    EXPECT_EQ(b["margin"], 0.0) << method;
    EXPECT_NEAR(a["delta"].get<double>(), b["delta"].get<double>(), 1e-12) << method;
    EXPECT_EQ(a["limiting_obstacle"], b["limiting_obstacle"]) << method;
    EXPECT_GT(a["delta"].get<double>(), 0.0) << method;
    EXPECT_LT(a["delta"].get<double>(), check(d, method)["delta"].get<double>()) << method;
  }
  // Defaults of the core (C = 0.208, Z_d = 0.1, Z_r = 0.01 m) and the paper's policy.
  with["margin"] = {{"policy", "iso_ts_15066"}, {"age", 0.02}};
  EXPECT_NEAR(check(with, "closed_form")["margin"].get<double>(),
              2.0 * (0.02 + 0.002 + 0.2823) + 0.318, 1e-15);
  with["margin"] = {{"policy", "paper_reproduction"}, {"age", 0.02}};
  EXPECT_EQ(check(with, "closed_form")["status"], "invalid_argument");  // strict refuses it
  with["parameters"] = "paper_reproduction";
  EXPECT_NEAR(check(with, "closed_form")["margin"].get<double>(), 1.6 * (0.02 + 0.002), 1e-15);
  struct Bad {
    const char* json;
    const char* field;
    const char* needle;
  };
  for (const Bad& b : {Bad{R"({"policy": "iso13855", "age": 0.02})", "margin.policy", "expected"},
                       Bad{R"({"policy": "iso_ts_15066"})", "margin.age", "missing"},
                       Bad{R"({"policy": "iso_ts_15066", "age": -0.1})", "margin.age", ">= 0"},
                       Bad{R"({"policy": "iso_ts_15066", "age": 0.1, "Z_d": -0.1})", "margin.Z_d",
                           ">= 0"},
                       Bad{R"({"policy": "iso_ts_15066", "age": 0.1, "K": 2})", "margin.K",
                           "unknown"}}) {
    Json e = d;
    e["margin"] = parse_json_text(b.json);
    expect_error(e, b.field, b.needle);
  }
}

TEST(Scenario, ClearanceOnlyLowersDelta) {
  Json d = base();
  const double d0 = check(d, "analytic")["delta"];
  d["clearance"] = {0, 0, 0, 0, 0, 0.05};
  const double d1 = check(d, "analytic")["delta"];
  EXPECT_LT(d1, d0);
  d["clearance"] = {0, 0, 0, 0, 0, 0.05};
  EXPECT_LE(check(d, "closed_form")["delta"].get<double>(), check(base(), "closed_form")["delta"].get<double>());
}

TEST(Scenario, ConvexAndCapsuleObstacles) {
  Json d = base();
  d["obstacles"] = parse_json_text(R"([
    {"type": "capsule", "a": [0.7, -0.35, 0.8], "b": [0.7, -0.35, 1.6], "r": 0.1},
    {"type": "convex", "vertices": [[1.0, 0.1, 1.2], [1.1, 0.1, 1.2], [1.0, 0.2, 1.2], [1.05, 0.15, 1.3]]}])");
  for (const char* m : {"analytic", "sampled", "sampled_libccd", "exact"}) {
    const Json out = check(d, m);
    EXPECT_EQ(out["status"], "ok") << m;
    EXPECT_LT(out["delta"].get<double>(), 1.0) << m;
    EXPECT_GE(out["limiting_obstacle"].get<int>(), 0) << m;
  }
}

TEST(Scenario, ErrorObjectCarriesId) {
  const Json e = dz::sim::error_object("field 'q': missing", Json(7));
  EXPECT_EQ(e["id"], 7);
  EXPECT_EQ(e["error"], "field 'q': missing");
  EXPECT_FALSE(dz::sim::error_object("x", Json()).contains("id"));
}

}  // namespace
