// dzfw's configuration file (docs/firmware.md "Configuration file"): `key = value` lines mapped
// onto FwConfig<float>, starting from default_config(). '#' starts a comment. Unknown keys,
// repeated keys, malformed numbers and a table validate_config refuses are errors; the loader
// seals the CRC (SELFTEST re-checks it). Host only.
#pragma once
#include <string>

#include "firmware/config/config.hpp"

namespace dz::fwhost {

using Cfg = fw::FwConfig<float>;

// Loads `path` into `out`: true, or false with `error` set to one line (file:line: what).
bool load_config_file(const std::string& path, Cfg& out, std::string& error);
// Parses the text of a configuration (`name` is used in errors).
bool parse_config_text(const std::string& text, const std::string& name, Cfg& out, std::string& error);

}  // namespace dz::fwhost
