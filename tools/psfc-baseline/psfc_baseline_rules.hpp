#pragma once
// psfc-baseline rules EXPERIMENT.json: how good is the rule search? The exhaustive
// optimum of a single-stage experiment's objective (the exact objective psfc-optimize
// minimises, stage_objective.hpp) where 3^n is small enough, and at one budget of distinct
// evaluations over several seeds: libpso with each velocity rule and topology and with the
// experiment's own swarm settings ("default"), NLopt's GN_CRS2_LM, GN_ISRES, GN_ESCH and
// GN_DIRECT_L on the continuous relaxation, and uniform random search (rule_search.hpp).
// A benchmark, not a test.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace psfc::baseline {

/// Settings of the `rules` subcommand.
struct RulesOptions {
  std::string experiment;          ///< single-stage experiment JSON
  bool exhaustive = false;         ///< enumerate all 3^n code vectors first (the ground truth)
  std::size_t exhaustive_limit = 1'000'000;  ///< refuse --exhaustive beyond this many vectors
  std::string optimum_file;        ///< a committed `--exhaustive --json` output to take the optimum from
  std::size_t budget = 2950;       ///< distinct evaluations per run, every method alike
  std::size_t seeds = 10;          ///< runs per method, seeds first_seed .. first_seed + seeds − 1 (0: none)
  std::uint64_t first_seed = 1;    ///< first seed (11 for the held-out check of a choice made on 1..10)
  std::vector<std::string> methods;  ///< methods to run; empty = all (rules_method_names())
  std::optional<int> threads;      ///< OpenMP threads, >= 1; unset = all cores (results do not depend on it)
  bool json = false;               ///< one JSON object instead of the text report
  std::string command_line;        ///< the command as typed, for the provenance
};

/// Misuse that only shows once the experiment is read (a staged file, --exhaustive too big):
/// the tool prints it as one line and exits with status 2.
struct RulesMisuse : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// "default", "pso:<velocity>:<topology>" for each libpso rule and topology, the NLopt
/// algorithms, "random".
const std::vector<std::string>& rules_method_names();

/// Adds the `rules` subcommand to `app`, filling `options` when it is parsed.
CLI::App* add_rules_command(CLI::App& app, RulesOptions& options);

/// Runs it; prints the report (or JSON) on stdout and returns the exit status. Throws
/// io::InputError for a bad experiment or optimum file, RulesMisuse as described there.
int run_rules(const RulesOptions& options);

}  // namespace psfc::baseline
