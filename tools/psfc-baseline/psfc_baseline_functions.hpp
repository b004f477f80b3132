#pragma once
// psfc-baseline functions: libpso against NLopt on the classic shifted benchmark functions,
// to place the swarm among established optimisers. A benchmark, not a test.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <map>

#include <CLI/CLI.hpp>
#include <nlopt.hpp>

namespace psfc::baseline {

/// Settings of the `functions` subcommand.
struct FunctionsOptions {
  std::size_t budget = 50000;      ///< fitness evaluations per run, every method alike
  std::size_t swarm = 40;          ///< libpso swarm size
  std::size_t seeds = 10;          ///< runs per (function, dim, method), seeds first_seed, first_seed + 1, ...
  std::uint64_t first_seed = 1;    ///< first seed of the runs
  bool json = false;               ///< print one JSON object instead of the table
  std::vector<std::string> functions{"sphere", "rosenbrock", "rastrigin", "ackley", "griewank"};
  std::vector<std::size_t> dims{10, 30};  ///< dimensions to run
  std::vector<std::string> methods{"libpso", "GN_CRS2_LM", "GN_ISRES", "GN_ESCH", "GN_DIRECT_L", "LN_SBPLX"};
  std::string pso_velocity;   ///< libpso velocity rule by name; empty = the library's default
  std::string pso_topology;   ///< libpso topology by name; empty = the library's default
  double pso_velocity_clamp = -1.0;  ///< libpso velocity clamp (fraction of range); < 0 = default
  double pso_cognitive = -1.0;       ///< libpso cognitive coefficient c1; < 0 = the rule's default
  double pso_social = -1.0;          ///< libpso social coefficient c2; < 0 = the rule's default
  std::size_t pso_refresh_gap = 0;   ///< libpso comprehensive_learning refreshing gap; 0 = default
  std::size_t overhead_evaluations = 400000;  ///< evaluations of the trivial 30-D overhead run
};

/// The NLopt methods the baselines compare with, by name: GN_CRS2_LM, GN_ISRES, GN_ESCH,
/// GN_DIRECT_L (global, derivative-free) and LN_SBPLX (local).
const std::map<std::string, nlopt::algorithm>& nlopt_methods();

/// Adds the `functions` subcommand to `app`, filling `options` when it is parsed.
CLI::App* add_functions_command(CLI::App& app, FunctionsOptions& options);

/// Runs it; prints the table (or JSON) on stdout and returns the exit status.
int run_functions(const FunctionsOptions& options);

}  // namespace psfc::baseline
