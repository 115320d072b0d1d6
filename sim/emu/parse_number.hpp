// The one parser of every numeric command-line option of the emulators and dzfw: `text` as a
// number in [lo, hi] (and whole if `whole`), the whole text, no trailing characters, not empty.
#pragma once
#include <cmath>
#include <cstdlib>
#include <string>

namespace dz::emu {

inline bool parse_number(const std::string& text, double lo, double hi, bool whole, double& out) {
  char* e = nullptr;
  const double x = std::strtod(text.c_str(), &e);
  if (text.empty() || *e != '\0' || !(x >= lo && x <= hi) || (whole && x != std::floor(x))) return false;
  out = x;
  return true;
}

}  // namespace dz::emu
