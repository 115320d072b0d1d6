// In-process closed loop for the executive tests: a robot that follows a path at the commanded
// speed scaling (q = q0 + A sin(w s), ds/dt = delta received one cycle earlier), a human of
// capsules walking towards and away from the robot, a vision unit at 30 Hz with 20 ms latency,
// simulated time. Fault injection through the switches below. No heap in step() or here.
#pragma once
#include <chrono>
#include <cmath>

#include "firmware/executive/executive.hpp"

namespace dz::fw::test {

template <class S>
struct Harness {
  static FwState<S>& state() {
    static FwState<S> fw;  // ~70 kB: static storage, as on the target
    return fw;
  }
  FwState<S>& fw = state();
  FwConfig<S> cfg = default_config<S>();
  static CycleInputs<S>& inputs() {
    static CycleInputs<S> in;
    return in;
  }
  CycleInputs<S>& in = inputs();
  FwOutputs<S> out{};
  Micros now{1000000};
  std::uint32_t robot_seq{1}, vision_seq{1};
  double s{0};                 // path parameter
  double q[kMaxJoints]{}, qd_n[kMaxJoints]{};
  double delta_rx{0};          // the delta the robot applies (received last cycle)
  double human_x{-1.9};         // human centre distance along x (m)
  double human_phase{0};
  // Fault switches.
  bool robot_silent{false}, vision_silent{false}, blind{false}, degraded{false};
  bool ignore_delta{false}, freeze{false}, controller_fault{false}, robot_rejected{false};
  Micros frozen_time{0};
  double human_min_x{-3.0}, human_max_x{-1.85}, human_speed{0.5};  // m, m, m/s
  double q_offset0{0};         // added to joint 0 (limit injection)
  Micros last_cycle_us{200};
  std::uint32_t robot_seq_skip{0};
  std::uint8_t robot_reject_reason{5};  // the reason of robot_rejected (5: CRC mismatch)
  bool robot_resync{false};  // the next accepted RobotState is a black-channel resync
  bool bad_shape{false}, plate{false};
  bool reverse{false};  // the robot runs its path backwards while reporting the forward q̇ₙ
  int extra_shapes{0};  // capsules added around the torso (up to kFwMaxHumanShapes): cycle-time load
  double min_delta{1}, sum_delta{0};
  std::uint64_t run_cycles{0};
  // Host wall-clock time of step() alone (printed, never asserted: no timed tests).
  double step_worst_us{0}, step_sum_us{0};
  std::uint64_t step_count{0};

  Harness() { fw = FwState<S>{}; in = CycleInputs<S>{}; }

  void path(double sp) {
    static constexpr double A[6] = {0.6, 0.3, 0.4, 0.5, 0.5, 0.6};
    static constexpr double Q0[6] = {0.0, -1.2, 1.4, -1.5, -1.57, 0.0};
    static constexpr double W[6] = {0.9, 1.1, 0.7, 1.3, 0.8, 1.0};
    for (int i = 0; i < 6; ++i) {
      q[i] = Q0[i] + A[i] * std::sin(W[i] * sp);
      qd_n[i] = A[i] * W[i] * std::cos(W[i] * sp);
    }
  }

  void fill_human(double t) {
    HumanFrameIn<S>& v = in.vision;
    v.n_shapes = 0;
    auto cap = [&](double ax, double ay, double az, double bx, double by, double bz, double r) {
      HumanShape<S>& h = v.shapes[v.n_shapes++];
      h.kind = HumanShapeKind::Capsule;
      h.a = Vec3<S>(S(ax), S(ay), S(az));
      h.b = Vec3<S>(S(bx), S(by), S(bz));
      h.r = S(r);
    };
    (void)t;
    const double x = human_x, y = 0.2;
    cap(x, y, 0.9, x, y, 1.45, 0.17);                    // torso
    cap(x, y - 0.2, 1.4, x + 0.25, y - 0.25, 1.1, 0.06);  // arms, reaching towards the robot
    cap(x, y + 0.2, 1.4, x + 0.25, y + 0.25, 1.1, 0.06);
    cap(x, y, 1.55, x, y, 1.65, 0.11);                   // head
    cap(x, y - 0.1, 0.0, x, y - 0.1, 0.9, 0.08);         // legs
    cap(x, y + 0.1, 0.0, x, y + 0.1, 0.9, 0.08);
    if (plate) {  // a thin plate far away: channel 2's bounding sphere of it is very coarse
      HumanShape<S>& h = v.shapes[v.n_shapes++];
      h.kind = HumanShapeKind::Polytope;
      h.n_vertices = 8;
      for (int i = 0; i < 8; ++i)
        h.v[i] = Vec3<S>(S(-2.3 + ((i & 1) ? 0.01 : -0.01)), S((i & 2) ? 0.6 : -0.6), S((i & 4) ? 1.5 : 0.3));
    }
    for (int k = 0; k < extra_shapes && v.n_shapes < kFwMaxHumanShapes; ++k) {  // bound: kFwMaxHumanShapes
      const double a = 0.4 * k, z = 0.95 + 0.02 * k;
      cap(x + 0.12 * std::cos(a), y + 0.12 * std::sin(a), z, x + 0.2 * std::cos(a), y + 0.2 * std::sin(a), z + 0.25, 0.07);
    }
    if (bad_shape) v.shapes[0].a = Vec3<S>(S(9.5), S(0), S(1));  // outside the core's domain
  }

  // One 2 ms cycle: the world advances, inputs are produced, step() runs.
  void cycle() {
    const double dt = 0.002;
    now += 2000;
    const double t = double(now) * 1e-6;
    // Human walks back and forth between human_min_x and human_max_x.
    human_phase += human_speed * dt;
    const double span = human_max_x - human_min_x;
    const double ph = std::fmod(human_phase, 2 * span);
    human_x = human_min_x + (ph < span ? span - ph : ph - span);
    // Robot.
    if (!freeze) {
      const double applied = ignore_delta ? 1.0 : delta_rx;
      s += (reverse ? -applied : applied) * dt;
    }

    path(s);
    in.robot = RobotStateIn<S>{};
    in.reset = ResetRequestIn{};
    if (robot_rejected) {
      in.robot.rx = RxVerdict::Rejected;
      in.robot.reject_reason = robot_reject_reason;
    } else if (!robot_silent) {
      in.robot.rx = RxVerdict::Accepted;
      in.robot.seq = robot_seq;
      in.robot.resync = robot_resync;  // one cycle only
      robot_resync = false;
      robot_seq += 1 + robot_seq_skip;
      robot_seq_skip = 0;
      in.robot.n_joints = 6;
      for (int i = 0; i < 6; ++i) {
        in.robot.q[i] = S(q[i] + (i == 0 ? q_offset0 : 0.0));
        in.robot.qd_n[i] = S(qd_n[i]);
      }
      in.robot.delta_applied = S(delta_rx);
      in.robot.controller = controller_fault ? ControllerStatus::Fault : ControllerStatus::Ok;
      // Frozen controller: same q, same timestamp, the sequence still counts.
      if (!freeze) frozen_time = now;
      in.robot.robot_time_us = frozen_time;
    }
    // Vision at 30 Hz (every 33.3 ms): frames captured 20 ms before sending.
    in.vision.rx = RxVerdict::None;
    if (!vision_silent && ((now - 2000) * 3 / 100000) != (now * 3 / 100000)) {
      in.vision.rx = RxVerdict::Accepted;
      in.vision.seq = vision_seq++;
      in.vision.latency_us = 20000;
      in.vision.status = blind ? SensorStatus::Blind : degraded ? SensorStatus::Degraded : SensorStatus::Ok;
      fill_human(t - 0.02);
    }
    const auto t0 = std::chrono::steady_clock::now();
    out = step(fw, cfg, in, now, last_cycle_us);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    step_worst_us = std::fmax(step_worst_us, us);
    step_sum_us += us;
    ++step_count;
    delta_rx = double(out.cmd.delta);
    if (out.state == SafetyState::Run) {
      ++run_cycles;
      min_delta = std::fmin(min_delta, delta_rx);
      sum_delta += delta_rx;
    }
  }

  // Boot to RUN; returns the cycles it took (or -1).
  int start(int max_cycles = 2000) {
    for (int k = 0; k < max_cycles; ++k) {
      cycle();
      if (out.state == SafetyState::Run) return k + 1;
    }
    return -1;
  }
  // Cycles until pred() holds (<= max), or -1.
  template <class P>
  int until(P pred, int max_cycles) {
    for (int k = 0; k < max_cycles; ++k) {
      cycle();
      if (pred()) return k + 1;
    }
    return -1;
  }
};

}  // namespace dz::fw::test
