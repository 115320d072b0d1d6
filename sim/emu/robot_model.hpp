// The robot controller emulator's model, one period at a time, with no clock and no socket:
// shared by `dz robot-emu` (wall clock, a host transport) and `dz fw-sim` (virtual time, the
// in-memory transports). Every period it takes the SpeedCommands received (its own black-channel
// receiver; no valid command for 20 ms = delta 0), steps sim/plant's ScaledTimeController (the
// Comau Smart SiX of `dz demo` on the bridge cycle), runs the referee (sim/referee) on the ground
// truth and sends a RobotState through the fault plan. docs/firmware.md "Emulators". Host only.
#pragma once
#include <cstdint>
#include <cstdio>

#include "firmware/black_channel/receiver.hpp"
#include "firmware/protocol/robot_link.hpp"
#include "sim/emu/diag_monitor.hpp"
#include "sim/emu/faults.hpp"
#include "sim/loop/demo_scenario.hpp"
#include "sim/plant/controller.hpp"
#include "sim/referee/referee.hpp"

namespace dz::emu {

// One row of the robot emulator's trace (`--trace`, docs/firmware.md "Emulators").
struct RobotTraceRow {
  double t{0};
  bool cmd_fresh{false};
  double delta{0};        // of the last accepted command
  unsigned stop{0}, category{0}, state{0}, code{0};
  double s{0};            // applied scaling
  double separation{0};   // true separation (referee)
  double delta_ref{0};    // referee's delta
  bool violation{false};
  double tau{0};          // nominal trajectory time reached
};
void write_trace_header(std::FILE* f);
void write_trace_row(std::FILE* f, const RobotTraceRow& r);

// Authenticated reset by the controller (docs/protocol.md 6.2): from `at` on, while the
// Diagnostics report FAULT, a ResetRequest for the published nonce with the token of
// configuration CRC `crc`, once per nonce, at most kMaxResetAttempts.
struct ResetPlan {
  bool wanted{false};
  double at{0};
  std::uint32_t crc{0};
  std::uint16_t requester{1};
};
inline constexpr int kMaxResetAttempts = 3;

// One period's ground truth for the referee: the robot at t (q, qd_n, applied scaling s; s = 0
// while frozen) and the trace row without its referee fields.
struct RefereeSample {
  double t{0};
  sim::JointVec q = sim::JointVec::Zero();
  sim::JointVec qd_n = sim::JointVec::Zero();
  double s{0};
  RobotTraceRow row{};
};
struct RefereeTally {
  std::uint64_t judged{0}, violations{0}, contacts{0};
  double min_separation{1e9};
};
// The referee's verdict on a sample (scenario time clamped at 0): fills the row's separation,
// delta_ref and violation and counts into `tally`.
void judge(const sim::Referee& referee, RefereeSample& s, RefereeTally& tally);

class RefereeWorker;

class RobotEmu {
 public:
  // `d`, `faults` and `link` must outlive the emulator; `start_us`: the emulator's clock at its
  // start (model time of plant step k = start_us + 2 ms k); `log`: "t=... rx stop|run" lines
  // (nullptr: none).
  RobotEmu(const sim::DemoScenario& d, const FaultPlan& faults, unsigned cell, std::uint64_t start_us,
           PduPort& link, std::FILE* log, const ResetPlan& reset = ResetPlan{});
  // One period at scenario time t and emulator clock now_us: commands in, the plant advanced to
  // `due_steps` steps since the start (at most 50 per call: a late wake-up catches up), the
  // referee, the RobotState out. False if a joint is not representable on the wire.
  // With a referee worker set (dz robot-emu), the referee runs there and `row` carries no referee
  // fields; without one (dz fw-sim, virtual time) it runs inline and fills them.
  bool period(double t, std::uint64_t now_us, std::uint64_t due_steps, RobotTraceRow& row);
  void set_referee_worker(RefereeWorker* w) { worker_ = w; }
  const sim::Referee& referee() const { return referee_; }
  const sim::PlantState& plant_state() const { return plant_.state(); }
  std::uint64_t steps() const { return steps_; }
  std::uint64_t commands() const { return cmds_; }
  // The inline referee's tally (no worker).
  const RefereeTally& tally() const { return tally_; }
  std::uint64_t violations() const { return tally_.violations; }
  std::uint64_t contacts() const { return tally_.contacts; }
  double min_separation() const { return tally_.min_separation; }
  const FaultySender& sender() const { return sender_; }
  const DiagMonitor& diag() const { return diag_; }
  int reset_attempts() const { return reset_attempts_; }

 private:
  void receive_commands(double t, std::uint64_t now_us);
  void maybe_reset(double t, std::uint64_t now_us);
  const sim::DemoScenario& d_;
  const FaultPlan& faults_;
  sim::ScaledTimeController plant_;
  sim::Referee referee_;
  bc::LinkRx cmd_rx_;
  bc::LinkTx tx_;
  PduPort& link_;
  FaultySender sender_;
  std::FILE* log_;
  std::uint64_t start_us_;
  ResetPlan reset_;
  bc::LinkTx reset_tx_;
  DiagMonitor diag_;
  int reset_attempts_{0};
  std::uint32_t reset_nonce_sent_{0};
  proto::SpeedCommandPdu cmd_{};  // last accepted; none yet: stop
  std::uint64_t model_steps_{0}, cmd_rx_us_{0}, steps_{0}, cmds_{0};
  bool have_cmd_{false}, last_stop_{true}, was_frozen_{false};
  double frozen_q_t_{0};
  RefereeTally tally_;
  RefereeWorker* worker_{nullptr};
  std::uint32_t last_echo_{0};
  proto::RobotStatePdu frozen_{};
};

}  // namespace dz::emu
