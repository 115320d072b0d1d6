#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/dz/commands.hpp"
#include "sim/studies/studies.hpp"

namespace dz::sim {

Stats stats_of(std::vector<double> v) {
  Stats s;
  s.n = long(v.size());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / double(v.size());
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.std = v.size() > 1 ? std::sqrt(ss / double(v.size() - 1)) : 0.0;
  auto q = [&](double p) { return v[std::size_t(p * double(v.size() - 1) + 0.5)]; };
  s.median = q(0.5);
  s.p05 = q(0.05);
  s.p95 = q(0.95);
  s.min = v.front();
  s.max = v.back();
  return s;
}

nlohmann::ordered_json stats_json(const Stats& s) {
  nlohmann::ordered_json j;
  j["n"] = s.n;
  j["mean"] = s.mean;
  j["std"] = s.std;
  j["median"] = s.median;
  j["p05"] = s.p05;
  j["p95"] = s.p95;
  j["min"] = s.min;
  j["max"] = s.max;
  return j;
}

std::string fixed(double v, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

void write_outputs(const std::string& dir, const nlohmann::ordered_json& summary,
                   const std::string& report, const char* plot_script, bool plots) {
  write_text(dir, "summary.json", summary.dump(2) + "\n");
  write_text(dir, "report.md", report);
  if (plots) run_plot_script(plot_script, dir);
}

Json study_defaults(const std::string& name) {
  return make_study(name, Json::object()).config;
}

Study make_study(const std::string& name, const Json& config) {
  if (name == "part1") return make_part1(config);
  if (name == "part2") return make_part2(config);
  if (name == "table3") return make_table3(config);
  if (name == "table2") return make_table2(config);
  if (name == "experiments") return make_experiments(config);
  if (name == "part3") return make_part3(config);
  throw cli::UsageError("unknown study '" + name + "'");
}

}  // namespace dz::sim
