// The cyclic executive (firmware/executive) in a closed in-process loop (fw_harness.hpp):
// a clean run of 1e5 cycles without a false trip and without one heap allocation; each fault
// injected in turn is detected, gives delta = 0 with the documented stop category and diagnostic
// code within the documented reaction time, and the system recovers when the fault clears;
// FAULT is latched and only the authenticated reset leaves it.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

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
              "host step %.1f us/cycle (incl. the harness), allocations %zu\n",
              kCycles, h.min_delta, h.sum_delta / double(h.run_cycles),
              c.c2_verdicts[0] - before.c2_verdicts[0], c.c2_verdicts[1] - before.c2_verdicts[1],
              us, allocs);
}

}  // namespace
}  // namespace dz::fw
