// The studies of `dz sim` (docs/sim-output.md, docs/reproduction.md), each a campaign Study:
//   part1   traversal times of p, pa, Z, C among random point obstacles (Section IV.A, Figs. 9-10)
//   part2   danger-zone volumes of p, pa, Z, S over random states (Section IV.B, Figs. 12-13)
//   table2  time of one collision query: ours, libccd, FCL (Table II)
//   table3  relative volume error of the convex representations per Comau link (Table III)
// make_study(name, config) rebuilds a study from its name and options (config keys absent take
// their defaults); `dz sim merge` uses it on the manifest of the slices.
#pragma once
#include <string>
#include <vector>

#include "sim/campaign/campaign.hpp"

namespace dz::sim {

Json study_defaults(const std::string& name);  // throws cli::UsageError for an unknown study
Study make_study(const std::string& name, const Json& config);

Study make_part1(const Json& config);
Study make_part2(const Json& config);
Study make_table3(const Json& config);
Study make_table2(const Json& config);
Study make_experiments(const Json& config);  // sim/studies/experiments.cpp (Section V.B)
Study make_part3(const Json& config);        // sim/studies/part3.cpp (Section IV.C)

// Statistics of a sample (summary.json "mean", "std", ... ; NaN-free input).
struct Stats {
  long n{0};
  double mean{0}, std{0}, median{0}, min{0}, max{0}, p05{0}, p95{0};
};
Stats stats_of(std::vector<double> v);
nlohmann::ordered_json stats_json(const Stats& s);
std::string fixed(double v, int decimals);  // "%.*f" for report.md
// summary.json, report.md and (if plots) sim/plots/<plot_script> into dir: the end of a finalize.
void write_outputs(const std::string& dir, const nlohmann::ordered_json& summary,
                   const std::string& report, const char* plot_script, bool plots);

}  // namespace dz::sim
