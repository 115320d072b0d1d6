// dz vision-emu: the perception model (sim/perception) speaking the vision link (docs/firmware.md
// "Emulators"): the CMU walk-in of `dz demo` captured at 30 Hz, delivered 20 ms after capture, as
// HumanFrame PDUs of the body capsules, in the scenario time the robot emulator's referee uses.
#include <cmath>
#include <cstdio>

#include "firmware/black_channel/receiver.hpp"
#include "firmware/protocol/human_frame.hpp"
#include "firmware/protocol/quantize.hpp"
#include "sim/dz/commands.hpp"
#include "sim/emu/emu_common.hpp"
#include "sim/perception/perception.hpp"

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
  const double latency = std::strtod(a.get("latency", "0.02").c_str(), nullptr);
  if (!(latency >= 0 && latency <= 0.2)) throw UsageError("--latency: seconds in [0, 0.2]");
  emu::PduLink link;
  std::string err;
  if (!link.open(a.get("link", ""), err)) throw UsageError(err);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const sim::DemoScenario d = emu::load_scenario(c);
  sim::PerceptionConfig pc;
  pc.rate_hz = 30.0;
  pc.latency = latency;
  sim::Perception camera(*d.track, pc);

  const std::uint64_t start = emu::mono_us();
  const std::uint16_t cell = static_cast<std::uint16_t>(c.cell);
  bc::LinkTx tx{static_cast<std::uint16_t>(0x0300 + cell),
                static_cast<std::uint16_t>((start ^ (start >> 18)) % 0xFFFE + 1), 1};
  emu::FaultySender sender(link, c.faults, static_cast<std::uint16_t>(0x0300 + (cell % 255) + 1),
                           static_cast<std::uint16_t>(0x0100 + cell));
  emu::install_stop_handlers();
  std::printf("vision-emu: start link=%s epoch_us=%llu faults=%zu\n", a.get("link", "").c_str(),
              static_cast<unsigned long long>(c.epoch_us), c.faults.windows.size());
  static proto::HumanFramePdu frame;  // ~40 kB
  std::uint64_t last_frame = ~0ull, frames = 0, deadline = start;
  double stale_capture = -1;
  std::vector<sim::Capsule> stale_caps, caps;
  const emu::FaultWindow* last_fault = nullptr;
  const std::uint64_t end = c.max_seconds > 0 ? start + static_cast<std::uint64_t>(c.max_seconds * 1e6) : 0;
  while (!emu::g_emu_stop) {
    const std::uint64_t now = emu::mono_us();
    if (end != 0 && now >= end) break;
    const double t = (double(now) - double(c.epoch_us)) * 1e-6;
    emu::log_fault_edges(c.faults, t, last_fault);
    const sim::PerceivedHuman& ph = camera.at(t < 0 ? 0 : t);
    if (t >= 0 && ph.valid && ph.frame != last_frame) {
      last_frame = ph.frame;
      const bool blind = c.faults.active(emu::FaultKind::Blind, t) != nullptr;
      const bool stale = c.faults.active(emu::FaultKind::Stale, t) != nullptr;
      double capture = ph.capture_time;
      caps = d.geometry->capsules(ph.joints);
      if (stale) {  // the sensor repeats its last picture; the latency says how old it is
        if (stale_capture < 0) { stale_capture = capture; stale_caps = caps; }
        capture = stale_capture;
        caps = stale_caps;
      } else {
        stale_capture = -1;
      }
      frame = proto::HumanFramePdu{};
      frame.latency_us = static_cast<std::uint32_t>(std::ceil((t - capture) * 1e6));
      frame.sensor_status = blind ? proto::SensorStatus::Blind : proto::SensorStatus::Ok;
      if (!blind) {
        for (std::size_t k = 0; k < caps.size(); ++k) {
          const double pts[2][3] = {{caps[k].a[0], caps[k].a[1], caps[k].a[2]},
                                    {caps[k].b[0], caps[k].b[1], caps[k].b[2]}};
          if (proto::add_shape<double>(frame, proto::ShapeKind::Capsule, 1, static_cast<std::uint8_t>(k), pts, 2,
                                       caps[k].r) != proto::Reject::None) {
            std::fprintf(stderr, "vision-emu: capsule %zu not representable on the wire\n", k);
            return kExitFailure;
          }
        }
      }
      sender.send(t, now, tx.next(static_cast<std::uint32_t>(now)),
                  [](const proto::Header& h, std::uint8_t* b, std::size_t cap) {
                    return proto::encode_pdu(h, frame, b, cap);
                  });
      ++frames;
    }
    sender.pump(now);
    emu::wait_next_period(deadline, 2000);
  }
  std::printf("vision-emu: summary frames=%llu sent=%llu altered=%llu\n",
              static_cast<unsigned long long>(frames), static_cast<unsigned long long>(sender.sent()),
              static_cast<unsigned long long>(sender.altered()));
  return kExitOk;
}

}  // namespace dz::cli
