// `dz`: host CLI over the certified core (docs/cli.md). Nothing escapes main: every exception
// becomes one line "dz: error: ..." on stderr and a non-zero exit status.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "sim/dz/commands.hpp"
#include "sim/lib/json_fields.hpp"

namespace {

const char* kUsage =
    "usage: dz <command> [options]\n"
    "\n"
    "commands:\n"
    "  zone STATE.json --out DIR [--repr analytic|sampled|exact] [--format ply|obj]\n"
    "        write each link's danger-zone mesh (DIR/link_<i>.<ext>) and DIR/zones.<ext>\n"
    "  check SCENARIO.json | check --batch\n"
    "        compute the scaling factor delta for a scenario (JSON out; --batch: JSON Lines)\n"
    "  demo [--out DIR]\n"
    "        the main job: closed-loop human-robot demo with the safety core (./dz-demo-out)\n"
    "  sim <study> --out DIR [--runs N --seed S --jobs N --shard i/N --only K] | sim merge DIR...\n"
    "        the paper's simulation studies as campaigns (dz sim --help, docs/sim-output.md)\n"
    "\n"
    "  dz --help, dz <command> --help   show help\n"
    "\n"
    "exit status: 0 ok, 1 internal failure, 2 usage or input error\n"
    "formats: docs/state-format.md, docs/scenario-format.md, docs/cli.md\n";

int dispatch(const std::vector<std::string>& args) {
  if (args.empty()) {
    std::fputs(kUsage, stderr);
    return dz::cli::kExitUsage;
  }
  const std::string& cmd = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    std::fputs(kUsage, stdout);
    return dz::cli::kExitOk;
  }
  if (cmd == "zone") return dz::cli::run_zone(rest);
  if (cmd == "check") return dz::cli::run_check(rest);
  if (cmd == "vectors") return dz::cli::run_vectors(rest);
  if (cmd == "demo") return dz::cli::run_demo(rest);
  if (cmd == "sim") return dz::cli::run_sim(rest);
  if (cmd == "robot-emu") return dz::cli::run_robot_emu(rest);
  if (cmd == "vision-emu") return dz::cli::run_vision_emu(rest);
  if (cmd == "fw-sim") return dz::cli::run_fwsim(rest);
  std::fprintf(stderr, "dz: error: unknown command '%s' (see dz --help)\n", cmd.c_str());
  return dz::cli::kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::vector<std::string> args;
    for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
    const int rc = dispatch(args);
    std::fflush(stdout);
    return rc;
  } catch (const dz::cli::UsageError& e) {
    std::fprintf(stderr, "dz: error: %s (see dz --help)\n", e.what());
    return dz::cli::kExitUsage;
  } catch (const dz::sim::InputError& e) {
    std::fprintf(stderr, "dz: error: %s\n", e.what());
    return dz::cli::kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dz: error: %s\n", e.what());
    return dz::cli::kExitFailure;
  } catch (...) {
    std::fputs("dz: error: unknown internal failure\n", stderr);
    return dz::cli::kExitFailure;
  }
}
