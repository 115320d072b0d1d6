// `dz sim part3`: Part III of the paper's simulation study (Section IV.C, Figs. 15-16). The
// Comau's tool follows a small bridge path back and forth ("the end-effector follows a predefined
// path", trapezoid, legs of nominal duration 1 s or 2 s, 0.2 s dwell; option path=sweep instead
// moves joint 1 alone, q1 -0.6 -> 0.6 rad) while the CMU mocap human (mesh of 340 triangles
// around the capsule skeleton) walks in, reaches into the robot's path and leaves (the demo's
// script, docs/simulator.md section 2.3). As in the paper's simulation the human is known exactly
// (no perception, no margin) and T_b = 0.2823 s without reaction time.
//   Fig. 15: each method drives its own closed loop. Z and C are point methods, so every method
//            sees the same obstacles: the mesh's 204 vertices (p: the core's delta-search).
//   Fig. 16: delta_p drives; the would-be delta_Z and delta_C are computed alongside.
//   Variants: pa on the vertices, and p_tri / pa_tri: our search against the 340 TRIANGLES
//            themselves (analytic round cone + GJK, the paper's own representation of the human);
//            Z_tri / C_tri: eq. 8 and Costanzo extended to triangles (triangle_baselines.hpp, ours).
//   Analysis: in the p loop, the (link, vertex) pair limiting the exact delta* and where on the
//            link it binds (limiting_pair.hpp): why delta_Z ~ delta_p on the sweep.
// Referee per step: the exact closed-form delta* for the mesh vertices (baselines.hpp
// referee_delta); violation iff the driving method's delta exceeds it. For the _tri drivers this
// is a necessary check only (the vertices lie on the triangles); the core's search is conservative
// against the triangles by construction (round cone contains the zone, GJK exact).
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "sim/baselines/baselines.hpp"
#include "sim/baselines/limiting_pair.hpp"
#include "sim/baselines/triangle_baselines.hpp"
#include "sim/loop/demo_scenario.hpp"
#include "sim/plant/bridge_path.hpp"
#include "sim/plant/repeated_trajectory.hpp"
#include "sim/referee/segment_distance.hpp"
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
  double t_end{0};  // s, 0 = the whole human script
  std::string drivers{"p,Z,C,pa,p_tri,pa_tri,Z_tri,C_tri"};  // the loops to run (comma list)
  bool tri_referee{true};     // check the traced steps against the sampled triangles too
  std::string path{"bridge"};  // "bridge" or "sweep"
  double bridge_span{0.8};    // m, bridge width (pick to place)
  double bridge_length{1.2};  // m, bridge arc length
  double tri_spacing{0.02};   // m, sample spacing of the triangle referee (traced steps)
  std::string bvh{DZ_PART3_MOCAP};
};

const double kDurations[] = {1.0, 2.0};
constexpr int kMaxTriangleGrid = 64;
const char* const kAllDrivers = "p,Z,C,pa,p_tri,pa_tri,Z_tri,C_tri";

// Whether the comma list `list` names `name`.
bool has_driver(const std::string& list, const std::string& name) {
  return ("," + list + ",").find("," + name + ",") != std::string::npos;
}  // subdivisions per triangle edge for the triangle referee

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


// Points on the triangles, barycentric grid with edges of at most `spacing` (the vertices
// included): the referee against the triangles themselves. delta* against these samples is >= the
// exact delta* against the triangles, so a violation it finds is a real one (it may miss some).
// Triangles whose bounding sphere stays beyond the reach T(1) v_max of every moving link are
// skipped (their points cannot lower delta*, the pruning argument of referee_delta).
std::vector<V3> triangle_samples(const std::vector<Triangle>& tris, double spacing, const Chain& chain,
                                 const JV& q, const JV& qd_n, double T1) {
  std::vector<V3> out;
  LinkState<double> links[kMaxJoints + 1];
  std::size_t nl = 0;
  if (links_of(chain, q, qd_n, links, nl) != Status::Ok) return out;  // the referee fails on it too
  for (const Triangle& t : tris) {
    const V3 c = (t.v[0] + t.v[1] + t.v[2]) / 3.0;
    const double r = std::max({(t.v[0] - c).norm(), (t.v[1] - c).norm(), (t.v[2] - c).norm()});
    bool near = false;
    for (std::size_t i = 0; i < nl && !near; ++i) {  // bound: kMaxJoints + 1
      const double reach = T1 * std::max(links[i].v_a.norm(), links[i].v_b.norm());
      near = segment_distance(links[i].r_a, links[i].r_b, c, c) - r < reach * (1 + 1e-6) + 1e-9;
    }
    if (!near) continue;
    const double e = std::max({(t.v[1] - t.v[0]).norm(), (t.v[2] - t.v[1]).norm(),
                               (t.v[0] - t.v[2]).norm()});
    const int n = std::clamp(int(std::ceil(e / spacing)), 1, kMaxTriangleGrid);
    for (int i = 0; i <= n; ++i)        // bound: kMaxTriangleGrid
      for (int j = 0; i + j <= n; ++j)  // bound: kMaxTriangleGrid
        out.push_back(t.v[0] + (double(i) / n) * (t.v[1] - t.v[0]) + (double(j) / n) * (t.v[2] - t.v[0]));
  }
  return out;
}

RunOutput run_part3(const Part3Opts& o, long run) {
  const double T = kDurations[run];
  // The robot's legs: "sweep" (joint 1 only, q1 -0.6 -> 0.6 rad, the arm in one vertical plane)
  // or "bridge" (a small bridge of the tool point, trapezoid with 20 % accel/decel as the
  // paper's 5 s / 1 s, the same geometry for T = 1 s and 2 s; docs/simulator.md section 7.2).
  BridgeGeometry g;
  g.y_span = o.bridge_span;
  g.corner = 0.15;
  g.T = T;
  g.t_acc = 0.2 * T;
  g.cruise = o.bridge_length / (T - g.t_acc);
  DemoOptions dopt;
  dopt.bvh_path = o.bvh;
  dopt.human_x = o.human_x;
  if (o.path == "bridge") dopt.reach_target = {g.x, 0.0, g.z_low + g.height()};  // its top
  const DemoScenario d = make_demo_scenario(dopt);
  std::unique_ptr<NominalTrajectory> leg;
  if (o.path == "bridge") {
    leg = make_bridge_trajectory(d.chain, g);
  } else {
    JV qs = JV::Zero(), qg = JV::Zero();
    const double a[6] = {-0.6, 0.5, -0.3, 0, 0.8, 0}, b[6] = {0.6, 0.5, -0.3, 0, 0.8, 0};
    for (int i = 0; i < 6; ++i) { qs[i] = a[i]; qg[i] = b[i]; }
    leg = std::make_unique<QuinticTrajectory>(qs, qg, 6, T);
  }
  const PingPongTrajectory cycle(*leg, 1000, 0.2);
  BaselineParams prm;
  RunOutput out;
  std::vector<CsvRow> trace, sums, limiting;
  struct Driver {
    const char* name;
    Method m;
    bool tri;
  };
  const Driver drivers[] = {{"p", Method::P, false},     {"Z", Method::Z, false},
                            {"C", Method::C, false},     {"pa", Method::PA, false},
                            {"p_tri", Method::P, true},  {"pa_tri", Method::PA, true},
                            {"Z_tri", Method::Z, true},  {"C_tri", Method::C, true}};
  const auto set = std::make_unique<ObstacleSet<double>>();  // 512 shapes: not on the stack
  for (const Driver& drv : drivers) {
    if (!has_driver(o.drivers, drv.name)) continue;
    const bool p_loop = std::string(drv.name) == "p";
    ScaledTimeController ctl(cycle, o.dt);
    long violations = 0, errors = 0, tri_violations = 0, traced_moving = 0;
    double sum = 0;
    long n = 0;
    const double t_end = o.t_end > 0 ? std::min(o.t_end, d.human->duration()) : d.human->duration();
    for (long k = 0; double(k) * o.dt <= t_end; ++k) {
      const PlantState st = ctl.state();
      const double t = double(k) * o.dt;
      const std::vector<Triangle> tris = d.geometry->mesh(d.track->joints(t));
      const std::vector<V3> pts = vertices(tris);
      double dp = -1, dZ = -1, dC = -1, delta = 0;
      bool ok = true;
      auto eval = [&](Method m) {
        const BaselineResult r = method_delta(m, d.chain, st.q, st.qd_n, pts, prm);
        ok = ok && r.status == Status::Ok;
        return r.delta;
      };
      if (drv.tri && (drv.m == Method::Z || drv.m == Method::C)) {
        const BaselineResult r = method_delta_triangles(drv.m, d.chain, st.q, st.qd_n, tris, prm);
        ok = ok && r.status == Status::Ok;
        delta = r.delta;
      } else if (drv.tri) {
        set->clear();
        for (const Triangle& tr : tris)
          if (set->add_triangle(tr.v[0], tr.v[1], tr.v[2]) != Status::Ok) ok = false;
        const BaselineResult r = search_delta(drv.m, d.chain, st.q, st.qd_n, *set, prm);
        ok = ok && r.status == Status::Ok;
        delta = r.delta;
      } else if (drv.m == Method::PA) {
        delta = eval(Method::PA);
      } else {
        if (p_loop) dp = eval(Method::P);
        if (p_loop || drv.m == Method::Z) dZ = eval(Method::Z);
        if (p_loop || drv.m == Method::C) dC = eval(Method::C);
        delta = p_loop ? dp : drv.m == Method::Z ? dZ : dC;
      }
      const BaselineResult ref = referee_delta(drv.m, d.chain, st.q, st.qd_n, pts, prm);
      if (!ok || ref.status != Status::Ok) ++errors;
      if (st.qd_n.squaredNorm() > 0 && delta > ref.delta * (1 + kRefereeSlack) + kRefereeSlack)
        ++violations;
      sum += delta;
      ++n;
      if (k % o.decimate == 0 && st.qd_n.squaredNorm() > 0) {
        const double T1 = drv.m == Method::PA ? adaptive_tb(st.qd_n, d.chain.n_joints, prm) : prm.Tb;
        const BaselineResult rt = !o.tri_referee ? ref : referee_delta(
            drv.m, d.chain, st.q, st.qd_n,
            triangle_samples(tris, o.tri_spacing, d.chain, st.q, st.qd_n, T1), prm);
        if (rt.status != Status::Ok) ++errors;
        ++traced_moving;
        if (delta > rt.delta * (1 + kRefereeSlack) + kRefereeSlack) ++tri_violations;
      }
      if (k % o.decimate == 0) {
        trace.push_back({cell(T), drv.name, cell(t), cell(st.tau), cell(dp), cell(dZ), cell(dC),
                         cell(ref.delta), cell(delta)});
        if (p_loop && st.qd_n.squaredNorm() > 0) {
          const LimitingPair lp = limiting_pair(d.chain, st.q, st.qd_n, pts, prm.Tb);
          if (lp.status == Status::Ok && lp.link >= 0)
            limiting.push_back({cell(T), cell(t), cell(long(lp.link)), cell(lp.pair.s_star),
                                cell(lp.pair.s_closest), cell(long(lp.pair.q_end)),
                                cell(lp.pair.dist_factor), cell(lp.pair.speed_factor),
                                cell(lp.delta_exact), cell(lp.pair.delta_Z), cell(dZ),
                                cell(dp), cell(ref.delta)});
        }
      }
      ctl.step(ok ? delta : 0.0);
    }
    sums.push_back({cell(T), drv.name, cell(ctl.state().tau / (T + 0.2)), cell(sum / double(n)),
                    cell(violations), cell(errors), cell(tri_violations), cell(traced_moving)});
  }
  out.tables.push_back(trace);
  out.tables.push_back(sums);
  out.tables.push_back(limiting);
  return out;
}

// Where the exact delta* binds in the p loop (limiting_pair.hpp) and how far eq. 8 is from it.
std::string limiting_report(const CampaignTable& t, nlohmann::ordered_json& j) {
  struct Acc {
    long n{0}, at_end{0}, exact{0};
    std::vector<double> ratio, dist, speed;
  };
  std::map<long, Acc> per_link;
  Acc all;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (!(t.num(r, "delta_exact") < 1.0) || !(t.num(r, "delta_exact") > 0.0)) continue;
    const double s = t.num(r, "s_star");
    const bool end = s <= 1e-9 || s >= 1 - 1e-9;
    const bool exact = end && std::fabs(t.num(r, "s_closest") - s) <= 1e-9 &&
                       double(t.num(r, "q_end")) == std::round(s);
    for (Acc* a : {&per_link[long(t.num(r, "link"))], &all}) {
      ++a->n;
      a->at_end += end ? 1 : 0;
      a->exact += exact ? 1 : 0;
      a->ratio.push_back(t.num(r, "delta_Z") / t.num(r, "delta_exact"));
      a->dist.push_back(t.num(r, "dist_factor"));
      a->speed.push_back(t.num(r, "speed_factor"));
    }
  }
  auto row = [](const std::string& name, const Acc& a) {
    const Stats st = stats_of(a.ratio);
    return "| " + name + " | " + std::to_string(a.n) + " | " +
           fixed(100.0 * double(a.at_end) / double(std::max(a.n, 1L)), 1) + " | " +
           fixed(100.0 * double(a.exact) / double(std::max(a.n, 1L)), 1) + " | " +
           fixed(stats_of(a.dist).mean, 3) + " | " + fixed(stats_of(a.speed).mean, 3) + " | " +
           fixed(st.mean, 3) + " | " + fixed(st.median, 3) + " | " + fixed(st.p05, 3) + " |\n";
  };
  std::string md = "\n## Where delta* binds (delta_p driving, traced steps with 0 < delta* < 1)\n\n"
                   "s* = the link point where the exact constraint binds for the limiting "
                   "(link, vertex) pair; eq. 8 is exact there iff s* is a link end that is "
                   "also the closest link point and the end of largest approach speed Q "
                   "(sim/baselines/limiting_pair.hpp).\n\n"
                   "delta_Z / delta* = distance factor x speed factor for the limiting pair; "
                   "delta_Z itself is the min over all pairs (<= the pair's).\n\n"
                   "| wire link | steps | s* at a link end (%) | eq. 8 exact there (%) | "
                   "mean distance factor | mean speed factor | mean delta_Z / delta* | median | 5 % |\n"
                   "|---|---|---|---|---|---|---|---|---|\n";
  auto& lj = j["limiting"];
  lj = nlohmann::ordered_json::object();
  for (const auto& [link, a] : per_link) {
    md += row(std::to_string(link + 1), a);
    lj["link" + std::to_string(link + 1)] = {{"steps", a.n}, {"at_end", a.at_end}, {"eq8_exact", a.exact}};
  }
  md += row("all", all);
  lj["steps"] = all.n;
  lj["at_end"] = all.at_end;
  lj["eq8_exact"] = all.exact;
  lj["Z_over_exact"] = stats_json(stats_of(all.ratio));
  lj["dist_factor_mean"] = stats_of(all.dist).mean;
  lj["speed_factor_mean"] = stats_of(all.speed).mean;
  return md;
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
                   "Each method drives its own closed loop for the whole human script; legs of "
                   "nominal duration T, path `" + d.config.value("path", std::string("?")) +
                   "` (docs/simulator.md section 7.2). p, pa, Z, C see the mesh's vertices as "
                   "points; p_tri, pa_tri see its triangles.\n\n"
                   "Referee violations: control steps where the driving delta exceeds the exact "
                   "delta* against the mesh's vertices (all steps), and against its triangles "
                   "sampled at `tri_spacing` (traced steps only; a sound detector, it may miss "
                   "some).\n\n"
                   "| T (s) | method | legs completed | mean delta | violations (vertices) | "
                   "violations (triangles) / traced moving steps |\n|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const CsvRow& c = t.rows[r].second;
    const std::string m = c[1];
    auto& mj = j["methods"][m];
    if (!mj.is_object()) mj = nlohmann::ordered_json::object();
    mj["violations"] = mj.value("violations", 0L) + long(t.num(r, "violations"));
    mj["errors"] = mj.value("errors", 0L) + long(t.num(r, "errors"));
    mj["tri_violations"] = mj.value("tri_violations", 0L) + long(t.num(r, "tri_violations"));
    mj["tri_checked"] = mj.value("tri_checked", 0L) + long(t.num(r, "tri_checked"));
    mj["legs_T" + c[0]] = t.num(r, "legs");
    mj["mean_delta_T" + c[0]] = t.num(r, "mean_delta");
    md += "| " + c[0] + " | " + m + " | " + fixed(t.num(r, "legs"), 2) + " | " +
          fixed(t.num(r, "mean_delta"), 3) + " | " + c[4] + " | " + c[6] + " / " + c[7] + " |\n";
  }
  md += limiting_report(d.table("limiting"), j);
  md += "\nPlots: part3_fig15.png (each method driving), part3_fig16.png (delta_p driving, "
        "would-be delta_Z, delta_C), part3_variants.png (vertices against triangles), "
        "part3_limiting.png (delta_Z / delta* against the speed factor). Differences to the paper: "
        "docs/reproduction.md.\n";
  write_outputs(dir, j, md, "studies_part3.py", plots);
}

}  // namespace

Study make_part3(const Json& config) {
  StudyConfig c("part3", config);
  Part3Opts o;
  o.dt = c.get<double>("dt", o.dt);
  o.decimate = c.get<long>("decimate", o.decimate);
  o.human_x = c.get<double>("human_x", o.human_x);
  o.t_end = c.get<double>("t_end", o.t_end);
  o.drivers = c.get<std::string>("drivers", o.drivers);
  o.tri_referee = c.get<bool>("tri_referee", o.tri_referee);
  {
    std::size_t b = 0;
    do {  // bound: the length of the option string
      const std::size_t e = std::min(o.drivers.find(',', b), o.drivers.size());
      const std::string name = o.drivers.substr(b, e - b);
      if (!has_driver(kAllDrivers, name) || name.empty())
        throw cli::UsageError("part3: unknown driver '" + name + "' (drivers: " + kAllDrivers + ")");
      b = e + 1;
    } while (b <= o.drivers.size());
  }
  o.path = c.get<std::string>("path", o.path);
  o.bridge_span = c.get<double>("bridge_span", o.bridge_span);
  o.bridge_length = c.get<double>("bridge_length", o.bridge_length);
  o.tri_spacing = c.get<double>("tri_spacing", o.tri_spacing);
  if (!(o.tri_spacing >= 0.005 && o.tri_spacing <= 0.5)) throw cli::UsageError("part3: tri_spacing must be in [0.005, 0.5] m");
  if (o.path != "sweep" && o.path != "bridge") throw cli::UsageError("part3: path must be sweep or bridge");
  if (!(o.bridge_span >= 0.4 && o.bridge_span <= 1.6 && o.bridge_length > o.bridge_span && o.bridge_length <= 3.0))
    throw cli::UsageError("part3: need 0.4 <= bridge_span <= 1.6 m and bridge_span < bridge_length <= 3 m");
  if (!(o.dt > 0 && o.dt <= 0.05)) throw cli::UsageError("part3: dt must be in (0, 0.05] s");
  if (o.decimate < 1) throw cli::UsageError("part3: decimate must be >= 1");
  Study s;
  s.name = "part3";
  s.config = c.finish();
  s.tables = {TableSpec{"trace", {"T_s", "driver", "t_s", "tau_s", "delta_p", "delta_Z", "delta_C",
                                   "delta_ref", "delta"}},
              TableSpec{"methods", {"T_s", "method", "legs", "mean_delta", "violations", "errors",
                                    "tri_violations", "tri_checked"}},
              TableSpec{"limiting", {"T_s", "t_s", "link", "s_star", "s_closest", "q_end",
                                     "dist_factor", "speed_factor", "delta_exact",
                                     "delta_Z_pair", "delta_Z", "delta_p", "delta_ref"}}};
  s.run = [o](long run, RunRng&) {
    if (run < 0 || run > 1) throw std::runtime_error("part3 has 2 runs (T = 1 s, 2 s)");
    return run_part3(o, run);
  };
  s.finalize = finalize_part3;
  return s;
}

}  // namespace dz::sim
