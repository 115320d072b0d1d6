// `dz demo`: the main job (docs/simulator.md section 6). The Comau Smart SiX palletizes on the
// bridge path while the CMU mocap human walks in, reaches into the robot's path and leaves, in
// closed loop with the REAL safety core (validated_search.hpp, strict SafetyParams). Methods:
// p (constant T_b), pa (adaptive T_b, eq. 14), p_lagged (p with the lagged controller).
// Writes into OUT (atomically: OUT.partial-<pid>, renamed at the end): demo_<method>.csv,
// human.csv, plots (PNG), report.md, summary.json (docs/sim-output.md schema).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/dz/commands.hpp"
#include "sim/lib/json_fields.hpp"
#include "sim/loop/demo_scenario.hpp"

#ifndef DZ_MOCAP_DIR
#define DZ_MOCAP_DIR "sim/data/mocap"
#endif
#ifndef DZ_LOOP_PLOTS_DIR
#define DZ_LOOP_PLOTS_DIR "sim/plots"
#endif

namespace dz::cli {

namespace fs = std::filesystem;
using namespace dz::sim;

const char* demo_usage() {
  return "usage: dz demo [--out DIR] [--bvh FILE] [--human-x M] [--human-y M] [--heading DEG]\n"
         "               [--latency S] [--noise M] [--drop P] [--seed N] [--no-plots]\n"
         "  The Comau on the bridge path, the mocap human walking in, reaching into the path\n"
         "  and leaving, in closed loop with the safety core (methods p, pa, p_lagged).\n"
         "  Writes DIR (default ./dz-demo-out): demo_<method>.csv, human.csv, demo_*.png,\n"
         "  report.md, summary.json. Exit 0 only if every method has zero referee violations.\n";
}

namespace {

double number_opt(const Args& a, const std::string& key, double fallback, double lo, double hi) {
  if (!a.has(key)) return fallback;
  const std::string s = a.get(key, "");
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream m;
    m << "option '--" << key << "': expected a number in [" << lo << ", " << hi << "], got '" << s
      << "'";
    throw UsageError(m.str());
  }
  return v;
}

struct MethodRun {
  std::string name;
  LoopResult result;
  double wall_s{0};
};

std::string fmt(double v, int prec = 6) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", prec, v);
  return b;
}

void write_steps_csv(const std::string& path, const LoopResult& r) {
  std::ofstream f(path);
  f << "t_s,tau_s,delta,s,delta_ref,separation_m,margin_m,age_s,compute_us,tool_x_m,tool_y_m,"
       "tool_z_m,tool_speed_mps,violation,core_status\n";
  for (const StepRecord& x : r.steps)
    f << fmt(x.t, 9) << ',' << fmt(x.tau, 9) << ',' << fmt(x.delta) << ',' << fmt(x.s) << ','
      << fmt(x.delta_ref) << ',' << fmt(x.separation) << ',' << fmt(x.margin) << ','
      << fmt(x.age) << ',' << fmt(x.compute_us, 4) << ',' << fmt(x.tool.x()) << ','
      << fmt(x.tool.y()) << ',' << fmt(x.tool.z()) << ',' << fmt(x.tool_speed) << ','
      << (x.violation ? 1 : 0) << ',' << x.status << '\n';
  if (!f) throw std::runtime_error("cannot write " + path);
}

void write_human_csv(const std::string& path, const DemoScenario& d) {
  std::ofstream f(path);
  const int hand = d.clip->find("RFingers_End"), head = d.clip->find("Head_End");
  f << "t_s,root_x_m,root_y_m,hand_x_m,hand_y_m,hand_z_m,head_z_m,phase\n";
  for (double t = 0; t <= d.t_end; t += 0.02) {
    const auto p = d.track->joints(t);
    const char* phase = t < d.human->reach_start() ? "walk_in"
                        : t < d.human->reach_end() ? "reach"
                        : t < d.human->leave_start() ? "stand"
                                                     : "leave";
    f << fmt(t) << ',' << fmt(p[0].x()) << ',' << fmt(p[0].y()) << ','
      << (hand >= 0 ? fmt(p[std::size_t(hand)].x()) : "") << ','
      << (hand >= 0 ? fmt(p[std::size_t(hand)].y()) : "") << ','
      << (hand >= 0 ? fmt(p[std::size_t(hand)].z()) : "") << ','
      << (head >= 0 ? fmt(p[std::size_t(head)].z()) : "") << ',' << phase << '\n';
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

Json method_json(const MethodRun& m) {
  const LoopSummary& s = m.result.summary;
  Json j;
  j["violations"] = s.violations;
  j["cycles"] = s.cycles;
  j["core_errors"] = s.core_errors;
  j["stale_steps"] = s.stale_steps;
  j["contact_while_stopped"] = s.contact_stopped;
  j["frames_dropped"] = s.frames_dropped;
  j["delta_min"] = s.delta_min;
  j["delta_mean"] = s.delta_mean;
  j["scaled_fraction"] = s.scaled_fraction;
  j["stopped_fraction"] = s.stopped_fraction;
  j["min_separation_m"] = s.min_separation;
  j["compute_median_us"] = s.compute_median_us;
  j["compute_max_us"] = s.compute_max_us;
  const double t_end = m.result.steps.empty() ? 0 : m.result.steps.back().t;
  const double tau_end = m.result.steps.empty() ? 0 : m.result.steps.back().tau;
  j["nominal_progress"] = t_end > 0 ? tau_end / t_end : 0.0;  // nominal s per wall s
  j["wall_s"] = m.wall_s;
  return j;
}

void write_report(const std::string& path, const std::vector<MethodRun>& runs, const Json& cfg) {
  std::ofstream f(path);
  f << "# dz demo\n\n"
    << "The Comau Smart SiX palletizes on the bridge path (5 s legs, 1 s accel/decel, "
       "658 mm/s cruise, 0.5 s dwell) while the CMU clip 131_01 walks in, reaches into the "
       "robot's path with the right arm, holds, retracts, turns and walks away. Closed loop at "
       "2 ms with the safety core's product entry (strict SafetyParams, ISO/TS 15066 margin), "
       "perception at 30 Hz. The referee checks every step against the TRUE human "
       "(docs/simulator.md section 4).\n\n"
    << "Configuration: `" << cfg.dump() << "`\n\n"
    << "| method | cycles | referee violations | delta min | delta mean | stopped | "
       "min separation (m) | nominal progress | compute median (us) | compute max (us) |\n"
    << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const MethodRun& m : runs) {
    const Json j = method_json(m);
    f << "| " << m.name << " | " << j["cycles"] << " | " << j["violations"] << " | "
      << fmt(j["delta_min"].get<double>(), 3) << " | " << fmt(j["delta_mean"].get<double>(), 3)
      << " | " << fmt(100 * j["stopped_fraction"].get<double>(), 3) << " % | "
      << fmt(j["min_separation_m"].get<double>(), 3) << " | "
      << fmt(j["nominal_progress"].get<double>(), 3) << " | "
      << fmt(j["compute_median_us"].get<double>(), 3) << " | "
      << fmt(j["compute_max_us"].get<double>(), 4) << " |\n";
  }
  f << "\nnominal progress = nominal trajectory time per wall-clock second (1 = never slowed).\n"
    << "Compute time: wall time of one delta_search call on this host (double), not the target's "
       "WCET (docs/wcet.md).\n\nPlots: demo_timeline.png (delta, tool speed, separation against "
       "time), demo_cell.png (top view of the cell).\n";
  if (!f) throw std::runtime_error("cannot write " + path);
}

}  // namespace

int run_demo(const std::vector<std::string>& argv) {
  const Args a = parse_args(argv,
                            {"out", "bvh", "human-x", "human-y", "heading", "latency", "noise",
                             "drop", "seed"},
                            {"no-plots", "help", "quiet"});
  if (a.has("help")) {
    std::fputs(demo_usage(), stdout);
    return kExitOk;
  }
  if (!a.positional.empty()) throw UsageError("unexpected argument '" + a.positional[0] + "'");
  DemoOptions o;
  o.bvh_path = a.get("bvh", std::string(DZ_MOCAP_DIR) + "/cmu_131_01_start_walk_stop.bvh");
  o.human_x = number_opt(a, "human-x", o.human_x, -7.0, 7.0);
  o.human_y = number_opt(a, "human-y", o.human_y, -7.0, 7.0);
  o.heading = number_opt(a, "heading", 180.0, -360.0, 360.0) * 3.14159265358979323846 / 180.0;
  LoopConfig cfg;
  cfg.perception.latency = number_opt(a, "latency", 0.0, 0.0, 0.2);
  cfg.perception.noise = number_opt(a, "noise", 0.0, 0.0, 0.1);  // <= Z_d (margins.hpp)
  cfg.perception.drop_probability = number_opt(a, "drop", 0.0, 0.0, 0.9);
  const double seed = number_opt(a, "seed", 1.0, 0.0, 9.007e15);
  if (seed != std::floor(seed)) throw UsageError("option '--seed': expected an integer");
  cfg.perception.seed = std::uint64_t(seed);
  const std::string out = a.get("out", "dz-demo-out");
  const bool plots = !a.has("no-plots");
  const bool quiet = a.has("quiet");

  const DemoScenario d = make_demo_scenario(o);  // InputError for a bad BVH: exit 2
  cfg.t_end = d.t_end;

  // Output folder: refuse to overwrite anything that is not a previous demo output.
  if (fs::exists(out) && !(fs::is_directory(out) && (fs::is_empty(out) || fs::exists(fs::path(out) / "summary.json"))))
    throw UsageError("output '" + out + "' exists and is not a previous dz demo output");
  const std::string tmp = out + ".partial-" + std::to_string(::getpid());
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  try {
    std::vector<MethodRun> runs;
    const struct { const char* name; bool adaptive; bool lagged; } methods[] = {
        {"p", false, false}, {"pa", true, false}, {"p_lagged", false, true}};
    for (const auto& m : methods) {
      if (!quiet) std::fprintf(stderr, "dz demo: method %s ...\n", m.name);
      LoopConfig c = cfg;
      c.lagged = m.lagged;
      const SafetyParams<double> params = m.adaptive ? product_params_pa(d.chain) : product_params_p();
      const auto t0 = std::chrono::steady_clock::now();
      MethodRun r{m.name, run_closed_loop(d.chain, *d.cycle, *d.track, *d.geometry, params, c), 0};
      r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      write_steps_csv(tmp + "/demo_" + r.name + ".csv", r.result);
      runs.push_back(std::move(r));
    }
    write_human_csv(tmp + "/human.csv", d);
    if (plots) {
      const std::string cmd = "/usr/bin/python3 '" + std::string(DZ_LOOP_PLOTS_DIR) +
                              "/demo_plots.py' '" + tmp + "'";
      if (std::system(cmd.c_str()) != 0)
        throw std::runtime_error("plotting failed (" + cmd + "); rerun with --no-plots");
    }
    Json conf;
    conf["bvh"] = fs::path(o.bvh_path).filename().string();
    conf["human_x_m"] = o.human_x;
    conf["human_y_m"] = o.human_y;
    conf["heading_deg"] = o.heading * 180.0 / 3.14159265358979323846;
    conf["latency_s"] = cfg.perception.latency;
    conf["noise_m"] = cfg.perception.noise;
    conf["drop_probability"] = cfg.perception.drop_probability;
    conf["human_repr"] = repr_name(cfg.repr);
    conf["t_end_s"] = cfg.t_end;
    write_report(tmp + "/report.md", runs, conf);
    Json sum;
    sum["study"] = "demo";
    sum["runs"] = 1;
    sum["seed"] = cfg.perception.seed;
    sum["config"] = conf;
    sum["methods"] = Json::object();
    std::size_t total = 0;
    for (const MethodRun& m : runs) {
      sum["methods"][m.name] = method_json(m);
      total += m.result.summary.violations;
    }
    {
      std::ofstream f(tmp + "/summary.json");
      f << sum.dump(2) << '\n';
      if (!f) throw std::runtime_error("cannot write summary.json");
    }
    fs::remove_all(out);
    fs::rename(tmp, out);
    std::printf("dz demo: %s, %.1f s of closed loop at 2 ms, human: %s\n", out.c_str(), cfg.t_end,
                conf["bvh"].get<std::string>().c_str());
    std::printf("%-9s %7s %10s %9s %9s %8s %10s %12s %12s\n", "method", "cycles", "violations",
                "delta_min", "delta_avg", "stopped", "min_sep_m", "median_us", "max_us");
    for (const MethodRun& m : runs) {
      const LoopSummary& s = m.result.summary;
      std::printf("%-9s %7zu %10zu %9.3f %9.3f %7.1f%% %10.3f %12.1f %12.1f\n", m.name.c_str(),
                  s.cycles, s.violations, s.delta_min, s.delta_mean, 100 * s.stopped_fraction,
                  s.min_separation, s.compute_median_us, s.compute_max_us);
    }
    std::printf("referee violations: %zu (must be 0)\n", total);
    return total == 0 ? kExitOk : kExitFailure;
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace dz::cli
