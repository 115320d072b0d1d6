// The vision emulator's model, one period at a time, with no clock and no socket: shared by
// `dz vision-emu` (wall clock, UDP) and `dz fw-sim` (virtual time, in-memory transport).
// sim/perception's camera on the demo's true human: frames captured at 30 Hz, delivered
// `latency` s after capture, sent as HumanFrame PDUs of the body capsules with the latency field,
// through the fault plan (blind, stale and the communication faults). docs/firmware.md
// "Emulators". Host only.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "firmware/black_channel/receiver.hpp"
#include "firmware/protocol/human_frame.hpp"
#include "sim/emu/faults.hpp"
#include "sim/loop/demo_scenario.hpp"
#include "sim/perception/perception.hpp"

namespace dz::emu {

class VisionEmu {
 public:
  // `d`, `faults` and `link` must outlive the emulator; `start_us` seeds the session ID.
  VisionEmu(const sim::DemoScenario& d, const FaultPlan& faults, unsigned cell, std::uint64_t start_us,
            double latency, PduPort& link);
  // One period at scenario time t, emulator clock now_us: a new frame out if one was delivered
  // since the last call. False if a capsule is not representable on the wire.
  bool period(double t, std::uint64_t now_us);
  std::uint64_t frames() const { return frames_; }
  const FaultySender& sender() const { return sender_; }

 private:
  const sim::DemoScenario& d_;
  const FaultPlan& faults_;
  sim::Perception camera_;
  bc::LinkTx tx_;
  FaultySender sender_;
  std::unique_ptr<proto::HumanFramePdu> frame_;  // ~40 kB
  std::uint64_t last_frame_{~0ull}, frames_{0};
  double stale_capture_{-1};
  std::vector<sim::Capsule> stale_caps_;
};

}  // namespace dz::emu
