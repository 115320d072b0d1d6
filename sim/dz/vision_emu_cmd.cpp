// dz vision-emu: the perception model (sim/perception) speaking the vision link (docs/firmware.md
// "Emulators"): the CMU walk-in of `dz demo` captured at 30 Hz, delivered 20 ms after capture, as
// HumanFrame PDUs of the body capsules, in the scenario time the robot emulator's referee uses.
#include <cmath>
#include <cstdio>

#include "sim/dz/commands.hpp"
#include "sim/emu/emu_common.hpp"
#include "sim/emu/link_io.hpp"
#include "sim/emu/vision_model.hpp"

namespace dz::cli {

const char* vision_emu_usage() {
  return "usage: dz vision-emu --link SPEC [--max-seconds S] [--epoch-us T] [--cell N] [--bvh FILE]\n"
         "                     [--latency S] [--fault KIND --fault-at S --fault-for S]...\n"
         "  vision emulator on the vision link (udp:L>P); KIND: crc, repeat, reorder, loss, delay,\n"
         "  foreign, masquerade, misaddress, blind, stale\n";
}

int run_vision_emu(const std::vector<std::string>& argv) {
  std::vector<std::string> valued = emu::common_valued();
  valued.push_back("link");
  valued.push_back("latency");
  const Args a = parse_args(argv, valued, {"help"});
  if (a.has("help")) {
    std::fputs(vision_emu_usage(), stdout);
    return kExitOk;
  }
  emu::EmuCommon c;
  emu::parse_common(a, c, [](emu::FaultKind k) {
    return emu::is_comm_fault(k) || k == emu::FaultKind::Blind || k == emu::FaultKind::Stale;
  });
  if (!a.has("link")) throw UsageError("--link SPEC is required");
  const double latency = emu::number_option(a, "latency", 0.02, 0, 0.2);
  emu::PduLink link;
  std::string err;
  if (!link.open(a.get("link", ""), err)) throw UsageError(err);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const sim::DemoScenario d = emu::load_scenario(c);
  const std::uint64_t start = emu::mono_us();
  emu::VisionEmu vision(d, c.faults, c.cell, start, latency, link);
  emu::install_stop_handlers();
  std::printf("vision-emu: start link=%s epoch_us=%llu faults=%zu\n", a.get("link", "").c_str(),
              static_cast<unsigned long long>(c.epoch_us), c.faults.windows.size());
  std::uint64_t deadline = start;
  const emu::FaultWindow* last_fault = nullptr;
  const std::uint64_t end = c.max_seconds > 0 ? start + static_cast<std::uint64_t>(c.max_seconds * 1e6) : 0;
  while (!emu::g_emu_stop) {
    const std::uint64_t now = emu::mono_us();
    if (end != 0 && now >= end) break;
    const double t = (double(now) - double(c.epoch_us)) * 1e-6;
    emu::log_fault_edges(c.faults, t, last_fault);
    if (!vision.period(t, now)) {
      std::fprintf(stderr, "vision-emu: a capsule is not representable on the wire\n");
      return kExitFailure;
    }
    emu::wait_next_period(deadline, 2000);
  }
  std::printf("vision-emu: summary frames=%llu sent=%llu altered=%llu\n",
              static_cast<unsigned long long>(vision.frames()),
              static_cast<unsigned long long>(vision.sender().sent()),
              static_cast<unsigned long long>(vision.sender().altered()));
  return kExitOk;
}

}  // namespace dz::cli
