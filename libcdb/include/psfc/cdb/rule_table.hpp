#pragma once
// A full set of fuzzy context rules (one BbcRules per bbc) with its memberships, T-norm and
// provenance, and its JSON file format (SPEC §7).
//
//   {"format": "psfc-rule-table", "version": 1, "name": "sfcr",
//    "inputs": ["d_front","d_left","d_right","d_goal","delta_goal"],     (optional, checked)
//    "behaviours": ["obs","lwall","rwall","goal"],                       (optional, checked)
//    "memberships": {"d_front": {"a": 0.8, "b": 1.2}, ..., "delta_goal": {"c": 0.196...}},
//    "t_norm": "min", "bbc_threshold": 0.0, "base": "sfcr",
//    "bbcs": [{"bbc": 7, "codes": {"obs": [1,0,0,0,0], "lwall": [0,1,0,0,0],
//                                  "rwall": [0,0,1,0,0], "goal": [-1,-1,-1,0,0]}}],
//    "behaviour_parameters": {"t_norm": "min", "goal": {...}, "wall": {...}, "obs": {...}},
//                                                                        (optional)
//    "provenance": {...any object...}}
//
// Missing memberships keep Table I, missing t_norm is "min", missing bbc_threshold is 0. The
// file may list a subset of the bbcs; the others come from the named base table ("base",
// default "sfcr"). Saving writes all eight bbcs, so a saved file stands on its own.
// "behaviour_parameters" carries the four behaviours' parameters a table was tuned with
// (BehaviourParams' JSON; missing keys keep the defaults). A table without it drives the default behaviours, so
// every file written before the key existed loads and runs as before; it is written only when
// set.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "psfc/cdb/bbc.hpp"
#include "psfc/cdb/behaviours.hpp"
#include "psfc/cdb/memberships.hpp"
#include "psfc/cdb/rule_codes.hpp"

namespace psfc::cdb {

inline constexpr std::string_view kRuleTableFormat = "psfc-rule-table";
inline constexpr int kRuleTableVersion = 1;

struct RuleTable {
  std::string name;                   // a label for plots and reports
  Memberships memberships;            // context terms (SPEC §4.1), Table I by default
  TNorm t_norm = TNorm::min;          // conjunction of the context rules (SPEC §4.3)
  double bbc_threshold = 0.0;         // theta of SPEC §4.2: active when NEAR > theta, in [0, 1)
  std::array<BbcRules, kBbcCount> bbcs{};  // the rules of bbc0 .. bbc7
  std::string base = "sfcr";          // named table that supplied the bbcs not in the file
  std::array<bool, kBbcCount> from_file{};  // true: this bbc's rules were read from the file
  std::optional<BehaviourParams> behaviours;  // the behaviours it was tuned with; none: the defaults
  nlohmann::json provenance = nlohmann::json::object();  // who made it: experiment, seed, fitness...
  friend bool operator==(const RuleTable&, const RuleTable&) = default;
};

// SPEC §4.5: the single fuzzy context rules of Hagras et al., the same in every bbc.
RuleTable sfcr();
// "sfcr"; throws std::invalid_argument listing the known names otherwise.
RuleTable named_table(std::string_view name);
std::vector<std::string> named_table_names();

// Throws std::invalid_argument naming the fault for a table that no file could hold: NEAR with
// a < 0 or a >= b, c <= 0, theta outside [0, 1), a code outside {-1, 0, 1}, non-finite numbers.
// The Controller checks its table with this.
void validate(const RuleTable& table);

// Reads a rule table file; every fault is an InputError naming the file and JSON path.
RuleTable load_rule_table(const std::filesystem::path& path);
// Writes all eight bbcs, atomically (temporary file + rename).
void save_rule_table(const RuleTable& table, const std::filesystem::path& path);

nlohmann::json to_json(const RuleTable& table);
// `file` names the source in errors.
RuleTable rule_table_from_json(const nlohmann::json& json, const std::string& file);
// The text save_rule_table writes: 2-space indentation, code vectors on one line.
std::string rule_table_text(const RuleTable& table);

}  // namespace psfc::cdb
