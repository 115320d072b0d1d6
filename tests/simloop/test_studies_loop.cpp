// Small versions of `dz sim part3` and `dz sim experiments` through their Study objects (the same
// code as the subcommands): zero referee violations for p, delta_p <= delta_ref on every traced step.
#include <gtest/gtest.h>

#include "sim/studies/studies.hpp"

namespace dz::sim {
namespace {

TEST(Part3Small, PAndZHaveNoViolationsOnATenSecondWindow) {
  Json cfg;
  cfg["t_end"] = 10.0;  // walk-in and the start of the reach (the human arrives at about 6 s)
  cfg["decimate"] = 1;
  const Study s = make_part3(cfg);
  RunRng rng(1, 0);
  const RunOutput out = s.run(0, rng);  // T = 1 s legs
  ASSERT_EQ(out.tables.size(), 2u);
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
