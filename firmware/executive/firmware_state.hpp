// All state of the firmware in one statically sized struct (docs/firmware.md, "Cycle"): no
// hidden state anywhere else, nothing allocated. ~70 kB in float (the core's ObstacleSet is most
// of it): give it static storage on the target.
#pragma once
#include <cstdint>

#include "firmware/channel2/channel2.hpp"
#include "firmware/config/selftest.hpp"
#include "firmware/executive/output_filter.hpp"
#include "firmware/monitors/crc_rate.hpp"
#include "firmware/monitors/limits.hpp"
#include "firmware/monitors/obey.hpp"
#include "firmware/monitors/sequence.hpp"
#include "firmware/protocol/reject.hpp"
#include "firmware/state/state_machine.hpp"
#include "safety/search/search_workspace.hpp"

namespace dz::fw {

inline constexpr std::size_t kRejectReasonSlots = proto::kRejectSlots;

struct FwCounters {
  std::uint32_t cycles{0};
  std::uint32_t state_changes{0};
  std::uint32_t state_entries[kStateCount]{};
  std::uint32_t cause_raised[kStopCauseCount]{};   // cycles in which the cause was present
  std::uint32_t cause_episodes[kStopCauseCount]{}; // absent -> present edges
  std::uint32_t faults[kFaultCauseCount]{};
  std::uint32_t robot_rejects[kRejectReasonSlots]{};   // [0] accepted
  std::uint32_t vision_rejects[kRejectReasonSlots]{};
  std::uint32_t robot_lost{0};
  std::uint32_t vision_lost{0};
  std::uint32_t c2_verdicts[4]{};   // Confirmed, Limited, Disagree, Fault
  std::uint32_t obey_violations{0};
  std::uint32_t actual_zone_violations{0};
  std::uint32_t monitor_trips{0};
  std::uint32_t resets_accepted{0};
  std::uint32_t resets_refused{0};
  std::uint32_t overruns{0};
  Micros cycle_worst_us{0};
  std::uint64_t cycle_sum_us{0};
  std::uint32_t cycle_samples{0};
  std::uint32_t cycle_hist[16]{};   // cycle-time histogram, bucket = budget / 16
};

template <class S>
struct FwState {
  SafetyState state{SafetyState::Boot};
  SafetyParams<S> params{};
  FaultCause fault{FaultCause::None};
  SelftestResult selftest{SelftestResult::Pass};
  // Inputs (last accepted).
  RobotStateIn<S> robot{};
  bool have_robot{false};
  Micros robot_rx_us{0};
  Micros robot_fresh_us{0};   // when the controller's timestamp last advanced (freeze detection)
  HumanFrameIn<S> vision{};
  bool have_vision{false};
  Micros vision_rx_us{0};
  LimitVerdict limits{LimitVerdict::Ok};
  SequenceMonitor robot_seq{};
  SequenceMonitor vision_seq{};
  CrcRateMonitor robot_crc{};   // docs/protocol.md 8.5
  CrcRateMonitor vision_crc{};
  ObeyMonitor<S> obey{};
  std::uint32_t actual_zone_consecutive{0};
  S actual_zone_delta{-1};  // the last actual-zone check's closed-form delta (< 1: collides), -1: none
  CauseTracker causes{};
  std::uint32_t last_present{0};
  // Computation.
  ObstacleSet<S> set{};
  SearchWorkspace search_ws;  // channel 1's scratch (search_workspace.hpp): static, not on the stack
  SphereCover<S> cover{};
  SphereCover<S> cover_actual{};
  SphereCover<S> cover_pruned{};  // channel 2's scratch (prune.hpp)
  S margin{0};
  S delta1{0};
  C2Outcome<S> c2{};
  S delta_verified{0};  // this cycle's delta before the output filter (0 outside RUN)
  DeltaFilter<S> out_filter{};
  S delta_sent{0};
  // Time and bookkeeping.
  bool started{false};
  Micros prev_now{0};
  Micros state_since{0};
  std::uint32_t nonce{0x1234567u};
  std::uint16_t diag_code{0};
  FwCounters counters{};
};

}  // namespace dz::fw
