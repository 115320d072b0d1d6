// STATE.json validation (sim/lib/state_io): good inputs parse to the right values, every bad
// field is rejected with an InputError naming exactly that field.
#include <gtest/gtest.h>

#include <string>

#include "sim/lib/state_io.hpp"

namespace {

using dz::sim::InputError;
using dz::sim::Json;
using dz::sim::parse_json_text;
using dz::sim::parse_state;

const char* kGood = R"({"robot": "comau_smartsix", "q": [0, 0.3, -0.4, 0, 0.5, 0],
  "qd": [1.0, -0.8, 0.9, 1.5, -1.2, 2.0], "Tb": 0.2823})";

Json good() { return parse_json_text(kGood); }

// Parses `doc`, expects an InputError on `field` whose message contains `needle`.
void expect_error(const Json& doc, const std::string& field, const std::string& needle) {
  try {
    (void)parse_state(doc);
    ADD_FAILURE() << "accepted: " << doc.dump() << " (expected error on " << field << ")";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "multi-line: " << e.what();
    if (!field.empty()) {
      EXPECT_EQ(std::string(e.what()).rfind("field '" + field + "': ", 0), 0u) << e.what();
    }
  }
}

TEST(StateIo, ParsesTheDefaultComauState) {
  const dz::sim::StateSpec s = parse_state(good());
  EXPECT_EQ(s.robot.name, "comau_smartsix");
  EXPECT_EQ(s.robot.chain.n_joints, 6u);
  ASSERT_EQ(s.q.size(), 6u);
  ASSERT_EQ(s.qd.size(), 6u);
  EXPECT_DOUBLE_EQ(s.q[1], 0.3);
  EXPECT_DOUBLE_EQ(s.qd[5], 2.0);
  EXPECT_DOUBLE_EQ(s.Tb, 0.2823);
}

TEST(StateIo, ParsesTheExampleFiles) {
  const dz::sim::StateSpec a =
      dz::sim::load_state_file(std::string(DZ_EXAMPLES_DIR) + "/comau_default.json");
  EXPECT_EQ(a.robot.name, "comau_smartsix");
  EXPECT_DOUBLE_EQ(a.q[4], 0.5);
  const dz::sim::StateSpec b =
      dz::sim::load_state_file(std::string(DZ_EXAMPLES_DIR) + "/inline_planar.json");
  EXPECT_EQ(b.robot.name, "inline");
  EXPECT_EQ(b.robot.chain.n_joints, 3u);
  EXPECT_DOUBLE_EQ(b.robot.chain.row[1].a, 0.5);
  EXPECT_DOUBLE_EQ(b.robot.chain.qd_max[2], 3.0);
  EXPECT_DOUBLE_EQ(b.robot.chain.q_max[0], dz::sim::kInlineDefaultQLimit);
}

TEST(StateIo, EveryPresetNameIsAccepted) {
  const char* names[] = {"comau_smartsix", "ur5e", "ur10e", "franka_panda", "kuka_iiwa14"};
  const std::size_t joints[] = {6, 6, 6, 7, 7};
  for (std::size_t i = 0; i < 5; ++i) {
    Json d = good();
    d["robot"] = names[i];
    d["q"] = Json::array();
    d["qd"] = Json::array();
    for (std::size_t k = 0; k < joints[i]; ++k) {
      d["q"].push_back(i == 3 && k == 3 ? -1.0 : 0.0);  // Panda q4 range is [-3.07, -0.07]
      d["qd"].push_back(0.1);
    }
    const dz::sim::StateSpec s = parse_state(d);
    EXPECT_EQ(s.robot.chain.n_joints, joints[i]) << names[i];
    EXPECT_EQ(s.robot.chain.has_flange, i == 3) << names[i];
  }
}

TEST(StateIo, IntegersAndTbZeroAreAccepted) {
  Json d = good();
  d["Tb"] = 0;
  d["q"] = {0, 0, 0, 0, 0, 0};
  EXPECT_DOUBLE_EQ(parse_state(d).Tb, 0.0);
}

TEST(StateIo, InlineModifiedChainWithFlange) {
  Json d = parse_json_text(R"({"robot": {"convention": "modified",
      "dh": [[0.333, 0, 0, 0], [0, 0, -1.57, 0]], "flange": [0.107, 0, 0, 0],
      "q_min": [-1, -1], "q_max": [1, 1], "qd_max": [2, 2], "qdd_max": [10, 10]},
      "q": [0.1, 0.2], "qd": [0.5, -0.5], "Tb": 0.1})");
  const dz::sim::StateSpec s = parse_state(d);
  EXPECT_EQ(s.robot.chain.convention, dz::DhConvention::Modified);
  EXPECT_TRUE(s.robot.chain.has_flange);
  EXPECT_DOUBLE_EQ(s.robot.chain.flange.d, 0.107);
  EXPECT_EQ(s.robot.chain.n_links(), 3u);
  EXPECT_DOUBLE_EQ(s.robot.chain.qdd_max[1], 10.0);
}

TEST(StateIo, MissingFieldsAreNamed) {
  for (const char* f : {"robot", "q", "qd", "Tb"}) {
    Json d = good();
    d.erase(f);
    expect_error(d, f, "missing");
  }
}

TEST(StateIo, WrongLengthIsNamedWithCounts) {
  Json d = good();
  d["qd"] = {1, 2, 0.5, 1, 1};
  expect_error(d, "qd", "expected 6 numbers, got 5");
  d = good();
  d["q"] = {0, 0, 0, 0, 0, 0, 0};
  expect_error(d, "q", "expected 6 numbers, got 7");
  d = good();
  d["q"] = Json::array();
  expect_error(d, "q", "expected 6 numbers, got 0");
}

TEST(StateIo, NonNumbersAreRejectedPerElement) {
  const Json bad[] = {Json("nan"), Json("NaN"), Json("inf"), Json("-Infinity"), Json("0.5"),
                      Json(nullptr), Json(true), Json::array(), Json::object()};
  for (const Json& b : bad) {
    Json d = good();
    d["qd"][2] = b;
    expect_error(d, "qd[2]", "expected a finite number");
    d = good();
    d["q"][0] = b;
    expect_error(d, "q[0]", "expected a finite number");
    d = good();
    d["Tb"] = b;
    expect_error(d, "Tb", "expected a finite number");
  }
}

TEST(StateIo, NonFiniteDoublesAreRejected) {
  // JSON text cannot spell NaN; a programmatic NaN/Inf (or a library that produced one) still fails.
  Json d = good();
  d["qd"][1] = std::numeric_limits<double>::quiet_NaN();
  expect_error(d, "qd[1]", "finite");
  d = good();
  d["Tb"] = std::numeric_limits<double>::infinity();
  expect_error(d, "Tb", "finite");
}

TEST(StateIo, OverflowingLiteralIsRejected) {
  // 1e400 is not a double: nlohmann refuses it at parse time (or it would become Inf).
  bool rejected = false;
  try {
    Json d = parse_json_text(R"({"robot": "comau_smartsix", "q": [0,0,0,0,0,0],
        "qd": [0,0,0,0,0,0], "Tb": 1e400})");
    (void)parse_state(d);
  } catch (const InputError& e) {
    rejected = true;
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
  EXPECT_TRUE(rejected);
}

TEST(StateIo, NegativeTbIsRejected) {
  Json d = good();
  d["Tb"] = -0.1;
  expect_error(d, "Tb", ">= 0");
}

TEST(StateIo, UnknownPresetIsNamed) {
  Json d = good();
  d["robot"] = "comau_smartseven";
  expect_error(d, "robot", "unknown preset \"comau_smartseven\"");
  d["robot"] = 42;
  expect_error(d, "robot", "expected a preset name");
  d["robot"] = nullptr;
  expect_error(d, "robot", "expected a preset name");
}

TEST(StateIo, JointLimitsAreEnforced) {
  Json d = good();
  d["q"][1] = 3.0;  // Comau q2 in [-85, 155] deg
  expect_error(d, "q[1]", "outside the joint range");
  d = good();
  d["qd"][0] = -2.5;  // Comau qd1 max 2.443 rad/s
  expect_error(d, "qd[0]", "exceeds qd_max");
}

TEST(StateIo, InlineRobotErrorsAreNamed) {
  Json d = good();
  d["robot"] = {{"convention", "craig"}, {"dh", {{0, 0, 0, 0}}}};
  expect_error(d, "robot.convention", "expected \"standard\" or \"modified\"");
  d["robot"] = {{"dh", {{0, 0, 0, 0}}}};
  expect_error(d, "robot.convention", "missing");
  d["robot"] = {{"convention", "standard"}};
  expect_error(d, "robot.dh", "missing");
  d["robot"] = {{"convention", "standard"}, {"dh", Json::array()}};
  expect_error(d, "robot.dh", "expected 1..7 rows");
  d["robot"] = {{"convention", "standard"}, {"dh", {{0, 0, 0, 0}, {0, 0.5, 0}}}};
  expect_error(d, "robot.dh[1]", "expected 4 numbers, got 3");
  d["robot"] = {{"convention", "standard"}, {"dh", {{0, 0, 0, 0}, {0, "nan", 0, 0}}}};
  expect_error(d, "robot.dh[1][1]", "expected a finite number");
  d["robot"] = {{"convention", "standard"}, {"dh", {{0, 0, 0, 0}}}, {"qd_max", {0.0}}};
  expect_error(d, "robot.qd_max[0]", "> 0");
  d["robot"] = {{"convention", "standard"}, {"dh", {{0, 0, 0, 0}}}, {"q_max", {1, 2}}};
  expect_error(d, "robot.q_max", "expected 1 numbers, got 2");
  d["robot"] = {{"convention", "standard"}, {"dh", {{0, 0, 0, 0}}}, {"dhh", 1}};
  expect_error(d, "robot.dhh", "unknown field");
  // q/qd lengths follow the inline chain
  d["robot"] = {{"convention", "standard"}, {"dh", {{0, 0.5, 0, 0}, {0, 0.5, 0, 0}}}};
  expect_error(d, "q", "expected 2 numbers, got 6");
}

TEST(StateIo, DocumentShapeErrors) {
  expect_error(Json::array(), "", "expected an object");
  Json d = good();
  d["TB"] = 0.2;
  expect_error(d, "TB", "unknown field");
  EXPECT_THROW((void)parse_json_text("{\"robot\": \"comau_smartsix\", \"q\": [NaN]}"), InputError);
  EXPECT_THROW((void)parse_json_text("{\"q\": [1, 2,]}"), InputError);
  EXPECT_THROW((void)dz::sim::load_state_file("/nonexistent/state.json"), InputError);
  try {
    (void)parse_json_text("{\n\"q\":\n [1,\n 2,]\n}");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("invalid JSON", 0), 0u) << e.what();
  }
}

}  // namespace

namespace {

std::string duplicate_field(const std::string& text) {
  try {
    (void)parse_json_text(text);
  } catch (const InputError& e) {
    EXPECT_EQ(e.detail(), "duplicate key") << e.what();
    return e.field();
  }
  ADD_FAILURE() << "accepted: " << text;
  return "";
}

// nlohmann keeps the last of two equal keys silently; the parser refuses them at every depth and
// names the repeated key by its path (array indices included).
TEST(StateIo, DuplicateKeysAreRefusedWithTheirPath) {
  EXPECT_EQ(duplicate_field(R"({"Tb": 0.2, "q": [0], "Tb": 0.3})"), "Tb");
  EXPECT_EQ(duplicate_field(R"({"robot": {"dh": [], "dh": []}})"), "robot.dh");
  EXPECT_EQ(duplicate_field(R"({"a": {"b": [1, [2], {"c": 1, "d": {}, "c": 2}]}})"), "a.b[2].c");
  EXPECT_EQ(duplicate_field(R"([{"k": 1}, {"k": 1, "k": 1}])"), "[1].k");
  // The same key in sibling or nested objects is not a duplicate.
  EXPECT_NO_THROW((void)parse_json_text(R"({"k": {"k": 1}, "o": [{"k": 1}, {"k": 2}]})"));
  EXPECT_EQ(parse_json_text(R"({"k": {"k": 1}, "o": [{"k": 1}, {"k": 2}]})")["o"][1]["k"], 2);
}

}  // namespace
