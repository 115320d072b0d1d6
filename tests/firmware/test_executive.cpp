// The cyclic executive (firmware/executive) in a closed in-process loop (fw_harness.hpp):
// a clean run of 1e5 cycles without a false trip and without one heap allocation; each fault
// injected in turn is detected, gives delta = 0 with the documented stop category and diagnostic
// code within the documented reaction time, and the system recovers when the fault clears;
// FAULT is latched and only the authenticated reset leaves it.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "firmware/io/wire_adapter.hpp"
#include "firmware/protocol/reset_request.hpp"
#include "fw_harness.hpp"
#include "tests/noheap/alloc_counter.hpp"

namespace dz::fw {
namespace {

using H = test::Harness<float>;
constexpr std::uint32_t bit(StopCause c) { return CauseTracker::bit(c); }

TEST(FwExecutive, BootsThroughSelftestAndWaitInputsToRun) {
  H h;
  h.cycle();
  EXPECT_EQ(h.out.state, SafetyState::Selftest);
  EXPECT_EQ(h.out.cmd.delta, 0.0f);
  EXPECT_TRUE(h.out.cmd.stop_request);
  h.cycle();
  EXPECT_EQ(h.out.state, SafetyState::WaitInputs);
  const int n = h.start();
  ASSERT_GT(n, 0);
  // WAIT_INPUTS -> RUN needs every cause absent for its hold time: no frame yet is VisionStale
  // (hold 0.5 s) until the first frame (<= 33 ms).
  EXPECT_GE(n, 500 / 2);
  EXPECT_LE(n, (500 + 34) / 2 + 4);
  EXPECT_FALSE(h.out.cmd.stop_request);
  EXPECT_EQ(h.fw.counters.state_changes, 3u);
}

TEST(FwExecutive, CleanRunOf1e5CyclesHasZeroFalseTripsAndNoHeap) {
  H h;
  ASSERT_GT(h.start(), 0);
  const FwCounters before = h.fw.counters;
  // 1e5 cycles where the allocation hook is live (Release); 2e4 under the sanitizers.
  const int kCycles = dz::test::alloc_hook_active() ? 100000 : 20000;
  dz::test::arm_alloc_counter();
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < kCycles; ++k) h.cycle();
  const auto t1 = std::chrono::steady_clock::now();
  const std::size_t allocs = dz::test::disarm_alloc_counter();
  const FwCounters& c = h.fw.counters;
  EXPECT_EQ(h.out.state, SafetyState::Run);
  EXPECT_EQ(c.state_changes, before.state_changes) << "a false trip";
  EXPECT_EQ(c.monitor_trips, before.monitor_trips);
  for (std::size_t k = 0; k < kStopCauseCount; ++k)
    EXPECT_EQ(c.cause_episodes[k], before.cause_episodes[k]) << to_string(static_cast<StopCause>(k));
  EXPECT_EQ(c.c2_verdicts[2] + c.c2_verdicts[3], before.c2_verdicts[2] + before.c2_verdicts[3]);
  EXPECT_EQ(c.obey_violations, before.obey_violations);
  EXPECT_EQ(h.run_cycles, std::uint64_t(kCycles) + 1);
  // The scenario exercises the limiting range: delta well below 1 for part of the run.
  EXPECT_LT(h.min_delta, 0.8);
  EXPECT_GT(h.min_delta, 0.0);
  if (dz::test::alloc_hook_active()) {
    EXPECT_EQ(allocs, 0u);
  }
  const double us = std::chrono::duration<double, std::micro>(t1 - t0).count() / kCycles;
  std::printf("clean run: %d cycles, delta min %.3f mean %.3f, channel 2 confirmed %u limited %u, "
              "loop %.1f us/cycle, step() mean %.1f us worst %.1f us (host wall clock), allocations %zu\n",
              kCycles, h.min_delta, h.sum_delta / double(h.run_cycles),
              c.c2_verdicts[0] - before.c2_verdicts[0], c.c2_verdicts[1] - before.c2_verdicts[1],
              us, h.step_sum_us / double(h.step_count), h.step_worst_us, allocs);
}

}  // namespace
}  // namespace dz::fw

namespace dz::fw {
namespace {

// One fault: inject, expect the cause within max_react cycles (delta 0, stop request, the
// category and diagnostic code of the cause), clear, expect RUN again within max_recover cycles.
struct FaultCase {
  const char* name;
  void (*inject)(H&);
  void (*clear)(H&);
  StopCause cause;
  int max_react;    // cycles from injection to the stop command
  int max_recover;  // cycles from clearing to RUN
};

void expect_stop(const H& h, StopCause cause) {
  EXPECT_EQ(h.out.state, SafetyState::ProtectiveStop);
  EXPECT_EQ(h.out.cmd.delta, 0.0f);
  EXPECT_TRUE(h.out.cmd.stop_request);
  EXPECT_NE(h.out.causes & bit(cause), 0u);
  EXPECT_EQ(static_cast<int>(more_severe(h.out.cmd.category, category_of(cause))),
            static_cast<int>(h.out.cmd.category));  // at least the cause's category
  EXPECT_EQ(static_cast<int>(h.fw.causes.category()), static_cast<int>(h.out.cmd.category));
}

class FwFault : public ::testing::TestWithParam<FaultCase> {};

TEST_P(FwFault, DetectedStoppedWithinReactionTimeAndRecovers) {
  const FaultCase& fc = GetParam();
  H h;
  ASSERT_GT(h.start(), 0);
  for (int k = 0; k < 50; ++k) h.cycle();
  ASSERT_EQ(h.out.state, SafetyState::Run);
  const std::uint32_t episodes = h.fw.counters.cause_episodes[static_cast<int>(fc.cause)];
  fc.inject(h);
  const int react = h.until([&] { return h.out.state != SafetyState::Run; }, fc.max_react + 10);
  ASSERT_GT(react, 0) << fc.name << " not detected";
  EXPECT_LE(react, fc.max_react) << fc.name;
  expect_stop(h, fc.cause);
  EXPECT_EQ(h.fw.counters.cause_episodes[static_cast<int>(fc.cause)], episodes + 1);
  // The diagnostic code names one active cause (the first in the cause order).
  bool code_ok = false;
  for (std::size_t k = 0; k < kStopCauseCount; ++k)
    if ((h.out.causes & (1u << k)) && h.out.cmd.diag_code == diag_code_of(static_cast<StopCause>(k))) code_ok = true;
  EXPECT_TRUE(code_ok) << std::hex << h.out.cmd.diag_code;
  for (int k = 0; k < 20; ++k) {  // stays stopped while the fault persists
    h.cycle();
    EXPECT_EQ(h.out.cmd.delta, 0.0f);
    EXPECT_NE(h.out.state, SafetyState::Run);
  }
  fc.clear(h);
  const int rec = h.until([&] { return h.out.state == SafetyState::Run; }, 4000);
  ASSERT_GT(rec, 0) << fc.name << " did not recover";
  EXPECT_LE(rec, fc.max_recover) << fc.name;
  std::printf("%-18s reaction %3d cycles (%5.1f ms), recovery %4d cycles, category %d, code 0x%04x\n",
              fc.name, react, 2.0 * react, rec, static_cast<int>(category_of(fc.cause)),
              diag_code_of(fc.cause));
}

// Reaction bounds (cycles of 2 ms, docs/firmware.md "Reaction time"): vision stale = max age
// (100 ms) - latency (20 ms) + 1 frame; blind = one frame (33.3 ms); robot watchdog 6 ms + 1.
const FaultCase kFaults[] = {
    {"vision_stale", [](H& h) { h.vision_silent = true; }, [](H& h) { h.vision_silent = false; },
     StopCause::VisionStale, (100 - 20) / 2 + 2, (500 + 34) / 2 + 3},
    {"vision_blind", [](H& h) { h.blind = true; }, [](H& h) { h.blind = false; },
     StopCause::SensorBlind, 34 / 2 + 2, (500 + 34) / 2 + 3},
    {"robot_silent", [](H& h) { h.robot_silent = true; }, [](H& h) { h.robot_silent = false; },
     StopCause::RobotWatchdog, 6 / 2 + 2, 1000 / 2 + 3},
    // Rejected as repeated (a stuck transmitter); CRC rejects are the CRC-rate test's below.
    {"robot_rejected", [](H& h) { h.robot_rejected = true; h.robot_reject_reason = 16; },
     [](H& h) { h.robot_rejected = false; },
     StopCause::RobotWatchdog, 6 / 2 + 2, 1000 / 2 + 3},
    {"robot_freezes", [](H& h) { h.freeze = true; }, [](H& h) { h.freeze = false; },
     StopCause::RobotWatchdog, 6 / 2 + 2, 1000 / 2 + 3},
    {"controller_fault", [](H& h) { h.controller_fault = true; }, [](H& h) { h.controller_fault = false; },
     StopCause::ControllerFault, 2, 1000 / 2 + 3},
    {"joint_limits", [](H& h) { h.q_offset0 = 7.0; }, [](H& h) { h.q_offset0 = 0.0; },
     StopCause::JointLimits, 2, 1000 / 2 + 5},
    {"sequence_gap", [](H& h) { h.robot_seq_skip = 10; }, [](H&) {},
     StopCause::SequenceGap, 2, 500 / 2 + 3},
    {"core_error", [](H& h) { h.bad_shape = true; }, [](H& h) { h.bad_shape = false; },
     StopCause::CoreError, 34 / 2 + 2, (1000 + 34) / 2 + 3},
    {"channels_disagree", [](H& h) { h.plate = true; }, [](H& h) { h.plate = false; },
     StopCause::ChannelsDisagree, 34 / 2 + 2, (1000 + 34) / 2 + 3},
    // The robot runs its path backwards while reporting the forward q̇ₙ (|q̇| obeys, the
    // direction does not): only the zone at the ACTUAL velocity sees it. Detected when the
    // reversed motion first heads into the human (scenario time, not a reaction bound).
    {"actual_zone", [](H& h) { h.reverse = true; h.human_max_x = -1.8; },
     [](H& h) { h.reverse = false; h.human_max_x = -2.2; h.human_phase = 0; },
     StopCause::ActualZone, 16000, 1000 / 2 + 400},
    {"human_in_zone", [](H& h) { h.human_max_x = -1.0; h.human_speed = 1.0; },
     [](H& h) { h.human_max_x = -2.2; h.human_min_x = -3.0; h.human_phase = 0; },
     StopCause::HumanInZone, 4000, (500 + 34) / 2 + 400},
};
INSTANTIATE_TEST_SUITE_P(Inject, FwFault, ::testing::ValuesIn(kFaults),
                         [](const ::testing::TestParamInfo<FaultCase>& i) { return std::string(i.param.name); });

// A foreign sender took the robot link over after its watchdog (the receiver resynchronised on
// its session, sequence numbers 10^5 ahead); when the genuine controller is back the receiver
// resynchronises again. Continuity restarts at each resync: the system recovers after the hold
// time instead of refusing the genuine stream as "not increasing" for 10^5 PDUs (found by the
// system test fault-foreign, tests/system).
TEST(FwExecutiveFault, SequenceContinuityRestartsAtABlackChannelResync) {
  for (const bool flagged : {true, false}) {
    H h;
    ASSERT_GT(h.start(), 0);
    for (int k = 0; k < 100; ++k) h.cycle();
    h.robot_seq += 100000;  // the foreign sender
    h.robot_resync = flagged;
    for (int k = 0; k < 50; ++k) h.cycle();
    h.robot_seq -= 100000 + 50;  // the genuine controller again
    h.robot_resync = flagged;
    h.cycle();
    const int n = h.until([&] { return h.out.state == SafetyState::Run; }, 2000);
    if (flagged) {
      EXPECT_GT(n, 0);
      EXPECT_LE(n, 1000 / 2 + 10);  // hold of sequence_gap / watchdog causes (<= 1 s) + a few cycles
    } else {
      EXPECT_EQ(n, -1);  // without the resync flag the genuine stream stays refused (safe: stopped)
    }
  }
}

TEST(FwExecutiveFault, RobotIgnoringTheStopTripsThenEscalatesToALatchedFault) {
  H h;
  ASSERT_GT(h.start(), 0);
  for (int k = 0; k < 50; ++k) h.cycle();
  h.blind = true;         // a protective stop: delta 0 ...
  h.ignore_delta = true;  // ... that the robot ignores
  const int stop = h.until([&] { return h.out.state == SafetyState::ProtectiveStop; }, 100);
  ASSERT_GT(stop, 0);
  const int trip = h.until([&] { return (h.out.causes & bit(StopCause::RobotDisobeys)) != 0; }, 100);
  ASSERT_GT(trip, 0);
  // T_trip = T_r + tol / decel + (trip_cycles + 1) period (docs/firmware.md), decel = qd_max / T_b.
  const double decel = double(h.cfg.chain.qd_max[0] / h.cfg.safety.braking.Tb);
  const double t_trip = double(h.cfg.safety.braking.Tr) + double(h.cfg.obey_tol[0]) / decel +
                        (h.cfg.obey_trip_cycles + 2) * 0.002;
  EXPECT_LE(2.0 * trip, 1e3 * t_trip + 2.0);
  EXPECT_EQ(h.out.cmd.category, StopCategory::Cat0);  // the most severe active cause
  EXPECT_EQ(h.out.cmd.delta, 0.0f);
  // Still moving after stop_escalation_us: FAULT, latched.
  const int esc = h.until([&] { return h.out.state == SafetyState::Fault; }, 2000);
  ASSERT_GT(esc, 0);
  EXPECT_EQ(h.out.fault, FaultCause::StopNotHonoured);
  EXPECT_EQ(h.out.cmd.category, StopCategory::Cat0);
  EXPECT_EQ(h.out.cmd.diag_code, diag_code_of(FaultCause::StopNotHonoured));
  std::printf("robot ignores delta: trip after %d cycles (%.1f ms, bound %.1f ms), FAULT after %d more\n",
              trip, 2.0 * trip, 1e3 * t_trip, esc);
  h.blind = false;
  h.ignore_delta = false;
  for (int k = 0; k < 600; ++k) {  // latched: the cause is gone, the state is not
    h.cycle();
    ASSERT_EQ(h.out.state, SafetyState::Fault);
  }
}

TEST(FwExecutiveFault, OverrunIsALatchedFaultAndOnlyTheAuthenticatedResetLeavesIt) {
  H h;
  ASSERT_GT(h.start(), 0);
  h.last_cycle_us = h.cfg.cycle_budget_us + 1;
  h.cycle();
  EXPECT_EQ(h.out.state, SafetyState::Fault);
  EXPECT_EQ(h.out.fault, FaultCause::CycleOverrun);
  EXPECT_EQ(h.out.cmd.delta, 0.0f);
  EXPECT_EQ(h.out.cmd.category, StopCategory::Cat0);
  h.last_cycle_us = 200;
  // Refused: a corrupted token, a stale nonce, a token for another configuration. The nonce
  // changes after every attempt.
  for (int attempt = 0; attempt < 3; ++attempt) {
    const std::uint32_t cur = h.out.nonce;
    ResetRequestIn r{true, cur, reset_token(h.cfg.crc, cur)};
    if (attempt == 0) r.token ^= 1u;
    if (attempt == 1) { r.nonce = cur + 1; r.token = reset_token(h.cfg.crc, cur + 1); }
    if (attempt == 2) r.token = reset_token(h.cfg.crc ^ 0x10u, cur);
    h.in.reset = r;
    h.out = step(h.fw, h.cfg, h.in, h.now += 2000, 200);
    EXPECT_EQ(h.out.state, SafetyState::Fault) << "attempt " << attempt;
    EXPECT_NE(h.out.nonce, cur);
  }
  EXPECT_EQ(h.fw.counters.resets_refused, 3u);
  // A request for any nonce but the current one (a replay) is refused; the current one is accepted.
  const std::uint32_t cur = h.out.nonce;
  h.in.reset = {true, cur - 1, reset_token(h.cfg.crc, cur - 1)};
  h.out = step(h.fw, h.cfg, h.in, h.now += 2000, 200);
  EXPECT_EQ(h.out.state, SafetyState::Fault);
  EXPECT_EQ(h.fw.counters.resets_refused, 4u);
  h.in.reset = {true, h.out.nonce, reset_token(h.cfg.crc, h.out.nonce)};
  h.out = step(h.fw, h.cfg, h.in, h.now += 2000, 200);
  EXPECT_EQ(h.out.state, SafetyState::Selftest);
  EXPECT_EQ(h.fw.counters.resets_accepted, 1u);
  h.in.reset = ResetRequestIn{};
  ASSERT_GT(h.start(), 0);  // SELFTEST -> WAIT_INPUTS -> RUN again
}

TEST(FwExecutiveFault, RuntimeConfigCorruptionAndTimeGoingBackwardsAreFaults) {
  {
    H h;
    ASSERT_GT(h.start(), 0);
    h.cfg.hold_us[0] += 1;  // a flipped bit in the table, not re-sealed
    h.cycle();
    EXPECT_EQ(h.out.state, SafetyState::Fault);
    EXPECT_EQ(h.out.fault, FaultCause::RuntimeConfigCrc);
  }
  {
    H h;
    ASSERT_GT(h.start(), 0);
    h.now -= 10000;
    h.cycle();
    EXPECT_EQ(h.out.state, SafetyState::Fault);
    EXPECT_EQ(h.out.fault, FaultCause::TimeWentBackwards);
  }
  {
    H h;
    h.cfg.crc ^= 1u;  // SELFTEST refuses a table whose CRC does not match
    h.cycle();
    h.cycle();
    EXPECT_EQ(h.out.state, SafetyState::Fault);
    EXPECT_EQ(h.out.fault, FaultCause::SelftestConfigCrc);
  }
}

TEST(FwExecutiveFault, RejectsAreCountedPerReasonAndDegradedVisionEnlargesTheMargin) {
  H h;
  ASSERT_GT(h.start(), 0);
  h.robot_rejected = true;
  h.cycle();
  h.cycle();
  EXPECT_EQ(h.fw.counters.robot_rejects[5], 2u);
  h.robot_rejected = false;
  H g;
  ASSERT_GT(g.start(), 0);
  for (int k = 0; k < 40; ++k) g.cycle();
  const float m_ok = g.fw.margin;
  g.degraded = true;
  for (int k = 0; k < 17; ++k) g.cycle();  // a Degraded frame arrives within 33.3 ms
  EXPECT_EQ(g.fw.vision.status, SensorStatus::Degraded);
  EXPECT_GE(g.fw.margin, m_ok + g.cfg.vision_margin.degraded_extra - 0.07f);  // frame age differs
  const proto::DiagnosticsPdu d = diagnostics(g.fw, g.cfg);
  EXPECT_EQ(d.safety_state, proto::SafetyState::Degraded);
  EXPECT_EQ(d.cycles, g.fw.counters.cycles);
  EXPECT_GT(d.cycle_time_typical_ns, 0u);
}

// docs/protocol.md 8.5 in the cycle: the second CRC reject on the robot link within the window
// stops (0x0103, category 1) even though the link stays alive; the cause stays while both rejects
// are in the window, then clears after its hold time. One reject per window does not stop.
TEST(FwExecutiveFault, CrcRejectRateStopsAtTheSecondRejectWithinTheWindow) {
  H h;
  h.cfg.crc_window_us = 2000000;  // 2 s, so that the test sees the cause leave the window
  seal_config(h.cfg);
  ASSERT_GT(h.start(), 0);
  auto one_crc_reject = [&h] {  // one corrupted RobotState among the accepted ones
    h.in.robot.crc_rejects = 0;
    h.robot_rejected = true;
    h.cycle();
    h.robot_rejected = false;
  };
  one_crc_reject();
  for (int k = 0; k < 20; ++k) h.cycle();
  EXPECT_EQ(h.out.state, SafetyState::Run);  // one reject: within the limit
  one_crc_reject();                           // the second, 42 ms later
  h.cycle();
  EXPECT_EQ(h.out.state, SafetyState::ProtectiveStop);
  EXPECT_NE(h.out.causes & bit(StopCause::RobotCrcRate), 0u);
  EXPECT_EQ(h.out.cmd.category, StopCategory::Cat1);
  EXPECT_EQ(h.out.cmd.diag_code, 0x0103);
  EXPECT_EQ(h.fw.counters.cause_episodes[static_cast<int>(StopCause::RobotCrcRate)], 1u);
  // Present until the first reject is 2 s old, then the 1 s hold: RUN again after ~3 s.
  const int rec = h.until([&] { return h.out.state == SafetyState::Run; }, 2000);
  EXPECT_GT(rec, (2000000 - 44000 + 1000000) / 2000 - 2);
  EXPECT_LE(rec, (2000000 + 1000000) / 2000 + 2);
  // Just below the rate: one reject every window for 5 windows never stops.
  for (int w = 0; w < 5; ++w) {
    one_crc_reject();
    for (int k = 0; k < 1000; ++k) {
      h.cycle();
      ASSERT_EQ(h.out.state, SafetyState::Run) << "window " << w << " cycle " << k;
    }
  }
}

// docs/protocol.md 6.2 end to end through the codecs: the Diagnostics publish the nonce only in
// FAULT; a ResetRequest built from it (token over the configuration CRC) is encoded, decoded,
// mapped into the cycle and accepted; the same bytes again (a replay) are refused afterwards.
TEST(FwExecutiveFault, ResetRequestPduFromTheDiagnosticsNonceLeavesFault) {
  H h;
  ASSERT_GT(h.start(), 0);
  EXPECT_EQ(diagnostics(h.fw, h.cfg).reset_nonce, 0u);  // not in FAULT: no nonce
  h.last_cycle_us = h.cfg.cycle_budget_us + 1;  // an overrun: latched FAULT
  h.cycle();
  h.last_cycle_us = 200;
  ASSERT_EQ(h.out.state, SafetyState::Fault);
  std::uint8_t diag[proto::kDiagnosticsPduBytes];
  proto::Header dh;
  dh.connection_id = 0x0401;
  dh.session_id = 7;
  dh.sequence = 1;
  ASSERT_EQ(proto::encode_pdu(dh, diagnostics(h.fw, h.cfg), diag, sizeof diag), sizeof diag);
  proto::DiagnosticsPdu d;
  ASSERT_EQ(proto::decode_pdu(diag, sizeof diag, dh, d), proto::Reject::None);
  ASSERT_NE(d.reset_nonce, 0u);
  EXPECT_EQ(d.reset_nonce, h.out.nonce);
  // The requester: nonce from the Diagnostics, token over the configuration CRC it knows.
  proto::ResetRequestPdu rq;
  rq.nonce = d.reset_nonce;
  rq.token = reset_token(h.cfg.crc, d.reset_nonce);
  rq.requester_id = 1;
  proto::Header rh;
  rh.connection_id = 0x0501;
  rh.session_id = 9;
  rh.sequence = 1;
  std::uint8_t wire[proto::kResetRequestPduBytes];
  ASSERT_EQ(proto::encode_pdu(rh, rq, wire, sizeof wire), sizeof wire);
  proto::ResetRequestPdu got;
  ASSERT_EQ(proto::decode_pdu(wire, sizeof wire, rh, got), proto::Reject::None);
  h.in.reset = reset_from_wire(got);
  h.out = step(h.fw, h.cfg, h.in, h.now += 2000, 200);
  EXPECT_EQ(h.out.state, SafetyState::Selftest);
  EXPECT_EQ(h.fw.counters.resets_accepted, 1u);
  h.in.reset = ResetRequestIn{};
  ASSERT_GT(h.start(), 0);  // SELFTEST -> WAIT_INPUTS -> RUN
  // A second FAULT: the old request replayed is refused (the nonce changed).
  h.last_cycle_us = h.cfg.cycle_budget_us + 1;
  h.cycle();
  h.last_cycle_us = 200;
  ASSERT_EQ(h.out.state, SafetyState::Fault);
  EXPECT_NE(h.out.nonce, got.nonce);
  h.in.reset = reset_from_wire(got);
  h.out = step(h.fw, h.cfg, h.in, h.now += 2000, 200);
  EXPECT_EQ(h.out.state, SafetyState::Fault);
  EXPECT_EQ(h.fw.counters.resets_refused, 1u);
  h.in.reset = ResetRequestIn{};
}

}  // namespace
}  // namespace dz::fw
