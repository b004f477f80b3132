// The rule-search methods of `psfc-baseline rules` (issue 6) over a generic integer objective:
// code vectors in {-1, 0, 1}^n scored in batches (psfc::pso::BatchFitness), each run limited to
// a budget of DISTINCT evaluations. Methods: libpso with given Options, NLopt's global methods
// on the continuous relaxation [-1.5, 1.5]^n rounded to -1/0/1 inside the objective, and uniform
// random search. Every run evaluates the base codes first, so none ends worse than the base.
//
//   tools::CodeMemo memo(objective, /*enabled=*/true);           // shared by all runs
//   tools::SearchProblem p{n, base_codes, 2950, optimum, std::ref(memo)};
//   tools::RunRecord r = tools::run_nlopt(nlopt::GN_CRS2_LM, p, 7);
//   // r.best_fitness, r.best_codes, r.evaluations, r.evaluations_to_target
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlopt.hpp>

#include "psfc/pso/fitness_cache.hpp"
#include "psfc/pso/options.hpp"
#include "psfc/pso/problem.hpp"

namespace psfc::tools {

/// Base-3 index of a code vector (digit c_d + 1, the first code most significant): the same
/// order as psfc::pso::point_index on Problem::integer(n, -1, 1), so an exhaustive
/// enumeration's values are indexed by it. Codes must be -1, 0 or 1 (std::invalid_argument).
using CodeRow = Eigen::Ref<const Eigen::RowVectorXd, 0, Eigen::InnerStride<>>;  // a row of a batch, no copy
[[nodiscard]] std::uint64_t code_index(const CodeRow& codes);

/// A memo in front of an objective: code vector -> value, shared by every run of one
/// invocation (pso::FitnessCache: rows already known are looked up, the new distinct ones
/// scored in one batch call). Exact only when the objective is a pure function of the codes
/// (rollouts without sonar noise); with noise a value can depend on the row's position in the
/// batch, so the memo must be off (`enabled` false: every row goes to the objective).
class CodeMemo {
 public:
  CodeMemo(pso::BatchFitness objective, bool enabled);

  /// BatchFitness: rows already known are looked up, the others scored in one batch call.
  void operator()(const Eigen::Ref<const Eigen::MatrixXd>& codes, Eigen::Ref<Eigen::VectorXd> fitness);

  /// Takes every value of an exhaustive enumeration (values[code_index(c)]): afterwards no row
  /// reaches the objective. Ignored when the memo is off.
  void preload(std::vector<double> values);

  bool enabled() const noexcept { return enabled_; }
  std::size_t computed() const noexcept { return computed_; }  ///< rows the objective scored
  std::size_t looked_up() const noexcept { return looked_up_; }  ///< rows the memo answered

 private:
  pso::BatchFitness objective_;
  bool enabled_;
  std::vector<double> table_;                // preloaded exhaustive values (empty = none)
  std::optional<pso::FitnessCache> known_;   // sized by the first batch's code count
  std::size_t computed_ = 0, looked_up_ = 0;
};

/// What one run searches.
struct SearchProblem {
  std::size_t dimension = 0;      ///< codes per vector (cdb::particle_length(bbc))
  std::vector<int> base_codes;    ///< the base table's codes: every run's first evaluation
  std::size_t budget = 2950;      ///< distinct evaluations per run (>= 1)
  std::optional<double> target;   ///< the known optimum: a run reaching f <= target succeeds
  pso::BatchFitness objective;    ///< scores rows of codes in {-1, 0, 1} (e.g. a CodeMemo)
  /// NLopt and random search: objective calls (repeats included) per run at most
  /// call_limit_factor · budget, so a method that keeps proposing known vectors ends.
  std::size_t call_limit_factor = 50;
};

/// The outcome of one run.
struct RunRecord {
  std::string method;           ///< method name
  std::uint64_t seed = 0;       ///< the run's seed
  double best_fitness = 0.0;    ///< best objective found
  std::vector<int> best_codes;  ///< the first vector found with it
  std::size_t evaluations = 0;  ///< distinct vectors evaluated (<= budget)
  /// The distinct-evaluation count (1-based) at which f <= target was first seen; unset when
  /// never, or no target.
  std::optional<std::size_t> evaluations_to_target;
};

/// libpso on Problem::integer(dimension, -1, 1): `options` as given (e.g. the experiment's
/// swarm settings incl. the base codes as initial particle; its iteration limit stays), with
/// stopping.max_evaluations = budget, cache on (the budget counts distinct vectors) and `seed`.
/// The base codes become particle 0 when options.initial_positions does not start with them.
[[nodiscard]] RunRecord run_libpso(const std::string& method, pso::Options options, const SearchProblem& problem,
                                   std::uint64_t seed);

/// NLopt `algorithm` on [-1.5, 1.5]^n, each coordinate rounded to the nearest code (±1.5 to
/// ±1) before the objective sees it; x0 = the base codes (evaluated first in any case, since
/// DIRECT_L ignores x0). nlopt::srand(seed). GN_DIRECT_L is deterministic: every seed gives
/// the same run. Ends with forced_stop when the budget is used or the call limit reached.
[[nodiscard]] RunRecord run_nlopt(nlopt::algorithm algorithm, const SearchProblem& problem, std::uint64_t seed);

/// Uniform random search: the base codes, then vectors drawn uniformly from {-1, 0, 1}^n
/// (pso::Random(seed)), repeats skipped, scored in batches of up to 64 new vectors.
[[nodiscard]] RunRecord run_random(const SearchProblem& problem, std::uint64_t seed);

/// NLopt's name for an algorithm this module runs ("GN_CRS2_LM", ...).
[[nodiscard]] const std::vector<std::pair<std::string, nlopt::algorithm>>& nlopt_algorithms();

}  // namespace psfc::tools
