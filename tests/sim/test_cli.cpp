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

// ---- one input domain, one answer -------------------------------------------------------

std::string json_field(const std::string& line, const std::string& key) {
  const std::string k = "\"" + key + "\":";
  const std::size_t p = line.find(k);
  if (p == std::string::npos) return "<missing>";
  const std::size_t e = line.find_first_of(",}", p + k.size());
  return line.substr(p + k.size(), e - p - k.size());
}

// An obstacle that ObstacleSet::add_* refuses (beyond the coordinate domain of 8 m, radius beyond
// 2 m, or a float overflow) is a result for every method: status out_of_range, delta 0, exit 1,
// and the refused obstacle's index; never an input error (exit 2), never an answer without it.
TEST(DzCli, ObstacleOutsideTheDomainIsOutOfRangeForEveryMethod) {
  const std::string near = "{\"type\": \"point\", \"p\": [1.05, 0.15, 1.25]}";
  for (const std::string far : {"{\"type\": \"point\", \"p\": [9, 0, 0]}",
                                "{\"type\": \"sphere\", \"c\": [1, 0, 1], \"r\": 2.5}",
                                "{\"type\": \"sphere\", \"c\": [1, 0, -1e39], \"r\": 0.1}"})
    for (const char* method : {"analytic", "sampled", "sampled_libccd", "exact", "closed_form"})
      for (const char* scalar : {"double", "float"}) {
        const std::string text = "{\"robot\": \"comau_smartsix\", \"q\": " + kQ +
                                 ", \"qd_nominal\": " + kQd +
                                 ", \"braking\": {\"mode\": \"constant\", \"Tb\": 0.2823, "
                                 "\"Tr\": 0.002}, \"obstacles\": [" + near + ", " + far + "], \"method\": \"" +
                                 method + "\", \"scalar\": \"" + scalar + "\"}";
        const std::string what = std::string(method) + "/" + scalar + " " + far;
        const DzRun r = dz("check '" + write_file("far_obstacle.json", text) + "'");
        EXPECT_EQ(r.status, 1) << what << ": " << r.out << r.err;
        EXPECT_TRUE(r.err.empty()) << what << ": " << r.err;
        EXPECT_EQ(json_field(r.out, "status"), "\"out_of_range\"") << what << ": " << r.out;
        EXPECT_EQ(json_field(r.out, "delta"), "0.0") << what << ": " << r.out;
        EXPECT_EQ(json_field(r.out, "rejected_obstacle"), "1") << what << ": " << r.out;
        // The same line in batch mode answers identically (in-band, exit 0).
        const DzRun b = dz("check --batch", text + "\n");
        EXPECT_EQ(b.status, 0) << what;
        EXPECT_EQ(json_field(b.out, "status"), "\"out_of_range\"") << what << ": " << b.out;
      }
}

// T_b beyond kMaxBrakingTime (10 s): `dz check` answers out_of_range (exit 1), and so does
// `dz zone` (exit 1, the status named on stderr) instead of drawing a 1e6 s zone. 10 s is inside.
TEST(DzCli, BrakingTimeHasOneDomainForZoneAndCheck) {
  for (const std::string tb : {"10.5", "1e6"}) {
    const std::string st = write_file("long_tb_state.json", state(kQ, kQd, tb));
    DzRun r = dz("zone '" + st + "' --out '" + (scratch() / "long_tb").string() + "'");
    EXPECT_EQ(r.status, 1) << tb << ": " << r.out << r.err;
    EXPECT_EQ(count_lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("Tb"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("out_of_range"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    std::string line = scenario_line("1", kQd);
    line.replace(line.find("0.2823"), 6, tb);
    r = dz("check '" + write_file("long_tb_scenario.json", line) + "'");
    EXPECT_EQ(r.status, 1) << tb << ": " << r.out << r.err;
    EXPECT_EQ(json_field(r.out, "status"), "\"out_of_range\"") << r.out;
  }
  const std::string st = write_file("max_tb_state.json", state(kQ, kQd, "10"));
  EXPECT_EQ(dz("zone '" + st + "' --repr sampled --out '" + (scratch() / "max_tb").string() + "'").status,
            0);
  // `dz check`'s zone time is T_r + T_b (docs/braking-and-margins.md): 0.5 + 9.5 = 10 s exactly.
  std::string line = scenario_line("1", kQd);
  const std::string tb_tr = "\"Tb\": 0.2823, \"Tr\": 0.002";
  line.replace(line.find(tb_tr), tb_tr.size(), "\"Tb\": 9.5, \"Tr\": 0.5");
  const DzRun r = dz("check '" + write_file("max_tb_scenario.json", line) + "'");
  EXPECT_EQ(json_field(r.out, "status"), "\"ok\"") << r.out;
}

// ---- input hygiene -------------------------------------------------------------------------

void expect_one_error_line(const DzRun& r, const std::string& line, const std::string& what) {
  EXPECT_EQ(r.status, 2) << what;
  EXPECT_EQ(r.err, line) << what;
}

TEST(DzCli, DuplicateKeysAreInputErrors) {
  std::string line = scenario_line("1", kQd);
  line.replace(line.find("\"Tb\""), 4, "\"Tb\": 0.3, \"Tb\"");  // braking.Tb twice
  DzRun r = dz("check '" + write_file("dup_scenario.json", line) + "'");
  expect_one_error_line(r, "dz: error: field 'braking.Tb': duplicate key\n", "check braking.Tb");
  EXPECT_EQ(r.out, "{\"error\":\"field 'braking.Tb': duplicate key\"}\n");
  line = scenario_line("1", kQd);
  line.replace(line.find("\"p\""), 3, "\"p\": [9, 9, 9], \"p\"");  // obstacles[0].p twice
  r = dz("check --batch", line + "\n");
  EXPECT_EQ(r.out, "{\"error\":\"field 'obstacles[0].p': duplicate key\"}\n");
  const std::string st = write_file(
      "dup_state.json", "{\"robot\": \"comau_smartsix\", \"q\": " + kQ + ", \"qd\": " + kQd +
                            ", \"Tb\": 0.2, \"qd\": " + kQd + "}");
  r = dz("zone '" + st + "' --out '" + (scratch() / "dup").string() + "'");
  expect_one_error_line(r, "dz: error: field 'qd': duplicate key\n", "zone qd");
}

// Input over kMaxInputBytes (1 MiB) gets one error, whether a file, stdin or a batch line (the
// batch goes on); a directory or a device is refused by name before anything is read.
TEST(DzCli, OversizedInputsDirectoriesAndDevicesAreRefused) {
  const std::string big = scenario_line("1", kQd) + std::string((1u << 20) + 1, ' ');
  const std::string path = write_file("big_scenario.json", big);
  DzRun r = dz("check '" + path + "'");
  expect_one_error_line(r, "dz: error: '" + path + "' is " + std::to_string(big.size()) +
                               " bytes, over the 1 MiB input limit (1048576 bytes)\n", "file");
  r = dz("check -", big);
  expect_one_error_line(r, "dz: error: stdin is over the 1 MiB input limit (1048576 bytes)\n",
                        "stdin");
  r = dz("check --batch", big + "\n" + scenario_line("2", kQd) + "\n");
  EXPECT_EQ(r.status, 0);
  const std::vector<std::string> lines = split_lines(r.out);
  ASSERT_EQ(lines.size(), 2u) << r.out.substr(0, 200);
  EXPECT_EQ(lines[0], "{\"error\":\"line is over the 1 MiB input limit (1048576 bytes)\"}");
  EXPECT_EQ(json_field(lines[1], "status"), "\"ok\"") << lines[1];
  const std::string big_state = write_file("big_state.json", state(kQ, kQd, "0.2") + std::string(1u << 20, '\n'));
  r = dz("zone '" + big_state + "' --out '" + (scratch() / "big").string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("over the 1 MiB input limit"), std::string::npos) << r.err;

  const std::string dir = scratch().string();
  expect_one_error_line(dz("check '" + dir + "'"),
                        "dz: error: '" + dir + "' is a directory, expected a JSON file\n", "dir");
  expect_one_error_line(dz("zone '" + dir + "' --out '" + (scratch() / "d").string() + "'"),
                        "dz: error: '" + dir + "' is a directory, expected a JSON file\n", "zone dir");
  expect_one_error_line(dz("check /dev/null"),
                        "dz: error: '/dev/null' is a character device, expected a JSON file\n", "dev");
  expect_one_error_line(dz("check /nonexistent.json"),
                        "dz: error: cannot read '/nonexistent.json': no such file\n", "missing");
}

TEST(DzCli, CheckBatchOfNothingIsNothing) {
  const DzRun r = dz("check --batch", "");
  EXPECT_EQ(r.status, 0);
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
