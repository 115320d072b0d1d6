#include "sim/dzfw/config_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "hal/api/status.hpp"

namespace dz::fwhost {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

bool to_u64(const std::string& v, std::uint64_t& out) {
  if (v.empty() || v[0] == '-') return false;
  errno = 0;
  char* end = nullptr;
  const unsigned long long x = std::strtoull(v.c_str(), &end, 0);
  if (errno != 0 || end == v.c_str() || *end != '\0') return false;
  out = x;
  return true;
}

bool to_float(const std::string& v, float& out) {
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (errno != 0 || end == v.c_str() || *end != '\0' || !std::isfinite(x)) return false;
  out = static_cast<float>(x);
  return true;
}

const char* kCauseKeys[fw::kStopCauseCount] = {
    "vision_stale", "sensor_blind", "robot_watchdog", "human_in_zone", "robot_disobeys",
    "channels_disagree", "core_error", "joint_limits", "sequence_gap", "actual_zone",
    "controller_fault", "robot_crc_rate", "vision_crc_rate"};

}  // namespace

bool parse_config_text(const std::string& text, const std::string& name, Cfg& c, std::string& error) {
  c = fw::default_config<float>();
  using Setter = std::function<bool(const std::string&)>;
  auto u64 = [](fw::Micros& f) { return Setter([&f](const std::string& v) { return to_u64(v, f); }); };
  auto u32 = [](std::uint32_t& f) {
    return Setter([&f](const std::string& v) {
      std::uint64_t x = 0;
      if (!to_u64(v, x) || x > 0xFFFFFFFFull) return false;
      f = static_cast<std::uint32_t>(x);
      return true;
    });
  };
  auto flt = [](float& f) { return Setter([&f](const std::string& v) { return to_float(v, f); }); };
  std::map<std::string, Setter> keys = {
      {"period_us", u64(c.period_us)},
      {"cycle_budget_us", u64(c.cycle_budget_us)},
      {"vision_max_age_us", u64(c.vision_max_age_us)},
      {"robot_watchdog_us", u64(c.robot_watchdog_us)},
      {"max_robot_gap", u32(c.max_robot_gap)},
      {"max_vision_gap", u32(c.max_vision_gap)},
      {"obey_trip_cycles", u32(c.obey_trip_cycles)},
      {"actual_zone_trip_cycles", u32(c.actual_zone_trip_cycles)},
      {"standstill_tol", flt(c.standstill_tol)},
      {"stop_escalation_us", u64(c.stop_escalation_us)},
      {"diag_period_cycles", u32(c.diag_period_cycles)},
      {"crc_reject_limit", u32(c.crc_reject_limit)},
      {"crc_window_us", u64(c.crc_window_us)},
      {"search_tolerance", flt(c.search_tolerance)},
      {"agree_band", flt(c.channel2.agree_band)},
      {"fk_tol", flt(c.channel2.fk_tol)},
      {"degraded_extra", flt(c.vision_margin.degraded_extra)},
      {"degraded_age_factor", flt(c.vision_margin.degraded_age_factor)},
      {"braking_tb", flt(c.safety.braking.Tb)},
      {"braking_tr", flt(c.safety.braking.Tr)},
      {"margin_c", flt(c.safety.margin.C)},
      {"margin_z_d", flt(c.safety.margin.Z_d)},
      {"margin_z_r", flt(c.safety.margin.Z_r)},
      {"obey_tol", Setter([&c](const std::string& v) {
         float x = 0;
         if (!to_float(v, x)) return false;
         for (auto& t : c.obey_tol) t = x;
         return true;
       })},
      {"robot", Setter([&c](const std::string& v) {
         for (std::size_t i = 0; i < kPresetCount; ++i) {
           const Preset p = static_cast<Preset>(i);
           if (v == preset_name(p)) {
             if (make_preset(p, c.chain) != Status::Ok) return false;
             c.safety.braking.n_joints = c.chain.n_joints;
             for (std::size_t j = 0; j < kMaxJoints; ++j) c.safety.braking.qdd_max[j] = c.chain.qdd_max[j];
             return true;
           }
         }
         return false;
       })},
  };
  for (std::size_t i = 0; i < fw::kStopCauseCount; ++i)
    keys["hold_us." + std::string(kCauseKeys[i])] = u64(c.hold_us[i]);

  std::istringstream in(text);
  std::string line;
  std::set<std::string> seen;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    const std::string where = name + ":" + std::to_string(no) + ": ";
    const auto hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      error = where + "expected 'key = value', got '" + line + "'";
      return false;
    }
    const std::string k = trim(line.substr(0, eq)), v = trim(line.substr(eq + 1));
    const auto it = keys.find(k);
    if (it == keys.end()) {
      error = where + "unknown key '" + k + "'";
      return false;
    }
    if (!seen.insert(k).second) {
      error = where + "key '" + k + "' given twice";
      return false;
    }
    if (!it->second(v)) {
      error = where + "bad value '" + v + "' for '" + k + "'";
      return false;
    }
  }
  // The core's control period follows period_us (one source of truth in the file).
  c.safety.control_period = static_cast<float>(static_cast<double>(c.period_us) * 1e-6);
  fw::seal_config(c);
  SafetyParams<float> p;
  const Status st = fw::validate_config(c, p);
  if (st != Status::Ok) {
    error = name + ": inconsistent configuration, validate_config refuses it (" +
            std::string(to_string(st)) + "; rules in docs/firmware.md \"Configuration\")";
    return false;
  }
  return true;
}

bool load_config_file(const std::string& path, Cfg& out, std::string& error) {
  std::ifstream f(path);
  if (!f) {
    error = path + ": cannot open the configuration file";
    return false;
  }
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_config_text(ss.str(), path, out, error);
}

}  // namespace dz::fwhost
