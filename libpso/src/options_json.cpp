// Options <-> JSON. One list of fields (for_each_field) gives the keys, the writer and the
// reader, each key beside the range its reader enforces (the ranges of check_options that need
// no problem), so a field cannot be written under one name and read under another.
#include "psfc/pso/options_json.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "json_number.hpp"

namespace psfc::pso {
namespace {

using nlohmann::json;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A count (std::size_t, std::uint64_t) within [min, max].
struct Count {
  std::uint64_t min = 0;
  std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
};

/// A double within [min, max]; `infinite`: "inf" and "-inf" are values too (within the range).
/// NaN is never accepted.
struct Real {
  double min = -kInf;
  double max = kInf;
  bool infinite = false;
};

// Every field of Options, in declaration order: `field(key, member)` for enums, booleans and
// the positions, `field(key, member, range)` for numbers.
template <class O, class Field>
void for_each_field(O& o, Field&& field) {
  field("swarm_size", o.swarm_size, Count{.min = 1, .max = std::numeric_limits<std::uint32_t>::max()});
  field("velocity", o.velocity);
  field("inertia", o.inertia);
  field("inertia_start", o.inertia_start, Real{.min = 0.0});
  field("inertia_end", o.inertia_end, Real{.min = 0.0});
  field("sigmoid_n", o.sigmoid_n, Real{.min = 0.0, .max = 1.0});  // a fraction of the horizon K
  field("cognitive", o.cognitive, Real{.min = 0.0});
  field("social", o.social, Real{.min = 0.0});
  field("refresh_gap", o.refresh_gap, Count{.min = 1});
  field("learning_probability_min", o.learning_probability_min, Real{.min = 0.0, .max = 1.0});
  field("learning_probability_max", o.learning_probability_max, Real{.min = 0.0, .max = 1.0});
  field("topology", o.topology);
  field("informants", o.informants, Count{.min = 1});
  field("velocity_clamp", o.velocity_clamp, Real{.infinite = true});
  field("bounds", o.bounds);
  field("max_iterations", o.stopping.max_iterations, Count{});
  field("max_evaluations", o.stopping.max_evaluations, Count{});
  field("target_fitness", o.stopping.target_fitness, Real{.infinite = true});
  field("stall_iterations", o.stopping.stall_iterations, Count{});
  field("wall_time_s", o.stopping.wall_time_s, Real{.min = 0.0, .infinite = true});
  field("seed", o.seed, Count{});
  field("initial_positions", o.initial_positions);
  field("mutation_probability", o.mutation_probability, Real{.min = 0.0, .max = 1.0});
  field("mutation_centre", o.mutation_centre);
  field("local_search_stall", o.local_search_stall, Count{});
  field("cache", o.cache);
}

std::vector<std::string_view> collect_keys() {
  std::vector<std::string_view> keys;
  const Options o;
  for_each_field(o, [&](std::string_view key, const auto&, auto...) { keys.push_back(key); });
  return keys;
}

// As io's messages show numbers: the shortest text that reads back to x ("2", "0.05").
std::string shown(double x) {
  if (std::isnan(x)) return "\"nan\"";
  if (std::isinf(x)) return x > 0 ? "\"inf\"" : "\"-inf\"";
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, x).ptr);
}

std::string describe(const Count& c) {
  if (c.max != std::numeric_limits<std::uint64_t>::max())
    return "an integer in [" + std::to_string(c.min) + ", " + std::to_string(c.max) + "]";
  return c.min == 0 ? "a non-negative integer" : "an integer >= " + std::to_string(c.min);
}

std::string describe(const Real& r) {
  std::string range;
  if (std::isfinite(r.min) && std::isfinite(r.max))
    range = "a number in [" + shown(r.min) + ", " + shown(r.max) + "]";
  else if (std::isfinite(r.min))
    range = (r.infinite ? "a number >= " : "a finite number >= ") + shown(r.min);
  else if (std::isfinite(r.max))
    range = "a number <= " + shown(r.max);
  else
    range = r.infinite ? "a number" : "a finite number";
  if (r.infinite) range += std::isfinite(r.min) ? " or \"inf\"" : " or \"inf\", \"-inf\"";
  return range;
}

std::uint64_t read_count(const io::JsonObjectReader& object, std::string_view key, const json& v, const Count& c) {
  const bool integer = v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0);
  if (!v.is_number_integer())
    object.fail(key, "expected " + describe(c) + ", got " + io::json_type_name(v));
  if (!integer || v.get<std::uint64_t>() < c.min || v.get<std::uint64_t>() > c.max)
    object.fail(key, "expected " + describe(c) + ", got " + v.dump());
  return v.get<std::uint64_t>();
}

// `nullable`: the field is optional, null unsets it (the caller handles null; this names it).
double read_real(const io::JsonObjectReader& object, std::string_view key, const json& v, const Real& r,
                 bool nullable = false) {
  const std::string expected = describe(r) + (nullable ? " or null" : "");
  double x = 0.0;
  if (const auto special = detail::non_finite_number(v); special && r.infinite) {
    x = *special;
  } else if (v.is_number()) {
    x = v.get<double>();
  } else {
    object.fail(key, "expected " + expected + ", got " + (v.is_string() ? v.dump() : io::json_type_name(v)));
  }
  const bool finite_or_allowed = std::isfinite(x) || (r.infinite && std::isinf(x));
  if (!finite_or_allowed || !(x >= r.min && x <= r.max)) object.fail(key, "expected " + expected + ", got " + shown(x));
  return x;
}

std::vector<std::vector<double>> read_positions(const io::JsonObjectReader& object, std::string_view key,
                                                const json& v) {
  if (!v.is_array()) object.fail(key, "expected an array of positions (arrays of numbers), got " + io::json_type_name(v));
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string at = io::json_pointer_append(object.pointer(key), i);
    const json& row = v[i];
    if (!row.is_array()) throw io::InputError(object.file(), at, "expected an array of numbers, got " + io::json_type_name(row));
    if (!out.empty() && row.size() != out.front().size())
      throw io::InputError(object.file(), at,
                           "expected " + std::to_string(out.front().size()) + " numbers (as position 0), got " +
                               std::to_string(row.size()));
    std::vector<double> position;
    for (std::size_t d = 0; d < row.size(); ++d)
      position.push_back(io::checked_number(row[d], object.file(), io::json_pointer_append(at, d)));
    out.push_back(std::move(position));
  }
  return out;
}

template <class Enum>
Enum read_enum(const io::JsonObjectReader& object, std::string_view key, const json& v) {
  const auto value = v.is_string() ? from_string<Enum>(v.get_ref<const std::string&>()) : std::nullopt;
  if (!value)
    object.fail(key, "expected one of " + quoted_names<Enum>() + ", got " +
                         (v.is_string() ? v.dump() : io::json_type_name(v)));
  return *value;
}

}  // namespace

std::span<const std::string_view> option_keys() noexcept {
  static const std::vector<std::string_view> keys = collect_keys();
  return keys;
}

nlohmann::json to_json(const Options& options) {
  json out = json::object();
  for_each_field(options, [&](std::string_view key, const auto& value, auto...) {
    using T = std::decay_t<decltype(value)>;
    json& slot = out[std::string(key)];
    if constexpr (std::is_enum_v<T>) {
      slot = to_string(value);
    } else if constexpr (std::is_same_v<T, double>) {
      slot = detail::number_json(value);
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      slot = value ? detail::number_json(*value) : json(nullptr);
    } else if constexpr (std::is_same_v<T, std::vector<std::vector<double>>>) {
      slot = json::array();
      for (const auto& position : value) {
        json row = json::array();
        for (const double x : position) row.push_back(detail::number_json(x));
        slot.push_back(std::move(row));
      }
    } else {
      slot = value;  // counts and booleans
    }
  });
  return out;
}

void read_options(io::JsonObjectReader& object, Options& options, std::span<const RefusedKey> refused) {
  const auto known = option_keys();
  for (const RefusedKey& r : refused)
    if (std::find(known.begin(), known.end(), r.key) == known.end())
      throw std::invalid_argument("pso::read_options: \"" + std::string(r.key) + "\" is not an option key");
  for_each_field(options, [&](std::string_view key, auto& value, auto... range) {
    using T = std::decay_t<decltype(value)>;
    const auto refusal = std::find_if(refused.begin(), refused.end(), [&](const RefusedKey& r) { return r.key == key; });
    if (refusal != refused.end()) {
      if (object.has(key)) object.fail(key, std::string(refusal->message));
      return;  // not read: finish() does not list it among the known keys
    }
    const json* v = object.optional_value(key);
    if (v == nullptr) return;
    if constexpr (std::is_enum_v<T>) {
      value = read_enum<T>(object, key, *v);
    } else if constexpr (std::is_same_v<T, bool>) {
      if (!v->is_boolean()) object.fail(key, "expected true or false, got " + io::json_type_name(*v));
      value = v->template get<bool>();
    } else if constexpr (std::is_same_v<T, double>) {
      value = read_real(object, key, *v, range...);
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      value = v->is_null() ? std::nullopt : std::optional<double>(read_real(object, key, *v, range..., true));
    } else if constexpr (std::is_same_v<T, std::vector<std::vector<double>>>) {
      value = read_positions(object, key, *v);
    } else {
      value = static_cast<T>(read_count(object, key, *v, range...));
    }
  });
}

Options options_from_json(const nlohmann::json& object, const std::string& file, const std::string& pointer,
                          Options defaults, std::span<const RefusedKey> refused) {
  io::JsonObjectReader reader(object, file, pointer);
  read_options(reader, defaults, refused);
  reader.finish();
  return defaults;
}

}  // namespace psfc::pso
