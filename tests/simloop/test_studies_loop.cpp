// Small versions of `dz sim part3` and `dz sim experiments` through their Study objects (the same
// code as the subcommands): zero referee violations for p, delta_p <= delta_ref on every traced step.
#include <gtest/gtest.h>

#include <cstdio>

#include "sim/studies/studies.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define DZ_LOOP_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DZ_LOOP_SANITIZED 1
#endif
#endif
#ifndef DZ_LOOP_SANITIZED
#define DZ_LOOP_SANITIZED 0
#endif

namespace dz::sim {
namespace {

// Control period of the analysis tests: 10 ms (the factors are geometric); 20 ms under ASan.
constexpr double kAnalysisDt = DZ_LOOP_SANITIZED ? 0.02 : 0.01;

TEST(Part3Small, PAndZHaveNoViolationsOnATenSecondWindow) {
  Json cfg;
  cfg["t_end"] = 10.0;  // walk-in and the start of the reach (the human arrives at about 6 s)
  cfg["dt"] = 0.004;  // half the steps of the paper's 2 ms (CI cost)
  cfg["decimate"] = 1;
  cfg["drivers"] = "p,Z,C";
  cfg["tri_referee"] = false;
  const Study s = make_part3(cfg);
  RunRng rng(1, 0);
  const RunOutput out = s.run(0, rng);  // T = 1 s legs
  ASSERT_EQ(out.tables.size(), 3u);
  const TableSpec& m = s.tables[1];
  ASSERT_EQ(out.tables[1].size(), 3u);  // p, Z, C
  for (const CsvRow& r : out.tables[1]) {
    const std::string method = r[std::size_t(m.column("method"))];
    const double v = std::stod(r[std::size_t(m.column("violations"))]);
    EXPECT_EQ(std::stod(r[std::size_t(m.column("errors"))]), 0.0) << method;
    if (method != "C") { EXPECT_EQ(v, 0.0) << method; }  // C: a reconstruction, measured only
  }
  const TableSpec& t = s.tables[0];
  std::size_t scaled = 0;
  for (const CsvRow& r : out.tables[0]) {
    if (r[std::size_t(t.column("driver"))] != "p") continue;
    const double dp = std::stod(r[std::size_t(t.column("delta_p"))]);
    EXPECT_LE(dp, std::stod(r[std::size_t(t.column("delta_ref"))]) * (1 + 1e-9) + 1e-9);
    scaled += dp < 1 ? 1 : 0;
  }
  EXPECT_GT(scaled, 100u);  // the human came close enough to matter
}

// Mean over the limiting table's steps with 0 < delta* < 1 of a column (or of delta_Z / delta*).
double limiting_mean(const Study& s, const RunOutput& out, const std::string& col) {
  const TableSpec& t = s.tables[2];
  double sum = 0;
  long n = 0;
  for (const CsvRow& r : out.tables[2]) {
    const double ex = std::stod(r[std::size_t(t.column("delta_exact"))]);
    if (!(ex > 0 && ex < 1)) continue;
    sum += col == "ratio" ? std::stod(r[std::size_t(t.column("delta_Z"))]) / ex
                          : std::stod(r[std::size_t(t.column(col))]);
    ++n;
  }
  EXPECT_GT(n, 30) << col;
  return n > 0 ? sum / double(n) : 0.0;
}

double legs_of(const Study& s, const RunOutput& out, const std::string& method) {
  const TableSpec& m = s.tables[1];
  for (const CsvRow& r : out.tables[1])
    if (r[std::size_t(m.column("method"))] == method) return std::stod(r[std::size_t(m.column("legs"))]);
  ADD_FAILURE() << method;
  return 0;
}

// Why p and Z nearly coincide on the joint-1 sweep and not on the bridge (docs/reproduction.md):
// eq. 8 loses delta_Z / delta* = distance factor x speed factor; the distance factor is ~1 on both
// paths (the human is close to the limiting link), the speed factor is ~1 only on the sweep, where
// every link point moves along the same direction at a speed proportional to its radius.
TEST(Part3Small, EqEightLosesThroughTheSpeedFactorOnTheBridgeNotOnTheSweep) {
  double ratio[2], speed[2], legs_gain[2];
  const char* paths[] = {"sweep", "bridge"};
  for (int k = 0; k < 2; ++k) {
    Json cfg;
    cfg["t_end"] = 10.0;
    cfg["dt"] = kAnalysisDt;
    cfg["decimate"] = 1;
    cfg["drivers"] = "p,Z";
    cfg["tri_referee"] = false;
    cfg["path"] = paths[k];
    const Study s = make_part3(cfg);
    RunRng rng(1, 0);
    const RunOutput out = s.run(0, rng);  // T = 1 s legs
    ASSERT_EQ(out.tables.size(), 3u);
    ratio[k] = limiting_mean(s, out, "ratio");
    speed[k] = limiting_mean(s, out, "speed_factor");
    EXPECT_GT(limiting_mean(s, out, "dist_factor"), 0.95) << paths[k];
    legs_gain[k] = legs_of(s, out, "p") / legs_of(s, out, "Z");
  }
  // Measured over the whole script at 2 ms: sweep 0.947 (speed factor 0.950), bridge 0.722
  // (0.797); on this 10 s window at 10 ms: sweep 0.919 (0.924), bridge 0.637 (0.716).
  EXPECT_GT(ratio[0], 0.88);
  EXPECT_GT(speed[0], 0.88);
  EXPECT_LT(ratio[1], 0.8);
  EXPECT_LT(speed[1], 0.85);
  std::printf("delta_Z/delta*: sweep %.3f (speed %.3f), bridge %.3f (speed %.3f); legs p/Z %.3f, %.3f\n",
              ratio[0], speed[0], ratio[1], speed[1], legs_gain[0], legs_gain[1]);
  EXPECT_LT(legs_gain[0], legs_gain[1]);  // p gains more over Z on the bridge
}

// p and Z (eq. 8 extended to triangles) against the 340 triangles themselves: zero violations by
// both referees, while p on the vertices alone lets links pass between them (violations against
// the sampled triangles).
TEST(Part3Small, TrianglesAreSafeVerticesAreNot) {
  Json cfg;
  cfg["t_end"] = 8.0;
  cfg["dt"] = kAnalysisDt;
  cfg["decimate"] = DZ_LOOP_SANITIZED ? 1 : 2;
  cfg["drivers"] = "p,p_tri,Z_tri";  // pa_tri, C_tri: the full run (docs/reproduction.md)
  const Study s = make_part3(cfg);
  RunRng rng(1, 0);
  const RunOutput out = s.run(0, rng);
  const TableSpec& m = s.tables[1];
  ASSERT_EQ(out.tables[1].size(), 3u);
  for (const CsvRow& r : out.tables[1]) {
    const std::string method = r[std::size_t(m.column("method"))];
    auto num = [&](const char* c) { return std::stod(r[std::size_t(m.column(c))]); };
    EXPECT_EQ(num("errors"), 0.0) << method;
    EXPECT_EQ(num("violations"), 0.0) << method;
    EXPECT_GT(num("tri_checked"), 300.0) << method;  // 400 traced steps (moving: not all)
    if (method == "p") { EXPECT_GT(num("tri_violations"), 0.0); }
    else { EXPECT_EQ(num("tri_violations"), 0.0) << method; }
  }
}

TEST(ExperimentsSmall, ThreeRunsZeroViolationsAndThePaperBehaviours) {
  Json cfg;
  cfg["dt"] = 0.01;
  const Study s = make_experiments(cfg);
  const TableSpec& e = s.tables[1];
  for (long k = 0; k < 3; ++k) {
    RunRng rng(1, std::uint64_t(k));
    const RunOutput out = s.run(k, rng);
    const CsvRow& r = out.tables[1].at(0);
    EXPECT_EQ(std::stod(r[std::size_t(e.column("violations"))]), 0.0) << k;
    const double min_delta = std::stod(r[std::size_t(e.column("min_delta"))]);
    if (k == 0) { EXPECT_EQ(min_delta, 1.0); }
    if (k == 1) { EXPECT_GT(min_delta, 0.0); EXPECT_LT(min_delta, 0.9); }
    if (k == 2) { EXPECT_GT(std::stod(r[std::size_t(e.column("steps_stopped"))]), 200.0); }
  }
}

}  // namespace
}  // namespace dz::sim
