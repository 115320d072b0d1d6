// Small versions of the studies (the full sizes are documented commands, docs/reproduction.md):
//   part1 (20 runs, 8 under ASan): zero referee violations for p and pa (delta_p <= delta* at every control
//          step), none for Z (eq. 8 is a sufficient condition), no timeouts, T_p <= T_Z on average;
//   part2 (20 states): mu_p <= mu_Z in every state with the same QMC points (DZ_p in DZ_Z), the
//          zone test agrees with the core's referee, analytic and QMC volumes agree;
//   table3 (300 states): the round cone never smaller than the exact zone; links 1, 5 exact;
//   table2 (30 pairs, 2 repetitions): every library answers; the containing hull collides
//          whenever the analytic zone does; about half of the pairs collide (no timing asserted).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "sim/studies/studies.hpp"

// The sanitizer build (CI's host-asan) runs part1 ~10x slower: fewer runs there, same asserts.
#if defined(__SANITIZE_ADDRESS__)
#define DZ_STUDIES_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DZ_STUDIES_SANITIZED 1
#endif
#endif
#ifndef DZ_STUDIES_SANITIZED
#define DZ_STUDIES_SANITIZED 0
#endif

namespace dz::sim {
namespace {

constexpr long kPart1Runs = DZ_STUDIES_SANITIZED ? 8 : 20;

namespace fs = std::filesystem;

struct Out {
  fs::path dir;
  explicit Out(const std::string& name)
      : dir(fs::temp_directory_path() / ("dz_studies_" + name + "_" + std::to_string(getpid()))) {
    fs::remove_all(dir);
  }
  ~Out() { fs::remove_all(dir); }
  Json summary() const {
    std::ifstream in(dir / "summary.json");
    return Json::parse(in);
  }
};

Json run(const std::string& study, const Json& config, long runs, Out& out) {
  CampaignOptions o;
  o.out = out.dir.string();
  o.runs = runs;
  o.seed = 11;
  o.jobs = 2;
  o.plots = false;
  o.quiet = true;
  EXPECT_EQ(run_campaign(make_study(study, config), o), 0);
  return out.summary();
}

TEST(Studies, Part1SmallHasNoViolationsForOurMethods) {
  Out out("part1");
  const Json s = run("part1", Json::object(), kPart1Runs, out);
  ASSERT_EQ(s["runs"], kPart1Runs);
  for (const char* m : {"p", "pa", "Z"}) {
    EXPECT_EQ(s["methods"][m]["violations"], 0) << m;
    EXPECT_LE(s["methods"][m]["max_delta_above_referee"].get<double>(), 1e-9) << m;
    EXPECT_EQ(s["methods"][m]["timeouts"], 0) << m;
  }
  EXPECT_GE(s["ratios"]["Z/p"].get<double>(), 1.0);
  EXPECT_GE(s["ratios"]["p/pa"].get<double>(), 0.9);
  EXPECT_TRUE(std::isfinite(s["ratios"]["C/p"].get<double>()));
  // The scenarios did make the methods slow down (otherwise the zero counts would be vacuous).
  EXPECT_GT(s["methods"]["p"]["traversal_time_s"]["mean"].get<double>(), 0.0);
  EXPECT_GT(s["ratio_stats"]["Z/p"]["max"].get<double>(), 1.05);
}

TEST(Studies, Part2SmallNestedZonesAndCrossChecks) {
  Out out("part2");
  const Json s = run("part2", Json{{"qmc_points", 20000}}, 20, out);
  EXPECT_EQ(s["states_with_mu_p_above_mu_Z"], 0);
  EXPECT_EQ(s["methods"]["p"]["violations"], 0);   // zone test vs the core's product bound
  EXPECT_EQ(s["methods"]["pa"]["violations"], 0);
  EXPECT_EQ(s["methods"]["Z"]["violations"], 0);   // DZ_Z contains DZ_p in every state
  EXPECT_GT(s["ratios"]["Z/p"].get<double>(), 1.0);
  for (const char* m : {"p", "pa", "S"})
    EXPECT_LT(std::fabs(s["methods"][m]["analytic_vs_qmc_rel_error"]["mean"].get<double>()), 0.03) << m;
}

TEST(Studies, Table3SmallRoundConeContainsExactZone) {
  Out out("table3");
  const Json s = run("table3", Json::object(), 300, out);
  EXPECT_EQ(s["methods"]["a_round_cone"]["violations"], 0);
  ASSERT_EQ(s["links"].size(), 6u);
  EXPECT_LT(s["links"][0]["a_round_cone"]["max"].get<double>(), 1e-6);  // link 1: exact
  EXPECT_LT(s["links"][4]["a_round_cone"]["max"].get<double>(), 1e-6);  // link 5: one ball
  EXPECT_GT(s["links"][1]["a_round_cone"]["mean"].get<double>(), 0.01);  // link 2 is not
  for (int i = 0; i < 6; ++i)
    EXPECT_GE(s["links"][std::size_t(i)]["b_sampled_hull"]["mean"].get<double>(),
              s["links"][std::size_t(i)]["a_round_cone"]["mean"].get<double>()) << i;
}

TEST(Studies, Table2SmallAnswersAgree) {
  Out out("table2");
  const Json s = run("table2", Json{{"reps", 2}}, 30, out);
  EXPECT_EQ(s["methods"]["hull435_gjk"]["violations"], 0);
  const long c = s["methods"]["analytic_gjk"]["collisions"].get<long>();
  EXPECT_GT(c, 5);
  EXPECT_LT(c, 27);
  // Our GJK, libccd GJK and MPR and FCL GJK see the same 434-vertex hull: same answers except
  // for pairs touching within the tolerances (none expected in 30 random pairs).
  for (const char* m : {"ccd_gjk", "ccd_mpr", "fcl_gjk_hull"})
    EXPECT_NEAR(s["methods"][m]["collisions"].get<double>(),
                s["methods"]["hull435_gjk"]["collisions"].get<double>(), 1.0) << m;
}

}  // namespace
}  // namespace dz::sim
