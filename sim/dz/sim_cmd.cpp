// `dz sim <study> ...` and `dz sim merge` (docs/sim-output.md): option parsing over the campaign
// framework (sim/campaign) and the studies (sim/studies).
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "sim/dz/commands.hpp"
#include "sim/studies/studies.hpp"

namespace dz::cli {
namespace {

const char* kSimUsage =
    "usage: dz sim <study> --out DIR [options]\n"
    "       dz sim merge SLICE_DIR... --out DIR [--no-plots]\n"
    "\n"
    "studies (docs/reproduction.md):\n"
    "  part1    traversal times of p, pa, Z, C among random point obstacles (Figs. 9-10)\n"
    "  part2    danger-zone volumes of p, pa, Z, S over random states (Figs. 12-13)\n"
    "           [--qmc-points N (100000)] [--states paths|uniform (paths)]\n"
    "  table3   convex-hull volume error per Comau link (Table III) [--no-meshes]\n"
    "  table2   time of one collision query: ours, libccd, FCL (Table II); use --jobs 1\n"
    "  part3    mocap mesh human, legs of 1 s and 2 s, delta of p, Z, C (Figs. 15-16)\n"
    "  experiments  the paper's three experiments, human far/near/too close (Figs. 19-21)\n"
    "\n"
    "campaign options (every study):\n"
    "  --out DIR        output folder (written as DIR.partial-PID, renamed when complete)\n"
    "  --runs N         number of runs (default: the paper's)\n"
    "  --seed S         campaign seed (run k draws from (S, k) only)\n"
    "  --only K         run K alone (0-based), to replay one run\n"
    "  --shard i/N      run slice i of N (1-based); combine with dz sim merge\n"
    "  --jobs N         worker threads (0 = all cores); the output does not depend on N\n"
    "  --no-plots       skip the PNG plots (python3 + matplotlib)\n"
    "  --quiet          no progress output\n"
    "  --set KEY=VALUE  a study option (part1: clearance, Tb, costanzo_nu, ...; docs/sim-output.md)\n"
    "output: CSVs, summary.json, report.md, PNGs (docs/sim-output.md)\n";

bool to_long(const std::string& s, long& v) {
  char* end = nullptr;
  errno = 0;
  v = std::strtol(s.c_str(), &end, 10);
  return !s.empty() && errno == 0 && *end == '\0';
}

long long_option(const Args& a, const std::string& key, long fallback, long lo, long hi) {
  if (!a.has(key)) return fallback;
  long v = 0;
  const std::string s = a.get(key, "");
  if (!to_long(s, v) || v < lo || v > hi)
    throw UsageError("--" + key + " expects an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got '" + s + "'");
  return v;
}

struct StudyCli {
  const char* name;
  long default_runs;
  std::uint64_t default_seed;
};
const StudyCli kStudies[] = {{"part1", 1000, 1},       {"part2", 1000, 2}, {"table3", 100000, 2823},
                             {"table2", 1000, 3},      {"experiments", 3, 1}, {"part3", 2, 1}};

int run_study(const StudyCli& sc, const std::vector<std::string>& argv) {
  const Args a = parse_args(argv, {"out", "runs", "seed", "only", "shard", "jobs", "qmc-points", "states", "set"},
                            {"no-plots", "quiet", "no-meshes", "help"});
  if (a.has("help")) { std::fputs(kSimUsage, stdout); return kExitOk; }
  if (!a.positional.empty()) throw UsageError("unexpected argument '" + a.positional[0] + "'");
  const std::string name = sc.name;
  sim::Json config = sim::Json::object();
  if (a.has("qmc-points")) {
    if (name != "part2") throw UsageError("--qmc-points is an option of part2");
    config["qmc_points"] = long_option(a, "qmc-points", 100000, 1, 100000000);
  }
  for (const auto& [key, value] : a.options) {  // --set KEY=VALUE (study options, docs/sim-output.md)
    if (key != "set") continue;
    const std::size_t eq = value.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--set expects KEY=VALUE, got '" + value + "'");
    const std::string v = value.substr(eq + 1);
    const sim::Json parsed = sim::Json::parse(v, nullptr, false);
    config[value.substr(0, eq)] = parsed.is_discarded() ? sim::Json(v) : parsed;
  }
  if (a.has("states")) {
    if (name != "part2") throw UsageError("--states is an option of part2");
    config["states"] = a.get("states", "");
  }
  if (a.has("no-meshes")) {
    if (name != "table3") throw UsageError("--no-meshes is an option of table3");
    config["meshes"] = false;
  }
  sim::CampaignOptions o;
  o.out = a.get("out", "");
  if (o.out.empty()) throw UsageError("--out DIR is required");
  o.runs = long_option(a, "runs", sc.default_runs, 1, 100000000);
  o.seed = std::uint64_t(long_option(a, "seed", long(sc.default_seed), 0, 2147483647L));
  o.only = long_option(a, "only", -1, 0, 100000000);
  const long jobs = long_option(a, "jobs", 1, 0, 1024);
  o.jobs = jobs == 0 ? std::max(1u, std::thread::hardware_concurrency()) : unsigned(jobs);
  if (a.has("shard")) {
    if (!sim::parse_shard(a.get("shard", ""), o.shard_i, o.shard_n))
      throw UsageError("--shard expects i/N with 1 <= i <= N, got '" + a.get("shard", "") + "'");
  }
  o.plots = !a.has("no-plots");
  o.quiet = a.has("quiet");
  const sim::Study study = sim::make_study(name, config);
  return sim::run_campaign(study, o);
}

}  // namespace

const char* sim_usage() { return kSimUsage; }

int run_sim(const std::vector<std::string>& argv) {
  if (argv.empty()) { std::fputs(kSimUsage, stderr); return kExitUsage; }
  const std::string& sub = argv[0];
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (sub == "--help" || sub == "-h" || sub == "help") { std::fputs(kSimUsage, stdout); return kExitOk; }
  if (sub == "merge") {
    const Args a = parse_args(rest, {"out"}, {"no-plots", "help"});
    if (a.has("help")) { std::fputs(kSimUsage, stdout); return kExitOk; }
    const std::string out = a.get("out", "");
    if (out.empty()) throw UsageError("--out DIR is required");
    return sim::merge_campaign(a.positional, out, !a.has("no-plots"), sim::make_study);
  }
  for (const auto& sc : kStudies)
    if (sub == sc.name) return run_study(sc, rest);
  throw UsageError("unknown dz sim study '" + sub + "'");
}

}  // namespace dz::cli
