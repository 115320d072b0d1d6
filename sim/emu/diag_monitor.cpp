#include "sim/emu/diag_monitor.hpp"

#include <cstdio>

namespace dz::emu {
namespace {
bc::LinkConfig diag_link(unsigned cell) {
  bc::LinkConfig c;  // docs/protocol.md 3.2: Diagnostics of cell n on 0x0400 + n
  c.connection_id = static_cast<std::uint16_t>(0x0400 + cell);
  c.type = proto::PduType::Diagnostics;
  c.watchdog_us = 1000000;  // dzfw sends one every 100 ms (diag_period_cycles 50)
  c.max_sequence_gap = 100;
  c.max_delay_growth_us = 100000;
  c.clock_drift_ppm = 200;
  return c;
}
std::string hex4(unsigned v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%04x", v);
  return b;
}
}  // namespace

DiagMonitor::DiagMonitor(unsigned cell) : rx_(diag_link(cell)) {}

std::string diag_fields(const proto::DiagnosticsPdu& d) {
  char b[64];
  std::snprintf(b, sizeof b, "0x%08x", d.reset_nonce);
  return "state=" + std::to_string(static_cast<unsigned>(d.safety_state)) +
         " code=" + hex4(d.last_diagnostic_code) + " cycles=" + std::to_string(d.cycles) +
         " state_changes=" + std::to_string(d.state_changes) +
         " monitor_trips=" + std::to_string(d.monitor_trips) + " nonce=" + b;
}

std::string link_fields(const proto::LinkDiag& l) {
  std::string s = "accepted=" + std::to_string(l.counters[0]) + " lost=" + std::to_string(l.lost) +
                  " watchdog_expiries=" + std::to_string(l.watchdog_expiries);
  for (std::size_t r = 1; r < proto::kRejectSlots; ++r)
    if (l.counters[r] != 0)
      s += " " + std::string(proto::to_string(static_cast<proto::Reject>(r))) + "=" + std::to_string(l.counters[r]);
  return s;
}

void DiagMonitor::push(const std::uint8_t* p, std::size_t n, std::uint64_t now_us, double t) {
  proto::Header h;
  proto::DiagnosticsPdu d;
  if (bc::receive(rx_, p, n, now_us, h, d) != proto::Reject::None) {
    ++rejected_;
    return;
  }
  const bool changed = accepted_ == 0 || d.safety_state != last_.safety_state ||
                       d.last_diagnostic_code != last_.last_diagnostic_code ||
                       d.reset_nonce != last_.reset_nonce;
  last_ = d;
  ++accepted_;
  if (changed)
    std::printf("t=%.4f diag %s robot_link[%s] vision_link[%s]\n", t, diag_fields(d).c_str(),
                link_fields(d.links[0]).c_str(), link_fields(d.links[1]).c_str());
}

std::string DiagMonitor::summary() const {
  return "diagnostics=" + std::to_string(accepted_) + " rejected=" + std::to_string(rejected_) + " " +
         diag_fields(last_) + " robot_link[" + link_fields(last_.links[0]) + "] vision_link[" +
         link_fields(last_.links[1]) + "]";
}

}  // namespace dz::emu
