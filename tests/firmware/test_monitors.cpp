// Monitors (firmware/monitors): the obey envelope accepts an obeying robot (reaction hold, then
// deceleration) and trips a robot that keeps its speed within the documented time; sequence
// continuity; joint limits; the degraded-vision margin; the CRC reject-rate monitor at and just
// below its documented rate.
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/monitors/crc_rate.hpp"
#include "firmware/monitors/limits.hpp"
#include "firmware/monitors/obey.hpp"
#include "firmware/monitors/sequence.hpp"
#include "firmware/monitors/vision_margin.hpp"
#include "fw_test_scene.hpp"

namespace dz::fw {
namespace {

constexpr double kPeriod = 0.002;
constexpr Micros kPeriodUs = 2000;

ObeyConfig<double> obey_cfg(double Tr) {
  ObeyConfig<double> c;
  c.n_joints = 1;
  c.decel[0] = 3.0;   // rad/s^2
  c.tol[0] = 0.05;    // rad/s
  c.hold_cycles = std::size_t(std::ceil(Tr / kPeriod)) + 1;
  c.trip_cycles = 3;
  return c;
}

// Simulates one joint: nominal speed 1 rad/s; delta drops from 1 to `delta_after` at t = 0.1 s;
// the robot reacts after `react` s and then decelerates at `decel` (or never, keep = true).
// Returns the time of the first Trip after the drop (s), or -1.
double run_obey(double delta_after, double react, double decel, bool keep, double Tr) {
  ObeyMonitor<double> m;
  const ObeyConfig<double> cfg = obey_cfg(Tr);
  double q = 0, v = 1.0;
  const double qd_n = 1.0;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * kPeriod;
    const double cmd = t < 0.1 ? 1.0 : delta_after;
    if (!keep && t >= 0.1 + react) v = std::fmax(cmd * qd_n, v - decel * kPeriod);
    q += v * kPeriod;
    const ObeyVerdict r = m.update(cfg, &q, &qd_n, Micros(k) * kPeriodUs, cmd);
    if (r == ObeyVerdict::Trip) return t - 0.1;
  }
  return -1;
}

TEST(FwObey, AnObeyingRobotNeverTrips) {
  // Reacts within T_r, decelerates at the configured bound or faster.
  EXPECT_LT(run_obey(0.0, 0.01, 3.0, false, 0.01), 0);
  EXPECT_LT(run_obey(0.3, 0.008, 3.0, false, 0.01), 0);
  EXPECT_LT(run_obey(0.0, 0.0, 10.0, false, 0.01), 0);
  EXPECT_LT(run_obey(1.0, 0.0, 3.0, true, 0.01), 0);  // no drop: keeping speed is obeying
}

TEST(FwObey, ARobotThatKeepsItsSpeedTripsWithinTheDocumentedTime) {
  const double Tr = 0.01;
  const ObeyConfig<double> cfg = obey_cfg(Tr);
  // T_trip = T_r + tol / decel + (trip_cycles + 1) * period (docs/firmware.md), plus one period
  // for the hold ring's sampling.
  const double bound = Tr + cfg.tol[0] / cfg.decel[0] + (cfg.trip_cycles + 2) * kPeriod;
  for (double after : {0.0, 0.5}) {
    const double t = run_obey(after, 0, 0, true, Tr);
    ASSERT_GE(t, 0) << "no trip for delta " << after;
    EXPECT_LE(t, bound) << "delta " << after;
    std::printf("keeps speed after delta 1 -> %.1f: trip after %.1f ms (bound %.1f ms)\n", after, 1e3 * t, 1e3 * bound);
  }
  // Decelerating too slowly (half the bound) also trips.
  EXPECT_GE(run_obey(0.0, 0.01, 1.5, false, Tr), 0);
  // Reacting later than T_r + hold also trips.
  EXPECT_GE(run_obey(0.0, 0.2, 3.0, false, Tr), 0);
}

TEST(FwObey, GapsRestartTheEstimateAndNaNViolates) {
  ObeyMonitor<double> m;
  ObeyConfig<double> cfg = obey_cfg(0.01);
  cfg.trip_cycles = 1;
  const double qd_n = 1.0;
  double q = 0;
  EXPECT_EQ(m.update(cfg, &q, &qd_n, 0, 1.0), ObeyVerdict::NoEstimate);
  q = 0.002;
  EXPECT_EQ(m.update(cfg, &q, &qd_n, 2000, 1.0), ObeyVerdict::Ok);
  q = 0.004;
  EXPECT_EQ(m.update(cfg, &q, &qd_n, 2000, 1.0), ObeyVerdict::NoEstimate);  // dt = 0
  q = 5.0;
  EXPECT_EQ(m.update(cfg, &q, &qd_n, 2000 + cfg.max_dt_us + 1, 1.0), ObeyVerdict::NoEstimate);  // gap
  q = std::nan("");
  EXPECT_EQ(m.update(cfg, &q, &qd_n, 2000 + cfg.max_dt_us + 2001, 1.0), ObeyVerdict::Trip);
}

TEST(FwSequence, GapsRepeatsAndWrapAround) {
  SequenceMonitor s;
  EXPECT_EQ(s.accept(0xFFFFFFFEu, 2), SeqVerdict::First);
  EXPECT_EQ(s.accept(0xFFFFFFFFu, 2), SeqVerdict::Ok);
  EXPECT_EQ(s.accept(0x00000001u, 2), SeqVerdict::Ok);  // wraps, one lost
  EXPECT_EQ(s.lost, 1u);
  EXPECT_EQ(s.accept(0x00000001u, 2), SeqVerdict::NotIncreasing);
  EXPECT_EQ(s.accept(0x00000000u, 2), SeqVerdict::NotIncreasing);
  EXPECT_EQ(s.accept(0x00000005u, 2), SeqVerdict::Gap);  // 3 lost > 2
  EXPECT_EQ(s.lost, 4u);
  EXPECT_EQ(s.accept(0x00000008u, 2), SeqVerdict::Ok);  // 2 lost: allowed
}

TEST(FwLimits, EveryVerdict) {
  const auto chain = test::ur5e<double>();
  RobotStateIn<double> r;
  r.n_joints = 6;
  r.delta_applied = 0.5;
  EXPECT_EQ(check_robot_limits(chain, r), LimitVerdict::Ok);
  r.n_joints = 7;
  EXPECT_EQ(check_robot_limits(chain, r), LimitVerdict::JointCount);
  r.n_joints = 6;
  r.q[2] = chain.q_max[2] + 1e-9;
  EXPECT_EQ(check_robot_limits(chain, r), LimitVerdict::Position);
  r.q[2] = 0;
  r.qd_n[5] = -chain.qd_max[5] * 1.0001;
  EXPECT_EQ(check_robot_limits(chain, r), LimitVerdict::Velocity);
  r.qd_n[5] = 0;
  r.q[0] = std::nan("");
  EXPECT_EQ(check_robot_limits(chain, r), LimitVerdict::NonFinite);
  r.q[0] = 0;
  r.delta_applied = 1.5;
  EXPECT_EQ(check_robot_limits(chain, r), LimitVerdict::Delta);
}

TEST(FwVisionMargin, DegradedEnlargesBlindRefuses) {
  const SafetyParams<double> p = test::strict_params<double>();
  VisionMarginConfig<double> cfg;
  double ok = 0, deg = 0;
  ASSERT_EQ(cycle_margin(p, cfg, SensorStatus::Ok, 0.05, static_cast<const double*>(nullptr), 0, 10.0, ok), Status::Ok);
  ASSERT_EQ(cycle_margin(p, cfg, SensorStatus::Degraded, 0.05, static_cast<const double*>(nullptr), 0, 10.0, deg), Status::Ok);
  // ISO/TS 15066 K = 1.6 m/s far away: degraded adds K * age * (factor - 1) + extra.
  EXPECT_NEAR(deg - ok, 1.6 * 0.05 * (cfg.degraded_age_factor - 1) + cfg.degraded_extra, 1e-12);
  double tmp = 0;
  EXPECT_EQ(cycle_margin(p, cfg, SensorStatus::Blind, 0.05, static_cast<const double*>(nullptr), 0, 10.0, tmp), Status::OutOfRange);
  EXPECT_EQ(cycle_margin(p, cfg, static_cast<SensorStatus>(7), 0.05, static_cast<const double*>(nullptr), 0, 10.0, tmp), Status::InvalidArgument);
  cfg.degraded_age_factor = 0.5;
  EXPECT_EQ(cycle_margin(p, cfg, SensorStatus::Degraded, 0.05, static_cast<const double*>(nullptr), 0, 10.0, tmp), Status::OutOfRange);
}

// docs/protocol.md 8.5: more than `limit` CRC rejects within the window trips. The documented
// rate (default limit 1 per hour): two rejects less than one window apart trip; two rejects one
// window apart (the most the limit allows) do not, however long the run.
TEST(FwCrcRate, TripsAtTheDocumentedRate) {
  constexpr Micros kHour = 3600000000ull;
  CrcRateMonitor m;
  EXPECT_FALSE(m.update(1, 5 * kHour, 1, kHour));             // the first reject: allowed
  EXPECT_FALSE(m.update(0, 5 * kHour + kHour / 4, 1, kHour));  // nothing new
  EXPECT_TRUE(m.update(1, 5 * kHour + kHour / 2, 1, kHour));   // the second within the hour
  EXPECT_TRUE(m.update(0, 6 * kHour - 1, 1, kHour));           // present while both are in it
  EXPECT_FALSE(m.update(0, 6 * kHour, 1, kHour));              // the first left the window
  EXPECT_TRUE(m.update(1, 6 * kHour + 1, 1, kHour));           // a third, < 1 h after the second
  // A burst in one cycle (a receiver reporting several CRC rejects at once) trips at once.
  CrcRateMonitor b;
  EXPECT_TRUE(b.update(2, 1000, 1, kHour));
  EXPECT_EQ(b.total, 2u);
  // limit 3: the fourth reject within the window trips, the third does not.
  CrcRateMonitor c;
  EXPECT_FALSE(c.update(1, 0, 3, kHour));
  EXPECT_FALSE(c.update(1, 10, 3, kHour));
  EXPECT_FALSE(c.update(1, 20, 3, kHour));
  EXPECT_TRUE(c.update(1, 30, 3, kHour));
}

TEST(FwCrcRate, DoesNotTripJustBelowTheRate) {
  constexpr Micros kHour = 3600000000ull;
  CrcRateMonitor m;
  // One CRC reject exactly every window (1 per hour = the limit, just below "more than 1"),
  // for 1000 hours: never present.
  for (Micros k = 0; k < 1000; ++k)  // bound: 1000 windows
    EXPECT_FALSE(m.update(1, 1 + k * kHour, 1, kHour)) << k;
  EXPECT_EQ(m.total, 1000u);
  // Only CRC verdicts count; a receiver count, when given, replaces the verdict.
  EXPECT_EQ(crc_rejects_this_cycle(RxVerdict::Rejected, 5, 0), 1u);
  EXPECT_EQ(crc_rejects_this_cycle(RxVerdict::Rejected, 4, 0), 1u);
  EXPECT_EQ(crc_rejects_this_cycle(RxVerdict::Rejected, 16, 0), 0u);
  EXPECT_EQ(crc_rejects_this_cycle(RxVerdict::Accepted, 0, 3), 3u);
  // An out-of-range limit (refused by validate_config) fails safe: every reject trips.
  CrcRateMonitor f;
  EXPECT_TRUE(f.update(1, 0, kMaxCrcRejectLimit + 1, kHour));
}

}  // namespace
}  // namespace dz::fw
