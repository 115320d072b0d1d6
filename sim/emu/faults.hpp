// Fault injection of the emulators (docs/firmware.md "Emulators and fault injection"): a plan of
// `--fault KIND --fault-at S --fault-for S` windows in scenario time, and a sender that applies
// the active communication fault to every PDU of one link while its window is open. Every
// communication fault REPLACES the genuine stream during its window (a faulty link, not one
// extra frame beside a healthy stream): the receiver refuses each PDU with the fault's reason and
// its watchdog stops the robot. Host only.
#pragma once
#include <cstdint>
#include <cstdio>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "firmware/protocol/pdu.hpp"
#include "sim/emu/pdu_port.hpp"

namespace dz::emu {

enum class FaultKind {
  Crc, Repeat, Reorder, Loss, Delay, Foreign, Masquerade, Misaddress,  // communication
  IgnoreDelta, Freeze,                                                 // robot emulator
  Blind, Stale,                                                        // vision emulator
};

struct FaultWindow {
  FaultKind kind;
  double at{0}, len{0};  // s, scenario time
  bool active(double t) const { return t >= at && t < at + len; }
};

// Name <-> kind ("crc", "repeat", "reorder", "loss", "delay", "foreign", "masquerade",
// "misaddress", "ignore-delta", "freeze", "blind", "stale").
bool parse_fault_kind(const std::string& s, FaultKind& k);
const char* fault_name(FaultKind k);
bool is_comm_fault(FaultKind k);

struct FaultPlan {
  std::vector<FaultWindow> windows;
  // The active window of `kind` at t, or nullptr.
  const FaultWindow* active(FaultKind kind, double t) const;
  // The active communication window at t, or nullptr.
  const FaultWindow* active_comm(double t) const;
};

// Builds the plan from the repeated options in order (kinds[i] with at[i], len[i]); false with
// `error` on a mismatch or a kind `allowed` refuses.
bool make_fault_plan(const std::vector<std::string>& kinds, const std::vector<std::string>& at,
                     const std::vector<std::string>& len, const std::function<bool(FaultKind)>& allowed,
                     FaultPlan& plan, std::string& error);

// Logs "t=... fault KIND begin/end" to f when the active window changes (`last` keeps it).
void log_fault_edges(const FaultPlan& plan, double t, const FaultWindow*& last, std::FILE* f = stdout);

// Sends one link's PDUs through the active communication fault.
class FaultySender {
 public:
  using Encode = std::function<std::size_t(const proto::Header&, std::uint8_t*, std::size_t)>;
  FaultySender(PduPort& link, const FaultPlan& plan, std::uint16_t other_cell_connection,
               std::uint16_t other_link_connection)
      : link_(link), plan_(plan), other_cell_(other_cell_connection), other_link_(other_link_connection) {}
  // Sends the PDU of header h (encoded by `enc`) at scenario time t; mono_us drives the delay queue.
  void send(double t, std::uint64_t mono_us, const proto::Header& h, const Encode& enc);
  // Delivers delayed PDUs whose time has come (call every cycle).
  void pump(std::uint64_t mono_us);
  std::uint64_t sent() const { return sent_; }
  std::uint64_t altered() const { return altered_; }

 private:
  void out(const std::vector<std::uint8_t>& b);
  PduPort& link_;
  const FaultPlan& plan_;
  std::uint16_t other_cell_, other_link_;
  std::vector<std::uint8_t> last_;                 // repetition: the PDU before the window
  std::vector<std::vector<std::uint8_t>> reorder_;  // reordering: blocks of 8 sent reversed
  std::deque<std::pair<std::uint64_t, std::vector<std::uint8_t>>> delayed_;
  double delay_start_{-1};
  std::uint64_t sent_{0}, altered_{0};
};

}  // namespace dz::emu
