// Campaign framework (sim/campaign): Hammersley test vectors, per-run determinism, --jobs and
// --shard independence, merge byte-identical to the unsharded run, the merge's refusals, and the
// atomic output folder. Runs the library in-process on small part2/table3 campaigns.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "sim/campaign/hammersley.hpp"
#include "sim/dz/commands.hpp"
#include "sim/studies/studies.hpp"

namespace dz::sim {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct TempDir {
  fs::path root;
  TempDir() {
    root = fs::temp_directory_path() / ("dz_campaign_test_" + std::to_string(getpid()));
    fs::remove_all(root);
    fs::create_directories(root);
  }
  ~TempDir() { fs::remove_all(root); }
  std::string operator/(const std::string& s) const { return (root / s).string(); }
};

Study small_part2() { return make_study("part2", Json{{"qmc_points", 3000}}); }

CampaignOptions opts(const std::string& out, long runs) {
  CampaignOptions o;
  o.out = out;
  o.runs = runs;
  o.seed = 77;
  o.plots = false;
  o.quiet = true;
  return o;
}

void expect_same_files(const std::string& a, const std::string& b) {
  int n = 0;
  for (const char* f : {"volumes.csv", "summary.json", "ratios.csv", "report.md", "campaign.json"}) {
    ASSERT_TRUE(fs::exists(fs::path(a) / f)) << a << "/" << f;
    EXPECT_EQ(slurp(fs::path(a) / f), slurp(fs::path(b) / f)) << f;
    ++n;
  }
  EXPECT_EQ(n, 5);
}

TEST(Hammersley, FactsTestVectors) {  // N = 1000: k = 1, 2, 3
  const double want[3][3] = {{0.001, 0.5, 0.333333}, {0.002, 0.25, 0.666667}, {0.003, 0.75, 0.111111}};
  for (int k = 1; k <= 3; ++k) {
    const Vec3<double> x = hammersley_point(std::uint64_t(k), 1000);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(x[a], want[k - 1][a], 5e-7) << k << "," << a;
  }
  EXPECT_DOUBLE_EQ(radical_inverse(6, 2), 0.375);  // 6 = 110b -> 0.011b
  // Volume of the unit ball inside [-1, 1]^3 by QMC: within 1 % at 1e5 points.
  QmcBox b;
  b.lo = Vec3<double>::Constant(-1);
  b.hi = Vec3<double>::Constant(1);
  const double v = hammersley_volume(b, 100000, [](const Vec3<double>& x) { return x.squaredNorm() < 1; });
  EXPECT_NEAR(v, 4.0 / 3.0 * 3.14159265358979, 0.01 * 4.19);
}

TEST(Campaign, RunRngDependsOnSeedAndRunOnly) {
  RunRng a(5, 3), b(5, 3), c(5, 4), d(6, 3);
  const std::uint64_t x = a.next();
  EXPECT_EQ(x, b.next());
  EXPECT_NE(x, c.next());
  EXPECT_NE(x, d.next());
  RunRng e(1, 0);
  for (int i = 0; i < 1000; ++i) {
    const double u = e.u01();
    ASSERT_TRUE(u >= 0 && u < 1);
    const long k = e.uniform_int(5, 200);
    ASSERT_TRUE(k >= 5 && k <= 200);
  }
}

TEST(Campaign, JobsShardsAndMergeAreByteIdentical) {
  TempDir t;
  const Study s = small_part2();
  ASSERT_EQ(run_campaign(s, opts(t / "full", 7)), 0);
  CampaignOptions j3 = opts(t / "jobs3", 7);
  j3.jobs = 3;
  ASSERT_EQ(run_campaign(s, j3), 0);
  expect_same_files(t / "full", t / "jobs3");
  std::vector<std::string> shards;
  for (long i = 1; i <= 3; ++i) {
    CampaignOptions o = opts(t / ("s" + std::to_string(i)), 7);
    o.shard_i = i;
    o.shard_n = 3;
    ASSERT_EQ(run_campaign(s, o), 0);
    EXPECT_FALSE(fs::exists(fs::path(t / ("s" + std::to_string(i))) / "summary.json"));  // a slice
    shards.push_back(t / ("s" + std::to_string(i)));
  }
  ASSERT_EQ(merge_campaign({shards[2], shards[0], shards[1]}, t / "merged", false, make_study), 0);
  expect_same_files(t / "full", t / "merged");
  // --only K reproduces row K of the full run.
  CampaignOptions only = opts(t / "only4", 7);
  only.only = 4;
  ASSERT_EQ(run_campaign(s, only), 0);
  const std::string full = slurp(fs::path(t / "full") / "volumes.csv");
  const std::string one = slurp(fs::path(t / "only4") / "volumes.csv");
  const std::string row = one.substr(one.find('\n') + 1);
  ASSERT_EQ(row.rfind("4,", 0), 0u);
  EXPECT_NE(full.find("\n" + row), std::string::npos);
  // More shards than runs: empty slices merge too.
  std::vector<std::string> many;
  for (long i = 1; i <= 9; ++i) {
    CampaignOptions o = opts(t / ("m" + std::to_string(i)), 7);
    o.shard_i = i;
    o.shard_n = 9;
    ASSERT_EQ(run_campaign(s, o), 0);
    many.push_back(t / ("m" + std::to_string(i)));
  }
  ASSERT_EQ(merge_campaign(many, t / "merged9", false, make_study), 0);
  expect_same_files(t / "full", t / "merged9");
}

TEST(Campaign, MergeRefusesInconsistentSlices) {
  TempDir t;
  const Study s = small_part2();
  for (long i = 1; i <= 2; ++i) {
    CampaignOptions o = opts(t / ("s" + std::to_string(i)), 4);
    o.shard_i = i;
    o.shard_n = 2;
    ASSERT_EQ(run_campaign(s, o), 0);
  }
  CampaignOptions other = opts(t / "seed", 4);
  other.seed = 78;
  other.shard_i = 2;
  other.shard_n = 2;
  ASSERT_EQ(run_campaign(s, other), 0);
  EXPECT_THROW(merge_campaign({t / "s1"}, t / "out", false, make_study), InputError);  // missing
  EXPECT_THROW(merge_campaign({t / "s1", t / "seed"}, t / "out", false, make_study), InputError);
  EXPECT_THROW(merge_campaign({t / "s1", t / "s1", t / "s2"}, t / "out", false, make_study), InputError);
  EXPECT_THROW(merge_campaign({t / "nope"}, t / "out", false, make_study), InputError);
  // A truncated slice (a row removed) is caught.
  const fs::path csv = fs::path(t / "s2") / "volumes.csv";
  std::string text = slurp(csv);
  text = text.substr(0, text.rfind('\n', text.size() - 2) + 1);
  std::ofstream(csv, std::ios::binary) << text;
  EXPECT_THROW(merge_campaign({t / "s1", t / "s2"}, t / "out", false, make_study), InputError);
  EXPECT_FALSE(fs::exists(t / "out"));  // nothing that looks complete is left behind
  for (const auto& e : fs::directory_iterator(t.root))
    EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();
}

TEST(Campaign, OutputFolderIsAtomicAndGuarded) {
  TempDir t;
  fs::create_directories(t / "precious");
  std::ofstream(fs::path(t / "precious") / "notes.txt") << "keep";
  EXPECT_THROW(run_campaign(small_part2(), opts(t / "precious", 2)), cli::UsageError);
  EXPECT_TRUE(fs::exists(fs::path(t / "precious") / "notes.txt"));
  // A failing run leaves nothing behind.
  Study bad = small_part2();
  bad.run = [](long k, RunRng&) -> RunOutput {
    if (k == 2) throw std::runtime_error("boom");
    return RunOutput{{{CsvRow(20, "0")}}};
  };
  EXPECT_THROW(run_campaign(bad, opts(t / "bad", 4)), std::runtime_error);
  EXPECT_FALSE(fs::exists(t / "bad"));
  // A previous output is replaced.
  ASSERT_EQ(run_campaign(small_part2(), opts(t / "again", 2)), 0);
  ASSERT_EQ(run_campaign(small_part2(), opts(t / "again", 3)), 0);
  EXPECT_NE(slurp(fs::path(t / "again") / "campaign.json").find("\"runs\": 3"), std::string::npos);
  // Option errors.
  CampaignOptions o = opts(t / "x", 3);
  o.only = 3;
  EXPECT_THROW(run_campaign(small_part2(), o), cli::UsageError);
  EXPECT_THROW(make_study("part2", Json{{"qmc_pointz", 3}}), cli::UsageError);
  EXPECT_THROW(make_study("part9", Json::object()), cli::UsageError);
  long i = 0, n = 0;
  EXPECT_TRUE(parse_shard("2/5", i, n));
  EXPECT_FALSE(parse_shard("0/5", i, n));
  EXPECT_FALSE(parse_shard("6/5", i, n));
  EXPECT_FALSE(parse_shard("2-5", i, n));
}

}  // namespace
}  // namespace dz::sim
