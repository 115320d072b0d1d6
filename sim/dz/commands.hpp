// Subcommands of the `dz` host CLI (docs/cli.md). Each returns the process exit status:
// 0 success, 1 internal failure, 2 usage or input error (one line on stderr naming the field).
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace dz::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

// A command-line usage error (exit status 2).
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& what) : std::runtime_error(what) {}
};

// Splits "--key=value" / "--key value" options from positionals. `flags` take no value.
struct Args {
  std::vector<std::string> positional;
  std::vector<std::pair<std::string, std::string>> options;  // key without dashes
  bool has(const std::string& key) const;
  // Value of the last occurrence, or `fallback`.
  std::string get(const std::string& key, const std::string& fallback) const;
};
Args parse_args(const std::vector<std::string>& argv, const std::vector<std::string>& valued,
                const std::vector<std::string>& flags);

const char* zone_usage();
const char* check_usage();
int run_zone(const std::vector<std::string>& argv);
int run_check(const std::vector<std::string>& argv);
const char* vectors_usage();
int run_vectors(const std::vector<std::string>& argv);
const char* demo_usage();
int run_demo(const std::vector<std::string>& argv);
// dz sim <study> | dz sim merge (sim_cmd.cpp, docs/sim-output.md)
const char* sim_usage();
int run_sim(const std::vector<std::string>& argv);
// dz robot-emu / dz vision-emu (robot_emu_cmd.cpp, vision_emu_cmd.cpp, docs/firmware.md)
const char* robot_emu_usage();
int run_robot_emu(const std::vector<std::string>& argv);
const char* vision_emu_usage();
int run_vision_emu(const std::vector<std::string>& argv);
// dz fw-sim (fwsim_cmd.cpp, docs/firmware.md "fw-sim")
const char* fwsim_usage();
int run_fwsim(const std::vector<std::string>& argv);

}  // namespace dz::cli
