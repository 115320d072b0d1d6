// `dz sim table3`: Table III of the paper. Per random state of the Comau (q within limits,
// |qd| <= qd_max, T_b = 0.2823 s, delta = 1) and per link, the volume of the exact zone and of
// (a) the round cone (our convex hull, exact O(1) support), (b) the circumscribed SampledHull200
// (the paper's sampled hull), (c) the conservative exact mesh; the mean relative error per link
// beside the paper's. The per-state code is sim/studies/table3_core.hpp (shared with the test).
#include <cmath>
#include <string>

#include "sim/studies/comau.hpp"
#include "sim/studies/config.hpp"
#include "sim/studies/studies.hpp"
#include "sim/studies/table3_core.hpp"

namespace dz::sim {
namespace {

// Relative volume difference counted as rounding, not as a smaller hull: the exact volume is a
// Simpson integral of a few-mm^3 zone in the worst case (measured min over 1e5 states: -4.1e-6).
constexpr double kVolumeRoundingTolerance = 1e-5;

struct Table3Opts {
  double Tb{0.2823};
  bool meshes{true};
};

std::vector<std::string> table3_columns() {
  std::vector<std::string> c;
  for (int i = 1; i <= kComauLinks; ++i)
    for (const char* k : {"ve", "va", "vb", "vc"}) c.push_back(std::string(k) + std::to_string(i));
  return c;
}

RunOutput run_table3(const Table3Opts& o, RunRng& rng) {
  JV q, qd;
  random_joint_state(comau_chain(), [&] { return rng.u01(); }, q, qd);
  thread_local SampledHull200<double> hull;
  thread_local ExactMeshDefault<double> mesh;
  LinkVolumes v[kComauLinks];
  if (table3_state(comau_chain(), q, qd, o.Tb, o.meshes, hull, mesh, v) != 0)
    throw std::runtime_error("zone construction failed");
  CsvRow row;
  for (int i = 0; i < kComauLinks; ++i) {
    // An exact zone below kTable3MinVolume is not used (its ratio is rounding noise): ve = 0.
    row.push_back(cell(v[i].used ? v[i].ve : 0.0));
    row.push_back(cell(v[i].va));
    row.push_back(cell(v[i].vb));
    row.push_back(cell(v[i].vc));
  }
  RunOutput out;
  out.tables.push_back({row});
  return out;
}

void finalize_table3(const CampaignData& d, const std::string& dir, bool plots) {
  const CampaignTable& t = d.table("volumes");
  const bool meshes = d.config.value("meshes", true);
  nlohmann::ordered_json links = nlohmann::ordered_json::array();
  std::string csv = "link,paper_percent,a_mean_percent,a_se_percent,a_median_percent,b_mean_percent,c_mean_percent,states_used,min_a_percent,min_b_minus_a,min_c_minus_exact\n";
  std::string md = "# Table III: relative volume error of the convex representations vs the exact zone\n\n";
  md += std::to_string(d.runs) + " random states of the Comau Smart SiX (q within limits, |qd| <= qd_max), T_b = " +
        fixed(d.config.value("Tb", 0.0), 4) + " s, seed " + std::to_string(d.seed) + ".\n\n";
  md += "| link | paper (%) | ours (a) round cone (%) | +- 1 SE | median | (b) SampledHull200 (%) | (c) exact mesh (%) |\n|---|---|---|---|---|---|---|\n";
  long neg = 0;
  for (int i = 1; i <= kComauLinks; ++i) {
    const std::string s = std::to_string(i);
    std::vector<double> ea, eb, ec;
    double min_b_a = 1e300, min_c = 1e300;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      const double ve = t.num(r, "ve" + s);
      if (!(ve > 0)) continue;
      const double va = t.num(r, "va" + s);
      ea.push_back((va - ve) / ve);
      if (meshes) {
        const double vb = t.num(r, "vb" + s), vc = t.num(r, "vc" + s);
        eb.push_back((vb - ve) / ve);
        ec.push_back((vc - ve) / ve);
        min_b_a = std::min(min_b_a, (vb - va) / ve);
        min_c = std::min(min_c, (vc - ve) / ve);
      }
    }
    const Stats sa = stats_of(ea), sb = stats_of(eb), sc = stats_of(ec);
    const double se = sa.n > 0 ? sa.std / std::sqrt(double(sa.n)) : 0.0;
    if (sa.min < -kVolumeRoundingTolerance) ++neg;
    if (!meshes) { min_b_a = 0; min_c = 0; }
    nlohmann::ordered_json l;
    l["link"] = i;
    l["paper_percent"] = kPaperTable3[i - 1];
    l["states_used"] = sa.n;
    l["a_round_cone"] = stats_json(sa);
    l["a_standard_error"] = se;
    if (meshes) { l["b_sampled_hull"] = stats_json(sb); l["c_exact_mesh"] = stats_json(sc); }
    links.push_back(l);
    csv += s + "," + cell(kPaperTable3[i - 1]) + "," + cell(100 * sa.mean) + "," + cell(100 * se) + "," +
           cell(100 * sa.median) + "," + cell(100 * sb.mean) + "," + cell(100 * sc.mean) + "," + cell(sa.n) +
           "," + cell(100 * sa.min) + "," + cell(min_b_a) + "," + cell(min_c) + "\n";
    md += "| " + s + " | " + fixed(kPaperTable3[i - 1], 1) + " | " + fixed(100 * sa.mean, 2) + " | " +
          fixed(100 * se, 2) + " | " + fixed(100 * sa.median, 2) + " | " + (meshes ? fixed(100 * sb.mean, 2) : "-") +
          " | " + (meshes ? fixed(100 * sc.mean, 2) : "-") + " |\n";
  }
  nlohmann::ordered_json j;
  j["study"] = "table3";
  j["runs"] = d.runs;
  j["seed"] = d.seed;
  j["config"] = d.config;
  // A convex representation smaller than the exact zone would be unsafe: counted per link.
  j["methods"]["a_round_cone"]["violations"] = neg;
  j["methods"]["a_round_cone"]["violations_definition"] = "links whose round cone is smaller than the exact zone (beyond 1e-5 relative rounding) in some state";
  j["links"] = links;
  write_text(dir, "table3.csv", csv);
  md += "\n(a) is the convex hull of the exact zone (a round cone); the paper's Table III compares its hull the same way.\n"
        "Differences to the paper: docs/reproduction.md (Table III). Plot: table3.png.\n";
  write_outputs(dir, j, md, "studies_table3.py", plots);
}

}  // namespace

Study make_table3(const Json& config) {
  StudyConfig c("table3", config);
  Table3Opts o;
  o.Tb = c.get<double>("Tb", o.Tb);
  o.meshes = c.get<bool>("meshes", o.meshes);
  if (!(o.Tb > 0 && o.Tb <= 10)) throw cli::UsageError("table3: Tb must be in (0, 10] s");
  Study s;
  s.name = "table3";
  s.config = c.finish();
  s.tables = {TableSpec{"volumes", table3_columns()}};
  s.run = [o](long, RunRng& rng) { return run_table3(o, rng); };
  s.finalize = finalize_table3;
  return s;
}

}  // namespace dz::sim
