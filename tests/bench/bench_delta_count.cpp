// Deterministic work of the delta-search: run under callgrind, it counts the x86-64 instructions
// of the queries only (collection is toggled on around the query loop, fixture set-up excluded).
//   valgrind --tool=callgrind --collect-atstart=no --callgrind-out-file=OUT
//            build/host-release/tests/bench/bench_delta_count CONFIG [capsules|triangles] [float]
// CONFIG: default | gjk | cold | nosep | shared | closedform | fast | sampled | exact | libccd.
// Prints: queries, mean support calls, mean iterations, fraction scaled, sum of delta (a
// checksum that the configurations compute the same answers). Instructions per query = the Ir
// total of OUT / queries (toolchain/regen-docs.sh perf-instructions does the division).
#include <valgrind/callgrind.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "tests/bench/delta_fixture.hpp"

namespace {

using namespace dz;
using namespace dz_bench;

bool parse(const char* s, Pipe& p) {
  const struct {
    const char* name;
    Pipe pipe;
  } kNames[] = {{"default", Pipe::Analytic},      {"gjk", Pipe::AnalyticGjk},
                {"cold", Pipe::AnalyticCold},
                {"nosep", Pipe::AnalyticNoSep},   {"shared", Pipe::AnalyticShared},
                {"closedform", Pipe::AnalyticCf}, {"fast", Pipe::AnalyticCfShared},
                {"sampled", Pipe::Sampled},       {"exact", Pipe::Exact},
                {"libccd", Pipe::Libccd}};
  for (const auto& n : kNames)
    if (std::strcmp(s, n.name) == 0) {
      p = n.pipe;
      return true;
    }
  return false;
}

template <class S>
int count(Pipe p, bool tri) {
  Fixture<S>& f = fixture<S>();
  const ObstacleSet<S>& set = tri ? *f.triangles : *f.capsules;
  std::unique_ptr<PipelineCollider> ccd;
  if constexpr (std::is_same_v<S, double>) ccd = std::make_unique<PipelineCollider>(set);
  if (p == Pipe::Libccd && !ccd) {
    std::fprintf(stderr, "libccd pipeline: double only\n");
    return 2;
  }
  double calls = 0, iters = 0, cert = 0, sum = 0;
  std::size_t scaled = 0;
  CALLGRIND_TOGGLE_COLLECT;
  for (std::size_t k = 0; k < kStates; ++k) {  // the queries, and nothing else, are counted
    const DeltaResult<S> r = run(f, p, set, k, ccd.get());
    calls += double(r.support_calls);
    iters += double(r.iterations);
    cert += double(r.certified_steps);
    sum += double(r.delta);
    scaled += (r.delta > S(0) && r.delta < S(1)) ? 1u : 0u;
  }
  CALLGRIND_TOGGLE_COLLECT;
  std::printf(
      "queries %zu support_calls %.2f iterations %.2f certified_steps %.2f frac_scaled %.3f "
      "delta_sum %.9g\n",
      kStates, calls / double(kStates), iters / double(kStates), cert / double(kStates),
              double(scaled) / double(kStates), sum);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Pipe p = Pipe::Analytic;
  if (argc < 2 || !parse(argv[1], p)) {
    std::fprintf(stderr, "usage: %s CONFIG [capsules|triangles] [float]\n", argv[0]);
    return 2;
  }
  const bool tri = argc > 2 && std::string(argv[2]) == "triangles";
  const bool flt = argc > 3 && std::string(argv[3]) == "float";
  return flt ? count<float>(p, tri) : count<double>(p, tri);
}
