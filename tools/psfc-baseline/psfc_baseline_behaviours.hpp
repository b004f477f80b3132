#pragma once
// psfc-baseline behaviours EXPERIMENT.json: libpso against NLopt on the continuous behaviour
// objective (issue 16): a single stage that tunes only behaviour parameters ("bbcs": "none",
// "behaviours": [...]), scored by the exact objective psfc-optimize minimises for it. Every
// method gets the same budget of evaluations per run and starts from the same base point where
// it takes one (libpso: particle 0 is the base, as psfc-optimize seeds it; NLopt: x0 is the
// base; CMA-ES: the base is in its first population). libpso runs the stage's own swarm
// settings. CMA-ES is pagmo2's (libpagmo-dev), offered when the build found pagmo
// (PSFC_HAVE_PAGMO). A benchmark, not a test.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace psfc::baseline {

/// The name of pagmo2's CMA-ES among the methods.
inline constexpr const char* kCmaes = "CMAES";

/// The methods run by default: libpso, NLopt's four global ones, and CMA-ES when built with pagmo.
[[nodiscard]] inline std::vector<std::string> default_behaviour_methods() {
  std::vector<std::string> methods{"libpso", "GN_CRS2_LM", "GN_ISRES", "GN_ESCH", "GN_DIRECT_L"};
#if PSFC_HAVE_PAGMO
  methods.emplace_back(kCmaes);
#endif
  return methods;
}

/// Settings of the `behaviours` subcommand.
struct BehavioursOptions {
  std::string experiment;        ///< single-stage experiment JSON that tunes behaviours only
  std::size_t budget = 600;      ///< objective evaluations per run, every method alike
  std::size_t seeds = 10;        ///< runs per method, seeds first_seed .. first_seed + seeds − 1
  std::uint64_t first_seed = 1;  ///< first seed
  std::vector<std::string> methods = default_behaviour_methods();
  double cmaes_sigma0 = 0.5;     ///< CMA-ES's initial step, a share of each parameter's range
  std::optional<int> threads;    ///< OpenMP threads, >= 1; unset = all cores (results do not depend on it)
  bool json = false;             ///< one JSON object instead of the text report
};

/// Adds the `behaviours` subcommand to `app`, filling `options` when it is parsed.
CLI::App* add_behaviours_command(CLI::App& app, BehavioursOptions& options);

/// Runs it; prints the report (or JSON) on stdout and returns the exit status. Throws
/// io::InputError for a bad experiment, std::invalid_argument (status 2) for an experiment that
/// is not a behaviours-only single stage.
int run_behaviours(const BehavioursOptions& options);

}  // namespace psfc::baseline
