// `dz sim part1`: path traversal times among point obstacles (paper Section IV.A, Figs. 9-10).
// Run k: a random scenario (below), then one closed loop per method m in {p, pa, Z, C} with the
// scaled-time controller of sim/plant (tau_{k+1} = tau_k + delta_k dt, dt = 2 ms, Section V.A).
// At every control step the referee (the exact closed-form delta* for points, for the braking law
// method m assumes) checks delta_m <= delta*: a step above it is a violation.
// Scenario (docs/reproduction.md, Part I):
//   duration T ~ U[min_duration, max_duration]; q_s, q_g uniform within the joint limits (clipped
//   to +-pi), "far apart": the flange origins at least min_tcp_distance apart, and the quintic's
//   peak joint speed 1.875 |q_g - q_s| / T within qd_max (redrawn otherwise);
//   N ~ U{min_obstacles..max_obstacles} points uniform in the workspace box, each redrawn while
//   it lies within `clearance` of a link at any of path_samples configurations of the nominal
//   path (the nominal path is collision-free with that clearance).
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "safety/search/closed_form_bounds.hpp"
#include "sim/plant/controller.hpp"
#include "sim/plant/trajectory.hpp"
#include "sim/studies/comau.hpp"
#include "sim/studies/config.hpp"
#include "sim/studies/motion.hpp"
#include "sim/studies/studies.hpp"
#include "sim/studies/volumes.hpp"

namespace dz::sim {
namespace {

struct Part1Opts {
  double dt{0.002};
  long min_obstacles{5}, max_obstacles{200};
  double min_duration{1.0}, max_duration{5.0};
  double min_tcp_distance{0.8};  // m
  double clearance{0.02};        // m (links are segments: "collision-free" with 2 cm)
  long path_samples{1000};  // a link moves <= ~3 mm between samples, far below the clearance
  double timeout_factor{20.0};   // a run stops at timeout_factor * T (counted as a timeout)
  double box_lo[3]{-1.6, -1.6, 0.0}, box_hi[3]{1.6, 1.6, 2.0};
  BaselineParams prm{};
};

const char* kNames[4] = {"p", "pa", "Z", "C"};

std::vector<std::string> part1_columns() {
  std::vector<std::string> c = {"n_obstacles", "duration", "tcp_distance", "min_clearance"};
  for (const char* m : kNames) {
    for (const char* k : {"T_", "violations_", "max_excess_", "min_delta_", "timeout_"})
      c.push_back(std::string(k) + m);
  }
  return c;
}

struct Scenario {
  JV q_s, q_g;
  double T{1};
  std::vector<V3> points;
  double tcp{0}, min_clear{0};
};

double point_link_distance(const LinkState<double>& l, const V3& p) {
  double d2 = 0;
  (void)cf_detail::segment_closest(l.r_a, l.r_b, p, d2);
  return std::sqrt(d2);
}

Scenario make_scenario(const Part1Opts& o, RunRng& rng) {
  const Chain& ch = comau_chain();
  Scenario sc;
  const NominalMotion nm = draw_nominal_motion(rng, o.min_duration, o.max_duration, o.min_tcp_distance);
  sc.q_s = nm.q_s;
  sc.q_g = nm.q_g;
  sc.T = nm.T;
  sc.tcp = nm.tcp_distance;
  const JV zero = JV::Zero();
  // Nominal path samples, for the collision-free check of the obstacles.
  QuinticTrajectory traj(sc.q_s, sc.q_g, ch.n_joints, sc.T);
  std::vector<LinkState<double>> path;
  for (long i = 0; i <= o.path_samples; ++i) {
    LinkState<double> l[kMaxJoints + 1];
    const std::size_t nl = comau_links(traj.sample(sc.T * double(i) / double(o.path_samples)).q, zero, l);
    path.insert(path.end(), l, l + nl);
  }
  const long n = rng.uniform_int(o.min_obstacles, o.max_obstacles);
  sc.min_clear = 1e300;
  for (long k = 0; k < n; ++k) {
    for (int d = 0;; ++d) {
      if (d >= kMaxDraws) throw std::runtime_error("no collision-free obstacle point found");  // bound
      const V3 p(rng.uniform(o.box_lo[0], o.box_hi[0]), rng.uniform(o.box_lo[1], o.box_hi[1]),
                 rng.uniform(o.box_lo[2], o.box_hi[2]));
      double dmin = 1e300;
      for (const auto& l : path) dmin = std::min(dmin, point_link_distance(l, p));
      if (dmin >= o.clearance) {
        sc.points.push_back(p);
        sc.min_clear = std::min(sc.min_clear, dmin);
        break;
      }
    }
  }
  return sc;
}

struct MethodRun {
  double T{0}, max_excess{-1}, min_delta{1};
  long violations{0};
  bool timeout{false};
};

MethodRun run_method(Method m, const Scenario& sc, const Part1Opts& o) {
  const Chain& ch = comau_chain();
  QuinticTrajectory traj(sc.q_s, sc.q_g, ch.n_joints, sc.T);
  ScaledTimeController ctrl(traj, o.dt);
  MethodRun r;
  const double t_max = o.timeout_factor * sc.T;
  while (!ctrl.finished()) {
    if (ctrl.state().t >= t_max) { r.timeout = true; break; }
    const PlantState& st = ctrl.state();
    const BaselineResult d = method_delta(m, ch, st.q, st.qd_n, sc.points, o.prm);
    const BaselineResult ref = referee_delta(m, ch, st.q, st.qd_n, sc.points, o.prm);
    if (d.status != Status::Ok || ref.status != Status::Ok)
      throw std::runtime_error(std::string("method ") + method_name(m) + ": status " +
                               std::to_string(int(d.status)) + "/" + std::to_string(int(ref.status)));
    const double excess = d.delta - ref.delta;
    r.max_excess = std::max(r.max_excess, excess);
    if (d.delta > ref.delta * (1 + kRefereeSlack) + kRefereeSlack) ++r.violations;
    r.min_delta = std::min(r.min_delta, d.delta);
    ctrl.step(d.delta);
  }
  r.T = ctrl.state().t;
  return r;
}

RunOutput run_part1(const Part1Opts& o, RunRng& rng) {
  const Scenario sc = make_scenario(o, rng);
  CsvRow row = {cell(long(sc.points.size())), cell(sc.T), cell(sc.tcp), cell(sc.min_clear)};
  for (Method m : kPart1Methods) {
    const MethodRun r = run_method(m, sc, o);
    for (const std::string& v : {cell(r.T), cell(r.violations), cell(r.max_excess), cell(r.min_delta),
                                 cell(long(r.timeout))})
      row.push_back(v);
  }
  RunOutput out;
  out.tables.push_back({row});
  return out;
}

void finalize_part1(const CampaignData& d, const std::string& dir, bool plots) {
  const CampaignTable& t = d.table("runs");
  const std::size_t n = t.rows.size();
  std::vector<double> T[4], rz, rc, rpa;
  long viol[4] = {0, 0, 0, 0}, runs_viol[4] = {0, 0, 0, 0}, timeouts[4] = {0, 0, 0, 0};
  double excess[4] = {-1, -1, -1, -1};
  for (std::size_t r = 0; r < n; ++r) {
    double tm[4];
    for (int m = 0; m < 4; ++m) {
      const std::string s = kNames[m];
      tm[m] = t.num(r, "T_" + s);
      T[m].push_back(tm[m]);
      const long v = long(t.num(r, "violations_" + s));
      viol[m] += v;
      runs_viol[m] += v > 0;
      timeouts[m] += t.num(r, "timeout_" + s) > 0;
      excess[m] = std::max(excess[m], t.num(r, "max_excess_" + s));
    }
    rz.push_back(tm[2] / tm[0]);
    rc.push_back(tm[3] / tm[0]);
    rpa.push_back(tm[0] / tm[1]);
  }
  const Stats sz = stats_of(rz), sc = stats_of(rc), spa = stats_of(rpa);
  nlohmann::ordered_json j;
  j["study"] = "part1";
  j["runs"] = d.runs;
  j["seed"] = d.seed;
  j["config"] = d.config;
  nlohmann::ordered_json methods;
  for (int m = 0; m < 4; ++m) {
    methods[kNames[m]]["violations"] = viol[m];
    methods[kNames[m]]["runs_with_violations"] = runs_viol[m];
    methods[kNames[m]]["max_delta_above_referee"] = excess[m];
    methods[kNames[m]]["timeouts"] = timeouts[m];
    methods[kNames[m]]["traversal_time_s"] = stats_json(stats_of(T[m]));
  }
  j["methods"] = methods;
  j["ratios"] = {{"Z/p", sz.mean}, {"C/p", sc.mean}, {"p/pa", spa.mean}};
  j["ratio_stats"] = {{"Z/p", stats_json(sz)}, {"C/p", stats_json(sc)}, {"p/pa", stats_json(spa)}};
  j["paper"] = {{"Z/p", "above 2"}, {"C/p", "about 1.45"}, {"p/pa", "about 1.10"}};
  std::string csv = "ratio,paper,mean,median,p05,p95\n";
  csv += "T_Z/T_p,>2," + cell(sz.mean) + "," + cell(sz.median) + "," + cell(sz.p05) + "," + cell(sz.p95) + "\n";
  csv += "T_C/T_p,1.45," + cell(sc.mean) + "," + cell(sc.median) + "," + cell(sc.p05) + "," + cell(sc.p95) + "\n";
  csv += "T_p/T_pa,1.10," + cell(spa.mean) + "," + cell(spa.median) + "," + cell(spa.p05) + "," + cell(spa.p95) + "\n";
  write_text(dir, "ratios.csv", csv);
  std::string md = "# Part I: path traversal times among point obstacles (paper Section IV.A)\n\n";
  md += std::to_string(d.runs) + " runs, seed " + std::to_string(d.seed) + ", Comau Smart SiX, T_b = " +
        fixed(d.config["Tb"].get<double>(), 4) + " s, dt = " + fixed(1000 * d.config["dt"].get<double>(), 1) +
        " ms; scenario rules in docs/reproduction.md.\n\n";
  md += "| mean ratio | paper | ours | median | 5-95 % |\n|---|---|---|---|---|\n";
  md += "| T_Z / T_p | > 2 | " + fixed(sz.mean, 3) + " | " + fixed(sz.median, 3) + " | " + fixed(sz.p05, 2) + " - " + fixed(sz.p95, 2) + " |\n";
  md += "| T_C / T_p | ~1.45 | " + fixed(sc.mean, 3) + " | " + fixed(sc.median, 3) + " | " + fixed(sc.p05, 2) + " - " + fixed(sc.p95, 2) + " |\n";
  md += "| T_p / T_pa | ~1.10 | " + fixed(spa.mean, 3) + " | " + fixed(spa.median, 3) + " | " + fixed(spa.p05, 2) + " - " + fixed(spa.p95, 2) + " |\n\n";
  md += "| method | mean traversal time (s) | median | referee violations (steps) | runs with violations | timeouts |\n|---|---|---|---|---|---|\n";
  for (int m = 0; m < 4; ++m) {
    const Stats s = stats_of(T[m]);
    md += std::string("| ") + kNames[m] + " | " + fixed(s.mean, 3) + " | " + fixed(s.median, 3) + " | " +
          std::to_string(viol[m]) + " | " + std::to_string(runs_viol[m]) + " | " + std::to_string(timeouts[m]) + " |\n";
  }
  md += "\nA violation is a control step where the method's delta exceeds the referee's exact delta* "
        "(closed form for points, the method's own braking law). Plots: part1_times.png (Fig. 9), "
        "part1_ratios.png (Fig. 10).\n";
  write_outputs(dir, j, md, "studies_part1.py", plots);
}

}  // namespace

Study make_part1(const Json& config) {
  StudyConfig c("part1", config);
  Part1Opts o;
  o.dt = c.get<double>("dt", o.dt);
  o.min_obstacles = c.get<long>("min_obstacles", o.min_obstacles);
  o.max_obstacles = c.get<long>("max_obstacles", o.max_obstacles);
  o.min_duration = c.get<double>("min_duration", o.min_duration);
  o.max_duration = c.get<double>("max_duration", o.max_duration);
  o.min_tcp_distance = c.get<double>("min_tcp_distance", o.min_tcp_distance);
  o.clearance = c.get<double>("clearance", o.clearance);
  o.path_samples = c.get<long>("path_samples", o.path_samples);
  o.timeout_factor = c.get<double>("timeout_factor", o.timeout_factor);
  o.prm.Tb = c.get<double>("Tb", o.prm.Tb);
  o.prm.tolerance = c.get<double>("tolerance", o.prm.tolerance);
  o.prm.costanzo.nu = c.get<double>("costanzo_nu", o.prm.costanzo.nu);
  o.prm.costanzo.b_factor = c.get<double>("costanzo_b_factor", o.prm.costanzo.b_factor);
  if (!(o.dt > 0 && o.dt <= 0.1)) throw cli::UsageError("part1: dt must be in (0, 0.1] s");
  if (o.min_obstacles < 1 || o.max_obstacles < o.min_obstacles || o.max_obstacles > 500)
    throw cli::UsageError("part1: obstacle counts must satisfy 1 <= min <= max <= 500");
  if (!(o.min_duration > 0 && o.max_duration >= o.min_duration))
    throw cli::UsageError("part1: durations must satisfy 0 < min <= max");
  if (!(o.prm.costanzo.nu > 1)) throw cli::UsageError("part1: costanzo_nu must be > 1");
  Study s;
  s.name = "part1";
  s.config = c.finish();
  s.tables = {TableSpec{"runs", part1_columns()}};
  s.run = [o](long, RunRng& rng) { return run_part1(o, rng); };
  s.finalize = finalize_part1;
  return s;
}

}  // namespace dz::sim
