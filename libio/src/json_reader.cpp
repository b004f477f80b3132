#include "psfc/io/json_reader.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <new>
#include <sstream>
#include <system_error>
#include <utility>

#include <unistd.h>

namespace psfc::io {

namespace {

std::string shown_path(const std::string& pointer) { return pointer.empty() ? "(root)" : pointer; }

// Control characters (a key or value holding a newline, say) are shown escaped, so that a
// message is always one line; with `ascii_only`, bytes beyond ASCII too (raw file bytes that
// may not be UTF-8).
std::string one_line(std::string_view text, bool ascii_only = false) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\r') {
      out += "\\r";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (byte < 0x20 || byte == 0x7f || (ascii_only && byte >= 0x80)) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", byte);
      out += hex;
    } else {
      out += ch;
    }
  }
  return out;
}

std::string in_quotes(std::string_view s) {
  std::string out(1, '"');
  out.append(s);
  out.push_back('"');
  return out;
}

std::string format_number(double x) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;  // shortest round trip
  return std::string(buffer, end);
}

std::string describe_limits(const NumberLimits& limits) {
  const bool has_min = std::isfinite(limits.min);
  const bool has_max = std::isfinite(limits.max);
  if (has_min && has_max) {
    return "a number in " + std::string(limits.min_exclusive ? "(" : "[") +
           format_number(limits.min) + ", " + format_number(limits.max) +
           (limits.max_exclusive ? ")" : "]");
  }
  if (has_min) {
    return "a number " + std::string(limits.min_exclusive ? "> " : ">= ") + format_number(limits.min);
  }
  if (has_max) {
    return "a number " + std::string(limits.max_exclusive ? "< " : "<= ") + format_number(limits.max);
  }
  return "a finite number";
}

// Tracks where the parser is, so that a duplicate key, a syntax error or a number out of
// range can be reported with its JSON pointer, and so that absurd nesting is refused before
// it costs memory (each level's pointer is a string as long as the depth).
struct ParsePosition {
  struct Frame {
    bool is_array = false;
    bool key_pending = false;     // a key was read, its value not yet (objects)
    std::size_t index = 0;        // next element index (arrays)
    std::string key;              // last key read (objects)
    std::set<std::string> keys;   // keys seen (objects)
    std::string pointer;
  };
  std::string file;
  std::vector<Frame> frames;

  std::string child_pointer() const {
    if (frames.empty()) return "";
    const Frame& top = frames.back();
    return top.is_array ? json_pointer_append(top.pointer, top.index)
                        : json_pointer_append(top.pointer, top.key);
  }
  // The value the parser is reading: the array element or the member whose key it has read,
  // else the innermost open container.
  std::string where() const {
    if (frames.empty()) return "";
    const Frame& top = frames.back();
    return top.is_array || top.key_pending ? child_pointer() : top.pointer;
  }
  void element_done() {
    if (frames.empty()) return;
    if (frames.back().is_array) {
      ++frames.back().index;
    } else {
      frames.back().key_pending = false;
    }
  }
  bool operator()(int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    switch (event) {
      case E::object_start:
      case E::array_start: {
        if (frames.size() >= kMaxJsonDepth) {
          throw InputError(file, child_pointer(),
                           "nested more than " + std::to_string(kMaxJsonDepth) + " levels deep");
        }
        Frame frame;
        frame.is_array = event == E::array_start;
        frame.pointer = child_pointer();
        frames.push_back(std::move(frame));
        break;
      }
      case E::object_end:
      case E::array_end:
        frames.pop_back();
        element_done();
        break;
      case E::key: {
        Frame& top = frames.back();
        top.key = parsed.get<std::string>();
        top.key_pending = true;
        if (!top.keys.insert(top.key).second) {
          throw InputError(file, json_pointer_append(top.pointer, top.key),
                           "key " + in_quotes(top.key) + " is given twice in the same object");
        }
        break;
      }
      case E::value:
        element_done();
        break;
    }
    return true;
  }
};

// nlohmann's what() is "[json.exception.parse_error.101] parse error at line L, column C: ...";
// keep the part a person needs.
std::string without_exception_id(const std::string& what) {
  const auto at = what.find("] ");
  return at == std::string::npos ? what : what.substr(at + 2);
}

}  // namespace

InputError::InputError(std::string file, std::string json_path, std::string message)
    : std::runtime_error(one_line(file + ": " + shown_path(json_path) + ": " + message)),
      file_(std::move(file)),
      json_path_(std::move(json_path)),
      message_(std::move(message)) {}

std::string json_pointer_append(const std::string& pointer, std::string_view token) {
  std::string out = pointer;
  out += '/';
  for (char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::string json_pointer_append(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

std::string json_type_name(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::object: return "an object";
    case nlohmann::json::value_t::array: return "an array";
    case nlohmann::json::value_t::string: return "a string";
    case nlohmann::json::value_t::boolean: return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned: return "an integer";
    case nlohmann::json::value_t::number_float: return "a number";
    case nlohmann::json::value_t::binary: return "binary data";
    case nlohmann::json::value_t::discarded: return "nothing";
  }
  return "an unknown value";
}

nlohmann::json parse_json_text(std::string_view text, const std::string& file) {
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    throw InputError(file, "", "the file is empty (expected a JSON object)");
  }
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    throw InputError(file, "", "not a JSON text file (a NUL byte at offset " + std::to_string(nul) + ")");
  }
  ParsePosition position;
  position.file = file;
  try {
    return nlohmann::json::parse(text.begin(), text.end(), std::ref(position));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file, position.where(), one_line(without_exception_id(e.what()), true));
  } catch (const nlohmann::json::out_of_range& e) {
    // A number too large for a double (1e999): "number overflow parsing '1e999'".
    throw InputError(file, position.where(), "expected a finite number: " + one_line(without_exception_id(e.what()), true));
  }
}

nlohmann::json read_json_file(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    throw InputError(file, "", "cannot read the file: it does not exist");
  }
  if (std::filesystem::is_directory(status)) {
    throw InputError(file, "", "cannot read the file: it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file, "", std::string("cannot open the file: ") + std::strerror(errno));
  try {
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw InputError(file, "", "cannot read the file");
    const std::string text = buffer.str();
    return parse_json_text(text, file);
  } catch (const std::bad_alloc&) {
    throw InputError(file, "", "out of memory reading the file (is it far larger than an input of this kind?)");
  }
}

double checked_number(const nlohmann::json& value, const std::string& file,
                      const std::string& pointer, const NumberLimits& limits) {
  if (!value.is_number()) {
    throw InputError(file, pointer, "expected " + describe_limits(limits) + ", got " +
                                        json_type_name(value));
  }
  const double x = value.get<double>();
  const bool below = limits.min_exclusive ? !(x > limits.min) : !(x >= limits.min);
  const bool above = limits.max_exclusive ? !(x < limits.max) : !(x <= limits.max);
  if (!std::isfinite(x) || below || above) {
    throw InputError(file, pointer,
                     "expected " + describe_limits(limits) + ", got " + format_number(x));
  }
  return x;
}

JsonObjectReader::JsonObjectReader(const nlohmann::json& object, std::string file,
                                   std::string pointer)
    : object_(&object), file_(std::move(file)), pointer_(std::move(pointer)) {
  if (!object.is_object()) fail_here("expected an object, got " + json_type_name(object));
}

void JsonObjectReader::mark(std::string_view key) {
  if (std::find(read_.begin(), read_.end(), key) == read_.end()) read_.emplace_back(key);
}

bool JsonObjectReader::has(std::string_view key) const { return object_->contains(key); }

std::string JsonObjectReader::pointer(std::string_view key) const {
  return json_pointer_append(pointer_, key);
}

void JsonObjectReader::fail(std::string_view key, const std::string& message) const {
  throw InputError(file_, pointer(key), message);
}

void JsonObjectReader::fail_here(const std::string& message) const {
  throw InputError(file_, pointer_, message);
}

const nlohmann::json* JsonObjectReader::optional_value(std::string_view key) {
  mark(key);
  const auto it = object_->find(key);
  return it == object_->end() ? nullptr : &*it;
}

const nlohmann::json& JsonObjectReader::value(std::string_view key) {
  const nlohmann::json* v = optional_value(key);
  if (v == nullptr) fail_here("missing required key " + in_quotes(key));
  return *v;
}

double JsonObjectReader::number(std::string_view key, const NumberLimits& limits) {
  return checked_number(value(key), file_, pointer(key), limits);
}

double JsonObjectReader::number_or(std::string_view key, double fallback,
                                   const NumberLimits& limits) {
  const nlohmann::json* v = optional_value(key);
  return v == nullptr ? fallback : checked_number(*v, file_, pointer(key), limits);
}

int JsonObjectReader::integer(std::string_view key, int min, int max) {
  const nlohmann::json& v = value(key);
  const std::string range = "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (!v.is_number_integer()) fail(key, "expected " + range + ", got " + json_type_name(v));
  // nlohmann stores non-negative literals as unsigned: compare every value as int64 (anything
  // beyond that is out of range for an int anyway), so both bounds apply to both kinds.
  const bool too_big_for_int64 =
      v.is_number_unsigned() &&
      v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  const std::int64_t value = too_big_for_int64 ? 0 : v.get<std::int64_t>();
  if (too_big_for_int64 || value < min || value > max) {
    fail(key, "expected " + range + ", got " + v.dump());
  }
  return static_cast<int>(value);
}

int JsonObjectReader::integer_or(std::string_view key, int fallback, int min, int max) {
  if (!has(key)) {
    mark(key);
    return fallback;
  }
  return integer(key, min, max);
}

bool JsonObjectReader::boolean(std::string_view key) {
  const nlohmann::json& v = value(key);
  if (!v.is_boolean()) fail(key, "expected true or false, got " + json_type_name(v));
  return v.get<bool>();
}

bool JsonObjectReader::boolean_or(std::string_view key, bool fallback) {
  if (!has(key)) {
    mark(key);
    return fallback;
  }
  return boolean(key);
}

std::string JsonObjectReader::string(std::string_view key) {
  const nlohmann::json& v = value(key);
  if (!v.is_string()) fail(key, "expected a string, got " + json_type_name(v));
  return v.get<std::string>();
}

std::string JsonObjectReader::string_or(std::string_view key, std::string fallback) {
  if (!has(key)) {
    mark(key);
    return fallback;
  }
  return string(key);
}

std::string JsonObjectReader::choice(std::string_view key, const std::vector<std::string>& choices) {
  std::string got = string(key);
  if (std::find(choices.begin(), choices.end(), got) == choices.end()) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + in_quotes(c);
    fail(key, "expected one of " + list + ", got " + in_quotes(got));
  }
  return got;
}

std::string JsonObjectReader::choice_or(std::string_view key, std::string fallback,
                                        const std::vector<std::string>& choices) {
  if (!has(key)) {
    mark(key);
    return fallback;
  }
  return choice(key, choices);
}

std::vector<double> JsonObjectReader::number_array(std::string_view key, std::size_t expected_size,
                                                   const NumberLimits& limits) {
  const nlohmann::json& v = array(key);
  if (expected_size != 0 && v.size() != expected_size) {
    fail(key, "expected an array of " + std::to_string(expected_size) + " numbers, got " +
                  std::to_string(v.size()) + " elements");
  }
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    out.push_back(checked_number(v[i], file_, json_pointer_append(pointer(key), i), limits));
  }
  return out;
}

const nlohmann::json& JsonObjectReader::array(std::string_view key) {
  const nlohmann::json& v = value(key);
  if (!v.is_array()) fail(key, "expected an array, got " + json_type_name(v));
  return v;
}

JsonObjectReader JsonObjectReader::object(std::string_view key) {
  return JsonObjectReader(value(key), file_, pointer(key));
}

void JsonObjectReader::finish() const {
  for (const auto& item : object_->items()) {
    const std::string& key = item.key();
    if (std::find(read_.begin(), read_.end(), key) == read_.end()) {
      std::string known;
      for (const auto& k : read_) known += (known.empty() ? "" : ", ") + in_quotes(k);
      fail(key, "unknown key " + in_quotes(key) + " (known keys here: " + known + ")");
    }
  }
}

}  // namespace psfc::io
