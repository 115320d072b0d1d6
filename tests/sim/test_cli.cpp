// End-to-end tests of the dz binary: exit statuses (0 ok, 2 usage/input error), one-line stderr
// errors naming the field, and the mesh files `dz zone` writes (parsed back and checked).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/lib/mesh_io.hpp"

namespace {

namespace fs = std::filesystem;

struct DzRun {
  int status{-1};
  std::string out, err;
};

fs::path scratch() {
  static const fs::path dir = [] {
    fs::path p = fs::temp_directory_path() / ("dz_cli_test_" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
  }();
  return dir;
}

// Removes the scratch directory after the last test.
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(scratch(), ec);
  }
};
const ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string write_file(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// Runs `dz <args>` with optional stdin text; captures exit status, stdout and stderr.
DzRun dz(const std::string& args, const std::string& stdin_text = "") {
  const fs::path in = scratch() / "stdin.txt", out = scratch() / "stdout.txt",
                 err = scratch() / "stderr.txt";
  std::ofstream(in, std::ios::binary) << stdin_text;
  const std::string cmd = std::string("'") + DZ_BINARY + "' " + args + " <'" + in.string() +
                          "' >'" + out.string() + "' 2>'" + err.string() + "'";
  const int rc = std::system(cmd.c_str());
  DzRun r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

std::size_t count_lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

const std::string kExample = std::string(DZ_EXAMPLES_DIR) + "/comau_default.json";

std::string state(const std::string& q, const std::string& qd, const std::string& tb,
                  const std::string& robot = "\"comau_smartsix\"") {
  return "{\"robot\": " + robot + ", \"q\": " + q + ", \"qd\": " + qd + ", \"Tb\": " + tb + "}";
}
const std::string kQ = "[0, 0.3, -0.4, 0, 0.5, 0]";
const std::string kQd = "[1.0, -0.8, 0.9, 1.5, -1.2, 2.0]";

void expect_input_error(const std::string& file_text, const std::string& expected_line) {
  const std::string path = write_file("bad_state.json", file_text);
  const DzRun r = dz("zone '" + path + "' --out '" + (scratch() / "bad_out").string() + "'");
  EXPECT_EQ(r.status, 2) << file_text;
  EXPECT_EQ(count_lines(r.err), 1u) << r.err;
  EXPECT_EQ(r.err.rfind(expected_line, 0), 0u) << "stderr: " << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(DzCli, HelpAndUsageErrors) {
  DzRun r = dz("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("usage: dz"), std::string::npos);
  EXPECT_NE(r.out.find("zone"), std::string::npos);
  EXPECT_NE(r.out.find("check"), std::string::npos);
  r = dz("zone --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--repr"), std::string::npos);
  r = dz("");
  EXPECT_EQ(r.status, 2);
  r = dz("frobnicate");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(count_lines(r.err), 1u);
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos) << r.err;
}

TEST(DzCli, ZoneUsageErrorsExit2) {
  const std::string out = " --out '" + (scratch() / "u").string() + "'";
  for (const std::string& args :
       {std::string("zone"), "zone" + out, "zone '" + kExample + "'",
        "zone '" + kExample + "'" + out + " --repr convex",
        "zone '" + kExample + "'" + out + " --format stl",
        "zone '" + kExample + "'" + out + " --bogus 1", "zone '" + kExample + "' a.json" + out,
        "zone '" + kExample + "' --out"}) {
    const DzRun r = dz(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(count_lines(r.err), 1u) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("dz: error: ", 0), 0u) << r.err;
  }
  const DzRun r = dz("zone '" + kExample + "'" + out + " --repr convex");
  EXPECT_NE(r.err.find("--repr"), std::string::npos) << r.err;
}

TEST(DzCli, ZoneInputErrorsNameTheField) {
  expect_input_error(state(kQ, "[1, 2, 0.5, 1, 1]", "0.2"),
                     "dz: error: field 'qd': expected 6 numbers, got 5\n");
  expect_input_error(state(kQ, "[1, \"nan\", 0.5, 1, 1, 1]", "0.2"),
                     "dz: error: field 'qd[1]': expected a finite number, got string \"nan\"\n");
  expect_input_error(state("[0, null, 0, 0, 0, 0]", kQd, "0.2"),
                     "dz: error: field 'q[1]': expected a finite number, got null\n");
  expect_input_error(state(kQ, kQd, "-0.1"), "dz: error: field 'Tb': must be >= 0 s");
  expect_input_error(state(kQ, kQd, "\"inf\""),
                     "dz: error: field 'Tb': expected a finite number, got string \"inf\"\n");
  expect_input_error(state(kQ, kQd, "0.2", "\"abb_irb\""),
                     "dz: error: field 'robot': unknown preset \"abb_irb\"");
  expect_input_error("{\"robot\": \"comau_smartsix\", \"q\": " + kQ + ", \"Tb\": 0.2}",
                     "dz: error: field 'qd': missing\n");
  expect_input_error("{\"robot\": \"comau_smartsix\", \"q\": [NaN]}", "dz: error: invalid JSON");
  expect_input_error("[1, 2]", "dz: error: expected an object");
  const DzRun r = dz("zone /nonexistent/x.json --out '" + (scratch() / "n").string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(count_lines(r.err), 1u);
}

// Parses every written file back: counts match the summary, indices in range, every mesh closed
// (each edge shared by exactly two triangles), outward-oriented, and zones.<ext> is the union.
void check_zone_output(const std::string& repr, const std::string& fmt, std::size_t verts) {
  const fs::path dir = scratch() / ("zone_" + repr + "_" + fmt);
  fs::remove_all(dir);
  const DzRun r = dz("zone '" + kExample + "' --repr " + repr + " --format " + fmt + " --out '" +
                     dir.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_EQ(count_lines(r.out), 7u) << r.out;  // 6 Comau links + the merged file
  const dz::sim::MeshFormat f = fmt == "ply" ? dz::sim::MeshFormat::Ply : dz::sim::MeshFormat::Obj;
  std::size_t total_v = 0, total_t = 0;
  for (int i = 0; i < 6; ++i) {
    const fs::path p = dir / ("link_" + std::to_string(i) + "." + fmt);
    ASSERT_TRUE(fs::exists(p)) << p;
    const dz::sim::Mesh m = dz::sim::read_mesh_file(p.string(), f);
    if (verts > 0) {
      EXPECT_EQ(m.vertices.size(), verts) << p;
    }
    const auto t = dz::sim::check_topology(m);
    EXPECT_TRUE(t.indices_in_range) << p;
    EXPECT_TRUE(t.closed) << p;
    EXPECT_TRUE(t.consistently_oriented) << p;
    EXPECT_GT(dz::sim::signed_volume(m), 0.0) << p;
    const std::string line = "link " + std::to_string(i) + ": " + std::to_string(m.vertices.size()) +
                             " vertices, " + std::to_string(m.triangles.size()) + " triangles";
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
    total_v += m.vertices.size();
    total_t += m.triangles.size();
  }
  const dz::sim::Mesh all = dz::sim::read_mesh_file((dir / ("zones." + fmt)).string(), f);
  EXPECT_EQ(all.vertices.size(), total_v);
  EXPECT_EQ(all.triangles.size(), total_t);
  EXPECT_TRUE(dz::sim::check_topology(all).closed);
  // Link 0 (O0 -> O1): v_a = 0, |v_b| = a1 |qd1| = 0.15 m/s, so R_b = Tb/2 * 0.15 = 0.021173 m.
  EXPECT_NE(r.out.find("link 0: "), std::string::npos);
  EXPECT_NE(r.out.find("R_a = 0.000000 m, R_b = 0.021173 m"), std::string::npos) << r.out;
}

TEST(DzCli, ZoneSampledPlyAndObj) {
  check_zone_output("sampled", "ply", 202);
  check_zone_output("sampled", "obj", 202);
}

TEST(DzCli, ZoneAnalyticDrawing) { check_zone_output("analytic", "ply", 0); }

TEST(DzCli, ZoneExactMesh) {
  check_zone_output("exact", "obj", 0);
}

// ---- dz check ----------------------------------------------------------------------------

const std::string kScenario = std::string(DZ_EXAMPLES_DIR) + "/scenario_comau.json";

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::string scenario_line(const std::string& id, const std::string& qd,
                          const std::string& extra = "") {
  return "{\"id\": " + id + ", \"robot\": \"comau_smartsix\", \"q\": " + kQ +
         ", \"qd_nominal\": " + qd +
         ", \"braking\": {\"mode\": \"constant\", \"Tb\": 0.2823, \"Tr\": 0.002}, " +
         "\"obstacles\": [{\"type\": \"point\", \"p\": [1.05, 0.15, 1.25]}]" + extra + "}";
}

TEST(DzCli, CheckSingleFile) {
  const DzRun r = dz("check '" + kScenario + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  ASSERT_EQ(count_lines(r.out), 1u) << r.out;
  for (const char* k : {"\"delta\":", "\"per_link_delta\":[", "\"limiting_link\":5",
                        "\"limiting_obstacle\":0", "\"iterations\":", "\"support_calls\":",
                        "\"separation\":", "\"compute_ns\":", "\"status\":\"ok\"",
                        "\"id\":\"comau-default\"", "\"repeat\":5"})
    EXPECT_NE(r.out.find(k), std::string::npos) << k << " in " << r.out;
  // The same scenario through stdin.
  const DzRun s = dz("check -", slurp(kScenario));
  EXPECT_EQ(s.status, 0) << s.err;
  EXPECT_NE(s.out.find("\"limiting_link\":5"), std::string::npos) << s.out;
}

// examples/scenario_comau_margin.json: the default ISO/TS 15066 margin through `dz check`,
// 2.0 (1/30 + 0.002 + 0.2823) + 0.208 + 0.1 + 0.01 = 0.9532 m (docs/braking-and-margins.md).
TEST(DzCli, CheckMarginExample) {
  const DzRun r = dz("check '" + std::string(DZ_EXAMPLES_DIR) + "/scenario_comau_margin.json'");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* k : {"\"margin\":0.9532,", "\"parameters\":\"strict\"", "\"limiting_link\":5",
                        "\"delta\":0.787109375,", "\"status\":\"ok\""})
    EXPECT_NE(r.out.find(k), std::string::npos) << k << " in " << r.out;
}

TEST(DzCli, CheckSingleFileErrorsExit2) {
  const std::string bad = write_file("bad_scenario.json", scenario_line("1", "[1, 2, 3, 4, 5]"));
  DzRun r = dz("check '" + bad + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(count_lines(r.err), 1u) << r.err;
  EXPECT_EQ(r.err, "dz: error: field 'qd_nominal': expected 6 numbers, got 5\n");
  EXPECT_EQ(r.out, "{\"error\":\"field 'qd_nominal': expected 6 numbers, got 5\",\"id\":1}\n");
  r = dz("check /nonexistent.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(count_lines(r.err), 1u);
  for (const std::string& args : std::vector<std::string>{"check", "check a.json b.json",
                                  "check --batch '" + kScenario + "'", "check --frob"}) {
    r = dz(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(count_lines(r.err), 1u) << args << ": " << r.err;
  }
}

TEST(DzCli, CheckBatchKeepsOrderAndContinuesAfterErrors) {
  const std::string qd = "[1.0, -0.8, 0.9, 1.5, -1.2, 2.0]";
  std::string in;
  in += scenario_line("\"a\"", qd) + "\n";                                     // ok
  in += scenario_line("\"b\"", "[1, 2]") + "\n";                               // bad length
  in += "\n";                                                                // empty line
  in += "{not json\n";                                                       // syntax error
  in += scenario_line("\"c\"", qd, ", \"method\": \"closed_form\"") + "\n";     // ok
  in += scenario_line("\"d\"", qd, ", \"tolerance\": 2") + "\n";               // bad tolerance
  in += scenario_line("\"e\"", "[2.0, -1.6, 1.8, 3.0, -2.4, 4.0]") + "\n";    // ok, 2 qd_n
  in += scenario_line("\"f\"", qd, ", \"scalar\": \"float\", \"method\": \"sampled_libccd\"");  // no final newline
  const DzRun r = dz("check --batch", in);
  EXPECT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> lines = split_lines(r.out);
  ASSERT_EQ(lines.size(), 8u) << r.out;
  EXPECT_EQ(lines[0].rfind("{", 0), 0u);
  EXPECT_NE(lines[0].find("\"id\":\"a\""), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("\"status\":\"ok\""), std::string::npos) << lines[0];
  EXPECT_EQ(lines[1], "{\"error\":\"field 'qd_nominal': expected 6 numbers, got 2\",\"id\":\"b\"}");
  EXPECT_EQ(lines[2], "{\"error\":\"empty line\"}");
  EXPECT_EQ(lines[3].rfind("{\"error\":\"invalid JSON", 0), 0u) << lines[3];
  EXPECT_NE(lines[4].find("\"id\":\"c\""), std::string::npos) << lines[4];
  EXPECT_NE(lines[4].find("\"method\":\"closed_form\""), std::string::npos) << lines[4];
  EXPECT_NE(lines[5].find("\"error\":\"field 'tolerance'"), std::string::npos) << lines[5];
  EXPECT_NE(lines[6].find("\"id\":\"e\""), std::string::npos) << lines[6];
  EXPECT_NE(lines[7].find("\"id\":\"f\""), std::string::npos) << lines[7];
  EXPECT_NE(lines[7].find("\"scalar\":\"float\""), std::string::npos) << lines[7];
  // Doubling qd_n halves the admissible delta (constant Tb: the zone depends on delta qd_n only).
  auto delta_of = [](const std::string& l) {
    const std::size_t p = l.find("\"delta\":");
    return std::stod(l.substr(p + 8));
  };
  const double da = delta_of(lines[0]), de = delta_of(lines[6]);
  EXPECT_GT(da, 0.1);
  EXPECT_LT(da, 0.9);
  EXPECT_NEAR(de, 0.5 * da, 2e-3);
}

// Valid JSON whose kinematics overflow (DH lengths 1e308): the safety core answers NonFinite.
// That is a result (delta = 0, exit 1 for `check`), or an internal failure for `zone` (exit 1).
TEST(DzCli, NonOkSafetyStatusExits1) {
  const std::string robot =
      "{\"convention\": \"standard\", \"dh\": [[1e308, 1e308, 0, 0], [1e308, 1e308, 0, 0]]}";
  const std::string sc = write_file(
      "overflow_scenario.json",
      "{\"robot\": " + robot + ", \"q\": [0, 0], \"qd_nominal\": [1, 1], \"braking\": "
      "{\"mode\": \"constant\", \"Tb\": 0.2, \"Tr\": 0.002}, "
      "\"obstacles\": [{\"type\": \"point\", \"p\": [1, 0, 0]}]}");
  DzRun r = dz("check '" + sc + "'");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("\"status\":\"non_finite\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"delta\":0.0"), std::string::npos) << r.out;
  const std::string st = write_file(
      "overflow_state.json", "{\"robot\": " + robot + ", \"q\": [0, 0], \"qd\": [1, 1], \"Tb\": 0.2}");
  r = dz("zone '" + st + "' --out '" + (scratch() / "ovf").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(count_lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("non_finite"), std::string::npos) << r.err;
}

TEST(DzCli, CheckBatchOfNothingIsNothing) {
  const DzRun r = dz("check --batch", "");
  EXPECT_EQ(r.status, 0);
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
