// What one finished stage of a staged run produced: its codes and what they score. The rule
// table's provenance lists one per stage ("stages"), and a checkpoint carries those finished so
// far.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "psfc/cdb/rule_codes.hpp"
#include "psfc/cdb/rule_coding.hpp"
#include "psfc/eval/fitness.hpp"
#include "psfc/pso/record.hpp"

namespace psfc::run {

/// One field's fitness under the stage's result.
struct FieldFitness {
  std::string field;  ///< the field's name
  std::string file;   ///< its file, relative to the folder of the table the run writes
  double fitness = 0.0;  ///< eq. 5 with the stage's weights
};

struct StageSummary {
  std::size_t stage = 0;       ///< 0-based index in the experiment
  std::string name;            ///< the stage's "name"
  std::string file;            ///< the stage's experiment file, relative to the table's folder
  /// The bbcs it optimised (one, or several at once).
  cdb::RuleCoding coding = cdb::RuleCoding::single(0);
  std::uint64_t seed = 0;      ///< its swarm's seed
  eval::Weights weights;       ///< its c1..c4
  std::vector<FieldFitness> fields;  ///< its training fields, in order
  eval::FitnessTerms terms;    ///< summed over them (terms.total: the stage's fitness)
  double objective = 0.0;      ///< the swarm's best objective (with the protection penalty)
  double base_objective = 0.0; ///< the base codes' objective
  std::size_t evaluations = 0; ///< distinct evaluations of the stage
  std::size_t cache_hits = 0;  ///< particles answered by the cache
  std::size_t iterations = 0;  ///< iterations run
  pso::StopReason stop_reason = pso::StopReason::running;  ///< why the swarm stopped
  /// The codes found, one entry per bbc of the coding, in its order (the active behaviours'
  /// codes matter).
  std::vector<cdb::BbcRules> rules;
  /// The behaviour parameters the stage tuned, by name, with the values found (empty for a
  /// stage of rule codes only).
  std::vector<std::pair<std::string, double>> behaviours;
};

/// The provenance form: {"stage", "name", "file", "bbc", "seed", "weights", "fields", "fitness",
/// "terms", "objective", "base_objective", "evaluations", "cache_hits", "iterations",
/// "stop_reason", "codes" (per active behaviour), "rules" (in words)}. A stage of several bbcs
/// has "bbcs" instead of "bbc", and "codes" and "rules" per bbc ("bbc0": {...}, ...); a stage
/// that tuned behaviour parameters adds "behaviours": {name: value}.
[[nodiscard]] nlohmann::json to_json(const StageSummary& summary);
/// Reads that form back (a checkpoint's finished stages); every fault is an io::InputError at
/// `pointer` in `file`.
[[nodiscard]] StageSummary stage_summary_from_json(const nlohmann::json& json, const std::string& file,
                                                   const std::string& pointer);

}  // namespace psfc::run
