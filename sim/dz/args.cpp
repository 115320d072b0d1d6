#include <algorithm>

#include "sim/dz/commands.hpp"

namespace dz::cli {

bool Args::has(const std::string& key) const {
  return std::any_of(options.begin(), options.end(), [&](const auto& o) { return o.first == key; });
}

std::string Args::get(const std::string& key, const std::string& fallback) const {
  std::string v = fallback;
  for (const auto& o : options)
    if (o.first == key) v = o.second;
  return v;
}

Args parse_args(const std::vector<std::string>& argv, const std::vector<std::string>& valued,
                const std::vector<std::string>& flags) {
  auto in = [](const std::vector<std::string>& set, const std::string& k) {
    return std::find(set.begin(), set.end(), k) != set.end();
  };
  Args a;
  bool only_positional = false;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& s = argv[i];
    if (only_positional || s.size() < 2 || s.compare(0, 2, "--") != 0) {
      if (!only_positional && s.size() > 1 && s[0] == '-')
        throw UsageError("unknown option '" + s + "'");
      a.positional.push_back(s);
      continue;
    }
    if (s == "--") { only_positional = true; continue; }
    std::string key = s.substr(2), value;
    const std::size_t eq = key.find('=');
    const bool inline_value = eq != std::string::npos;
    if (inline_value) { value = key.substr(eq + 1); key = key.substr(0, eq); }
    if (in(flags, key)) {
      if (inline_value) throw UsageError("option '--" + key + "' takes no value");
    } else if (in(valued, key)) {
      if (!inline_value) {
        if (i + 1 >= argv.size()) throw UsageError("option '--" + key + "' needs a value");
        value = argv[++i];
      }
    } else {
      throw UsageError("unknown option '--" + key + "'");
    }
    a.options.emplace_back(key, value);
  }
  return a;
}

}  // namespace dz::cli
