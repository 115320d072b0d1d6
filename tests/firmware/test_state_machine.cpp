// The state machine (firmware/state): EVERY (state, event) pair against the expected table of
// docs/firmware.md, including the transitions that must not exist; the per-cause hold rule;
// the stop category per cause; the reset token.
#include <gtest/gtest.h>

#include "firmware/state/reset_token.hpp"
#include "firmware/state/state_machine.hpp"

namespace dz::fw {
namespace {

using St = SafetyState;
using Ev = Event;

// Expected next state: rows = states (Boot..Fault), columns = events (None..ResetInvalid).
// Written out by hand from docs/firmware.md, independent of next_state's code.
constexpr St B = St::Boot, T = St::Selftest, W = St::WaitInputs, R = St::Run, P = St::ProtectiveStop,
             F = St::Fault;
constexpr St kExpected[kStateCount][kEventCount] = {
    //        None Start Pass Fail Ready Stop Clear Fault ResetOk ResetBad
    /*BOOT*/ {B,   T,    B,   B,   B,    B,   B,    F,    B,      B},
    /*SELF*/ {T,   T,    W,   F,   T,    T,   T,    F,    T,      T},
    /*WAIT*/ {W,   W,    W,   W,   R,    W,   W,    F,    W,      W},
    /*RUN */ {R,   R,    R,   R,   R,    P,   R,    F,    R,      R},
    /*STOP*/ {P,   P,    P,   P,   P,    P,   R,    F,    P,      P},
    /*FLT */ {F,   F,    F,   F,   F,    F,   F,    F,    T,      F},
};

TEST(FwStateMachine, EveryStateEventPairMatchesTheTable) {
  int changes = 0;
  for (std::size_t s = 0; s < kStateCount; ++s) {
    for (std::size_t e = 0; e < kEventCount; ++e) {
      const St got = next_state(static_cast<St>(s), static_cast<Ev>(e));
      EXPECT_EQ(got, kExpected[s][e]) << to_string(static_cast<St>(s)) << " event " << e;
      changes += got != static_cast<St>(s);
    }
  }
  EXPECT_EQ(changes, 12);  // exactly the documented transitions (7 + 5 Fault edges)
}

TEST(FwStateMachine, FaultIsLatchedAndOnlyAValidResetLeavesIt) {
  for (std::size_t e = 0; e < kEventCount; ++e) {
    const Ev ev = static_cast<Ev>(e);
    EXPECT_EQ(next_state(St::Fault, ev), ev == Ev::ResetValid ? St::Selftest : St::Fault);
  }
  // No path from FAULT to RUN in one step, nor from BOOT / SELFTEST to RUN.
  for (std::size_t e = 0; e < kEventCount; ++e) {
    EXPECT_NE(next_state(St::Boot, static_cast<Ev>(e)), St::Run);
    EXPECT_NE(next_state(St::Selftest, static_cast<Ev>(e)), St::Run);
    EXPECT_NE(next_state(St::Fault, static_cast<Ev>(e)), St::Run);
  }
}

TEST(FwStateMachine, CorruptedStateValueFailsSafe) {
  EXPECT_EQ(next_state(static_cast<St>(77), Ev::None), St::Fault);
  EXPECT_STREQ(to_string(static_cast<St>(77)), "INVALID");
}

TEST(FwStateMachine, StopCategoryPerCauseAndSeverityOrder) {
  EXPECT_EQ(category_of(StopCause::RobotDisobeys), StopCategory::Cat0);
  EXPECT_EQ(category_of(StopCause::VisionStale), StopCategory::Cat2);
  EXPECT_EQ(category_of(StopCause::SensorBlind), StopCategory::Cat2);
  EXPECT_EQ(category_of(StopCause::HumanInZone), StopCategory::Cat2);
  EXPECT_EQ(category_of(StopCause::RobotWatchdog), StopCategory::Cat1);
  EXPECT_EQ(category_of(StopCause::ChannelsDisagree), StopCategory::Cat1);
  EXPECT_EQ(category_of(StopCause::CoreError), StopCategory::Cat1);
  EXPECT_EQ(more_severe(StopCategory::Cat2, StopCategory::Cat0), StopCategory::Cat0);
  EXPECT_EQ(more_severe(StopCategory::Cat1, StopCategory::Cat2), StopCategory::Cat1);
  EXPECT_EQ(more_severe(StopCategory::None, StopCategory::Cat2), StopCategory::Cat2);
  CauseTracker t;
  Micros hold[kStopCauseCount]{};
  t.update(CauseTracker::bit(StopCause::VisionStale) | CauseTracker::bit(StopCause::RobotDisobeys), 0, hold);
  EXPECT_EQ(t.category(), StopCategory::Cat0);  // the most severe active cause
}

TEST(FwStateMachine, CauseClearsOnlyAfterItsHoldTimeWithoutInterruption) {
  CauseTracker t;
  Micros hold[kStopCauseCount]{};
  hold[static_cast<int>(StopCause::VisionStale)] = 500000;
  const std::uint32_t b = CauseTracker::bit(StopCause::VisionStale);
  t.update(b, 1000, hold);
  EXPECT_TRUE(t.any());
  t.update(0, 2000, hold);         // absent since 1000 (last present)
  t.update(0, 400000, hold);
  EXPECT_TRUE(t.any());
  t.update(b, 450000, hold);       // back: the hold restarts
  t.update(0, 900000, hold);
  EXPECT_TRUE(t.any());            // 450 ms < 500 ms
  t.update(0, 950000, hold);
  EXPECT_FALSE(t.any());           // 500 ms since the last presence
}

TEST(FwResetToken, DependsOnConfigCrcAndNonceAndNonceNeverRepeatsSoon) {
  const std::uint32_t t = reset_token(0xDEADBEEFu, 42u);
  EXPECT_NE(t, reset_token(0xDEADBEEEu, 42u));
  EXPECT_NE(t, reset_token(0xDEADBEEFu, 43u));
  EXPECT_EQ(t, reset_token(0xDEADBEEFu, 42u));
  // Independent recomputation: CRC-32C of "DZRESET1" + LE bytes (bitwise reference).
  const std::uint8_t msg[16] = {'D', 'Z', 'R', 'E', 'S', 'E', 'T', '1', 0xEF, 0xBE, 0xAD, 0xDE, 42, 0, 0, 0};
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::uint8_t byte : msg) {
    crc ^= byte;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0x82F63B78u & (0u - (crc & 1u)));
  }
  EXPECT_EQ(t, ~crc);
  std::uint32_t n = 1;
  for (std::uint32_t i = 0; i < 10000; ++i) {
    const std::uint32_t m = next_nonce(n, i);
    ASSERT_NE(m, n);
    ASSERT_NE(m, 0u);
    n = m;
  }
}

}  // namespace
}  // namespace dz::fw
