// SCENARIO.json / one JSON Lines record of `dz check` (docs/scenario-format.md): robot, q,
// qd_nominal, braking, parameters, control_period, margin, clearance, obstacles, method,
// tolerance, scalar, repeat. Host code:
// throws InputError naming the first bad field.
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "sim/lib/json_fields.hpp"
#include "sim/lib/robot_io.hpp"

namespace dz::sim {

enum class CheckMethod { Analytic, Sampled, SampledLibccd, Exact, ClosedForm };
bool check_method_from_name(const std::string& s, CheckMethod& out);
const char* check_method_name(CheckMethod m);

enum class ScalarType { Float, Double };

struct BrakingSpec {
  enum class Mode { Constant, Adaptive };
  Mode mode{Mode::Constant};
  double Tb{0};                  // s, stopping time, > 0 (constant)
  std::vector<double> qdd_max;   // rad/s^2, n_joints entries > 0 (adaptive)
  double Tr{0};                  // s, reaction time, >= 0 (both modes; strict: >= control_period)
};

// Which constructor of the parameter set (safety/search/safety_params.hpp) `dz check` uses.
enum class ParametersProfile { Strict, PaperReproduction };

// The human margin (safety/search/margins.hpp); absent: the obstacles are used as given.
struct MarginSpec {
  enum class Policy { IsoTs15066, PaperReproduction };
  bool present{false};
  Policy policy{Policy::IsoTs15066};
  double age{0};   // s, perception age, >= 0
  double C{0};     // m, >= 0 (default: the core's default of the policy)
  double Z_d{0};   // m, >= 0
  double Z_r{0};   // m, >= 0
};

struct ObstacleSpec {
  enum class Type { Point, Sphere, Capsule, Convex };
  Type type{Type::Point};
  std::array<double, 3> p{};   // point p, sphere centre c, capsule end a
  std::array<double, 3> b{};   // capsule end b
  double r{0};                 // sphere / capsule radius, m, >= 0
  std::vector<std::array<double, 3>> vertices;  // convex: 1..kMaxPolytopeVertices points
};

// Scenario limits beyond safety/ capacities.
inline constexpr long long kMaxRepeat = 100000;

struct ScenarioSpec {
  RobotSpec robot;                      // chain.clearance holds the scenario's clearance
  std::vector<double> q;                // rad
  std::vector<double> qd_nominal;       // rad/s
  BrakingSpec braking;
  ParametersProfile parameters{ParametersProfile::Strict};
  double control_period{0.002};         // s, > 0
  MarginSpec margin;
  std::vector<double> clearance;        // m per link (n_links entries), default 0
  std::vector<ObstacleSpec> obstacles;  // base frame, at most kMaxShapes
  CheckMethod method{CheckMethod::Analytic};
  double tolerance{1e-3};               // in (0, 1)
  ScalarType scalar{ScalarType::Double};
  long long repeat{1};                  // 1..kMaxRepeat
  Json id;                              // echoed into the output if present (null otherwise)
};

ScenarioSpec parse_scenario(const Json& doc);

}  // namespace dz::sim
