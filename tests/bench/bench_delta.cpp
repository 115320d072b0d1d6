// Benchmark of the full delta computation (FK + Jacobian + zones + bisection + separation) for
// the Comau Smart SiX against a humanoid of 15 capsules and against the same humanoid
// tessellated into 360 triangles (the paper's Part III human has ~350). States are chosen so that
// most queries scale (0 < delta < 1). Methods: analytic round cone (own GJK, default), sampled
// hull (own GJK), and the paper's pipeline "sampled hull + libccd" through the same bisection.
// Run: build/<dir>/tests/bench/bench_delta --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "tests/bench/delta_fixture.hpp"

namespace {

using namespace dz;
using namespace dz_bench;

template <class S>
void BM_Delta(benchmark::State& state, Pipe p, bool tri) {
  Fixture<S>& f = fixture<S>();
  const ObstacleSet<S>& set = tri ? *f.triangles : *f.capsules;
  std::unique_ptr<PipelineCollider> ccd;
  if constexpr (std::is_same_v<S, double>) ccd = std::make_unique<PipelineCollider>(set);
  std::size_t k = 0, scaled = 0, n = 0;
  double calls = 0;
  for (auto _ : state) {
    const DeltaResult<S> r = run(f, p, set, k, ccd.get());
    benchmark::DoNotOptimize(r.delta);
    scaled += (r.delta > S(0) && r.delta < S(1)) ? 1u : 0u;
    calls += double(r.support_calls);
    ++n;
    k = (k + 1) % kStates;
  }
  state.counters["frac_scaled"] = double(scaled) / double(n);
  state.counters["support_calls"] = calls / double(n);
}

// Per-query distribution and the speed ratios, measured in the same run on the same states.
template <class S>
void BM_Ratio(benchmark::State& state, bool tri) {
  Fixture<S>& f = fixture<S>();
  const ObstacleSet<S>& set = tri ? *f.triangles : *f.capsules;
  PipelineCollider ccd(set);
  std::vector<double> ta, tg, tc, tf, ts, tl;
  for (auto _ : state) {
    for (std::size_t k = 0; k < kStates; ++k) {
      for (Pipe p : {Pipe::Analytic, Pipe::AnalyticGjk, Pipe::AnalyticCold, Pipe::AnalyticCfShared,
                     Pipe::Sampled, Pipe::Libccd}) {
        const auto t0 = std::chrono::steady_clock::now();
        const DeltaResult<S> r = run(f, p, set, k, &ccd);
        const auto t1 = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(r.delta);
        const double us = std::chrono::duration<double, std::micro>(t1 - t0).count();
        (p == Pipe::Analytic           ? ta
         : p == Pipe::AnalyticGjk      ? tg
         : p == Pipe::AnalyticCold     ? tc
         : p == Pipe::AnalyticCfShared ? tf
         : p == Pipe::Sampled          ? ts
                                       : tl)
            .push_back(us);
      }
    }
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  auto p99 = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[(v.size() * 99) / 100];
  };
  const double ma = median(ta), ms = median(ts), ml = median(tl);
  state.counters["analytic_median_us"] = ma;
  state.counters["analytic_p99_us"] = p99(ta);
  const double mg = median(tg);
  state.counters["gjk_median_us"] = mg;  // the GJK narrow phase (the default before issue 12)
  state.counters["ratio_gjk_over_analytic"] = mg / ma;
  state.counters["ratio_libccd_over_gjk"] = ml / mg;
  const double mc = median(tc);
  state.counters["cold_median_us"] = mc;  // default before the warm start (AnalyticCold)
  state.counters["ratio_cold_over_analytic"] = mc / ma;
  state.counters["sampled_median_us"] = ms;
  state.counters["libccd_median_us"] = ml;
  state.counters["ratio_sampled_over_analytic"] = ms / ma;
  state.counters["ratio_libccd_over_analytic"] = ml / ma;
  const double mf = median(tf);
  state.counters["fast_median_us"] = mf;  // analytic + closed-form narrow phase + shared bound
  state.counters["fast_p99_us"] = p99(tf);
  state.counters["ratio_libccd_over_fast"] = ml / mf;
}

void BM_Capsules_Analytic(benchmark::State& s) { BM_Delta<double>(s, Pipe::Analytic, false); }
void BM_Capsules_AnalyticGjk(benchmark::State& s) { BM_Delta<double>(s, Pipe::AnalyticGjk, false); }
void BM_Capsules_AnalyticGjkFloat(benchmark::State& s) { BM_Delta<float>(s, Pipe::AnalyticGjk, false); }
void BM_Capsules_AnalyticCold(benchmark::State& s) { BM_Delta<double>(s, Pipe::AnalyticCold, false); }
void BM_Capsules_AnalyticNoSeparation(benchmark::State& s) { BM_Delta<double>(s, Pipe::AnalyticNoSep, false); }
void BM_Capsules_AnalyticColdFloat(benchmark::State& s) { BM_Delta<float>(s, Pipe::AnalyticCold, false); }
void BM_Triangles_AnalyticCold(benchmark::State& s) { BM_Delta<double>(s, Pipe::AnalyticCold, true); }
void BM_Capsules_AnalyticShared(benchmark::State& s) { BM_Delta<double>(s, Pipe::AnalyticShared, false); }
void BM_Capsules_AnalyticClosedForm(benchmark::State& s) { BM_Delta<double>(s, Pipe::AnalyticCf, false); }
void BM_Capsules_AnalyticClosedFormShared(benchmark::State& s) { BM_Delta<double>(s, Pipe::AnalyticCfShared, false); }
void BM_Capsules_AnalyticClosedFormSharedFloat(benchmark::State& s) { BM_Delta<float>(s, Pipe::AnalyticCfShared, false); }
void BM_Capsules_AnalyticFloat(benchmark::State& s) { BM_Delta<float>(s, Pipe::Analytic, false); }
void BM_Capsules_Sampled(benchmark::State& s) { BM_Delta<double>(s, Pipe::Sampled, false); }
void BM_Capsules_Exact(benchmark::State& s) { BM_Delta<double>(s, Pipe::Exact, false); }
void BM_Capsules_SampledLibccd(benchmark::State& s) { BM_Delta<double>(s, Pipe::Libccd, false); }
void BM_Triangles_Analytic(benchmark::State& s) { BM_Delta<double>(s, Pipe::Analytic, true); }
void BM_Triangles_AnalyticShared(benchmark::State& s) { BM_Delta<double>(s, Pipe::AnalyticShared, true); }
void BM_Triangles_Sampled(benchmark::State& s) { BM_Delta<double>(s, Pipe::Sampled, true); }
void BM_Triangles_SampledLibccd(benchmark::State& s) { BM_Delta<double>(s, Pipe::Libccd, true); }
void BM_Capsules_Ratio(benchmark::State& s) { BM_Ratio<double>(s, false); }
void BM_Triangles_Ratio(benchmark::State& s) { BM_Ratio<double>(s, true); }

BENCHMARK(BM_Capsules_Analytic);
BENCHMARK(BM_Capsules_AnalyticGjk);
BENCHMARK(BM_Capsules_AnalyticGjkFloat);
BENCHMARK(BM_Capsules_AnalyticCold);
BENCHMARK(BM_Capsules_AnalyticNoSeparation);
BENCHMARK(BM_Capsules_AnalyticShared);
BENCHMARK(BM_Capsules_AnalyticClosedForm);
BENCHMARK(BM_Capsules_AnalyticClosedFormShared);
BENCHMARK(BM_Capsules_AnalyticClosedFormSharedFloat);
BENCHMARK(BM_Capsules_AnalyticFloat);
BENCHMARK(BM_Capsules_AnalyticColdFloat);
BENCHMARK(BM_Capsules_Sampled);
BENCHMARK(BM_Capsules_Exact);
BENCHMARK(BM_Capsules_SampledLibccd);
BENCHMARK(BM_Triangles_Analytic);
BENCHMARK(BM_Triangles_AnalyticCold);
BENCHMARK(BM_Triangles_AnalyticShared);
BENCHMARK(BM_Triangles_Sampled);
BENCHMARK(BM_Triangles_SampledLibccd);
BENCHMARK(BM_Capsules_Ratio)->Iterations(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Triangles_Ratio)->Iterations(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
