#include "sim/lib/json_fields.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace dz::sim {

namespace {
std::string make_what(const std::string& field, const std::string& detail) {
  return field.empty() ? detail : "field '" + field + "': " + detail;
}
}  // namespace

InputError::InputError(const std::string& field, const std::string& detail)
    : std::runtime_error(make_what(field, detail)), field_(field), detail_(detail) {}

std::string describe(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return v.get<bool>() ? "true" : "false";
    case Json::value_t::string: {
      std::string s = v.get<std::string>();
      if (s.size() > 24) s = s.substr(0, 24) + "...";
      return "string " + Json(s).dump();
    }
    case Json::value_t::array: return "an array of " + std::to_string(v.size());
    case Json::value_t::object: return "an object";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return v.dump();
    default: return "an unsupported value";
  }
}

std::string join(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

Json parse_json_text(const std::string& text) {
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {
    // e.what() is "[json.exception.parse_error.101] parse error at line 1, column 5: ..."
    std::string msg = e.what();
    const std::size_t p = msg.find("] ");
    if (p != std::string::npos) msg = msg.substr(p + 2);
    for (char& c : msg)
      if (c == '\n' || c == '\r') c = ' ';
    throw InputError("", "invalid JSON: " + msg);
  }
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("", "cannot read '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void require_object(const Json& v, const std::string& path) {
  if (!v.is_object()) throw InputError(path, "expected an object, got " + describe(v));
}

void reject_unknown_keys(const Json& obj, const std::string& path,
                         std::initializer_list<const char*> allowed) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || it.key() == a;
    if (!ok) throw InputError(join(path, it.key()), "unknown field");
  }
}

const Json& require_key(const Json& obj, const std::string& path, const char* key) {
  const auto it = obj.find(key);
  if (it == obj.end()) throw InputError(join(path, key), "missing");
  return *it;
}

double to_number(const Json& v, const std::string& path) {
  if (!v.is_number()) throw InputError(path, "expected a finite number, got " + describe(v));
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw InputError(path, "expected a finite number, got " + describe(v));
  return x;
}

long long to_integer(const Json& v, const std::string& path, long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (v.is_number_integer()) {
    const long long x = v.get<long long>();
    if (v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(hi))
      throw InputError(path, "expected an integer in " + range + ", got " + describe(v));
    if (x < lo || x > hi)
      throw InputError(path, "expected an integer in " + range + ", got " + describe(v));
    return x;
  }
  if (v.is_number_float()) {  // 3.0 is accepted as 3, 2.5 is not
    const double x = v.get<double>();
    if (std::isfinite(x) && std::floor(x) == x && x >= static_cast<double>(lo) &&
        x <= static_cast<double>(hi))
      return static_cast<long long>(x);
  }
  throw InputError(path, "expected an integer in " + range + ", got " + describe(v));
}

std::string to_string_value(const Json& v, const std::string& path) {
  if (!v.is_string()) throw InputError(path, "expected a string, got " + describe(v));
  return v.get<std::string>();
}

std::vector<double> to_numbers(const Json& v, const std::string& path, std::size_t expected) {
  const std::string want =
      expected > 0 ? std::to_string(expected) + " numbers" : std::string("an array of numbers");
  if (!v.is_array()) throw InputError(path, "expected " + want + ", got " + describe(v));
  if (expected > 0 && v.size() != expected)
    throw InputError(path, "expected " + want + ", got " + std::to_string(v.size()));
  if (v.empty()) throw InputError(path, "expected " + want + ", got 0");
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(to_number(v[i], index(path, i)));
  return out;
}

std::array<double, 3> to_vec3(const Json& v, const std::string& path) {
  const std::vector<double> x = to_numbers(v, path, 3);
  return {x[0], x[1], x[2]};
}

}  // namespace dz::sim
