// An experiment (SPEC §7): which bbc to optimise, on which fields, with which weights, base
// table, swarm settings, seed and outputs; or a list of such stages run in turn on the table
// built so far (experiments/all.json). psfc-optimize and psfc-eval read it with the strict
// reader of libio: unknown keys are errors and every fault names the file and JSON path.
//
//   psfc::run::Experiment e = psfc::run::load_experiment("experiments/bbc7.json");
//   for (const psfc::run::Stage& s : e.stages) { /* s.bbc, s.fields, s.weights, s.swarm */ }
//   e.hash;   // "sha256:…" of everything that affects the result, field contents included
//
// A single-bbc experiment file:
//   {"format": "psfc-experiment", "version": 1, "name": "bbc7", "description": "...",
//    "bbc": 7, "fields": ["fields/field05.json", ...],          (relative to the experiment file;
//                                                               "bbcs": "all" searches all eight)
//    "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1},
//    "base": "sfcr",                                            (or a rule-table path, relative
//                                                               to the experiment file)
//    "swarm": {"swarm_size": 20, "max_iterations": 15, ...},     (libpso's options, see stage_swarm_defaults)
//    "protect": {"penalty": 100},                                (see Protection)
//    "objective": {"aggregate": "sum"},                          (see Objective)
//    "behaviours": ["goal"],                                     (optional: tune these behaviour
//                                                               parameters too; Stage::behaviours)
//    "seed": 1, "threads": 2, "sonar_noise_std_m": 0.0,        (threads: >= 1, absent = all cores)
//    "output": {"table": "results/bbc7.json", "log": "results/bbc7-log.csv"}}
// A staged file replaces bbc/fields/weights/swarm/protect/sonar_noise_std_m by
//   "stages": ["bbc0.json", ..., "bbc7.json"]  (single-bbc experiment files, relative to it)
// and may add "evaluation": {"fields": [...], "weights": {...}}, the fields and weights a full
// table is judged on (Table II); every stage then also protects those fields (Protection).
//
// Output paths are relative to the working directory (as a shell user expects of an output
// option), not to the experiment file; the fields, stages and base are relative to the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "psfc/cdb/behaviour_coding.hpp"
#include "psfc/cdb/rule_coding.hpp"
#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/fitness.hpp"
#include "psfc/pso/options.hpp"
#include "psfc/run/field_source.hpp"

namespace psfc::run {

using eval::Weights;

inline constexpr const char* kExperimentFormat = "psfc-experiment";
inline constexpr int kExperimentVersion = 1;

/// The swarm of a stage when its "swarm" block does not say otherwise: the author's modified
/// PSO (SPEC §5): the inertia rule with the sigmoid decreasing inertia weight, global best, 20
/// particles, 15 iterations, velocity clamp 0.2 of the range, the fitness cache. The block's
/// keys are libpso's option names (psfc/pso/options_json.hpp: "swarm_size", "max_iterations",
/// "topology", ...); "seed" and "initial_positions" are the stage's own (its "seed", and the
/// base table's codes as particle 0 when "seed_base").
[[nodiscard]] pso::Options stage_swarm_defaults();

/// How a stage keeps the fields it may not make worse [chosen, see results/table2.md]: the
/// stage objective is Σ_fields f + penalty · Σ_protected max(0, f − f_base), f_base being the
/// field's fitness under the stage's base table. Training fields are protected with the stage
/// weights, the experiment's evaluation fields (staged experiments) with the evaluation
/// weights. With seed_base the base is in the swarm, so the result never scores worse than it.
/// With "fields", exactly those fields are protected (with the stage's weights) and the
/// training fields are not: e.g. the hand-made fields of Table II while the training set is
/// generated. With "against" (only beside "fields"), the protected fields are compared with that
/// table's fitness instead of the base's: a fine-tuning stage whose base is an optimised table
/// can then be held to "never worse than SFCR" on Table II's fields (experiments/general-table2.json).
struct Protection {
  double penalty = 100.0;  ///< "penalty": per unit of fitness lost on a protected field; 0 = off
  std::optional<std::vector<FieldSource>> fields;  ///< "fields": the protected fields instead
  std::optional<cdb::RuleTable> against;  ///< "against": "sfcr" or a rule-table file (relative to the experiment file)
};

/// How a stage scores a candidate on its training fields ("objective"; see stage_objective.hpp).
/// The default is SPEC §6's: eq. 5 summed over the fields.
struct Objective {
  enum class Aggregate {
    sum,   ///< Σ f over the training fields
    tail,  ///< Σ f + tail_weight · n · (mean of the worst tail_fraction of the fields): risk-averse
  };
  Aggregate aggregate = Aggregate::sum;  ///< "aggregate": "sum" or "tail"
  double tail_fraction = 0.1;      ///< "tail_fraction": the share of fields in the tail, (0, 1]
  double tail_weight = 1.0;        ///< "tail_weight": λ of the tail term, >= 0
  double unreached_penalty = 0.0;  ///< "unreached_penalty": added per training target not reached, >= 0
  double code_penalty = 0.0;       ///< "code_penalty": added per code differing from the base table's (a prior toward it), >= 0
  [[nodiscard]] bool is_default() const noexcept {
    return aggregate == Aggregate::sum && unreached_penalty == 0.0 && code_penalty == 0.0;
  }
};

/// One bbc's optimisation, or several bbcs' at once.
struct Stage {
  std::string name;                               ///< "name"
  std::string description;                        ///< "description"
  std::filesystem::path file;                     ///< the stage's experiment file
  int bbc = 7;                                    ///< "bbc": 0..7; -1 for a stage of several bbcs
  /// The codes the stage searches: "bbc": N (that bbc's particle), or "bbcs": [..] or "all"
  /// (their particles one after the other, judged on the whole table at once), or "none".
  cdb::RuleCoding coding = cdb::RuleCoding::single(7);
  /// "behaviours": the behaviour parameters the stage tunes after the codes, continuous, in
  /// their parameter_bounds() box: "all", or an array of names, groups ("goal") and prefixes
  /// ("wall.v_mps[*"); see cdb::BehaviourCoding. Empty (absent): the table's behaviours are
  /// kept. With "bbcs": "none" the stage tunes only them (a continuous problem), else the codes
  /// and the behaviours jointly (a mixed integer/continuous problem).
  cdb::BehaviourCoding behaviours;
  Objective objective;                            ///< "objective"
  std::size_t noise_repeats = 1;                  ///< "noise_repeats": each training field under this many noise draws (with sonar_noise_std_m > 0)
  std::vector<FieldSource> fields;                ///< "fields": files resolved against `file`, and generated sets
  Weights weights;                                ///< "weights": c1..c4 of eq. 5
  pso::Options swarm = stage_swarm_defaults();    ///< "swarm" (its seed and initial positions: see swarm_options)
  bool seed_base = true;                          ///< "swarm"/"seed_base": the base table's codes are particle 0
  Protection protect;                             ///< "protect"
  std::uint64_t seed = 1;                         ///< "seed" (after any override)
  double sonar_noise_std_m = 0.0;                 ///< "sonar_noise_std_m": 0 = exact sonars [m]
};

/// What a full table is judged on (staged experiments; psfc-eval --experiment, Table II).
struct Evaluation {
  std::vector<FieldSource> fields;                 ///< "fields": files resolved against the file, and generated sets
  Weights weights;                                 ///< "weights"
};

/// Where the results go (relative to the working directory).
struct OutputPaths {
  std::filesystem::path table;  ///< "table": the rule table JSON
  std::filesystem::path log;    ///< "log": the per-iteration CSV
};

/// Overrides from the command line (psfc-optimize --seed/--threads).
struct ExperimentOverrides {
  std::optional<std::uint64_t> seed;  ///< stage k gets seed + k (k = 0 for a single stage)
  std::optional<int> threads;         ///< OpenMP threads (>= 1; unset: the file's, else all cores)
};

struct Experiment {
  std::string name;                  ///< "name"
  std::string description;           ///< "description"
  std::filesystem::path file;        ///< as given to load_experiment
  bool staged = false;               ///< true: read from a "stages" file
  std::string base = "sfcr";         ///< "base" of the first stage: "sfcr" or a table path
                                     ///< (resolved against the file)
  cdb::RuleTable base_table;         ///< that table, loaded
  std::vector<Stage> stages;         ///< one for a single-bbc experiment
  std::optional<Evaluation> evaluation;  ///< "evaluation" (staged only), else none
  /// "sets": named field sets to judge a table on that the optimisation never sees, e.g.
  /// {"validation": {"fields": [...], "weights": {...}}, "test": {...}} (psfc-eval --set NAME).
  /// Not in the hash: they do not change what the run finds.
  std::map<std::string, Evaluation> sets;
  int threads = 0;                   ///< "threads" (>= 1 in the file); 0 = absent: all cores
                                     ///< (does not change the result)
  OutputPaths output;                ///< "output"
  nlohmann::json canonical;          ///< everything that affects the result, fields included
  std::string hash;                  ///< "sha256:" + hex SHA-256 of canonical.dump()
};

/// Reads and validates an experiment, its stages, fields (each read and checked with
/// load_field) and base table. Every fault is a psfc::io::InputError naming the file and
/// JSON path; a fault inside a field, stage or base file is reported at the entry that names
/// it, with that file and its own JSON path in the message ("in f.json: /start: ..."). A staged file's stages ignore their own "base", "threads" and "output".
[[nodiscard]] Experiment load_experiment(const std::filesystem::path& path,
                                         const ExperimentOverrides& overrides = {});

/// libpso options of a stage: its swarm with the stage's seed, and the base codes as particle 0
/// when seed_base.
[[nodiscard]] pso::Options swarm_options(const Stage& stage, const cdb::RuleTable& base);
/// The base table as a point of the stage's search space: its codes, then its behaviour
/// parameters (the defaults when it carries none) clamped to the box.
[[nodiscard]] std::vector<double> base_position(const Stage& stage, const cdb::RuleTable& base);

/// The evaluation fields of an experiment: its "evaluation" fields, else the union of the
/// stages' fields in order of first appearance.
[[nodiscard]] std::vector<FieldSource> evaluation_fields(const Experiment& e);
/// The weights a full table is judged with: "evaluation" weights, else the single stage's.
/// Throws std::invalid_argument for a staged experiment without "evaluation".
[[nodiscard]] Weights evaluation_weights(const Experiment& e);

/// Hex SHA-256 of a byte string, "sha256:" prefixed (OpenSSL).
[[nodiscard]] std::string content_hash(const std::string& bytes);

}  // namespace psfc::run
