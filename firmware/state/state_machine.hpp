// The safety state machine (docs/firmware.md, "State machine"): one pure transition table,
// next_state(state, event). The executive derives ONE event per cycle, by priority
// Fault > SelftestFail > SelftestPass > ResetValid > ResetInvalid > Stop > Cleared > InputsReady
// > Start > None. Every (state, event) pair not listed keeps the state (tested over all pairs).
//   BOOT            --Start-->         SELFTEST
//   SELFTEST        --SelftestPass-->  WAIT_INPUTS     --SelftestFail--> FAULT
//   WAIT_INPUTS     --InputsReady-->   RUN
//   RUN             --Stop-->          PROTECTIVE_STOP
//   PROTECTIVE_STOP --Cleared-->       RUN   (every active cause cleared for its hold time)
//   any but FAULT   --Fault-->         FAULT (latched)
//   FAULT           --ResetValid-->    SELFTEST (authenticated reset, reset_token.hpp)
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/io/inputs.hpp"

namespace dz::fw {

enum class SafetyState : std::uint8_t {
  Boot = 0, Selftest = 1, WaitInputs = 2, Run = 3, ProtectiveStop = 4, Fault = 5,
};
inline constexpr std::size_t kStateCount = 6;

enum class Event : std::uint8_t {
  None = 0, Start = 1, SelftestPass = 2, SelftestFail = 3, InputsReady = 4, Stop = 5,
  Cleared = 6, Fault = 7, ResetValid = 8, ResetInvalid = 9,
};
inline constexpr std::size_t kEventCount = 10;

// Causes of a protective stop (one bit each) and of a fault.
enum class StopCause : std::uint8_t {
  VisionStale = 0,     // newest frame older than its expectation (latency + time since rx)
  SensorBlind = 1,     // vision reports Blind
  RobotWatchdog = 2,   // no accepted RobotState within the robot link's watchdog
  HumanInZone = 3,     // a human shape inside a zone even at delta = 0 (delta 0 from both channels)
  RobotDisobeys = 4,   // obey monitor tripped
  ChannelsDisagree = 5,  // channel 2 Disagree (including the FK cross-check)
  CoreError = 6,       // any core call non-Ok, channel 2 Fault
  JointLimits = 7,     // q or qd_n outside the configured limits, wrong joint count
  SequenceGap = 8,     // accepted stream discontinuous beyond its gap
  ActualZone = 9,      // the zone at the ACTUAL velocity collides (monitor tripped)
  ControllerFault = 10,  // controller reports Fault
  RobotCrcRate = 11,   // robot link: more CRC rejects than allowed within the window (0x0103)
  VisionCrcRate = 12,  // vision link: likewise (0x0104)
};
inline constexpr std::size_t kStopCauseCount = 13;

enum class FaultCause : std::uint8_t {
  None = 0, SelftestConfigCrc = 1, SelftestKat = 2, RuntimeConfigCrc = 3, CycleOverrun = 4,
  StopNotHonoured = 5, TimeWentBackwards = 6,
};
inline constexpr std::size_t kFaultCauseCount = 7;

// IEC 60204-1 category requested per cause (docs/firmware.md table "Causes").
constexpr StopCategory category_of(StopCause c) {
  switch (c) {
    case StopCause::VisionStale: return StopCategory::Cat2;
    case StopCause::SensorBlind: return StopCategory::Cat2;
    case StopCause::RobotWatchdog: return StopCategory::Cat1;
    case StopCause::HumanInZone: return StopCategory::Cat2;
    case StopCause::RobotDisobeys: return StopCategory::Cat0;
    case StopCause::ChannelsDisagree: return StopCategory::Cat1;
    case StopCause::CoreError: return StopCategory::Cat1;
    case StopCause::JointLimits: return StopCategory::Cat1;
    case StopCause::SequenceGap: return StopCategory::Cat2;
    case StopCause::ActualZone: return StopCategory::Cat1;
    case StopCause::ControllerFault: return StopCategory::Cat1;
    case StopCause::RobotCrcRate: return StopCategory::Cat1;
    case StopCause::VisionCrcRate: return StopCategory::Cat2;
  }
  return StopCategory::Cat0;
}

// Category order by severity: Cat0 (uncontrolled, power off) > Cat1 > Cat2.
constexpr StopCategory more_severe(StopCategory a, StopCategory b) {
  if (a == StopCategory::None) return b;
  if (b == StopCategory::None) return a;
  return static_cast<std::uint8_t>(a) <= static_cast<std::uint8_t>(b) ? a : b;
}

constexpr SafetyState next_state(SafetyState s, Event e) {
  if (e == Event::Fault && s != SafetyState::Fault) return SafetyState::Fault;
  switch (s) {
    case SafetyState::Boot:
      return e == Event::Start ? SafetyState::Selftest : s;
    case SafetyState::Selftest:
      if (e == Event::SelftestPass) return SafetyState::WaitInputs;
      if (e == Event::SelftestFail) return SafetyState::Fault;
      return s;
    case SafetyState::WaitInputs:
      return e == Event::InputsReady ? SafetyState::Run : s;
    case SafetyState::Run:
      return e == Event::Stop ? SafetyState::ProtectiveStop : s;
    case SafetyState::ProtectiveStop:
      return e == Event::Cleared ? SafetyState::Run : s;
    case SafetyState::Fault:
      return e == Event::ResetValid ? SafetyState::Selftest : s;
  }
  return SafetyState::Fault;  // corrupted state value: fail safe
}

constexpr const char* to_string(SafetyState s) {
  switch (s) {
    case SafetyState::Boot: return "BOOT";
    case SafetyState::Selftest: return "SELFTEST";
    case SafetyState::WaitInputs: return "WAIT_INPUTS";
    case SafetyState::Run: return "RUN";
    case SafetyState::ProtectiveStop: return "PROTECTIVE_STOP";
    case SafetyState::Fault: return "FAULT";
  }
  return "INVALID";
}

constexpr const char* to_string(StopCause c) {
  switch (c) {
    case StopCause::VisionStale: return "vision_stale";
    case StopCause::SensorBlind: return "sensor_blind";
    case StopCause::RobotWatchdog: return "robot_watchdog";
    case StopCause::HumanInZone: return "human_in_zone";
    case StopCause::RobotDisobeys: return "robot_disobeys";
    case StopCause::ChannelsDisagree: return "channels_disagree";
    case StopCause::CoreError: return "core_error";
    case StopCause::JointLimits: return "joint_limits";
    case StopCause::SequenceGap: return "sequence_gap";
    case StopCause::ActualZone: return "actual_zone";
    case StopCause::ControllerFault: return "controller_fault";
    case StopCause::RobotCrcRate: return "robot_crc_rate";
    case StopCause::VisionCrcRate: return "vision_crc_rate";
  }
  return "unknown";
}

// Stop causes as a bit set; the hold-time rule per cause (docs/firmware.md): a cause is CLEARED
// once it has been absent for its hold time without interruption.
struct CauseTracker {
  std::uint32_t active{0};       // bit c: cause c present this cycle or not yet cleared
  Micros absent_since[kStopCauseCount]{};

  static constexpr std::uint32_t bit(StopCause c) { return 1u << static_cast<std::uint8_t>(c); }

  // present: causes raised this cycle. hold_us[c]: hold time of cause c.
  void update(std::uint32_t present, Micros now, const Micros (&hold_us)[kStopCauseCount]) {
    for (std::size_t c = 0; c < kStopCauseCount; ++c) {  // bound: kStopCauseCount
      const std::uint32_t b = 1u << c;
      if (present & b) {
        active |= b;
        absent_since[c] = now;
      } else if ((active & b) && now - absent_since[c] >= hold_us[c]) {
        active &= ~b;
      }
    }
  }
  bool any() const { return active != 0; }
  StopCategory category() const {
    StopCategory cat = StopCategory::None;
    for (std::size_t c = 0; c < kStopCauseCount; ++c)  // bound: kStopCauseCount
      if (active & (1u << c)) cat = more_severe(cat, category_of(static_cast<StopCause>(c)));
    return cat;
  }
  void clear() { *this = CauseTracker{}; }
};

}  // namespace dz::fw
