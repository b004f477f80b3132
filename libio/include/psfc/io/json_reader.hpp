#pragma once
// Strict JSON input: every fault names the file, the JSON pointer of the fault and what was
// expected, and keys nobody asked about are errors (a typo must not be silently ignored). The
// reader of every file the toolkit takes.
//
//   nlohmann::json doc = psfc::io::read_json_file("field01.json");
//   psfc::io::JsonObjectReader root(doc, "field01.json");
//   std::string name = root.string("name");
//   double limit = root.number_or("time_limit_s", 60.0, {.min = 0.0, .min_exclusive = true});
//   auto start = root.numbers<3>("start");
//   root.finish();                       // throws on any key not read above
//
// Tools catch InputError, print what() as one line and exit with status 2.

#include <array>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "psfc/io/input_error.hpp"

namespace psfc::io {

// Deepest nesting of arrays and objects the reader accepts (no project file needs more than 5).
inline constexpr std::size_t kMaxJsonDepth = 64;

// Reads and parses a JSON file. A missing file, a directory, an unreadable file, a parse error
// (reported with line and column, at the JSON path the parser had reached), a number beyond
// the range of a double (1e999), nesting deeper than kMaxJsonDepth or a key given twice in one
// object give InputError.
nlohmann::json read_json_file(const std::filesystem::path& path);

// Parses JSON text with the same checks; `file` only names the source in errors.
nlohmann::json parse_json_text(std::string_view text, const std::string& file);

// Appends one reference token to a JSON pointer, escaping '~' and '/' (RFC 6901).
std::string json_pointer_append(const std::string& pointer, std::string_view token);
std::string json_pointer_append(const std::string& pointer, std::size_t index);

// Constraints on a number. Every number must be finite (NaN and infinities are rejected).
struct NumberLimits {
  double min = -std::numeric_limits<double>::infinity();  // lower bound (inclusive by default)
  double max = std::numeric_limits<double>::infinity();   // upper bound (inclusive by default)
  bool min_exclusive = false;                             // true: the value must exceed min
  bool max_exclusive = false;                             // true: the value must be below max
};
inline constexpr NumberLimits kNonNegative{.min = 0.0};
inline constexpr NumberLimits kPositive{.min = 0.0, .min_exclusive = true};

// A short name for a JSON value's type in messages ("a string", "an array", ...).
std::string json_type_name(const nlohmann::json& value);

// Checks a JSON value against the limits; throws InputError at `pointer` otherwise.
double checked_number(const nlohmann::json& value, const std::string& file,
                      const std::string& pointer, const NumberLimits& limits = {});

// Walks one JSON object. Each getter marks its key as read; finish() then rejects every key that
// no getter asked about. Getters without a default throw when the key is missing.
class JsonObjectReader {
 public:
  // Throws InputError at `pointer` when `object` is not a JSON object.
  JsonObjectReader(const nlohmann::json& object, std::string file, std::string pointer = "");

  bool has(std::string_view key) const;           // present (does not mark the key as read)
  const nlohmann::json& value(std::string_view key);  // required, any type, marked as read
  const nlohmann::json* optional_value(std::string_view key);  // nullptr when absent

  double number(std::string_view key, const NumberLimits& limits = {});
  double number_or(std::string_view key, double fallback, const NumberLimits& limits = {});
  int integer(std::string_view key, int min = std::numeric_limits<int>::min(),
              int max = std::numeric_limits<int>::max());
  int integer_or(std::string_view key, int fallback, int min = std::numeric_limits<int>::min(),
                 int max = std::numeric_limits<int>::max());
  bool boolean(std::string_view key);
  bool boolean_or(std::string_view key, bool fallback);
  std::string string(std::string_view key);
  std::string string_or(std::string_view key, std::string fallback);
  // One of `choices`; the error lists them.
  std::string choice(std::string_view key, const std::vector<std::string>& choices);
  std::string choice_or(std::string_view key, std::string fallback,
                        const std::vector<std::string>& choices);
  // An array of exactly N numbers, each within limits.
  template <std::size_t N>
  std::array<double, N> numbers(std::string_view key, const NumberLimits& limits = {}) {
    std::array<double, N> out{};
    const std::vector<double> got = number_array(key, N, limits);
    for (std::size_t i = 0; i < N; ++i) out[i] = got[i];
    return out;
  }
  // An array of arrays of exactly N numbers each, e.g. wall segments [[x1, y1, x2, y2], ...].
  template <std::size_t N>
  std::vector<std::array<double, N>> number_tuples(std::string_view key, const NumberLimits& limits = {}) {
    const nlohmann::json& v = array(key);
    std::vector<std::array<double, N>> out(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string at = json_pointer_append(pointer(key), i);
      if (!v[i].is_array() || v[i].size() != N) {
        throw InputError(file_, at, "expected an array of " + std::to_string(N) + " numbers, got " +
                                        (v[i].is_array() ? std::to_string(v[i].size()) + " elements" : json_type_name(v[i])));
      }
      for (std::size_t j = 0; j < N; ++j) out[i][j] = checked_number(v[i][j], file_, json_pointer_append(at, j), limits);
    }
    return out;
  }
  // An array of numbers; `expected_size` 0 = any length.
  std::vector<double> number_array(std::string_view key, std::size_t expected_size = 0,
                                   const NumberLimits& limits = {});
  const nlohmann::json& array(std::string_view key);    // required JSON array
  JsonObjectReader object(std::string_view key);        // required nested object
  // Throws InputError naming the first key that no getter read, listing the known keys.
  void finish() const;

  std::string pointer(std::string_view key) const;  // JSON pointer of a member
  const std::string& pointer() const noexcept { return pointer_; }
  const std::string& file() const noexcept { return file_; }
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  [[noreturn]] void fail_here(const std::string& message) const;

 private:
  const nlohmann::json* object_;
  std::string file_;
  std::string pointer_;
  std::vector<std::string> read_;  // keys asked about (present or not)
  void mark(std::string_view key);
};

}  // namespace psfc::io
