// A field an experiment names: a field file, or one field of a generated set (an entry
// {"generate": {...generator options...}, "seed": S, "count": N, "first": 0} in a "fields" list:
// fields first .. first + count − 1 of eval::generate_fields(options, seed)).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "psfc/eval/field.hpp"

namespace psfc::run {

struct FieldSource {
  std::filesystem::path file;                    ///< the file (resolved against the experiment); empty when generated
  std::shared_ptr<const eval::Field> generated;  ///< the generated field; null for a file
  /// What reports and provenance call it: the file's path, or "generated:<field name>".
  [[nodiscard]] std::string label() const;
  /// The field's name ("field06", "office-s1-0007"), read from the file when it is one.
  [[nodiscard]] std::string name() const;
};

using WorldPtr = std::shared_ptr<const eval::World>;

/// Builds each field's world once and hands out shared worlds (a field named twice, in two
/// stages or in a stage and the evaluation, is one world). Worlds of a list are built in
/// parallel (each world is independent; the result does not depend on the thread count).
class WorldCache {
 public:
  WorldPtr get(const FieldSource& source);
  std::vector<WorldPtr> get(const std::vector<FieldSource>& sources);

 private:
  std::map<std::string, WorldPtr> worlds_;
};

}  // namespace psfc::run
