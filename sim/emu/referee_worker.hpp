// The robot emulator's referee off its real-time path (docs/firmware.md "Emulators"). The exact
// referee (sim/referee) costs up to ~35 ms per period while the human is near and the robot moves
// (its sharp stage: one closed form per track sample of the braking window). Run inline, that
// made the emulator's RobotState late enough to trip dzfw's 20 ms robot watchdog at the same
// scenario time in most system-test runs (5.83 s: a stop the firmware took for the host's sake,
// not for the human's). The emulator now hands every period's ground truth to this worker, a
// thread of its own (normal priority: at nice 19 it starved under load and could not drain by
// the end of the run) that judges the samples in order, writes the trace rows and keeps the
// tally; finish() drains and joins it before the summary is printed. The verdicts
// are the same function of the same samples as inline (fw-sim judges inline, in virtual time).
#pragma once
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <thread>

#include "sim/emu/robot_model.hpp"

namespace dz::emu {

class RefereeWorker {
 public:
  // `referee` must outlive the worker; `trace`: the trace file (header already written) or nullptr.
  RefereeWorker(const sim::Referee& referee, std::FILE* trace);
  ~RefereeWorker();
  RefereeWorker(const RefereeWorker&) = delete;
  RefereeWorker& operator=(const RefereeWorker&) = delete;
  void push(const RefereeSample& s);
  // Judges what is queued, stops the thread. Idempotent.
  void finish();
  // Valid after finish().
  const RefereeTally& tally() const { return tally_; }
  std::size_t max_backlog() const { return max_backlog_; }  // samples queued at most (periods behind)

 private:
  void run();
  const sim::Referee& referee_;
  std::FILE* trace_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<RefereeSample> q_;
  bool done_{false};
  std::size_t max_backlog_{0};
  RefereeTally tally_;
  std::thread th_;
};

}  // namespace dz::emu
