#include "sim/fwsim/fw_sim.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "firmware/executive/executive.hpp"
#include "hal/api/memory_transports.hpp"
#include "sim/dzfw/fw_host.hpp"
#include "sim/emu/pdu_port.hpp"
#include "sim/emu/robot_model.hpp"
#include "sim/emu/vision_model.hpp"
#include "sim/referee/segment_distance.hpp"

namespace dz::fwsim {
namespace {

constexpr std::uint64_t kStartUs = 1000000000ull;  // virtual CLOCK_MONOTONIC at the parties' start
constexpr std::uint64_t kPeriodUs = 2000;          // the robot link's period (emulators and firmware)
constexpr double kFirstStopAfter = 4.0;            // s: the first stop after this is the profile landmark
// Robot link: RobotState, SpeedCommand and Diagnostics are small; 16 deep holds a reordered block.
using RobotWire = hal::MemoryDatagramLink<16, proto::kDiagnosticsPduBytes + 64>;
// Vision link: whole HumanFrames; 8 deep holds the delay fault's queue of one window.
using VisionWire = hal::MemoryDatagramLink<8, proto::kMaxPduBytes>;

// Static storage as in dzfw (FwState ~70 kB); run_fw_sim is not re-entrant.
fw::FwState<float> g_fw;
fw::CycleInputs<float> g_in;

// Exact distance (double) of the firmware's inputs this cycle: the robot's link segments at the
// decoded q minus their clearance against the decoded capsules inflated by the cycle's margin
// (m; < 0: an inflated shape touches a link even at delta = 0). A diagnostic of the two channels'
// verdicts (docs/firmware.md "Channel 2 disagreement on the demo"), not part of the firmware.
double inflated_gap(const sim::DemoScenario& d, const fw::FwState<float>& fw) {
  if (!fw.have_vision || fw.vision.n_shapes == 0) return 1e9;
  std::vector<sim::Capsule> caps;
  for (std::size_t k = 0; k < fw.vision.n_shapes && k < fw::kFwMaxHumanShapes; ++k) {
    const fw::HumanShape<float>& h = fw.vision.shapes[k];
    if (h.kind != fw::HumanShapeKind::Capsule) continue;
    caps.push_back(sim::Capsule{h.a.cast<double>(), h.b.cast<double>(), double(h.r) + double(fw.margin)});
  }
  sim::JointVec q = sim::JointVec::Zero();
  for (std::size_t i = 0; i < d.chain.n_joints; ++i) q[Eigen::Index(i)] = double(fw.robot.q[i]);
  return sim::robot_capsule_distance(d.chain, q, caps);
}
// The index of the link segment closest to the inflated capsules (see inflated_gap).
int inflated_gap_link(const sim::DemoScenario& d, const fw::FwState<float>& fw) {
  WireModel<double, kMaxJoints> w;
  sim::JointVec q = sim::JointVec::Zero();
  for (std::size_t i = 0; i < d.chain.n_joints; ++i) q[Eigen::Index(i)] = double(fw.robot.q[i]);
  if (!fw.have_vision || wire_model(d.chain, q, sim::JointVec::Zero(), w) != Status::Ok) return -1;
  double best = 1e9;
  int link = -1;
  for (std::size_t i = 0; i + 1 < w.n_frames; ++i)
    for (std::size_t k = 0; k < fw.vision.n_shapes && k < fw::kFwMaxHumanShapes; ++k) {
      const fw::HumanShape<float>& h = fw.vision.shapes[k];
      const double g = sim::segment_distance(w.origin[i], w.origin[i + 1], h.a.cast<double>(), h.b.cast<double>()) -
                       double(h.r) - double(fw.margin) - d.chain.clearance[i];
      if (g < best) {
        best = g;
        link = int(i);
      }
    }
  return link;
}

void write_cycles_header(std::FILE* f) {
  std::fputs("t,delta,delta_verified,delta1,delta2,c2_verdict,margin,inflated_gap,gap_link,state,causes,code,separation,delta_ref,violation,s,tau\n", f);
}

}  // namespace

FwSimSummary run_fw_sim(const FwSimOptions& o, const FwSimOutputs& out) {
  sim::DemoOptions dopt;
  dopt.bvh_path = o.bvh;
  const sim::DemoScenario d = sim::make_demo_scenario(dopt);
  const auto robot_wire = std::make_unique<RobotWire>();
  const auto vision_wire = std::make_unique<VisionWire>();
  emu::DatagramPduPort fw_robot(robot_wire->a()), emu_robot(robot_wire->b());
  emu::DatagramPduPort fw_vision(vision_wire->a()), emu_vision(vision_wire->b());
  emu::LaggedPduPort emu_robot_lagged(emu_robot, static_cast<std::uint64_t>(std::llround(o.command_lag * 1e6)));
  emu::RobotEmu robot(d, o.robot_faults, o.cell, kStartUs, emu_robot_lagged, out.robot_log);
  emu::VisionEmu vision(d, o.vision_faults, o.cell, kStartUs, o.latency, emu_vision);
  const std::uint16_t session = static_cast<std::uint16_t>((kStartUs ^ (kStartUs >> 16)) % 0xFFFE + 1);
  fwhost::FwLinks links(o.cfg, fwhost::FwLinkOptions{o.cell, 1000, 20000, session, out.fw_log});
  g_fw = fw::FwState<float>{};
  g_in = fw::CycleInputs<float>{};
  if (out.cycles_csv) write_cycles_header(out.cycles_csv);
  if (out.robot_csv) emu::write_trace_header(out.robot_csv);
  if (out.fw_log)
    std::fprintf(out.fw_log, "dzfw: start fw-sim (virtual time) config crc=0x%08x period_us=%llu latency=%.3f\n",
                 o.cfg.crc, static_cast<unsigned long long>(o.cfg.period_us), o.latency);

  FwSimSummary sum;
  const std::uint64_t epoch = kStartUs + static_cast<std::uint64_t>(std::llround(o.lead_in * 1e6));
  const std::uint64_t ticks = static_cast<std::uint64_t>(std::llround((o.lead_in + o.seconds) * 1e6)) / kPeriodUs;
  double prev_delta = 0;
  const emu::FaultWindow* last_rf = nullptr;
  const emu::FaultWindow* last_vf = nullptr;
  for (std::uint64_t k = 0; k < ticks; ++k) {  // bound: ticks (the run's length)
    const std::uint64_t now = kStartUs + k * kPeriodUs;
    const double t = (double(now) - double(epoch)) * 1e-6;
    if (out.robot_log) {
      emu::log_fault_edges(o.robot_faults, t, last_rf, out.robot_log);
      emu::log_fault_edges(o.vision_faults, t, last_vf, out.robot_log);
    }
    if (!vision.period(t, now)) throw std::runtime_error("fw-sim: a capsule is not representable on the wire");
    emu::RobotTraceRow row;
    if (!robot.period(t, now, k + 1, row)) throw std::runtime_error("fw-sim: a joint is not representable on the wire");
    if (out.robot_csv) emu::write_trace_row(out.robot_csv, row);
    links.poll(fw_robot, fw_vision, now, t, g_fw.state == fw::SafetyState::Fault, g_in);
    // The cycle time is not modelled: the caller's measurement of step() is passed as 0.
    const fw::FwOutputs<float> fo = fw::step(g_fw, o.cfg, g_in, now, 0);
    links.send(fw_robot, g_fw, fo, now);
    links.log_change(out.fw_log, fo, t);
    if (t < 0) continue;
    const bool run = fo.state == fw::SafetyState::Run;
    const double delta = double(fo.cmd.delta);
    const double verified = double(g_fw.delta_verified);
    ++sum.cycles;
    if (delta <= 0) ++sum.zero_cycles;
    if ((delta > 0) != (prev_delta > 0)) ++sum.transitions;
    sum.total_variation += std::fabs(delta - prev_delta);
    if (delta < verified) ++sum.filter_lowered;
    if (run && (delta > verified || delta > double(g_fw.c2.delta_out) || delta > double(g_fw.delta1)))
      ++sum.raw_exceeded;
    if (!run && delta != 0) ++sum.raw_exceeded;
    if (fo.cmd.stop_request && sum.first_stop < 0 && t > kFirstStopAfter) sum.first_stop = t;
    prev_delta = delta;
    if (out.cycles_csv)
      std::fprintf(out.cycles_csv, "%.3f,%.5f,%.5f,%.5f,%.5f,%u,%.4f,%.5f,%d,%s,0x%03x,0x%04x,%.4f,%.5f,%d,%.5f,%.4f\n", t,
                   delta, verified, double(g_fw.delta1), double(g_fw.c2.delta2_lo),
                   static_cast<unsigned>(g_fw.c2.verdict), double(g_fw.margin), inflated_gap(d, g_fw),
                   inflated_gap_link(d, g_fw),
                   fwhost::state_name(fo.state), fo.causes, fo.cmd.diag_code, row.separation, row.delta_ref,
                   row.violation ? 1 : 0, row.s, row.tau);
  }
  const fw::FwCounters& c = g_fw.counters;
  sum.violations = robot.violations();
  sum.contacts = robot.contacts();
  sum.min_separation = robot.min_separation();
  sum.tau = robot.plant_state().tau;
  sum.state_changes = c.state_changes;
  for (int i = 0; i < 4; ++i) sum.c2_verdicts[i] = c.c2_verdicts[i];
  if (out.fw_log) {
    std::fprintf(out.fw_log, "dzfw: summary cycles=%u state=%s state_changes=%u monitor_trips=%u overruns=%u "
                             "send_errors=%llu last_code=0x%04x\n",
                 c.cycles, fwhost::state_name(links.state()), c.state_changes, c.monitor_trips, c.overruns,
                 static_cast<unsigned long long>(links.send_errors()), g_fw.diag_code);
    links.print_summary(out.fw_log, c);
    std::fprintf(out.fw_log,
                 "fw-sim: summary cycles=%llu violations=%llu contacts=%llu min_separation=%.4f tau=%.3f "
                 "zero_cycles=%llu transitions=%llu total_variation=%.2f filter_lowered=%llu raw_exceeded=%llu "
                 "first_stop=%.3f\n",
                 static_cast<unsigned long long>(sum.cycles), static_cast<unsigned long long>(sum.violations),
                 static_cast<unsigned long long>(sum.contacts), sum.min_separation, sum.tau,
                 static_cast<unsigned long long>(sum.zero_cycles), static_cast<unsigned long long>(sum.transitions),
                 sum.total_variation, static_cast<unsigned long long>(sum.filter_lowered),
                 static_cast<unsigned long long>(sum.raw_exceeded), sum.first_stop);
  }
  return sum;
}

}  // namespace dz::fwsim
