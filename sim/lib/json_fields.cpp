#include "sim/lib/json_fields.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <system_error>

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

std::string over_input_limit(const std::string& subject) {
  return subject + " over the 1 MiB input limit (" + std::to_string(kMaxInputBytes) + " bytes)";
}

namespace {

// Parser-callback state that refuses a key repeated within one object (nlohmann keeps the last
// one silently). One frame per open object or array; the frames' current keys and indices give
// the path of the value being parsed.
class DuplicateKeyGuard {
 public:
  bool operator()(int /*depth*/, Json::parse_event_t event, Json& parsed) {
    using E = Json::parse_event_t;
    if (event == E::object_start || event == E::array_start || event == E::value) {
      if (!frames_.empty() && !frames_.back().is_object) ++frames_.back().count;
      if (event != E::value) frames_.push_back(Frame{event == E::object_start, {}, {}, 0});
    } else if (event == E::key) {
      Frame& f = frames_.back();
      f.key = parsed.get<std::string>();
      if (!f.keys.insert(f.key).second) throw InputError(path(), "duplicate key");
    } else {  // object_end, array_end
      frames_.pop_back();
    }
    return true;
  }

 private:
  struct Frame {
    bool is_object;
    std::set<std::string> keys;
    std::string key;    // object: the current key
    std::size_t count;  // array: elements begun so far
  };
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) p = f.is_object ? join(p, f.key) : index(p, f.count - 1);
    return p;
  }
  std::vector<Frame> frames_;
};

const char* file_kind(std::filesystem::file_type t) {
  using T = std::filesystem::file_type;
  switch (t) {
    case T::directory: return "a directory";
    case T::character: return "a character device";
    case T::block: return "a block device";
    case T::socket: return "a socket";
    default: return "not a regular file";
  }
}

}  // namespace

Json parse_json_text(const std::string& text) {
  try {
    DuplicateKeyGuard guard;
    return Json::parse(text, std::ref(guard));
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
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError("", "cannot read '" + path + "': no such file");
  const fs::file_type t = st.type();
  if (t != fs::file_type::regular && t != fs::file_type::fifo)
    throw InputError("", "'" + path + "' is " + file_kind(t) + ", expected a JSON file");
  if (t == fs::file_type::regular) {
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > kMaxInputBytes)
      throw InputError("", over_input_limit("'" + path + "' is " + std::to_string(size) + " bytes,"));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("", "cannot read '" + path + "'");
  return read_bounded_stream(in, "'" + path + "' is");
}

std::string read_bounded_stream(std::istream& in, const std::string& subject) {
  std::string text;
  char buf[4096];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxInputBytes) throw InputError("", over_input_limit(subject));
  }
  return text;
}

bool read_bounded_line(std::istream& in, std::string& line, bool& too_long) {
  using Traits = std::istream::traits_type;
  line.clear();
  too_long = false;
  Traits::int_type c = in.get();
  if (Traits::eq_int_type(c, Traits::eof())) return false;
  for (; !Traits::eq_int_type(c, Traits::eof()) && Traits::to_char_type(c) != '\n'; c = in.get()) {
    if (too_long) continue;
    line.push_back(Traits::to_char_type(c));
    if (line.size() > kMaxInputBytes) {
      too_long = true;
      line.clear();
      line.shrink_to_fit();
    }
  }
  return true;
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
