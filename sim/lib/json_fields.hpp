// Host-side JSON field readers with one-line, field-naming errors (sim/ only, not safety/).
// Every reader throws InputError whose what() reads "field 'qd[2]': expected a finite number,
// got string \"nan\"". JSON has no NaN/Inf literal; strings such as "nan"/"inf", null, booleans
// and any other non-number are rejected the same way, as are values that overflow to Inf.
#pragma once
#include <array>
#include <cstddef>
#include <initializer_list>
#include <istream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace dz::sim {

using Json = nlohmann::json;

// An input error tied to a field path ("qd", "robot.dh[2]", "obstacles[0].r"); empty = whole input.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& field, const std::string& detail);
  const std::string& field() const noexcept { return field_; }
  const std::string& detail() const noexcept { return detail_; }

 private:
  std::string field_;
  std::string detail_;
};

// Short description of a JSON value for messages: null, true, string "nan", an array of 3, ...
std::string describe(const Json& v);

// Field path helpers: join("robot", "dh") = "robot.dh"; index("q", 2) = "q[2]".
std::string join(const std::string& parent, const std::string& key);
std::string index(const std::string& path, std::size_t i);

// Largest input document (a file, stdin, or one --batch line), bytes. The largest valid
// scenario (kMaxShapes obstacles, kMaxObstacleVertices vertices at 17 digits) is ~150 kB.
inline constexpr std::size_t kMaxInputBytes = std::size_t{1} << 20;  // 1 MiB
// subject + " over the 1 MiB input limit (1048576 bytes)"; subject: "stdin is", "line is", ...
std::string over_input_limit(const std::string& subject);

// Parse text as one JSON value; InputError("", "invalid JSON: ...") on syntax errors. A key that
// appears twice in one object, at any depth, is refused: InputError("a.b[2].k", "duplicate key").
Json parse_json_text(const std::string& text);
// Read a whole regular file (or FIFO) of at most kMaxInputBytes. InputError("", ...) if it cannot
// be opened, is a directory / device / socket (named), or is over the limit.
std::string read_text_file(const std::string& path);
// Read `in` to its end, at most kMaxInputBytes (InputError("", over_input_limit(subject)) beyond).
std::string read_bounded_stream(std::istream& in, const std::string& subject);
// One line of `in` (without '\n') into `line`; false at end of input. A line longer than
// kMaxInputBytes is consumed to its end and reported through `too_long` (line is then empty).
bool read_bounded_line(std::istream& in, std::string& line, bool& too_long);

void require_object(const Json& v, const std::string& path);
// Reject keys not in `allowed` (typos must not silently fall back to defaults).
void reject_unknown_keys(const Json& obj, const std::string& path,
                         std::initializer_list<const char*> allowed);
// obj[key] or InputError(path.key, "missing").
const Json& require_key(const Json& obj, const std::string& path, const char* key);

// A finite JSON number (integers included).
double to_number(const Json& v, const std::string& path);
// A JSON integer in [lo, hi] (a number with a fractional part is rejected).
long long to_integer(const Json& v, const std::string& path, long long lo, long long hi);
std::string to_string_value(const Json& v, const std::string& path);
// An array of finite numbers; expected = 0 accepts any length >= 1.
std::vector<double> to_numbers(const Json& v, const std::string& path, std::size_t expected);
std::array<double, 3> to_vec3(const Json& v, const std::string& path);

}  // namespace dz::sim
