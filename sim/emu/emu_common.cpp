#include "sim/emu/emu_common.hpp"
#include "sim/emu/parse_number.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "hal/host/posix_clock.hpp"

#ifndef DZ_MOCAP_DIR
#define DZ_MOCAP_DIR "sim/data/mocap"
#endif

namespace dz::emu {

volatile std::sig_atomic_t g_emu_stop = 0;
namespace {
void on_signal(int) { g_emu_stop = 1; }
}  // namespace

namespace {
double checked_option(const cli::Args& a, const std::string& k, double fallback, double lo, double hi,
                      bool whole) {
  if (!a.has(k)) return fallback;
  const std::string v = a.get(k, "");
  double x = 0;
  if (!parse_number(v, lo, hi, whole, x))
    throw cli::UsageError("option '--" + k + "': expected a " + (whole ? "whole number" : "number") +
                          " in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + v + "'");
  return x;
}
}  // namespace

double number_option(const cli::Args& a, const std::string& k, double fallback, double lo, double hi) {
  return checked_option(a, k, fallback, lo, hi, false);
}

std::uint64_t integer_option(const cli::Args& a, const std::string& k, std::uint64_t fallback,
                             std::uint64_t lo, std::uint64_t hi) {
  return static_cast<std::uint64_t>(checked_option(a, k, double(fallback), double(lo), double(hi), true));
}

namespace {
std::vector<std::string> all(const cli::Args& a, const std::string& k) {
  std::vector<std::string> v;
  for (const auto& kv : a.options)
    if (kv.first == k) v.push_back(kv.second);
  return v;
}
}  // namespace

std::vector<std::string> common_valued() {
  return {"max-seconds", "epoch-us", "cell", "fault", "fault-at", "fault-for", "bvh"};
}

void parse_common(const cli::Args& a, EmuCommon& c, const std::function<bool(FaultKind)>& allowed) {
  c.max_seconds = number_option(a, "max-seconds", 0, 0, 86400);
  c.epoch_us = integer_option(a, "epoch-us", 0, 0, std::uint64_t(1) << 53);
  if (c.epoch_us == 0) c.epoch_us = mono_us();
  c.cell = static_cast<unsigned>(integer_option(a, "cell", 1, 1, 255));
  c.bvh = a.get("bvh", std::string(DZ_MOCAP_DIR) + "/cmu_131_01_start_walk_stop.bvh");
  std::string err;
  if (!make_fault_plan(all(a, "fault"), all(a, "fault-at"), all(a, "fault-for"), allowed, c.faults, err))
    throw cli::UsageError(err);
}

sim::DemoScenario load_scenario(const EmuCommon& c) {
  sim::DemoOptions o;
  o.bvh_path = c.bvh;
  return sim::make_demo_scenario(o);
}

std::uint64_t mono_us() {
  static hal::host::PosixMonotonicClock clock;
  hal::MonotonicTime t;
  if (clock.now(t) != hal::Status::Ok) std::abort();  // host tool: a broken clock ends the run
  return t.us;
}

void wait_next_period(std::uint64_t& deadline, std::uint64_t period_us) {
  deadline += period_us;
  const std::uint64_t after = mono_us();
  if (after > deadline) deadline += ((after - deadline) / period_us + 1) * period_us;
  sleep_until_us(deadline);
}

void sleep_until_us(std::uint64_t t) { (void)hal::host::sleep_until(hal::MonotonicTime{t}); }

void install_stop_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

}  // namespace dz::emu
