// `dz sim part2`: danger-zone volumes (paper Section IV.B, Figs. 12-13). Per random feasible state
// of the Comau: the volume of the union of all links' zones for p (exact DZ of eq. 11, T_b),
// pa (the same with eq. 14's T_b), Z (Zanchettin's region to avoid) and S (Scalera capsule), by
// Hammersley QMC in one box containing every zone of the state (the same points for every method,
// so DZ_p in DZ_Z shows as mu_p <= mu_Z state by state). Analytic volumes (p, pa, S per link)
// are cross-checked against QMC on the state's largest link. docs/reproduction.md.
#include <cmath>
#include <string>

#include "safety/search/closed_form_bounds.hpp"
#include "sim/campaign/hammersley.hpp"
#include "sim/studies/comau.hpp"
#include "sim/plant/trajectory.hpp"
#include "sim/studies/config.hpp"
#include "sim/studies/motion.hpp"
#include "sim/studies/studies.hpp"
#include "sim/studies/table3_core.hpp"
#include "sim/studies/volumes.hpp"

namespace dz::sim {
namespace {

constexpr int kRefereeStride = 8;  // every 8th QMC point is also classified by the core's referee

// States: "paths" (default) = a random Part I nominal motion (motion.hpp) at a uniform random
// nominal time, (q_n(tau), qd_n(tau)); "uniform" = q uniform within the limits and qd uniform in
// [-qd_max, qd_max] (the Table III distribution; full speed is rare along real paths).
struct Part2Opts {
  std::string states{"paths"};
  long qmc_points{100000};
  double Tb{0.2823};
  double scalera_b_factor{0.5};
};

const std::vector<std::string> kColumns = {
    "Tb_pa",    "box_m3",    "mu_p",     "mu_pa",     "mu_Z",     "mu_S",    "sum_p",
    "sum_pa",   "sum_S",     "xlink",    "xp_exact",  "xp_qmc",   "xpa_exact", "xpa_qmc",
    "xS_exact", "xS_qmc",    "miss_Z",   "miss_S",    "ref_disagree_p", "ref_disagree_pa"};

double exact_volume(const LinkState<double>& l, double T) {
  ExactDz<double> e;
  if (!link_moves(l, 0.0) || !(T > 0)) return 0.0;
  if (make_exact_dz(l, T, 1.0, e) != Status::Ok) throw std::runtime_error("make_exact_dz failed");
  return exact_dz_volume(e);
}

void include_zone_boxes(QmcBox& box, const LinkState<double>& l, double T, double Ta, double rZ,
                        double rS) {
  for (const auto& [r, v] : {std::pair{l.r_a, l.v_a}, std::pair{l.r_b, l.v_b}}) {
    box.include(r + 0.5 * T * v, 0.5 * T * v.norm());
    box.include(r + 0.5 * Ta * v, 0.5 * Ta * v.norm());
    box.include(r, std::max(rZ, rS));
  }
}

// Point x inside the exact zone per the core's product bound (closed_form_bounds.hpp): K < T.
// Returns -1 when x is within rounding of the boundary (not classified).
int referee_inside(const LinkState<double>& l, double T, const V3& x) {
  double K = 0;
  if (point_product_bound(l, x, K) != Status::Ok) throw std::runtime_error("point_product_bound failed");
  if (std::isfinite(K) && std::fabs(K - T) <= 1e-9 * T) return -1;
  return K < T ? 1 : 0;
}

RunOutput run_part2(const Part2Opts& o, RunRng& rng) {
  BaselineParams prm;
  prm.Tb = o.Tb;
  JV q, qd;
  if (o.states == "uniform") {
    random_joint_state(comau_chain(), [&] { return rng.u01(); }, q, qd);
  } else {
    const NominalMotion m = draw_nominal_motion(rng, 1.0, 5.0, 0.8);
    const TrajectorySample x =
        QuinticTrajectory(m.q_s, m.q_g, comau_chain().n_joints, m.T).sample(rng.uniform(0.0, m.T));
    q = x.q;
    qd = x.qd;
  }
  LinkState<double> links[kMaxJoints + 1];
  const std::size_t nl = comau_links(q, qd, links);
  const double T = o.Tb, Ta = adaptive_tb(qd, comau_chain().n_joints, prm);
  double rZ[kMaxJoints + 1], rS[kMaxJoints + 1];
  QmcBox box = QmcBox::empty();
  double sum_p = 0, sum_pa = 0, sum_S = 0, best = -1;
  std::size_t xl = 0;
  for (std::size_t i = 0; i < nl; ++i) {
    rZ[i] = zanchettin_extent(links[i], T);
    rS[i] = scalera_radius(links[i], T, o.scalera_b_factor);
    include_zone_boxes(box, links[i], T, Ta, rZ[i], rS[i]);
    const double vp = exact_volume(links[i], T);
    sum_p += vp;
    sum_pa += exact_volume(links[i], Ta);
    sum_S += link_moves(links[i], 0.0) ? capsule_volume((links[i].r_b - links[i].r_a).norm(), rS[i]) : 0.0;
    if (vp > best) { best = vp; xl = i; }
  }
  const std::uint64_t n = std::uint64_t(o.qmc_points);
  std::uint64_t hit_p = 0, hit_pa = 0, hit_Z = 0, hit_S = 0, miss_Z = 0, miss_S = 0;
  long dis_p = 0, dis_pa = 0;
  for (std::uint64_t k = 0; k < n; ++k) {
    const V3 x = box.map(hammersley_point(k, n));
    bool in_p = false, in_pa = false, in_Z = false, in_S = false;
    for (std::size_t i = 0; i < nl; ++i) {
      in_p = in_p || in_zone_p(links[i], T, x);
      in_pa = in_pa || in_zone_p(links[i], Ta, x);
      in_Z = in_Z || in_zone_Z(links[i], T, x);
      in_S = in_S || in_zone_S(links[i], rS[i], x);
      if (k % kRefereeStride == 0) {
        const int rp = referee_inside(links[i], T, x), rpa = referee_inside(links[i], Ta, x);
        if (rp >= 0 && (rp == 1) != in_zone_p(links[i], T, x)) ++dis_p;
        if (rpa >= 0 && (rpa == 1) != in_zone_p(links[i], Ta, x)) ++dis_pa;
      }
    }
    hit_p += in_p; hit_pa += in_pa; hit_Z += in_Z; hit_S += in_S;
    miss_Z += in_p && !in_Z;
    miss_S += in_p && !in_S;
  }
  const double unit = box.volume() / double(n);
  // Cross-check on the largest link, in its own box.
  const LinkState<double>& L = links[xl];
  // Each method in the tight box of its own zone (a small zone in a large box has a large
  // relative QMC error): the round-cone box for p and pa, the capsule box for S.
  auto own_box = [&](double Tz, double r) {
    QmcBox b = QmcBox::empty();
    for (const auto& [pt, v] : {std::pair{L.r_a, L.v_a}, std::pair{L.r_b, L.v_b}}) {
      if (r > 0) b.include(pt, r);
      else b.include(pt + 0.5 * Tz * v, 0.5 * Tz * v.norm());
    }
    return b;
  };
  const double xp = hammersley_volume(own_box(T, 0), n, [&](const V3& x) { return in_zone_p(L, T, x); });
  const double xpa = hammersley_volume(own_box(Ta, 0), n, [&](const V3& x) { return in_zone_p(L, Ta, x); });
  const double xs = hammersley_volume(own_box(0, rS[xl]), n, [&](const V3& x) { return in_zone_S(L, rS[xl], x); });
  RunOutput out;
  out.tables.push_back({{cell(Ta), cell(box.volume()), cell(double(hit_p) * unit),
                         cell(double(hit_pa) * unit), cell(double(hit_Z) * unit),
                         cell(double(hit_S) * unit), cell(sum_p), cell(sum_pa), cell(sum_S),
                         cell(long(xl) + 1), cell(best), cell(xp), cell(exact_volume(L, Ta)),
                         cell(xpa), cell(capsule_volume((L.r_b - L.r_a).norm(), rS[xl])),
                         cell(xs), cell(long(miss_Z)), cell(long(miss_S)), cell(dis_p),
                         cell(dis_pa)}});
  return out;
}

void finalize_part2(const CampaignData& d, const std::string& dir, bool plots) {
  const CampaignTable& t = d.table("volumes");
  const std::size_t n = t.rows.size();
  std::vector<double> mu[4], rz, rs, rpa, xerr[3];
  long states_miss_Z = 0, states_miss_S = 0, dis_p = 0, dis_pa = 0, incl = 0;
  const char* names[4] = {"p", "pa", "Z", "S"};
  for (std::size_t r = 0; r < n; ++r) {
    const double p = t.num(r, "mu_p"), pa = t.num(r, "mu_pa"), z = t.num(r, "mu_Z"), s = t.num(r, "mu_S");
    mu[0].push_back(p); mu[1].push_back(pa); mu[2].push_back(z); mu[3].push_back(s);
    if (p > 0) { rz.push_back(z / p); rs.push_back(s / p); rpa.push_back(pa / p); }
    if (p > z) ++incl;
    states_miss_Z += t.num(r, "miss_Z") > 0;
    states_miss_S += t.num(r, "miss_S") > 0;
    dis_p += long(t.num(r, "ref_disagree_p"));
    dis_pa += long(t.num(r, "ref_disagree_pa"));
    const char* xa[3] = {"xp_exact", "xpa_exact", "xS_exact"};
    const char* xq[3] = {"xp_qmc", "xpa_qmc", "xS_qmc"};
    for (int m = 0; m < 3; ++m) {
      const double e = t.num(r, xa[m]);
      if (e > 1e-6) xerr[m].push_back((t.num(r, xq[m]) - e) / e);
    }
  }
  const Stats sz = stats_of(rz), ss = stats_of(rs), spa = stats_of(rpa);
  const Stats s_mu[4] = {stats_of(mu[0]), stats_of(mu[1]), stats_of(mu[2]), stats_of(mu[3])};
  nlohmann::ordered_json j;
  j["study"] = "part2";
  j["runs"] = d.runs;
  j["seed"] = d.seed;
  j["config"] = d.config;
  nlohmann::ordered_json methods;
  const long viol[4] = {dis_p, dis_pa, states_miss_Z, states_miss_S};
  const char* vdef[4] = {"QMC points where the zone test disagrees with the core's referee",
                         "QMC points where the zone test disagrees with the core's referee",
                         "states where DZ_Z misses part of DZ_p", "states where DZ_S misses part of DZ_p"};
  for (int m = 0; m < 4; ++m) {
    methods[names[m]]["violations"] = viol[m];
    methods[names[m]]["violations_definition"] = vdef[m];
    methods[names[m]]["volume_m3"] = stats_json(s_mu[m]);
  }
  const char* xnames[3] = {"p", "pa", "S"};
  for (int m = 0; m < 3; ++m) {
    const Stats sx = stats_of(xerr[m]);
    methods[xnames[m]]["analytic_vs_qmc_rel_error"] = {{"mean", sx.mean}, {"max_abs", std::max(std::fabs(sx.min), std::fabs(sx.max))}, {"n", sx.n}};
  }
  j["methods"] = methods;
  j["ratios"] = {{"Z/p", sz.mean}, {"S/p", ss.mean}, {"pa/p", spa.mean}};
  j["ratios_of_means"] = {{"Z/p", s_mu[2].mean / s_mu[0].mean}, {"S/p", s_mu[3].mean / s_mu[0].mean},
                          {"pa/p", s_mu[1].mean / s_mu[0].mean}};
  j["ratio_stats"] = {{"Z/p", stats_json(sz)}, {"S/p", stats_json(ss)}, {"pa/p", stats_json(spa)}};
  j["paper"] = {{"Z/p", "about 3"}, {"S/p", "about 10"}, {"pa/p", "below 0.8"}};
  j["states_with_mu_p_above_mu_Z"] = incl;
  std::string csv = "ratio,paper,mean_of_ratios,median,ratio_of_means\n";
  csv += "Z/p,3," + cell(sz.mean) + "," + cell(sz.median) + "," + cell(s_mu[2].mean / s_mu[0].mean) + "\n";
  csv += "S/p,10," + cell(ss.mean) + "," + cell(ss.median) + "," + cell(s_mu[3].mean / s_mu[0].mean) + "\n";
  csv += "pa/p,<0.8," + cell(spa.mean) + "," + cell(spa.median) + "," + cell(s_mu[1].mean / s_mu[0].mean) + "\n";
  write_text(dir, "ratios.csv", csv);
  std::string md = "# Part II: danger-zone volumes (paper Section IV.B)\n\n";
  md += std::to_string(d.runs) + " random feasible states (" + d.config.value("states", std::string()) +
        ") of the Comau Smart SiX, seed " + std::to_string(d.seed) +
        ", " + std::to_string(d.config.value("qmc_points", 0L)) + " Hammersley points per state, T_b = " +
        fixed(d.config.value("Tb", 0.0), 4) + " s.\n\n";
  md += "| ratio of volumes | paper | ours (mean of per-state ratios) | median | ratio of means |\n|---|---|---|---|---|\n";
  md += "| mu_Z / mu_p | ~3 | " + fixed(sz.mean, 2) + " | " + fixed(sz.median, 2) + " | " + fixed(s_mu[2].mean / s_mu[0].mean, 2) + " |\n";
  md += "| mu_S / mu_p | ~10 | " + fixed(ss.mean, 2) + " | " + fixed(ss.median, 2) + " | " + fixed(s_mu[3].mean / s_mu[0].mean, 2) + " |\n";
  md += "| mu_pa / mu_p | < 0.8 | " + fixed(spa.mean, 3) + " | " + fixed(spa.median, 3) + " | " + fixed(s_mu[1].mean / s_mu[0].mean, 3) + " |\n\n";
  md += "| method | mean volume (m^3) | median | violations |\n|---|---|---|---|\n";
  for (int m = 0; m < 4; ++m)
    md += std::string("| ") + names[m] + " | " + fixed(s_mu[m].mean, 4) + " | " + fixed(s_mu[m].median, 4) +
          " | " + std::to_string(viol[m]) + " (" + vdef[m] + ") |\n";
  md += "\nStates with mu_p > mu_Z (same QMC points; must be 0, DZ_p is inside DZ_Z): " + std::to_string(incl) + ".\n";
  md += "Analytic vs QMC volume on each state's largest link (mean relative difference): p " +
        fixed(100 * stats_of(xerr[0]).mean, 3) + " %, pa " + fixed(100 * stats_of(xerr[1]).mean, 3) +
        " %, S " + fixed(100 * stats_of(xerr[2]).mean, 3) + " %.\n\nPlots: part2_volumes.png (Fig. 12), part2_ratios.png (Fig. 13).\n";
  write_outputs(dir, j, md, "studies_part2.py", plots);
}

}  // namespace

Study make_part2(const Json& config) {
  StudyConfig c("part2", config);
  Part2Opts o;
  o.states = c.get<std::string>("states", o.states);
  o.qmc_points = c.get<long>("qmc_points", o.qmc_points);
  if (o.states != "paths" && o.states != "uniform")
    throw cli::UsageError("part2: --states must be paths or uniform");
  o.Tb = c.get<double>("Tb", o.Tb);
  o.scalera_b_factor = c.get<double>("scalera_b_factor", o.scalera_b_factor);
  if (o.qmc_points < 1 || o.qmc_points > 100000000) throw cli::UsageError("part2: --qmc-points must be in [1, 1e8]");
  if (!(o.Tb > 0 && o.Tb <= 10)) throw cli::UsageError("part2: Tb must be in (0, 10] s");
  Study s;
  s.name = "part2";
  s.config = c.finish();
  s.tables = {TableSpec{"volumes", kColumns}};
  s.run = [o](long, RunRng& rng) { return run_part2(o, rng); };
  s.finalize = finalize_part2;
  return s;
}

}  // namespace dz::sim
