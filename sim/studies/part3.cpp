// `dz sim part3`: Part III of the paper's simulation study (Section IV.C, Figs. 15-16). The
// Comau moves back and forth on a quintic joint trajectory in front of the cell (q_s -> q_g, legs
// of nominal duration 1 s or 2 s, 0.2 s dwell) while the CMU mocap human (mesh of 340 triangles
// around the capsule skeleton) walks in, reaches into the robot's path and leaves (the demo's
// script, docs/simulator.md section 2.3). As in the paper's simulation the human is known exactly
// (no perception, no margin) and T_b = 0.2823 s without reaction time.
//   Fig. 15: each method drives its own closed loop. Z and C are point methods, so every method
//            sees the same obstacles: the mesh's 204 vertices (p: the core's delta-search).
//   Fig. 16: delta_p drives; the would-be delta_Z and delta_C are computed alongside.
// Referee per step: the exact closed-form delta* for the mesh vertices (baselines.hpp
// referee_delta); violation iff the driving method's delta exceeds it.
#include <algorithm>
#include <cmath>
#include <string>

#include "sim/baselines/baselines.hpp"
#include "sim/loop/demo_scenario.hpp"
#include "sim/plant/repeated_trajectory.hpp"
#include "sim/studies/config.hpp"
#include "sim/studies/studies.hpp"

#ifndef DZ_PART3_MOCAP
#define DZ_PART3_MOCAP "sim/data/mocap/cmu_131_01_start_walk_stop.bvh"
#endif

namespace dz::sim {
namespace {

struct Part3Opts {
  double dt{0.002};
  long decimate{10};
  double human_x{3.6};
  std::string bvh{DZ_PART3_MOCAP};
};

const double kDurations[] = {1.0, 2.0};

std::vector<V3> vertices(const std::vector<Triangle>& tris) {
  std::vector<V3> v;
  for (const Triangle& t : tris)
    for (const auto& p : t.v) v.push_back(p);
  std::sort(v.begin(), v.end(), [](const V3& a, const V3& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}


RunOutput run_part3(const Part3Opts& o, long run) {
  DemoOptions dopt;
  dopt.bvh_path = o.bvh;
  dopt.human_x = o.human_x;
  const DemoScenario d = make_demo_scenario(dopt);
  const double T = kDurations[run];
  JV qs = JV::Zero(), qg = JV::Zero();
  const double a[6] = {-0.6, 0.5, -0.3, 0, 0.8, 0}, b[6] = {0.6, 0.5, -0.3, 0, 0.8, 0};
  for (int i = 0; i < 6; ++i) { qs[i] = a[i]; qg[i] = b[i]; }
  const QuinticTrajectory leg(qs, qg, 6, T);
  const PingPongTrajectory cycle(leg, 1000, 0.2);
  BaselineParams prm;
  RunOutput out;
  std::vector<CsvRow> trace, sums;
  const char* drivers[] = {"p", "Z", "C"};
  for (int drv = 0; drv < 3; ++drv) {
    ScaledTimeController ctl(cycle, o.dt);
    long violations = 0, errors = 0;
    double sum = 0;
    long n = 0;
    for (long k = 0; double(k) * o.dt <= d.human->duration(); ++k) {
      const PlantState st = ctl.state();
      const double t = double(k) * o.dt;
      const std::vector<Triangle> tris = d.geometry->mesh(d.track->joints(t));
      const std::vector<V3> pts = vertices(tris);
      double dp = -1, dZ = -1, dC = -1;
      bool ok = true;
      if (drv == 0) {
        const BaselineResult r = method_delta(Method::P, d.chain, st.q, st.qd_n, pts, prm);
        dp = r.delta;
        ok = r.status == Status::Ok;
      }
      if (drv == 0 || drv == 1) {
        const BaselineResult r = method_delta(Method::Z, d.chain, st.q, st.qd_n, pts, prm);
        dZ = r.delta;
        ok = ok && r.status == Status::Ok;
      }
      if (drv == 0 || drv == 2) {
        const BaselineResult r = method_delta(Method::C, d.chain, st.q, st.qd_n, pts, prm);
        dC = r.delta;
        ok = ok && r.status == Status::Ok;
      }
      const double delta = drv == 0 ? dp : drv == 1 ? dZ : dC;
      const Method m = drv == 0 ? Method::P : drv == 1 ? Method::Z : Method::C;
      const BaselineResult ref = referee_delta(m, d.chain, st.q, st.qd_n, pts, prm);
      if (!ok || ref.status != Status::Ok) ++errors;
      if (st.qd_n.squaredNorm() > 0 && delta > ref.delta * (1 + kRefereeSlack) + kRefereeSlack)
        ++violations;
      sum += delta;
      ++n;
      if (k % o.decimate == 0)
        trace.push_back({cell(T), drivers[drv], cell(t), cell(st.tau), cell(dp), cell(dZ),
                         cell(dC), cell(ref.delta)});
      ctl.step(ok ? delta : 0.0);
    }
    sums.push_back({cell(T), drivers[drv], cell(ctl.state().tau / (T + 0.2)), cell(sum / double(n)),
                    cell(violations), cell(errors)});
  }
  out.tables.push_back(trace);
  out.tables.push_back(sums);
  return out;
}

void finalize_part3(const CampaignData& d, const std::string& dir, bool plots) {
  const CampaignTable& t = d.table("methods");
  nlohmann::ordered_json j;
  j["study"] = "part3";
  j["runs"] = d.runs;
  j["seed"] = d.seed;
  j["config"] = d.config;
  j["methods"] = nlohmann::ordered_json::object();
  std::string md = "# Part III: mocap human (mesh, 340 triangles) against the Comau (Figs. 15-16)\n\n"
                   "Each method drives its own closed loop for the whole human script; legs are "
                   "quintic joint motions of nominal duration T (docs/simulator.md section 7).\n\n"
                   "| T (s) | method | legs completed | mean delta | referee violations |\n"
                   "|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const CsvRow& c = t.rows[r].second;
    const std::string m = c[1];
    auto& mj = j["methods"][m];
    if (!mj.is_object()) mj = nlohmann::ordered_json::object();
    mj["violations"] = mj.value("violations", 0L) + long(t.num(r, "violations"));
    mj["errors"] = mj.value("errors", 0L) + long(t.num(r, "errors"));
    mj["legs_T" + c[0]] = t.num(r, "legs");
    mj["mean_delta_T" + c[0]] = t.num(r, "mean_delta");
    md += "| " + c[0] + " | " + m + " | " + fixed(t.num(r, "legs"), 2) + " | " +
          fixed(t.num(r, "mean_delta"), 3) + " | " + c[4] + " |\n";
  }
  md += "\nPlots: part3_fig15.png (each method driving), part3_fig16.png (delta_p driving, "
        "would-be delta_Z, delta_C). Differences to the paper: docs/reproduction.md.\n";
  write_outputs(dir, j, md, "studies_part3.py", plots);
}

}  // namespace

Study make_part3(const Json& config) {
  StudyConfig c("part3", config);
  Part3Opts o;
  o.dt = c.get<double>("dt", o.dt);
  o.decimate = c.get<long>("decimate", o.decimate);
  o.human_x = c.get<double>("human_x", o.human_x);
  if (!(o.dt > 0 && o.dt <= 0.05)) throw cli::UsageError("part3: dt must be in (0, 0.05] s");
  if (o.decimate < 1) throw cli::UsageError("part3: decimate must be >= 1");
  Study s;
  s.name = "part3";
  s.config = c.finish();
  s.tables = {TableSpec{"trace", {"T_s", "driver", "t_s", "tau_s", "delta_p", "delta_Z", "delta_C",
                                   "delta_ref"}},
              TableSpec{"methods", {"T_s", "method", "legs", "mean_delta", "violations", "errors"}}};
  s.run = [o](long run, RunRng&) {
    if (run < 0 || run > 1) throw std::runtime_error("part3 has 2 runs (T = 1 s, 2 s)");
    return run_part3(o, run);
  };
  s.finalize = finalize_part3;
  return s;
}

}  // namespace dz::sim
