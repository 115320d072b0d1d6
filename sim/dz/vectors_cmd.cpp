// `dz vectors export|run|compare` (docs/vectors.md): certification vectors with bit parity
// between the host float build and the target runner image.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/dz/commands.hpp"
#include "safety/search/delta_search.hpp"
#include "sim/lib/check_run.hpp"
#include "sim/lib/scenario_io.hpp"
#include "sim/lib/vector_export.hpp"

namespace dz::cli {

const char* vectors_usage() {
  return "usage: dz vectors export --out FILE.dzv [--derive-bad] SET=SCENARIOS.jsonl...\n"
         "         SET: paper, property, human, edge, dh or other; every line is a `dz check`\n"
         "         scenario, run in float; the host float result is stored with it and must equal\n"
         "         `dz check`'s output field by field (else exit 1). --derive-bad adds NaN, Inf and\n"
         "         out-of-range variants of the first edge vector (JSON cannot carry NaN).\n"
         "         --numerics FILE: also the double delta of every scenario and the float delta\n"
         "         re-checked in double (exit 1 if one is not collision-free); docs/numerics.md\n"
         "       dz vectors run FILE.dzv --out RESULTS.dzr     host float build, runner's format\n"
         "       dz vectors compare FILE.dzv RESULTS.dzr [--report DIR] [--human-budget N]\n"
         "         every field bit-identical, else exit 1; prints instructions per delta (typical,\n"
         "         worst) and stack; fails if a 15-capsule human vector exceeds N instructions\n"
         "         (default 480000). Format: docs/vectors.md\n";
}

namespace {

namespace vec = dz::vec;

const std::map<std::string, vec::SetTag>& set_names() {
  static const std::map<std::string, vec::SetTag> m = {
      {"paper", vec::SetTag::PaperExperiment}, {"property", vec::SetTag::SafetyProperty},
      {"human", vec::SetTag::BenchmarkHuman},  {"edge", vec::SetTag::DomainEdge},
      {"dh", vec::SetTag::RandomDh},           {"other", vec::SetTag::Other}};
  return m;
}

const char* set_name(vec::SetTag t) {
  for (const auto& kv : set_names())
    if (kv.second == t) return kv.first.c_str();
  return "?";
}

struct Loaded {
  std::vector<std::unique_ptr<vec::VectorInput>> in;
  std::vector<vec::VectorResult> expected;
};

Loaded load_vectors(const std::string& path) {
  Loaded l;
  for (const auto& p : sim::unframe_file(sim::read_binary_file(path), vec::kMagicVectors, path)) {
    auto v = std::make_unique<vec::VectorInput>();
    vec::VectorResult r;
    vec::Reader rd(p.data(), p.size());
    if (!vec::decode_vector(rd, *v, r)) throw sim::InputError(path, "malformed vector record");
    l.in.push_back(std::move(v));
    l.expected.push_back(r);
  }
  return l;
}

std::vector<vec::VectorResult> load_results(const std::string& path) {
  std::vector<vec::VectorResult> out;
  for (const auto& p : sim::unframe_file(sim::read_binary_file(path), vec::kMagicResults, path)) {
    vec::VectorResult r;
    vec::Reader rd(p.data(), p.size());
    if (!vec::decode_result(rd, r)) throw sim::InputError(path, "malformed result record");
    out.push_back(r);
  }
  return out;
}

// NaN / Inf / out-of-range variants of a valid vector at the float level (docs/vectors.md).
void derive_bad(const vec::VectorInput& base, std::uint32_t& id, std::vector<std::vector<std::uint8_t>>& out,
                std::size_t& n) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  auto emit = [&](auto&& mutate) {
    auto v = std::make_unique<vec::VectorInput>(base);
    v->id = id++;
    v->set = vec::SetTag::DomainEdge;
    mutate(*v);
    out.push_back(sim::encode_vector_payload(*v, sim::host_float_result(*v)));
    ++n;
  };
  emit([&](vec::VectorInput& v) { v.q[0] = nan; });
  emit([&](vec::VectorInput& v) { v.qd[0] = inf; });
  emit([&](vec::VectorInput& v) { v.q[0] = v.q_max[0] + 0.5f; });
  emit([&](vec::VectorInput& v) { v.qd[0] = v.qd_max[0] * 2.0f; });
  emit([&](vec::VectorInput& v) { v.Tb = nan; v.braking_adaptive = 0; });
  emit([&](vec::VectorInput& v) { v.tolerance = nan; });
  emit([&](vec::VectorInput& v) { v.dh[0][1] = inf; });
  emit([&](vec::VectorInput& v) { v.clearance[0] = nan; });
  emit([&](vec::VectorInput& v) { v.n_joints = 0; });
  emit([&](vec::VectorInput& v) { v.n_joints = 9; });
  if (base.n_obstacles > 0) {
    emit([&](vec::VectorInput& v) { v.obstacles[0].p[0] = nan; });
    emit([&](vec::VectorInput& v) { v.obstacles[0].r = -inf; });
    emit([&](vec::VectorInput& v) { v.obstacles[0].p[2] = 1e30f; });
  }
}

// docs/numerics.md "Float vs double over the vectors": the double build's delta of the same
// scenario, and the float delta re-checked in double. The re-check runs the double search with
// qd_n scaled by delta_f: its zone at delta = 1 is the zone at delta_f (k(delta) scales with
// delta, eqs. 10-12; T_b(delta) of eq. 14 is T_b(1) of the scaled qd_n), so the double core
// answers delta = 1 exactly when zone(delta_f) is verified collision-free in double. Skipped for
// adaptive braking with a margin (the margin of `dz check` depends on qd_n through T_b).
struct Numerics {
  std::size_t n = 0, ok_both = 0, within = 0, float_above = 0, rechecked = 0, recheck_free = 0, skipped = 0;
  double worst = 0;
  std::string worst_id, failures;
};

void numerics_of(const sim::ScenarioSpec& s, const vec::VectorResult& rf, Numerics& num) {
  ++num.n;
  sim::ScenarioSpec d = s;
  d.scalar = sim::ScalarType::Double;
  const sim::Json rd = sim::run_check(d);
  if (rf.status != 0 || rd["status"].get<std::string>() != "ok") return;
  ++num.ok_both;
  const double df = double(rf.delta), dd = rd["delta"].get<double>();
  const double cells = 2.0 * std::ldexp(1.0, -int(bisection_steps(s.tolerance)));
  const double gap = std::fabs(df - dd);
  if (gap <= cells) ++num.within;
  if (df > dd + cells) ++num.float_above;
  if (gap > num.worst) { num.worst = gap; num.worst_id = s.id.dump(); }
  if (!(df > 0)) return;  // stop: nothing to verify
  if (s.margin.present && s.braking.mode == sim::BrakingSpec::Mode::Adaptive) { ++num.skipped; return; }
  sim::ScenarioSpec c = d;
  for (double& x : c.qd_nominal) x *= df;
  const sim::Json rc = sim::run_check(c);
  ++num.rechecked;
  if (rc["status"].get<std::string>() == "ok" && rc["delta"].get<double>() == 1.0) ++num.recheck_free;
  else num.failures += "  " + s.id.dump() + ": delta_f " + std::to_string(df) + " not verified free in double\n";
}

int run_export(const Args& a) {
  if (!a.has("out")) throw UsageError("vectors export needs --out FILE.dzv");
  Numerics num;
  const bool want_numerics = a.has("numerics");
  std::vector<std::vector<std::uint8_t>> payloads;
  std::uint32_t id = 0;
  std::unique_ptr<vec::VectorInput> first_edge;
  for (const std::string& arg : a.positional) {
    const std::size_t eq = arg.find('=');
    if (eq == std::string::npos || set_names().count(arg.substr(0, eq)) == 0)
      throw UsageError("vectors export: '" + arg + "' is not SET=FILE (SET: paper, property, human, edge, dh, other)");
    const vec::SetTag tag = set_names().at(arg.substr(0, eq));
    const std::string path = arg.substr(eq + 1);
    std::ifstream f(path);
    if (!f) throw sim::InputError(path, "cannot open");
    std::string line;
    std::size_t lineno = 0, n = 0;
    while (std::getline(f, line)) {
      ++lineno;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      sim::ScenarioSpec s = sim::parse_scenario(sim::parse_json_text(line));
      s.scalar = sim::ScalarType::Float;
      s.repeat = 1;
      auto v = std::make_unique<vec::VectorInput>();
      sim::scenario_to_vector(s, id, tag, *v);
      const vec::VectorResult r = sim::host_float_result(*v);
      const std::string diff = sim::compare_with_check(r, sim::run_check(s));
      if (!diff.empty()) {
        std::fprintf(stderr, "dz: error: %s:%zu: vector result differs from dz check in '%s'\n",
                     path.c_str(), lineno, diff.c_str());
        return kExitFailure;
      }
      payloads.push_back(sim::encode_vector_payload(*v, r));
      if (want_numerics) numerics_of(s, r, num);
      if (tag == vec::SetTag::DomainEdge && !first_edge && r.status == 0) first_edge = std::move(v);
      ++id;
      ++n;
    }
    std::printf("vectors export: %s: %zu vectors from %s\n", set_name(tag), n, path.c_str());
  }
  if (a.has("derive-bad")) {
    if (!first_edge) throw UsageError("--derive-bad needs an edge set with a valid (status ok) vector");
    std::size_t n = 0;
    derive_bad(*first_edge, id, payloads, n);
    std::printf("vectors export: edge: %zu derived NaN/Inf/out-of-range vectors\n", n);
  }
  if (want_numerics) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "float vs double over %zu scenarios (%zu ok in both): |delta_f - delta_d| <= 2 bisection cells in "
                  "%zu, largest %.3g (%s), delta_f above delta_d + 2 cells in %zu; float delta re-checked in double: "
                  "%zu of %zu verified collision-free (%zu skipped: adaptive braking with a margin)\n",
                  num.n, num.ok_both, num.within, num.worst, num.worst_id.c_str(), num.float_above,
                  num.recheck_free, num.rechecked, num.skipped);
    std::fputs(buf, stdout);
    std::ofstream(a.get("numerics", "")) << buf << num.failures;
    if (num.recheck_free != num.rechecked) {
      std::fputs(num.failures.c_str(), stderr);
      return kExitFailure;
    }
  }
  const std::vector<std::uint8_t> file = sim::frame_file(vec::kMagicVectors, payloads);
  sim::write_binary_file(a.get("out", ""), file);
  std::printf("vectors export: %zu vectors, %zu bytes -> %s (format v%u)\n", payloads.size(), file.size(),
              a.get("out", "").c_str(), vec::kVectorFormatVersion);
  return kExitOk;
}

int run_host(const Args& a) {
  if (a.positional.size() != 1 || !a.has("out")) throw UsageError("vectors run FILE.dzv --out RESULTS.dzr");
  const Loaded l = load_vectors(a.positional[0]);
  std::vector<std::vector<std::uint8_t>> payloads;
  for (const auto& v : l.in) payloads.push_back(sim::encode_result_payload(sim::host_float_result(*v)));
  sim::write_binary_file(a.get("out", ""), sim::frame_file(vec::kMagicResults, payloads));
  std::printf("vectors run: %zu vectors (host float build) -> %s\n", payloads.size(), a.get("out", "").c_str());
  return kExitOk;
}

std::string field_diff(const vec::VectorResult& a, const vec::VectorResult& b) {
  if (a.status != b.status) return "status";
  if (a.rejected_obstacle != b.rejected_obstacle) return "rejected_obstacle";
  if (!vec::same_bits(a.delta, b.delta)) return "delta";
  if (a.n_links != b.n_links) return "n_links";
  for (std::size_t i = 0; i < kMaxLinks; ++i)
    if (!vec::same_bits(a.per_link_delta[i], b.per_link_delta[i])) return "per_link_delta";
  if (a.limiting_link != b.limiting_link) return "limiting_link";
  if (a.limiting_obstacle != b.limiting_obstacle) return "limiting_obstacle";
  if (a.iterations != b.iterations) return "iterations";
  if (a.support_calls != b.support_calls) return "support_calls";
  if (!vec::same_bits(a.separation, b.separation)) return "separation";
  if (!vec::same_bits(a.margin, b.margin)) return "margin";
  return a.id != b.id ? "id" : "";
}

int run_compare(const Args& a) {
  if (a.positional.size() != 2) throw UsageError("vectors compare FILE.dzv RESULTS.dzr");
  const Loaded l = load_vectors(a.positional[0]);
  const std::vector<vec::VectorResult> got = load_results(a.positional[1]);
  if (got.size() != l.expected.size()) {
    std::fprintf(stderr, "dz: error: %zu vectors but %zu results\n", l.expected.size(), got.size());
    return kExitFailure;
  }
  const long long budget = std::stoll(a.get("human-budget", "480000"));
  std::size_t mismatches = 0;
  std::map<std::string, std::vector<std::pair<std::uint32_t, std::uint32_t>>> instr;  // set -> (instr, id)
  std::vector<std::uint32_t> all;
  std::uint32_t max_stack = 0, worst_human = 0;
  std::string report;
  // docs/wcet.md: the support-call bound of delta_search.hpp converted to instructions with the
  // largest measured instructions per support call (c_max) plus the largest count of a vector
  // without support calls (o_max: validation, FK, refusals).
  double c_max = 0;
  std::uint32_t o_max = 0;
  std::vector<std::uint64_t> call_bound(got.size(), 0);
  for (std::size_t i = 0; i < got.size(); ++i) {
    const vec::VectorInput& v = *l.in[i];
    if (got[i].support_calls == 0) o_max = std::max(o_max, got[i].instructions);
    else c_max = std::max(c_max, double(got[i].instructions) / double(got[i].support_calls));
    bool thick = false;
    for (std::size_t k = 0; k < kMaxLinks; ++k) thick = thick || v.clearance[k] > 0.0f;
    const std::uint64_t L = got[i].n_links, M = v.n_obstacles, B = bisection_steps(v.tolerance);
    const std::uint64_t P = v.method == vec::Method::Exact ? kExactPieces : 1;
    call_bound[i] = L * M * kGjkMaxSupportCallsPerQuery * ((thick ? 1 : 0) + (1 + B) * P + P);
  }
  std::size_t above = 0;
  double worst_ratio = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (got[i].support_calls > call_bound[i] && got[i].support_calls > 0) ++above;
    const double b = double(call_bound[i]) * c_max + o_max;
    worst_ratio = std::max(worst_ratio, double(got[i].instructions) / b);
    if (double(got[i].instructions) > b) ++above;
  }
  for (std::size_t i = 0; i < got.size(); ++i) {
    const std::string d = field_diff(got[i], l.expected[i]);
    if (!d.empty()) {
      if (mismatches < 20)
        std::printf("MISMATCH vector %u (%s): %s\n", l.expected[i].id, set_name(l.in[i]->set), d.c_str());
      ++mismatches;
    }
    const vec::VectorInput& v = *l.in[i];
    std::string key = set_name(v.set);
    if (v.set == vec::SetTag::BenchmarkHuman) {
      const bool capsules = v.n_obstacles == 15 && v.obstacles[0].type == vec::ObstacleType::Capsule;
      key += capsules ? "-15-capsules" : "-triangles";
      if (capsules) worst_human = std::max(worst_human, got[i].instructions);
    }
    instr[key].push_back({got[i].instructions, got[i].id});
    all.push_back(got[i].instructions);
    max_stack = std::max(max_stack, got[i].stack_bytes);
    report += std::to_string(got[i].id) + "," + set_name(v.set) + "," + std::to_string(got[i].instructions) + "," +
              std::to_string(got[i].stack_bytes) + "," + std::to_string(got[i].support_calls) + "," +
              (d.empty() ? "equal" : d) + "\n";
  }
  std::printf("vectors compare: %zu vectors, %zu mismatches (every field bit-identical: %s)\n", got.size(),
              mismatches, mismatches == 0 ? "yes" : "NO");
  std::string summary;
  char buf[256];
  for (auto& kv : instr) {
    auto& xs = kv.second;
    std::sort(xs.begin(), xs.end());
    std::snprintf(buf, sizeof buf, "  %-20s n %5zu  instructions per delta: median %8u  worst %8u (vector %u)\n",
                  kv.first.c_str(), xs.size(), xs[xs.size() / 2].first, xs.back().first, xs.back().second);
    summary += buf;
  }
  std::sort(all.begin(), all.end());
  if (!all.empty()) {
    std::snprintf(buf, sizeof buf, "  %-20s n %5zu  instructions per delta: median %8u  worst %8u\n", "all",
                  all.size(), all[all.size() / 2], all.back());
    summary += buf;
  }
  std::snprintf(buf, sizeof buf, "  stack high-water max %u B; 15-capsule human worst %u instructions (budget %lld)\n",
                max_stack, worst_human, budget);
  summary += buf;
  std::snprintf(buf, sizeof buf,
                "  static bound in instructions = support-call bound x c_max %.1f + o_max %u: worst measured/bound "
                "%.2e, %zu vectors above it\n", c_max, o_max, worst_ratio, above);
  summary += buf;
  std::fputs(summary.c_str(), stdout);
  if (a.has("report")) {
    const std::string dir = a.get("report", "");
    std::ofstream(dir + "/vectors.csv") << "id,set,instructions,stack_bytes,support_calls,parity\n" << report;
    std::ofstream(dir + "/vectors-summary.txt")
        << got.size() << " vectors, " << mismatches << " mismatches\n" << summary;
  }
  if (mismatches != 0 || above != 0) return kExitFailure;
  if (worst_human > budget) {
    std::fprintf(stderr, "dz: error: 15-capsule human needs %u instructions > budget %lld\n", worst_human, budget);
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

int run_vectors(const std::vector<std::string>& argv) {
  if (argv.empty() || argv[0] == "--help") {
    std::fputs(vectors_usage(), argv.empty() ? stderr : stdout);
    return argv.empty() ? kExitUsage : kExitOk;
  }
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  const Args a = parse_args(rest, {"out", "report", "human-budget", "numerics"}, {"derive-bad", "help"});
  if (argv[0] == "export") return run_export(a);
  if (argv[0] == "run") return run_host(a);
  if (argv[0] == "compare") return run_compare(a);
  throw UsageError("unknown vectors subcommand '" + argv[0] + "'");
}

}  // namespace dz::cli
