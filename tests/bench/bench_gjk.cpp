// Collision-query benchmark after the paper's Table II: 1000 random scenarios, each a random
// danger zone (random position / orientation) and a random convex obstacle in its vicinity,
// placed so that about 50 % collide. All channels run on the same query sets (fixed seed) in
// one run, and the ratios to libccd are printed at the end.
//   own GJK (double, gjk_intersect): analytic DZ vs capsule, analytic DZ vs 100-vertex polytope,
//   sampled DZ (SampledHull200 / SampledHull435) vs 100-vertex polytope; float variant of the
//   analytic case; libccd 2.1 GJK and MPR on the same pairs (through sim/lib/ccd_adapter).
// Also: the same polytopes with a precomputed hull topology (HullPolytope, climbing support),
// both channels, and the cost of building one topology.
// Run: build/<dir>/tests/bench/bench_gjk   (Release; see docs/performance.md)
//      bench_gjk --hot N ...    the queries cycle through the first N scenarios (hot caches)
//      bench_gjk --count CASE   under callgrind: own-poly | own-hull | ccd-poly | ccd-hull, the
//                               1000 queries once each (deterministic instructions per query)
#include <benchmark/benchmark.h>
#include <valgrind/callgrind.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "safety/danger_zone/danger_zone.hpp"
#include "safety/danger_zone/sampled_hull.hpp"
#include "safety/geometry/shapes.hpp"
#include "safety/geometry/hull_polytope.hpp"
#include "safety/gjk/gjk.hpp"
#if DZ_BENCH_LIBCCD
#include "sim/lib/ccd_adapter.hpp"
#endif

namespace {

using V = dz::Vec3<double>;
using Poly = dz::ConvexPolytope<double>;
constexpr std::size_t kScenarios = 1000;
// Queries cycle through the first n_hot scenarios (default: all 1000, cold caches). `--hot N`
// cycles through N of them, so that their data stays in cache (the firmware's case: the same
// obstacles every cycle).
std::size_t n_hot = kScenarios;
constexpr std::size_t kObstacleVertices = 100;

struct Scenario {
  dz::DangerZone<double> z;
  Poly poly;            // ~100-vertex convex obstacle
  dz::Capsule<double> cap;
};

struct QuerySet {
  std::vector<Scenario> s;
  std::vector<dz::SampledHull200<double>> h200;
  std::vector<dz::SampledHull435<double>> h435;
  std::vector<dz::DangerZone<float>> zf;
  std::vector<dz::ConvexPolytope<float>> pf;
  std::vector<dz::HullPolytope<double>> hull;  // the same polytopes with their hull topology
};

V unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const double x = n(rng);  // one statement each: argument order is unspecified
  const double y = n(rng);
  const double z = n(rng);
  return V(x, y, z).normalized();
}

// Move `shape` along u until it just touches the zone (bisection on the offset, own GJK in
// double), then scale the offset by U(0.9, 1.1): about half of the pairs collide.
template <class T>
double place(const dz::DangerZone<double>& z, T& shape, const V& u, std::mt19937& rng,
             void (*shift)(T&, const V&)) {
  double lo = 0.0, hi = 5.0;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    T t = shape;
    shift(t, mid * u);
    (dz::gjk_intersect<double>(z, t).collides() ? lo : hi) = mid;
  }
  const double off = hi * std::uniform_real_distribution<double>(0.9, 1.1)(rng);
  shift(shape, off * u);
  return off;
}

void shift_poly(Poly& p, const V& d) {
  for (std::size_t i = 0; i < p.n; ++i) p.v[i] += d;
}
void shift_cap(dz::Capsule<double>& c, const V& d) {
  c.a += d;
  c.b += d;
}

const QuerySet& queries() {
  static const QuerySet q = [] {
    QuerySet out;
    std::mt19937 rng(20240613u);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (std::size_t k = 0; k < kScenarios; ++k) {
      Scenario s;
      auto uni3 = [&] {
        const double x = u01(rng);
        const double y = u01(rng);
        const double z = u01(rng);
        return V(x, y, z);
      };
      const V oa = (uni3() - V(0.5, 0.5, 0.5)) * 2.0;
      s.z.o_a = oa;
      const V axis = unit(rng);
      s.z.o_b = oa + axis * (0.2 + 0.5 * u01(rng));
      s.z.R_a = 0.02 + 0.2 * u01(rng);
      s.z.R_b = 0.02 + 0.2 * u01(rng);
      // Obstacle: 100 points on a random ellipsoid (all extreme), random orientation.
      const V ax = unit(rng), ay = ax.unitOrthogonal(), az = ax.cross(ay);
      const V ext = V(0.05, 0.05, 0.05) + 0.2 * uni3();
      const V c0 = s.z.center();
      for (std::size_t i = 0; i < kObstacleVertices; ++i) {
        const V e = unit(rng);
        (void)s.poly.push(c0 + ext.x() * e.x() * ax + ext.y() * e.y() * ay + ext.z() * e.z() * az);
      }
      place(s.z, s.poly, unit(rng), rng, &shift_poly);
      s.cap.a = c0;
      const V cap_axis = unit(rng);
      s.cap.b = c0 + cap_axis * (0.1 + 0.3 * u01(rng));
      s.cap.r = 0.03 + 0.1 * u01(rng);
      place(s.z, s.cap, unit(rng), rng, &shift_cap);
      out.s.push_back(s);
      out.h200.emplace_back();
      out.h435.emplace_back();
      if (out.h200.back().build(s.z) != dz::Status::Ok || out.h435.back().build(s.z) != dz::Status::Ok)
        std::abort();
      dz::DangerZone<float> zf;
      zf.o_a = s.z.o_a.cast<float>();
      zf.o_b = s.z.o_b.cast<float>();
      zf.R_a = static_cast<float>(s.z.R_a);
      zf.R_b = static_cast<float>(s.z.R_b);
      out.zf.push_back(zf);
      dz::ConvexPolytope<float> pf;
      for (std::size_t i = 0; i < s.poly.n; ++i) (void)pf.push(s.poly.v[i].cast<float>());
      out.pf.push_back(pf);
      static dz::HullBuildWorkspace<dz::kMaxPolytopeVertices> ws;
      out.hull.emplace_back();
      if (out.hull.back().build(s.poly, ws) != dz::Status::Ok) std::abort();
    }
    return out;
  }();
  return q;
}

// One query per benchmark iteration, cycling through the set; counters: collision fraction and
// support calls per query (the deterministic work counter).
template <class F>
void run(benchmark::State& state, F query) {
  const QuerySet& q = queries();
  std::size_t i = 0, hits = 0, calls = 0, n = 0;
  for (auto _ : state) {
    const auto r = query(q, i);
    benchmark::DoNotOptimize(r.first);
    hits += r.first ? 1u : 0u;
    calls += r.second;
    ++n;
    i = (i + 1 >= n_hot) ? 0 : i + 1;
  }
  state.counters["collide"] = double(hits) / double(n);
  state.counters["supp/q"] = double(calls) / double(n);
}

using R = std::pair<bool, std::size_t>;
template <class G>
R own(const G& g) {
  return {g.collides(), g.support_calls};
}

void BM_Own_AnalyticDZ_vs_Capsule(benchmark::State& st) {
  run(st, [](const QuerySet& q, std::size_t i) { return own(dz::gjk_intersect<double>(q.s[i].z, q.s[i].cap)); });
}
void BM_Own_AnalyticDZ_vs_Poly100(benchmark::State& st) {
  run(st, [](const QuerySet& q, std::size_t i) { return own(dz::gjk_intersect<double>(q.s[i].z, q.s[i].poly)); });
}
void BM_Own_AnalyticDZ_vs_Poly100_float(benchmark::State& st) {
  run(st, [](const QuerySet& q, std::size_t i) { return own(dz::gjk_intersect<float>(q.zf[i], q.pf[i])); });
}
void BM_Own_AnalyticDZ_vs_Poly100_distance(benchmark::State& st) {
  run(st, [](const QuerySet& q, std::size_t i) { return own(dz::gjk_distance<double>(q.s[i].z, q.s[i].poly)); });
}
void BM_Own_AnalyticDZ_vs_Hull100(benchmark::State& st) {
  run(st, [](const QuerySet& q, std::size_t i) { return own(dz::gjk_intersect<double>(q.s[i].z, q.hull[i])); });
}
// Cost of the precomputed topology: one build per polytope (outside the query timings above).
void BM_HullTopology_Build100(benchmark::State& st) {
  const QuerySet& q = queries();
  static dz::HullBuildWorkspace<dz::kMaxPolytopeVertices> ws;
  static dz::HullPolytope<double> h;
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(h.build(q.s[i].poly, ws));
    i = (i + 1 >= n_hot) ? 0 : i + 1;
  }
}
void BM_Own_Sampled200_vs_Poly100(benchmark::State& st) {
  run(st, [](const QuerySet& q, std::size_t i) { return own(dz::gjk_intersect<double>(q.h200[i], q.s[i].poly)); });
}
void BM_Own_Sampled435_vs_Poly100(benchmark::State& st) {
  run(st, [](const QuerySet& q, std::size_t i) { return own(dz::gjk_intersect<double>(q.h435[i], q.s[i].poly)); });
}
BENCHMARK(BM_Own_AnalyticDZ_vs_Capsule);
BENCHMARK(BM_Own_AnalyticDZ_vs_Poly100);
BENCHMARK(BM_Own_AnalyticDZ_vs_Poly100_float);
BENCHMARK(BM_Own_AnalyticDZ_vs_Poly100_distance);
BENCHMARK(BM_Own_AnalyticDZ_vs_Hull100);
BENCHMARK(BM_HullTopology_Build100);
BENCHMARK(BM_Own_Sampled200_vs_Poly100);
BENCHMARK(BM_Own_Sampled435_vs_Poly100);

#if DZ_BENCH_LIBCCD
template <class C>
R ccd(const C& c) {
  return {c.collides, c.support_calls};
}
void BM_CcdGjk_AnalyticDZ_vs_Capsule(benchmark::State& st) {
  run(st, [](const QuerySet& q, std::size_t i) { return ccd(dz::sim::ccd_intersect_gjk(q.s[i].z, q.s[i].cap)); });
}
void BM_CcdMpr_AnalyticDZ_vs_Capsule(benchmark::State& st) {
  run(st, [](const QuerySet& q, std::size_t i) { return ccd(dz::sim::ccd_intersect_mpr(q.s[i].z, q.s[i].cap)); });
}
void BM_CcdGjk_AnalyticDZ_vs_Poly100(benchmark::State& st) {
  run(st, [](const QuerySet& q, std::size_t i) { return ccd(dz::sim::ccd_intersect_gjk(q.s[i].z, q.s[i].poly)); });
}
void BM_CcdMpr_AnalyticDZ_vs_Poly100(benchmark::State& st) {
  run(st, [](const QuerySet& q, std::size_t i) { return ccd(dz::sim::ccd_intersect_mpr(q.s[i].z, q.s[i].poly)); });
}
void BM_CcdGjk_AnalyticDZ_vs_Hull100(benchmark::State& st) {
  run(st, [](const QuerySet& q, std::size_t i) { return ccd(dz::sim::ccd_intersect_gjk(q.s[i].z, q.hull[i])); });
}
void BM_CcdMpr_AnalyticDZ_vs_Hull100(benchmark::State& st) {
  run(st, [](const QuerySet& q, std::size_t i) { return ccd(dz::sim::ccd_intersect_mpr(q.s[i].z, q.hull[i])); });
}
void BM_CcdGjk_Sampled200_vs_Poly100(benchmark::State& st) {
  run(st, [](const QuerySet& q, std::size_t i) { return ccd(dz::sim::ccd_intersect_gjk(q.h200[i], q.s[i].poly)); });
}
void BM_CcdMpr_Sampled200_vs_Poly100(benchmark::State& st) {
  run(st, [](const QuerySet& q, std::size_t i) { return ccd(dz::sim::ccd_intersect_mpr(q.h200[i], q.s[i].poly)); });
}
void BM_CcdGjk_Sampled435_vs_Poly100(benchmark::State& st) {
  run(st, [](const QuerySet& q, std::size_t i) { return ccd(dz::sim::ccd_intersect_gjk(q.h435[i], q.s[i].poly)); });
}
void BM_CcdMpr_Sampled435_vs_Poly100(benchmark::State& st) {
  run(st, [](const QuerySet& q, std::size_t i) { return ccd(dz::sim::ccd_intersect_mpr(q.h435[i], q.s[i].poly)); });
}
BENCHMARK(BM_CcdGjk_AnalyticDZ_vs_Capsule);
BENCHMARK(BM_CcdMpr_AnalyticDZ_vs_Capsule);
BENCHMARK(BM_CcdGjk_AnalyticDZ_vs_Poly100);
BENCHMARK(BM_CcdMpr_AnalyticDZ_vs_Poly100);
BENCHMARK(BM_CcdGjk_AnalyticDZ_vs_Hull100);
BENCHMARK(BM_CcdMpr_AnalyticDZ_vs_Hull100);
BENCHMARK(BM_CcdGjk_Sampled200_vs_Poly100);
BENCHMARK(BM_CcdMpr_Sampled200_vs_Poly100);
BENCHMARK(BM_CcdGjk_Sampled435_vs_Poly100);
BENCHMARK(BM_CcdMpr_Sampled435_vs_Poly100);
#endif

// Console reporter that also remembers ns/query per benchmark to print the ratios.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    // CPU time per query (ns; robust on a shared machine); the median when repetitions ran.
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Iteration && r.iterations > 0) ns_[r.run_name.str()] = r.GetAdjustedCPUTime();
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median")
        ns_[r.run_name.str()] = r.GetAdjustedCPUTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void ratios() const {
    static const char* const kCases[] = {"AnalyticDZ_vs_Capsule", "AnalyticDZ_vs_Poly100",
                                         "AnalyticDZ_vs_Hull100", "Sampled200_vs_Poly100",
                                         "Sampled435_vs_Poly100"};
    std::printf("\nRatio own GJK / libccd, CPU time per query on the same queries (same run; < 1 = own faster):\n");
    for (const char* c : kCases) {
      const auto own = ns_.find(std::string("BM_Own_") + c);
      const auto g = ns_.find(std::string("BM_CcdGjk_") + c);
      const auto m = ns_.find(std::string("BM_CcdMpr_") + c);
      if (own == ns_.end() || g == ns_.end() || m == ns_.end()) continue;
      std::printf("  %-24s own %8.1f ns  libccd GJK %8.1f ns (ratio %.3f)  libccd MPR %8.1f ns (ratio %.3f)\n",
                  c, own->second, g->second, own->second / g->second, m->second, own->second / m->second);
    }
  }

 private:
  std::map<std::string, double> ns_;
};

}  // namespace

// `bench_gjk --count CASE` under `valgrind --tool=callgrind --collect-atstart=no`: every one of
// the 1000 queries once, and nothing else, is counted (deterministic instructions per query).
static int count(const std::string& c) {
  const QuerySet& q = queries();
  const int k = c == "own-poly" ? 0 : c == "own-hull" ? 1 : c == "ccd-poly" ? 2 : c == "ccd-hull" ? 3 : -1;
  if (k < 0 || (k >= 2 && !DZ_BENCH_LIBCCD)) return 2;
  std::size_t hits = 0;
  CALLGRIND_TOGGLE_COLLECT;
  for (std::size_t i = 0; i < kScenarios; ++i) {
    bool hit = false;
    switch (k) {
      case 0: hit = dz::gjk_intersect<double>(q.s[i].z, q.s[i].poly).collides(); break;
      case 1: hit = dz::gjk_intersect<double>(q.s[i].z, q.hull[i]).collides(); break;
#if DZ_BENCH_LIBCCD
      case 2: hit = dz::sim::ccd_intersect_gjk(q.s[i].z, q.s[i].poly).collides; break;
      case 3: hit = dz::sim::ccd_intersect_gjk(q.s[i].z, q.hull[i]).collides; break;
#endif
      default: break;
    }
    hits += hit ? 1u : 0u;
  }
  CALLGRIND_TOGGLE_COLLECT;
  std::printf("queries %zu collide %zu\n", kScenarios, hits);
  return 0;
}

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--count") return count(argv[2]);
  for (int i = 1; i + 1 < argc; ++i) {  // `--hot N` anywhere: taken out before the library sees it
    if (std::string(argv[i]) != "--hot") continue;
    char* end = nullptr;
    n_hot = std::strtoul(argv[i + 1], &end, 10);
    if (*end != '\0' || n_hot < 1 || n_hot > kScenarios) return 2;
    for (int j = i; j + 2 < argc; ++j) argv[j] = argv[j + 2];
    argc -= 2;
    break;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  (void)queries();  // build the query sets outside the timed region
  RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  rep.ratios();
  benchmark::Shutdown();
  return 0;
}
