// The cyclic executive (docs/firmware.md, "Cycle"): one entry, step(fw, cfg, in, now, last_cycle)
// -> outputs. All state is in FwState; time is passed in (now: monotonic us at the start of this
// cycle; last_cycle_us: how long the PREVIOUS step took, measured by the caller's HAL, so that an
// overrun is detected by the next cycle). Each cycle: (1) poll = the decoded inputs `in`,
// (2) black-channel verdicts and the sequence/limit monitors, (3) monitors, (4) delta with the
// core's product entry, (5) channel 2, (6) state machine and output, (7) the caller encodes the
// SpeedCommand (and Diagnostics when diag_due) with the protocol codecs.
#pragma once
#include <cstdint>

#include "firmware/executive/firmware_state.hpp"
#include "firmware/monitors/crc_rate.hpp"
#include "firmware/monitors/vision_margin.hpp"
#include "firmware/protocol/diagnostics.hpp"
#include "firmware/state/reset_token.hpp"

namespace dz::fw {

// Diagnostic codes of the firmware area 0x05xx (docs/firmware.md): 0x0500 + stop cause,
// 0x0580 + fault cause; the two CRC-rate causes keep the codes docs/protocol.md 6.1 gives them.
constexpr std::uint16_t diag_code_of(StopCause c) {
  return c == StopCause::RobotCrcRate    ? std::uint16_t(0x0103u)
         : c == StopCause::VisionCrcRate ? std::uint16_t(0x0104u)
                                         : std::uint16_t(0x0500u + std::uint8_t(c));
}
constexpr std::uint16_t diag_code_of(FaultCause f) { return std::uint16_t(0x0580u + std::uint8_t(f)); }

template <class S>
struct FwOutputs {
  SpeedCommandOut<S> cmd{};
  SafetyState state{SafetyState::Boot};
  bool state_changed{false};
  SafetyState previous{SafetyState::Boot};
  std::uint32_t causes{0};       // active stop causes (bit per StopCause)
  FaultCause fault{FaultCause::None};
  bool diag_due{false};
  std::uint32_t nonce{0};        // published reset nonce (valid in FAULT)
};

namespace exec_detail {

inline constexpr std::uint32_t kMaxTripCount = 1000000u;  // consecutive counters saturate here

// Cycles an obeying robot may still follow an earlier, higher command (docs/firmware.md
// "Monitors"): its reaction time T_r in whole cycles, one cycle for the command to reach it and
// one for the velocity estimate (the mean over the last interval). The obey monitor holds a
// command this long less the estimate's cycle (validate_config bounds T_r to
// kMaxHoldCycles - 1 periods; ObeyMonitor clamps its hold to kMaxHoldCycles).

template <class S>
inline std::uint32_t reaction_cycles(const FwConfig<S>& cfg) {
  const S period = S(cfg.period_us) * S(1e-6);
  return static_cast<std::uint32_t>(std::ceil(cfg.safety.braking.Tr / period)) + 2u;
}

template <class S>
inline void count_cycle_time(FwCounters& c, Micros last, Micros budget) {
  if (last > c.cycle_worst_us) c.cycle_worst_us = last;
  c.cycle_sum_us += last;
  ++c.cycle_samples;
  const Micros w = budget / 16 > 0 ? budget / 16 : 1;
  const Micros b = last / w;
  ++c.cycle_hist[b < 16 ? b : 15];
}

// Lower bound of the human-robot separation (m): segment-to-sphere distance over a sphere cover
// of the UNINFLATED shapes, minus the link clearance. Never above the true distance.
template <class S>
inline S separation_lower_bound(const LinkState<S>* links, std::size_t nl, const S* clearance,
                                const SphereCover<S>& raw) {
  ClosedFormObstacles<S> obs;
  obs.spheres = raw.s;
  obs.n_spheres = raw.n;
  S sep = std::numeric_limits<S>::infinity();
  for (std::size_t i = 0; i < nl; ++i)  // bound: kMaxLinks
    sep = std::fmin(sep, segment_obstacle_distance(links[i], obs) - clearance[i]);
  return sep;
}

template <class S>
inline Status fill_obstacles(ObstacleSet<S>& set, const HumanFrameIn<S>& v, S margin) {
  set.clear();
  for (std::size_t k = 0; k < v.n_shapes && k < kFwMaxHumanShapes; ++k) {  // bound: kFwMaxHumanShapes
    const HumanShape<S>& h = v.shapes[k];
    Status st = Status::InvalidArgument;
    switch (h.kind) {
      case HumanShapeKind::Sphere: st = set.add_sphere(h.a, h.r, margin, int(k)); break;
      case HumanShapeKind::Capsule: st = set.add_capsule(h.a, h.b, h.r, margin, int(k)); break;
      case HumanShapeKind::Polytope: st = set.add_convex(h.v, h.n_vertices, margin + h.r, int(k)); break;
    }
    if (st != Status::Ok) return st;
  }
  return v.n_shapes <= kFwMaxHumanShapes ? set.validate() : Status::CapacityExceeded;
}

template <class S>
inline JointVector<S, kMaxJoints> joints(const S* v, std::size_t n) {
  JointVector<S, kMaxJoints> j = JointVector<S, kMaxJoints>::Zero();
  for (std::size_t i = 0; i < n && i < kMaxJoints; ++i) j[Eigen::Index(i)] = v[i];  // bound: kMaxJoints
  return j;
}

// The velocity of the actual-zone check: the actual direction of motion at no more than the speed
// the last command allows, per joint: |qa_i| <= delta_sent |qd_n,i|. An obeying robot may still
// move at the speed of an earlier, higher command for its reaction time (a new vision frame can
// lower delta from 1 to 0.28 in one cycle); that speed was verified against the human of then, it
// brakes within T_r (inside every zone), and a speed above the envelope is the obey monitor's.
// Without the cap the check tripped on such a robot (dz fw-sim --command-lag 0.008, test
// fwsim_command_lag). A robot whose speed obeys but whose direction does not keeps its zone.
// A non-finite estimate stays non-finite (the closed form refuses it: a collision).
template <class S>
inline JointVector<S, kMaxJoints> actual_zone_velocity(const FwState<S>& fw, std::size_t n) {
  JointVector<S, kMaxJoints> qa = joints(fw.obey.qd_est, n);
  for (std::size_t i = 0; i < n && i < kMaxJoints; ++i) {  // bound: kMaxJoints
    const auto j = static_cast<Eigen::Index>(i);
    const S cap = fw.delta_sent * std::fabs(fw.robot.qd_n[i]);
    if (std::fabs(qa[j]) > cap) qa[j] = std::copysign(cap, qa[j]);
  }
  return qa;
}

inline void raise(std::uint32_t& present, StopCause c) { present |= CauseTracker::bit(c); }

// (2)-(3): inputs and the input monitors. Returns the causes present from the inputs alone.
template <class S>
inline std::uint32_t poll_inputs(FwState<S>& fw, const FwConfig<S>& cfg, const CycleInputs<S>& in,
                                 Micros now, ObeyVerdict& obey) {
  std::uint32_t present = 0;
  obey = ObeyVerdict::NoEstimate;
  FwCounters& c = fw.counters;
  if (in.robot.rx == RxVerdict::Rejected)
    ++c.robot_rejects[in.robot.reject_reason < kRejectReasonSlots ? in.robot.reject_reason : kRejectReasonSlots - 1];
  if (in.vision.rx == RxVerdict::Rejected)
    ++c.vision_rejects[in.vision.reject_reason < kRejectReasonSlots ? in.vision.reject_reason : kRejectReasonSlots - 1];
  // CRC reject rate of each link (docs/protocol.md 8.5), whatever else arrived this cycle.
  if (fw.robot_crc.update(crc_rejects_this_cycle(in.robot.rx, in.robot.reject_reason, in.robot.crc_rejects),
                          now, cfg.crc_reject_limit, cfg.crc_window_us))
    raise(present, StopCause::RobotCrcRate);
  if (fw.vision_crc.update(crc_rejects_this_cycle(in.vision.rx, in.vision.reject_reason, in.vision.crc_rejects),
                           now, cfg.crc_reject_limit, cfg.crc_window_us))
    raise(present, StopCause::VisionCrcRate);
  if (in.robot.rx == RxVerdict::Accepted) {
    ++c.robot_rejects[0];
    // A black-channel resync follows a link interruption (or another sender taking the link
    // over): continuity restarts there, and the interruption is a robot-watchdog cause.
    if (in.robot.resync) {
      fw.robot_seq.reset();
      raise(present, StopCause::RobotWatchdog);
    }
    const SeqVerdict sv = fw.robot_seq.accept(in.robot.seq, cfg.max_robot_gap);
    if (sv == SeqVerdict::Gap || sv == SeqVerdict::NotIncreasing) raise(present, StopCause::SequenceGap);
    if (sv != SeqVerdict::NotIncreasing) {
      // A frozen controller (timestamp not advancing) is not a live robot state.
      if (!fw.have_robot || in.robot.robot_time_us > fw.robot.robot_time_us) fw.robot_fresh_us = now;
      fw.robot = in.robot;
      fw.have_robot = true;
      fw.robot_rx_us = now;
      fw.limits = check_robot_limits(cfg.chain, fw.robot);
      if (fw.limits == LimitVerdict::Ok) {
        ObeyConfig<S> oc;
        oc.n_joints = cfg.chain.n_joints;
        for (std::size_t i = 0; i < oc.n_joints; ++i) {  // bound: kMaxJoints
          oc.decel[i] = cfg.safety.braking.mode == BrakingPolicy<S>::Adaptive
                            ? cfg.safety.braking.qdd_max[i]
                            : cfg.chain.qd_max[i] / cfg.safety.braking.Tb;
          oc.tol[i] = cfg.obey_tol[i];
        }
        oc.hold_cycles = reaction_cycles(cfg) - 1;
        oc.trip_cycles = cfg.obey_trip_cycles;
        oc.max_dt_us = cfg.robot_watchdog_us;
        obey = fw.obey.update(oc, fw.robot.q, fw.robot.qd_n, fw.robot.robot_time_us, fw.delta_sent);
        if (obey == ObeyVerdict::Violation || obey == ObeyVerdict::Trip) ++c.obey_violations;
      }
    }
  }
  c.robot_lost = fw.robot_seq.lost;
  if (in.vision.rx == RxVerdict::Accepted) {
    ++c.vision_rejects[0];
    if (in.vision.resync) {  // as for the robot link: a vision-stale cause
      fw.vision_seq.reset();
      raise(present, StopCause::VisionStale);
    }
    const SeqVerdict sv = fw.vision_seq.accept(in.vision.seq, cfg.max_vision_gap);
    if (sv == SeqVerdict::Gap || sv == SeqVerdict::NotIncreasing) raise(present, StopCause::SequenceGap);
    if (sv != SeqVerdict::NotIncreasing) {
      fw.vision = in.vision;
      fw.have_vision = true;
      fw.vision_rx_us = now;
    }
  }
  c.vision_lost = fw.vision_seq.lost;
  if (!fw.have_robot || now - fw.robot_rx_us > cfg.robot_watchdog_us ||
      now - fw.robot_fresh_us > cfg.robot_watchdog_us)
    raise(present, StopCause::RobotWatchdog);
  if (!fw.have_vision || now - fw.vision_rx_us + fw.vision.latency_us > cfg.vision_max_age_us)
    raise(present, StopCause::VisionStale);
  if (fw.have_vision && fw.vision.status == SensorStatus::Blind) raise(present, StopCause::SensorBlind);
  if (fw.have_robot && fw.limits != LimitVerdict::Ok) raise(present, StopCause::JointLimits);
  if (fw.have_robot && fw.robot.controller == ControllerStatus::Fault) raise(present, StopCause::ControllerFault);
  if (obey == ObeyVerdict::Trip) raise(present, StopCause::RobotDisobeys);
  return present;
}

// (4)-(5): delta from both channels and the zone at the actual velocity. Returns causes present.
template <class S>
inline std::uint32_t compute_delta(FwState<S>& fw, const FwConfig<S>& cfg, Micros now,
                                   bool have_estimate, S& delta_out) {
  std::uint32_t present = 0;
  delta_out = S(0);
  fw.actual_zone_delta = S(-1);
  const std::size_t n = cfg.chain.n_joints;
  const JointVector<S, kMaxJoints> q = joints(fw.robot.q, n), qd = joints(fw.robot.qd_n, n);
  WireModel<S, kMaxJoints> wire;
  LinkState<S> links[kMaxJoints + 1];
  std::size_t nl = 0;
  if (wire_model(cfg.chain, q, qd, wire) != Status::Ok || link_states(wire, links, nl) != Status::Ok) {
    raise(present, StopCause::CoreError);
    return present;
  }
  // Margin: separation lower bound from the raw shapes, age = latency + time since reception.
  if (build_cover(fw.vision.shapes, fw.vision.n_shapes, S(0), fw.cover) != Status::Ok) {
    raise(present, StopCause::CoreError);
    return present;
  }
  const S sep = separation_lower_bound(links, nl, cfg.chain.clearance, fw.cover);
  const S age = S(now - fw.vision_rx_us + fw.vision.latency_us) * S(1e-6);
  if (cycle_margin(fw.params, cfg.vision_margin, fw.vision.status, age, fw.robot.qd_n, n, sep,
                   fw.margin) != Status::Ok ||
      fill_obstacles(fw.set, fw.vision, fw.margin) != Status::Ok ||
      build_cover(fw.vision.shapes, fw.vision.n_shapes, fw.margin, fw.cover) != Status::Ok) {
    raise(present, StopCause::CoreError);
    return present;
  }
  // Channel 1: the core's product entry.
  SearchConfig<S> sc;
  sc.tolerance = cfg.search_tolerance;
  sc.compute_separation = false;
  sc.exact_per_link = false;
  const DeltaResult<S> d1 = delta_search(cfg.chain, q, qd, fw.set, fw.params, sc, fw.search_ws);
  fw.delta1 = d1.delta;
  if (d1.status != Status::Ok) {
    raise(present, StopCause::CoreError);
    return present;
  }
  // Channel 2.
  fw.c2 = channel2_check(cfg.chain, q, qd, wire, fw.cover, fw.params, d1.delta, cfg.channel2,
                         fw.cover_pruned);
  ++fw.counters.c2_verdicts[static_cast<std::uint8_t>(fw.c2.verdict) & 3u];
  if (fw.c2.verdict == C2Verdict::Fault) raise(present, StopCause::CoreError);
  if (fw.c2.verdict == C2Verdict::Disagree) raise(present, StopCause::ChannelsDisagree);
  if (present != 0) return present;
  delta_out = fw.c2.delta_out;
  if (!(delta_out > S(0))) raise(present, StopCause::HumanInZone);
  // Zone at the ACTUAL velocity against the human inflated by the margin less the human travel
  // during one reaction time plus two periods (the lag of an obeying robot, docs/firmware.md).
  if (have_estimate) {
    const JointVector<S, kMaxJoints> qa = actual_zone_velocity(fw, n);
    const S lag = cfg.safety.braking.Tr + S(2) * cfg.safety.control_period;
    const S reduced = std::fmax(S(0), fw.margin - MarginConstants<S>::kArmSpeed * lag);
    bool clear = build_cover(fw.vision.shapes, fw.vision.n_shapes, reduced, fw.cover_actual) == Status::Ok;
    WireModel<S, kMaxJoints> wa;
    clear = clear && wire_model(cfg.chain, q, qa, wa) == Status::Ok;
    if (clear) {
      const ClosedFormResult<S> ca = channel2_delta_pruned(cfg.chain, q, qa, wa, fw.cover_actual,
                                                           fw.params, fw.cover_pruned);
      clear = ca.status == Status::Ok && ca.delta >= S(1);
      fw.actual_zone_delta = ca.status == Status::Ok ? ca.delta : S(0);
    }
    if (!clear) {
      ++fw.counters.actual_zone_violations;
      if (fw.actual_zone_consecutive < kMaxTripCount) ++fw.actual_zone_consecutive;  // saturates
    } else {
      fw.actual_zone_consecutive = 0;
    }
    if (fw.actual_zone_consecutive >= cfg.actual_zone_trip_cycles) raise(present, StopCause::ActualZone);
  }
  return present;
}

template <class S>
inline bool at_standstill(const FwState<S>& fw, const FwConfig<S>& cfg) {
  if (!fw.obey.have_estimate) return false;
  for (std::size_t i = 0; i < cfg.chain.n_joints; ++i)  // bound: kMaxJoints
    if (!(std::fabs(fw.obey.qd_est[i]) <= cfg.standstill_tol)) return false;
  return true;
}

}  // namespace exec_detail

template <class S>
inline FwOutputs<S> step(FwState<S>& fw, const FwConfig<S>& cfg, const CycleInputs<S>& in,
                         Micros now, Micros last_cycle_us) {
  using namespace exec_detail;
  FwOutputs<S> out;
  FwCounters& c = fw.counters;
  ++c.cycles;
  const SafetyState before = fw.state;
  Event ev = Event::None;
  FaultCause fault = FaultCause::None;
  std::uint32_t present = 0;
  S delta = S(0);
  if (fw.started && now < fw.prev_now) fault = FaultCause::TimeWentBackwards;
  if (fw.started) count_cycle_time<S>(c, last_cycle_us, cfg.cycle_budget_us);
  if (fw.started && last_cycle_us > cfg.cycle_budget_us) {
    ++c.overruns;
    fault = FaultCause::CycleOverrun;
  }
  fw.prev_now = now;
  switch (fw.state) {
    case SafetyState::Boot:
      ev = Event::Start;
      break;
    case SafetyState::Selftest: {
      fw.selftest = run_selftest(cfg, fw.params, fw.set, fw.search_ws, fw.cover);  // FwState's scratch
      ev = fw.selftest == SelftestResult::Pass ? Event::SelftestPass : Event::SelftestFail;
      if (ev == Event::SelftestFail)
        fault = fw.selftest == SelftestResult::ConfigCrc || fw.selftest == SelftestResult::ConfigInvalid
                    ? FaultCause::SelftestConfigCrc : FaultCause::SelftestKat;
      break;
    }
    case SafetyState::Fault:
      if (in.reset.present) {
        const bool ok = in.reset.nonce == fw.nonce && in.reset.token == reset_token(cfg.crc, fw.nonce);
        ev = ok ? Event::ResetValid : Event::ResetInvalid;
        ++(ok ? c.resets_accepted : c.resets_refused);
        fw.nonce = next_nonce(fw.nonce, c.cycles);  // never reusable
      }
      break;
    case SafetyState::WaitInputs:
    case SafetyState::Run:
    case SafetyState::ProtectiveStop: {
      if (config_crc(cfg) != cfg.crc) fault = FaultCause::RuntimeConfigCrc;
      ObeyVerdict obey = ObeyVerdict::NoEstimate;
      present = poll_inputs(fw, cfg, in, now, obey);
      const std::uint32_t blocking = CauseTracker::bit(StopCause::RobotWatchdog) |
                                     CauseTracker::bit(StopCause::VisionStale) |
                                     CauseTracker::bit(StopCause::SensorBlind) |
                                     CauseTracker::bit(StopCause::JointLimits);
      if ((present & blocking) == 0)
        present |= compute_delta(fw, cfg, now, fw.obey.have_estimate, delta);
      fw.causes.update(present, now, cfg.hold_us);
      for (std::size_t k = 0; k < kStopCauseCount; ++k) {  // bound: kStopCauseCount
        const std::uint32_t b = 1u << k;
        if (present & b) ++c.cause_raised[k];
        if ((present & b) && !(fw.last_present & b)) {
          ++c.cause_episodes[k];
          ++c.monitor_trips;
        }
      }
      fw.last_present = present;
      if (fw.state == SafetyState::WaitInputs && !fw.causes.any()) ev = Event::InputsReady;
      if (fw.state == SafetyState::Run && fw.causes.any()) ev = Event::Stop;
      if (fw.state == SafetyState::ProtectiveStop) {
        if (!fw.causes.any()) ev = Event::Cleared;
        else if (now - fw.state_since > cfg.stop_escalation_us && fw.obey.have_estimate &&
                 !at_standstill(fw, cfg))
          fault = FaultCause::StopNotHonoured;
      }
      break;
    }
  }
  if (fault != FaultCause::None && fw.state != SafetyState::Fault) {
    ev = Event::Fault;
    fw.fault = fault;
    ++c.faults[static_cast<std::uint8_t>(fault)];
  }
  const SafetyState after = next_state(fw.state, ev);
  fw.started = true;
  if (after != before) {
    ++c.state_changes;
    ++c.state_entries[static_cast<std::uint8_t>(after)];
    fw.state_since = now;
    if (after == SafetyState::Fault) fw.nonce = next_nonce(fw.nonce, c.cycles);
    if (after == SafetyState::Selftest) {  // a reset or the boot: every monitor starts afresh
      const FwCounters keep = fw.counters;
      const std::uint32_t nonce = fw.nonce;
      fw.obey.reset();
      fw.robot_seq.reset();
      fw.vision_seq.reset();
      fw.robot_crc.reset();
      fw.vision_crc.reset();
      fw.causes.clear();
      fw.have_robot = fw.have_vision = false;
      fw.actual_zone_consecutive = 0;
      fw.out_filter.reset();
      fw.last_present = 0;
      fw.fault = FaultCause::None;
      fw.counters = keep;
      fw.nonce = nonce;
    }
  }
  fw.state = after;
  // (6) output: delta only in RUN (after this cycle's transition), otherwise 0 + stop request.
  SpeedCommandOut<S> cmd;
  cmd.echo_robot_seq = fw.robot_seq.have ? fw.robot_seq.last : 0u;
  cmd.safety_state = static_cast<std::uint8_t>(after);
  // The output filter may only lower delta (output_filter.hpp); outside RUN its input is 0.
  fw.delta_verified = after == SafetyState::Run ? delta : S(0);
  const S filtered = fw.out_filter.apply(fw.delta_verified, now, cfg.delta_filter);
  if (after == SafetyState::Run) {
    cmd.delta = filtered;
    cmd.stop_request = false;
    cmd.category = StopCategory::None;
  } else {
    cmd.delta = S(0);
    cmd.stop_request = true;
    cmd.category = after == SafetyState::Fault ? StopCategory::Cat0
                   : after == SafetyState::ProtectiveStop ? fw.causes.category()
                                                          : StopCategory::Cat1;
  }
  std::uint16_t code = 0;
  if (after == SafetyState::Fault) {
    code = diag_code_of(fw.fault);
  } else {
    for (std::size_t k = 0; k < kStopCauseCount && code == 0; ++k)  // bound: kStopCauseCount
      if (fw.causes.active & (1u << k)) code = diag_code_of(static_cast<StopCause>(k));
  }
  cmd.diag_code = code;
  fw.diag_code = code;
  fw.delta_sent = cmd.delta;
  out.cmd = cmd;
  out.state = after;
  out.previous = before;
  out.state_changed = after != before;
  out.causes = fw.causes.active;
  out.fault = fw.fault;
  out.nonce = fw.nonce;
  out.diag_due = cfg.diag_period_cycles > 0 && c.cycles % cfg.diag_period_cycles == 0;
  return out;
}

// Typical cycle time: the histogram bucket holding the median sample (upper edge, us).
inline Micros typical_cycle_us(const FwCounters& c, Micros budget) {
  const Micros w = budget / 16 > 0 ? budget / 16 : 1;
  std::uint32_t acc = 0;
  for (std::size_t b = 0; b < 16; ++b) {  // bound: 16 buckets
    acc += c.cycle_hist[b];
    if (2u * acc >= c.cycle_samples && c.cycle_samples > 0) return (b + 1) * w;
  }
  return 0;
}

// The Diagnostics PDU fields of docs/protocol.md section 6 from the counters.
template <class S>
inline proto::DiagnosticsPdu diagnostics(const FwState<S>& fw, const FwConfig<S>& cfg) {
  proto::DiagnosticsPdu d;
  switch (fw.state) {
    case SafetyState::Run: d.safety_state = proto::SafetyState::Run; break;
    case SafetyState::ProtectiveStop: d.safety_state = proto::SafetyState::SafeStop; break;
    case SafetyState::Fault: d.safety_state = proto::SafetyState::Fault; break;
    default: d.safety_state = proto::SafetyState::Startup; break;
  }
  if (fw.state == SafetyState::Run && fw.vision.status == SensorStatus::Degraded)
    d.safety_state = proto::SafetyState::Degraded;
  const FwCounters& c = fw.counters;
  d.last_diagnostic_code = fw.diag_code;
  d.cycles = c.cycles;
  d.state_changes = c.state_changes;
  d.monitor_trips = c.monitor_trips;
  const Micros worst = c.cycle_worst_us < 4000000u ? c.cycle_worst_us : 4000000u;
  d.cycle_time_worst_ns = static_cast<std::uint32_t>(worst * 1000u);
  d.cycle_time_typical_ns = static_cast<std::uint32_t>(typical_cycle_us(c, cfg.cycle_budget_us) * 1000u);
  d.reset_nonce = fw.state == SafetyState::Fault ? fw.nonce : 0u;  // docs/protocol.md 6.2
  d.links[0].lost = c.robot_lost;
  d.links[1].lost = c.vision_lost;
  for (std::size_t r = 0; r < kRejectReasonSlots; ++r) {  // bound: kRejectReasonSlots
    d.links[0].counters[r] = c.robot_rejects[r];
    d.links[1].counters[r] = c.vision_rejects[r];
  }
  return d;
}

}  // namespace dz::fw
