#include <cstdio>

#include "sim/dz/commands.hpp"

namespace dz::cli {

const char* check_usage() { return "usage: dz check SCENARIO.json | dz check --batch\n"; }

int run_check(const std::vector<std::string>&) {
  std::fputs("dz: error: check is not implemented yet\n", stderr);
  return kExitFailure;
}

}  // namespace dz::cli
