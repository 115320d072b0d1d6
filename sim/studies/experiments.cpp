// `dz sim experiments`: the paper's three experiments of Section V.B (human far, near, too close)
// with the shared scenario of sim/loop/paper_experiments.hpp at the paper's 2 ms; per experiment
// tool speed, separation and delta against time (Figs. 19-21). Run r is experiment r + 1.
#include <string>

#include "sim/loop/paper_experiments.hpp"
#include "sim/studies/config.hpp"
#include "sim/studies/studies.hpp"

namespace dz::sim {
namespace {

struct ExpOpts {
  double dt{0.002};
  long decimate{5};  // one trace row every `decimate` control steps
};

const char* kNames[] = {"far", "near", "too_close"};

RunOutput run_experiment(const ExpOpts& o, long run) {
  const int which = int(run) + 1;
  const PaperExperimentTrace tr = run_paper_experiment(which, o.dt, true);
  RunOutput out;
  std::vector<CsvRow> trace;
  for (std::size_t k = 0; k < tr.steps.size(); k += std::size_t(o.decimate)) {
    const PaperExperimentStep& s = tr.steps[k];
    trace.push_back({cell(s.t), cell(s.tau), cell(s.delta), cell(s.separation), cell(s.tool_speed),
                     cell(s.human_x), cell(s.delta_ref)});
  }
  out.tables.push_back(trace);
  out.tables.push_back({{kNames[run], cell(tr.min_delta), cell(long(tr.steps_scaled)),
                         cell(long(tr.steps_stopped)), cell(tr.finish_time),
                         cell(long(tr.violations)), cell(long(tr.errors)),
                         cell(long(tr.recovered_after_stop ? 1 : 0))}});
  return out;
}

void finalize_experiments(const CampaignData& d, const std::string& dir, bool plots) {
  const CampaignTable& t = d.table("experiments");
  long violations = 0, errors = 0;
  nlohmann::ordered_json exps = nlohmann::ordered_json::array();
  const double dt = d.config.value("dt", 0.002);
  std::string md = "# The paper's experiments (Section V.B, Figs. 19-21)\n\n"
                   "Comau Smart SiX on a 5 s trapezoidal joint path in scaled time at " +
                   fixed(1000 * dt, 1) +
                   " ms, single capsule human (r = 0.2 m) with the paper's margin v_H (age + "
                   "control period), 30 Hz, T_b = 0.2823 s (docs/simulator.md section 7).\n\n"
                   "| experiment | paper | min delta | scaled steps | stopped steps | finish (s) | "
                   "referee violations |\n|---|---|---|---|---|---|---|\n";
  const char* paper[] = {"nominal speed throughout (Fig. 19)", "slowed, never stopped (Fig. 20)",
                         "stopped, resumes after the human leaves (Fig. 21)"};
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const CsvRow& c = t.rows[r].second;
    nlohmann::ordered_json e;
    e["experiment"] = c[0];
    e["min_delta"] = t.num(r, "min_delta");
    e["steps_scaled"] = long(t.num(r, "steps_scaled"));
    e["steps_stopped"] = long(t.num(r, "steps_stopped"));
    e["finish_time_s"] = t.num(r, "finish_time_s");
    e["violations"] = long(t.num(r, "violations"));
    violations += long(t.num(r, "violations"));
    errors += long(t.num(r, "errors"));
    exps.push_back(e);
    const long k = t.rows[r].first;
    md += "| " + c[0] + " | " + (k >= 0 && k < 3 ? paper[k] : "") + " | " +
          fixed(t.num(r, "min_delta"), 3) + " | " + c[2] + " | " + c[3] + " | " +
          fixed(t.num(r, "finish_time_s"), 2) + " | " + c[5] + " |\n";
  }
  nlohmann::ordered_json j;
  j["study"] = "experiments";
  j["runs"] = d.runs;
  j["seed"] = d.seed;
  j["config"] = d.config;
  j["methods"]["p"]["violations"] = violations;
  j["methods"]["p"]["errors"] = errors;
  j["methods"]["p"]["violations_definition"] =
      "control steps with delta above the closed-form delta* against the true capsule";
  j["experiments"] = exps;
  md += "\nPlot: experiments.png (tool speed, separation and delta against time, one column per "
        "experiment). Differences to the paper: docs/reproduction.md.\n";
  write_outputs(dir, j, md, "experiments.py", plots);
}

}  // namespace

Study make_experiments(const Json& config) {
  StudyConfig c("experiments", config);
  ExpOpts o;
  o.dt = c.get<double>("dt", o.dt);
  o.decimate = c.get<long>("decimate", o.decimate);
  if (!(o.dt > 0 && o.dt <= 0.05)) throw cli::UsageError("experiments: dt must be in (0, 0.05] s");
  if (o.decimate < 1) throw cli::UsageError("experiments: decimate must be >= 1");
  Study s;
  s.name = "experiments";
  s.config = c.finish();
  s.tables = {TableSpec{"trace", {"t_s", "tau_s", "delta", "separation_m", "tool_speed_mps",
                                   "human_x_m", "delta_ref"}},
              TableSpec{"experiments", {"experiment", "min_delta", "steps_scaled", "steps_stopped",
                                        "finish_time_s", "violations", "errors", "recovered"}}};
  s.run = [o](long run, RunRng&) {
    if (run < 0 || run > 2) throw std::runtime_error("experiments has 3 runs (0, 1, 2)");
    return run_experiment(o, run);
  };
  s.finalize = finalize_experiments;
  return s;
}

}  // namespace dz::sim
