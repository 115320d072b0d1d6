// dzfw-replay: firmware replays on the host (docs/firmware-replay.md). Host only.
//   generate --scene ci|full --out FILE.dzfr   record the closed in-process loop of the firmware
//                                              tests (tests/firmware/fw_harness.hpp), deterministic
//   run FILE.dzfr --out OUT.dzfo [--trace CSV]  replay through the host float build; every cycle's
//                                              outputs must equal the recorded ones bit for bit;
//                                              --trace: one CSV row of monitor internals per cycle
//                                              --profile A:B: callgrind collects only the step()
//                                              calls of cycles A..B (run under valgrind
//                                              --tool=callgrind --collect-atstart=no)
//   compare FILE.dzfr OUT.dzfo [--budget N] [--selftest-budget N] [--report DIR]
//                                              outputs of another replay (the target image
//                                              dz_fw_replay) against the recording, bit for bit,
//                                              and the instructions per step() against N
// exit: 0 ok, 1 parity mismatch or budget exceeded, 2 usage or file error.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <valgrind/callgrind.h>

#include "sim/dzfw/replay_io.hpp"
#include "tests/firmware/fw_harness.hpp"

namespace {

using namespace dz;
using H = fw::test::Harness<float>;

const char* kUsage =
    "usage: dzfw-replay generate --scene ci|full --out FILE.dzfr\n"
    "       dzfw-replay run FILE.dzfr --out OUT.dzfo [--trace CSV] [--profile FIRST:LAST]\n"
    "       dzfw-replay compare FILE.dzfr OUT.dzfo [--budget N] [--selftest-budget N] [--report DIR]\n"
    "  scenes: ci   boot, clean run, a human walking into the zone, vision blind, a cycle\n"
    "               overrun with refused and accepted resets (about 2 100 cycles)\n"
    "          full ci, then every fault of the firmware tests in turn, 10^4 clean cycles and a\n"
    "               human of 32 capsules (the vision capacity) walking into the zone (about 19 000)\n"
    "  --budget N           instructions per step() of every cycle but SELFTEST (default 480000:\n"
    "                       the 1 ms cycle budget of a 480 MHz Cortex-M7 at one instruction per\n"
    "                       clock, docs/firmware.md \"Cycle time\"); 0: report only\n"
    "  --selftest-budget N  the same for the SELFTEST cycle (default 480000); 0: report only\n"
    "  --profile A:B        under valgrind --tool=callgrind --collect-atstart=no: collect only\n"
    "                       the step() calls of cycles A..B\n"
    "exit: 0 ok, 1 parity mismatch or budget exceeded, 2 usage or file error\n";

int usage(const char* what) {
  std::fprintf(stderr, "dzfw-replay: %s\n%s", what, kUsage);
  return 2;
}

// ---- generate -------------------------------------------------------------------------------
struct Scene {
  H h;
  fwhost::ReplayRecorder rec;
  bool ok{true};
  void record() { ok = ok && rec.add(h.in, h.now, h.last_cycle_us, h.out, h.fw); }
  void cycles(int n) {
    for (int k = 0; k < n; ++k) {
      h.cycle();
      record();
    }
  }
  template <class P>
  void until(P pred, int max_cycles) {
    for (int k = 0; k < max_cycles; ++k) {
      h.cycle();
      record();
      if (pred()) return;
    }
  }
  // One step() outside the harness's world model (the reset requests), recorded.
  void raw_step(const fw::ResetRequestIn& r) {
    h.in.robot.rx = fw::RxVerdict::None;
    h.in.vision.rx = fw::RxVerdict::None;
    h.in.reset = r;
    h.now += 2000;
    h.out = fw::step(h.fw, h.cfg, h.in, h.now, h.last_cycle_us);
    record();
    h.in.reset = fw::ResetRequestIn{};
  }
  bool run_state(fw::SafetyState s) const { return h.out.state == s; }
};

void scene_ci(Scene& s) {
  H& h = s.h;
  s.until([&] { return s.run_state(fw::SafetyState::Run); }, 2000);  // BOOT, SELFTEST, WAIT_INPUTS
  s.cycles(300);
  // A human walking into the zone (the closest, most expensive cycles) and out again.
  h.human_max_x = -1.0;
  h.human_speed = 1.0;
  s.cycles(900);
  h.human_max_x = -2.2;
  h.human_min_x = -3.0;
  h.human_phase = 0;
  s.until([&] { return s.run_state(fw::SafetyState::Run); }, 1000);
  // Vision blind: a protective stop, then recovery.
  h.blind = true;
  s.cycles(40);
  h.blind = false;
  s.until([&] { return s.run_state(fw::SafetyState::Run); }, 1000);
  // A cycle overrun (latched FAULT), a refused and an accepted reset, back to RUN.
  h.last_cycle_us = h.cfg.cycle_budget_us + 1;
  s.cycles(1);
  h.last_cycle_us = 200;
  const std::uint32_t cur = h.out.nonce;
  s.raw_step({true, cur, fw::reset_token(h.cfg.crc, cur) ^ 1u});
  s.raw_step({true, h.out.nonce, fw::reset_token(h.cfg.crc, h.out.nonce)});
  s.until([&] { return s.run_state(fw::SafetyState::Run); }, 2000);
  s.cycles(50);
}

void scene_full(Scene& s) {
  scene_ci(s);
  H& h = s.h;
  // Not robot_rejected: the harness rejects with "CRC mismatch", and more than one CRC reject
  // per hour is a protective stop for the rest of the window (docs/protocol.md 8.5).
  struct Fault { void (*inject)(H&); void (*clear)(H&); };
  const Fault faults[] = {
      {[](H& x) { x.vision_silent = true; }, [](H& x) { x.vision_silent = false; }},
      {[](H& x) { x.robot_silent = true; }, [](H& x) { x.robot_silent = false; }},
      {[](H& x) { x.freeze = true; }, [](H& x) { x.freeze = false; }},
      {[](H& x) { x.controller_fault = true; }, [](H& x) { x.controller_fault = false; }},
      {[](H& x) { x.q_offset0 = 7.0; }, [](H& x) { x.q_offset0 = 0.0; }},
      {[](H& x) { x.robot_seq_skip = 10; }, [](H&) {}},
      {[](H& x) { x.bad_shape = true; }, [](H& x) { x.bad_shape = false; }},
      {[](H& x) { x.plate = true; }, [](H& x) { x.plate = false; }},
      {[](H& x) { x.degraded = true; }, [](H& x) { x.degraded = false; }},
      {[](H& x) { x.reverse = true; x.human_max_x = -1.8; },
       [](H& x) { x.reverse = false; x.human_max_x = -2.2; x.human_phase = 0; }},
  };
  for (const Fault& f : faults) {
    f.inject(h);
    s.cycles(150);
    f.clear(h);
    s.until([&] { return s.run_state(fw::SafetyState::Run); }, 4000);
    s.cycles(20);
  }
  s.cycles(10000);
  // At the vision capacity: 32 capsules (the 6 of the human + 26 around the torso), walking
  // into the zone and out again: the most expensive cycles of the scene.
  h.extra_shapes = int(fw::kFwMaxHumanShapes) - 6;
  s.cycles(200);
  h.human_max_x = -1.0;
  h.human_speed = 1.0;
  h.human_phase = 0;
  s.cycles(900);
  h.human_max_x = -2.2;
  h.human_min_x = -3.0;
  h.human_phase = 0;
  s.until([&] { return s.run_state(fw::SafetyState::Run); }, 2000);
  s.cycles(50);
}

int cmd_generate(const std::vector<std::string>& a) {
  std::string scene = "ci", out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == "--scene" && i + 1 < a.size()) scene = a[++i];
    else if (a[i] == "--out" && i + 1 < a.size()) out = a[++i];
    else return usage(("unknown or incomplete option '" + a[i] + "'").c_str());
  }
  if (out.empty() || (scene != "ci" && scene != "full")) return usage("generate needs --scene ci|full and --out");
  static Scene s;  // the harness holds ~0.1 MB of firmware state
  std::string err;
  if (!s.rec.open(out, s.h.cfg, err)) { std::fprintf(stderr, "dzfw-replay: %s\n", err.c_str()); return 2; }
  if (scene == "ci") scene_ci(s); else scene_full(s);
  const std::uint32_t n = s.rec.count();
  if (!s.rec.close() || !s.ok) { std::fprintf(stderr, "dzfw-replay: cannot write '%s'\n", out.c_str()); return 2; }
  std::printf("dzfw-replay: generated %s: scene %s, %u cycles, final state %u, state changes %u\n",
              out.c_str(), scene.c_str(), n, static_cast<unsigned>(s.h.out.state), s.h.fw.counters.state_changes);
  return 0;
}

// ---- run / compare --------------------------------------------------------------------------
struct Replay {
  replay::Cfg cfg;
  std::vector<replay::CycleOutputs> expected;
  std::vector<fw::SafetyState> before;  // state at the start of each cycle (from the recording)
  fwhost::RecordFile file;
};

bool load_replay(const std::string& path, Replay& r, std::string& err) {
  if (!fwhost::read_records(path, replay::kMagicReplay, r.file, err)) return false;
  replay::Reader cr(r.file.records[0].data(), r.file.records[0].size());
  if (!replay::decode_config(cr, r.cfg)) { err = path + ": malformed configuration record"; return false; }
  return true;
}

void print_mismatch(const replay::CycleOutputs& got, const replay::CycleOutputs& want) {
  auto bits = [](float x) { std::uint32_t u; std::memcpy(&u, &x, 4); return u; };
  std::fprintf(stderr,
               "dzfw-replay: MISMATCH cycle %u: state %u/%u causes 0x%x/0x%x fault %u/%u delta 0x%08x/0x%08x "
               "delta1 0x%08x/0x%08x margin 0x%08x/0x%08x code 0x%04x/0x%04x (got/want)\n",
               got.index, got.state, want.state, got.causes, want.causes, got.fault, want.fault,
               bits(got.delta), bits(want.delta), bits(got.delta1), bits(want.delta1), bits(got.margin),
               bits(want.margin), got.diag_code, want.diag_code);
}

// The actual-zone check's slack for --trace: the largest factor f <= 2 such that the zone at f
// times the check's velocity (actual_zone_velocity: q̇_est capped at the command) is clear
// against this cycle's reduced cover (1: the check's limit; < 1: it collided), from the closed
// form at twice that velocity. -1: no check this cycle or the closed form failed.
double actual_zone_factor(const fw::FwConfig<float>& cfg, const fw::FwState<float>& s) {
  if (!(s.actual_zone_delta >= 0.0f)) return -1;
  const std::size_t n = cfg.chain.n_joints;
  const JointVector<float, kMaxJoints> q = fw::exec_detail::joints(s.robot.q, n);
  const JointVector<float, kMaxJoints> qa = 2.0f * fw::exec_detail::actual_zone_velocity(s, n);
  WireModel<float, kMaxJoints> wa;
  static fw::SphereCover<float> scratch;
  if (wire_model(cfg.chain, q, qa, wa) != Status::Ok) return -1;
  const ClosedFormResult<float> r = fw::channel2_delta_pruned(cfg.chain, q, qa, wa, s.cover_actual, s.params, scratch);
  return r.status == Status::Ok ? 2.0 * double(r.delta) : -1;
}

int cmd_run(const std::vector<std::string>& a) {
  std::string in, out, trace_path;
  std::uint32_t prof_first = 1, prof_last = 0;  // empty range: no profiling
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == "--out" && i + 1 < a.size()) out = a[++i];
    else if (a[i] == "--trace" && i + 1 < a.size()) trace_path = a[++i];
    else if (a[i] == "--profile" && i + 1 < a.size()) {
      unsigned first = 0, last = 0;
      char tail = 0;
      if (std::sscanf(a[++i].c_str(), "%u:%u%c", &first, &last, &tail) != 2 || first > last)
        return usage("--profile needs FIRST:LAST cycle indices");
      prof_first = first;
      prof_last = last;
    }
    else if (in.empty() && a[i].rfind("--", 0) != 0) in = a[i];
    else return usage(("unknown or incomplete option '" + a[i] + "'").c_str());
  }
  if (in.empty() || out.empty()) return usage("run needs FILE.dzfr and --out");
  static Replay r;
  std::string err;
  if (!load_replay(in, r, err)) { std::fprintf(stderr, "dzfw-replay: %s\n", err.c_str()); return 2; }
  static fw::FwState<float> state;
  static replay::In inputs;
  std::FILE* f = std::fopen(out.c_str(), "wb");
  if (f == nullptr) { std::fprintf(stderr, "dzfw-replay: cannot create '%s'\n", out.c_str()); return 2; }
  std::uint8_t h[replay::kHeaderBytes];
  replay::write_header(h, replay::kMagicOutputs, r.file.count);
  bool wrote = std::fwrite(h, 1, sizeof h, f) == sizeof h;
  std::vector<std::uint8_t> buf(512);
  std::uint32_t mismatches = 0;
  std::FILE* tr = trace_path.empty() ? nullptr : std::fopen(trace_path.c_str(), "w");
  if (!trace_path.empty() && tr == nullptr) {
    std::fprintf(stderr, "dzfw-replay: cannot create '%s'\n", trace_path.c_str());
    std::fclose(f);
    return 2;
  }
  if (tr != nullptr)
    std::fputs("cycle,now_us,state,causes,delta_sent,delta_verified,delta1,c2_verdict,margin,"
               "actual_zone_delta,actual_zone_consecutive,obey_estimate,qd_est_max,robot_ts_us,"
               "robot_rx_us,vision_rx_us,vision_seq,applied_delta,actual_zone_factor\n", tr);
  for (std::uint32_t k = 0; k < r.file.count; ++k) {
    const std::vector<std::uint8_t>& rec = r.file.records[k + 1];
    replay::Reader rd(rec.data(), rec.size());
    fw::Micros now = 0, last = 0;
    replay::CycleOutputs want;
    if (!replay::decode_cycle(rd, inputs, now, last, want) || want.index != k) {
      std::fprintf(stderr, "dzfw-replay: %s: malformed cycle record %u\n", in.c_str(), k);
      std::fclose(f);
      return 2;
    }
    const bool prof = k >= prof_first && k <= prof_last;
    if (prof) CALLGRIND_TOGGLE_COLLECT;
    const fw::FwOutputs<float> o = fw::step(state, r.cfg, inputs, now, last);
    if (prof) CALLGRIND_TOGGLE_COLLECT;
    const replay::CycleOutputs got = replay::outputs_of(k, o, state);
    if (tr != nullptr) {
      float qd_max = 0.0f;
      for (std::size_t i = 0; i < r.cfg.chain.n_joints; ++i)
        qd_max = std::max(qd_max, std::fabs(state.obey.qd_est[i]));
      std::fprintf(tr, "%u,%llu,%u,0x%x,%.6f,%.6f,%.6f,%u,%.6f,%.6f,%u,%d,%.6f,%llu,%llu,%llu,%u,%.6f,%.4f\n", k,
                   static_cast<unsigned long long>(now), static_cast<unsigned>(o.state), o.causes,
                   double(state.delta_sent), double(state.delta_verified), double(state.delta1),
                   static_cast<unsigned>(state.c2.verdict), double(state.margin), double(state.actual_zone_delta),
                   state.actual_zone_consecutive, state.obey.have_estimate ? 1 : 0, double(qd_max),
                   static_cast<unsigned long long>(state.robot.robot_time_us),
                   static_cast<unsigned long long>(state.robot_rx_us),
                   static_cast<unsigned long long>(state.vision_rx_us), state.vision.seq,
                   double(state.robot.delta_applied), actual_zone_factor(r.cfg, state));
    }
    if (!replay::parity_equal(got, want)) {
      if (mismatches < 10) print_mismatch(got, want);
      ++mismatches;
    }
    replay::Writer w(buf.data() + 4, buf.size() - 8);
    const bool enc = replay::encode_result(got, w);
    const std::size_t n = replay::frame_record(buf.data(), w.size());
    wrote = wrote && enc && std::fwrite(buf.data(), 1, n, f) == n;
  }
  wrote = std::fclose(f) == 0 && wrote;
  if (tr != nullptr && std::fclose(tr) != 0) wrote = false;
  if (!wrote) { std::fprintf(stderr, "dzfw-replay: cannot write '%s'\n", out.c_str()); return 2; }
  std::printf("dzfw-replay: host float replay of %s: %u cycles, %u mismatches against the recording\n",
              in.c_str(), r.file.count, mismatches);
  return mismatches == 0 ? 0 : 1;
}

std::uint32_t median(std::vector<std::uint32_t> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

int cmd_compare(const std::vector<std::string>& a) {
  std::string in, res, report;
  std::uint32_t budget = 480000, selftest_budget = 480000;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == "--budget" && i + 1 < a.size()) budget = static_cast<std::uint32_t>(std::strtoul(a[++i].c_str(), nullptr, 10));
    else if (a[i] == "--selftest-budget" && i + 1 < a.size())
      selftest_budget = static_cast<std::uint32_t>(std::strtoul(a[++i].c_str(), nullptr, 10));
    else if (a[i] == "--report" && i + 1 < a.size()) report = a[++i];
    else if (a[i].rfind("--", 0) != 0 && in.empty()) in = a[i];
    else if (a[i].rfind("--", 0) != 0 && res.empty()) res = a[i];
    else return usage(("unknown or incomplete option '" + a[i] + "'").c_str());
  }
  if (in.empty() || res.empty()) return usage("compare needs FILE.dzfr and OUT.dzfo");
  static Replay r;
  fwhost::RecordFile outs;
  std::string err;
  if (!load_replay(in, r, err) || !fwhost::read_records(res, replay::kMagicOutputs, outs, err)) {
    std::fprintf(stderr, "dzfw-replay: %s\n", err.c_str());
    return 2;
  }
  if (outs.count != r.file.count) {
    std::fprintf(stderr, "dzfw-replay: %s has %u cycles, %s %u\n", res.c_str(), outs.count, in.c_str(), r.file.count);
    return 1;
  }
  static replay::In inputs;
  std::vector<std::uint32_t> all, run, stopped;
  std::uint32_t mismatches = 0, worst = 0, worst_at = 0, selftest = 0, selftest_at = 0, max_stack = 0;
  std::FILE* csv = nullptr;
  if (!report.empty()) {
    csv = std::fopen((report + "/fw-replay.csv").c_str(), "w");
    if (csv == nullptr) { std::fprintf(stderr, "dzfw-replay: cannot write into '%s'\n", report.c_str()); return 2; }
    std::fprintf(csv, "cycle,state_before,state,causes,delta,instructions,stack_bytes\n");
  }
  std::uint32_t state_before = static_cast<std::uint32_t>(fw::SafetyState::Boot);
  for (std::uint32_t k = 0; k < r.file.count; ++k) {
    replay::Reader rd(r.file.records[k + 1].data(), r.file.records[k + 1].size());
    replay::Reader ro(outs.records[k].data(), outs.records[k].size());
    fw::Micros now = 0, last = 0;
    replay::CycleOutputs want, got;
    if (!replay::decode_cycle(rd, inputs, now, last, want) || !replay::decode_result(ro, got)) {
      std::fprintf(stderr, "dzfw-replay: malformed record %u\n", k);
      return 2;
    }
    if (!replay::parity_equal(got, want)) {
      if (mismatches < 10) print_mismatch(got, want);
      ++mismatches;
    }
    const std::uint32_t n = got.instructions;
    all.push_back(n);
    if (state_before == static_cast<std::uint32_t>(fw::SafetyState::Selftest)) {
      selftest = std::max(selftest, n);
      selftest_at = k;
    } else if (n > worst) {
      worst = n;
      worst_at = k;
    }
    if (state_before == static_cast<std::uint32_t>(fw::SafetyState::Run)) run.push_back(n);
    if (state_before == static_cast<std::uint32_t>(fw::SafetyState::ProtectiveStop)) stopped.push_back(n);
    max_stack = std::max(max_stack, got.stack_bytes);
    if (csv != nullptr)
      std::fprintf(csv, "%u,%u,%u,0x%x,%.6f,%u,%u\n", k, state_before, got.state, got.causes,
                   double(got.delta), n, got.stack_bytes);
    state_before = got.state;
  }
  if (csv != nullptr) std::fclose(csv);
  const bool over = (budget != 0 && worst > budget) || (selftest_budget != 0 && selftest > selftest_budget);
  const auto above = [&](std::uint32_t n) {
    return std::count_if(all.begin(), all.end(), [n](std::uint32_t x) { return x > n; });
  };
  std::printf("dzfw-replay: %u cycles, %u parity mismatches (outputs bit-identical to the recording: %s)\n",
              r.file.count, mismatches, mismatches == 0 ? "yes" : "NO");
  std::printf("dzfw-replay: instructions per step(): median %u, worst %u (cycle %u) excluding SELFTEST; "
              "RUN median %u (%zu cycles), PROTECTIVE_STOP median %u (%zu cycles); SELFTEST worst %u (cycle %u)\n",
              median(all), worst, worst_at, median(run), run.size(), median(stopped), stopped.size(), selftest,
              selftest_at);
  std::printf("dzfw-replay: cycles above 480000 instructions (1 ms at 480 MHz): %ld, above 960000 (2 ms): %ld; "
              "stack high water max %u B\n",
              long(above(480000)), long(above(960000)), max_stack);
  std::printf("dzfw-replay: budget %u (0 = report only), SELFTEST budget %u: %s\n", budget, selftest_budget,
              over ? "EXCEEDED" : "within");
  return mismatches == 0 && !over ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage("no command");
  const std::string cmd = argv[1];
  const std::vector<std::string> rest(argv + 2, argv + argc);
  if (cmd == "--help" || cmd == "-h") { std::fputs(kUsage, stdout); return 0; }
  if (cmd == "generate") return cmd_generate(rest);
  if (cmd == "run") return cmd_run(rest);
  if (cmd == "compare") return cmd_compare(rest);
  return usage(("unknown command '" + cmd + "'").c_str());
}
