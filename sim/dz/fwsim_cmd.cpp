// dz fw-sim: the firmware in a deterministic closed loop in virtual time (sim/fwsim/fw_sim.hpp,
// docs/firmware.md "fw-sim"). Writes DIR/fw-sim.cycles.csv, fw-sim.robot.csv (the robot
// emulator's trace), fw-sim.fw.log (dzfw's log lines and summary, also on stdout) and
// fw-sim.robot.log.
#include <cstdio>
#include <filesystem>
#include <string>

#include "sim/dz/commands.hpp"
#include "sim/dzfw/config_file.hpp"
#include "sim/emu/emu_common.hpp"
#include "sim/fwsim/fw_sim.hpp"

#ifndef DZ_MOCAP_DIR
#define DZ_MOCAP_DIR "sim/data/mocap"
#endif

namespace dz::cli {

const char* fwsim_usage() {
  return "usage: dz fw-sim [--out DIR] [--config FILE] [--seconds S] [--latency S] [--lead-in S]\n"
         "                 [--command-lag S]   (SpeedCommands reach the robot S later; default 0)\n"
         "                 [--bvh FILE] [--fault KIND --fault-at S --fault-for S]...\n"
         "  the firmware (dzfw's cycle) with the robot and vision emulators in one process, in\n"
         "  virtual time (deterministic). Output in DIR (default ./dz-fw-sim-out): fw-sim.cycles.csv,\n"
         "  fw-sim.robot.csv, fw-sim.fw.log (also on stdout), fw-sim.robot.log. --config: dzfw's file.\n"
         "  KIND: robot:C or vision:C for a communication fault C (crc, repeat, reorder, loss, delay,\n"
         "  foreign, masquerade, misaddress); ignore-delta, freeze (robot); blind, stale (vision)\n";
}

namespace {
// Splits the --fault options between the two emulators' plans.
void fault_plans(const Args& a, fwsim::FwSimOptions& o) {
  std::vector<std::string> k[2], at[2], len[2];  // [0] robot, [1] vision
  std::vector<std::string> kinds, ats, lens;
  for (const auto& kv : a.options) {
    if (kv.first == "fault") kinds.push_back(kv.second);
    if (kv.first == "fault-at") ats.push_back(kv.second);
    if (kv.first == "fault-for") lens.push_back(kv.second);
  }
  if (kinds.size() != ats.size() || kinds.size() != lens.size())
    throw UsageError("every --fault needs one --fault-at and one --fault-for");
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    std::string kind = kinds[i];
    int side = -1;
    if (kind.rfind("robot:", 0) == 0) { side = 0; kind = kind.substr(6); }
    else if (kind.rfind("vision:", 0) == 0) { side = 1; kind = kind.substr(7); }
    emu::FaultKind fk;
    if (!emu::parse_fault_kind(kind, fk)) throw UsageError("--fault '" + kinds[i] + "' is not a fault");
    if (emu::is_comm_fault(fk) && side < 0)
      throw UsageError("--fault '" + kinds[i] + "': say which link (robot:" + kind + " or vision:" + kind + ")");
    if (!emu::is_comm_fault(fk)) {
      if (side >= 0) throw UsageError("--fault '" + kinds[i] + "': " + kind + " takes no link prefix");
      side = fk == emu::FaultKind::IgnoreDelta || fk == emu::FaultKind::Freeze ? 0 : 1;
    }
    k[side].push_back(kind);
    at[side].push_back(ats[i]);
    len[side].push_back(lens[i]);
  }
  std::string err;
  const auto any = [](emu::FaultKind) { return true; };
  if (!emu::make_fault_plan(k[0], at[0], len[0], any, o.robot_faults, err) ||
      !emu::make_fault_plan(k[1], at[1], len[1], any, o.vision_faults, err))
    throw UsageError(err);
}
std::FILE* open_out(const std::filesystem::path& p) {
  std::FILE* f = std::fopen(p.string().c_str(), "w");
  if (!f) throw UsageError("cannot write '" + p.string() + "'");
  return f;
}
}  // namespace

int run_fwsim(const std::vector<std::string>& argv) {
  const Args a = parse_args(
      argv, {"out", "config", "seconds", "latency", "lead-in", "command-lag", "bvh", "fault", "fault-at", "fault-for"}, {"help"});
  if (a.has("help")) {
    std::fputs(fwsim_usage(), stdout);
    return kExitOk;
  }
  fwsim::FwSimOptions o;
  if (a.has("config")) {
    std::string err;
    if (!fwhost::load_config_file(a.get("config", ""), o.cfg, err)) throw UsageError(err);
  }
  o.seconds = emu::number_option(a, "seconds", 28.0, 0.002, 3600);
  o.latency = emu::number_option(a, "latency", 0.02, 0, 0.2);
  o.lead_in = emu::number_option(a, "lead-in", 0.4, 0, 10);
  o.command_lag = emu::number_option(a, "command-lag", 0, 0, 0.1);
  o.bvh = a.get("bvh", std::string(DZ_MOCAP_DIR) + "/cmu_131_01_start_walk_stop.bvh");
  fault_plans(a, o);
  const std::filesystem::path dir = a.get("out", "dz-fw-sim-out");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UsageError("cannot create '" + dir.string() + "'");
  fwsim::FwSimOutputs out;
  out.cycles_csv = open_out(dir / "fw-sim.cycles.csv");
  out.robot_csv = open_out(dir / "fw-sim.robot.csv");
  out.robot_log = open_out(dir / "fw-sim.robot.log");
  out.fw_log = open_out(dir / "fw-sim.fw.log");
  const fwsim::FwSimSummary s = fwsim::run_fw_sim(o, out);
  for (std::FILE* f : {out.cycles_csv, out.robot_csv, out.robot_log, out.fw_log}) std::fclose(f);
  // stdout: the firmware's log (a copy of fw-sim.fw.log).
  std::FILE* log = std::fopen((dir / "fw-sim.fw.log").string().c_str(), "r");
  if (log) {
    char line[512];
    while (std::fgets(line, sizeof line, log)) std::fputs(line, stdout);
    std::fclose(log);
  }
  return s.violations == 0 && s.raw_exceeded == 0 ? kExitOk : kExitFailure;
}

}  // namespace dz::cli
