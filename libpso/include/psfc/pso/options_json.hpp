#pragma once
// Options as JSON: one flat object whose keys are the C++ field names, the Stopping fields
// among them without a prefix ("max_iterations", not "stopping.max_iterations"), enums by their
// names (names.hpp), `cognitive` and `social` null when unset, and the doubles that may be
// infinite written as "inf" or "-inf" (target_fitness is -inf by default).
//
//   nlohmann::json j = pso::to_json(options);              // every field
//   pso::Options o = pso::options_from_json(j, "run.json", "/swarm");
//
// Reading is strict, through io::JsonObjectReader: an unknown key, a wrong type or a value out
// of its range is an io::InputError naming the file, the JSON pointer and what was expected
// ("run.json: /swarm/swarm_size: expected an integer in [1, 4294967295], got 0"). Absent keys
// keep the value of `defaults`. What needs the problem or several fields at once (initial
// positions inside the box, more of them than particles, a schedule without a horizon) is
// checked when the Swarm is built.
//
// Inside a larger object, read_options reads the option keys and leaves the others, and
// finish(), to the caller; `refused` names option keys the caller sets itself:
//
//   io::JsonObjectReader block(doc.at("swarm"), file, "/swarm");
//   constexpr pso::RefusedKey kSetHere[] = {{"seed", "the experiment's \"seed\" sets it"}};
//   pso::Options o;
//   pso::read_options(block, o, kSetHere);   // "/swarm/seed: the experiment's "seed" sets it"
//   int threads = block.integer_or("threads", 1);
//   block.finish();

#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "psfc/io/json_reader.hpp"
#include "psfc/pso/options.hpp"

namespace psfc::pso {

/// Every field of `options`, flat, keyed by its field name (option_keys(), in that order).
[[nodiscard]] nlohmann::json to_json(const Options& options);

/// The keys to_json writes and the readers know, in the order of Options' fields.
[[nodiscard]] std::span<const std::string_view> option_keys() noexcept;

/// An option key that a caller sets itself and therefore refuses in its input; `message` is
/// the error's text when the key is present (io::InputError at that key's JSON pointer).
struct RefusedKey {
  std::string_view key;      ///< one of option_keys() (else std::invalid_argument)
  std::string_view message;  ///< e.g. "not allowed in a stage: the experiment's \"seed\" sets it"
};

/// Reads the option keys present in `object` into `options` (absent ones keep its values) and
/// marks them read; other keys and finish() are the caller's. Throws io::InputError at the
/// first bad value or refused key present.
void read_options(io::JsonObjectReader& object, Options& options, std::span<const RefusedKey> refused = {});

/// Options from a JSON object of option keys only: `defaults` with the keys present applied.
/// `file` and `pointer` (the object's JSON pointer, "" for a whole document) name it in errors.
[[nodiscard]] Options options_from_json(const nlohmann::json& object, const std::string& file,
                                        const std::string& pointer = "", Options defaults = {},
                                        std::span<const RefusedKey> refused = {});

}  // namespace psfc::pso
