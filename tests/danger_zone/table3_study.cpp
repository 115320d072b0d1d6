// Table III printed-figure tool (not a test): table3_study [n_states=100000] [seed=2823]
// [meshes=1]. Prints the per-link mean relative volume error of (a), (b), (c) vs the exact zone.
#include <cstdlib>

#include "comau_study.hpp"

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::atol(argv[1]) : 100000;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 2823u;
  const bool meshes = argc > 3 ? std::atoi(argv[3]) != 0 : true;
  const dzt::Table3 t = dzt::comau_table3(n, seed, meshes);
  dzt::print_table3(t, meshes);
  return t.status_errors == 0 ? 0 : 1;
}
