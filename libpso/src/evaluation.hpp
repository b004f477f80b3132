#pragma once
// The swarm's batch evaluation: the evaluation budget (Stopping::max_evaluations is met exactly:
// the rows past it are not evaluated), the fitness cache of all-integer problems
// (Options::cache: only distinct, never seen vectors count) and the counts of both. Every batch
// goes through here: the particles' and the local search's.

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "psfc/pso/fitness_cache.hpp"
#include "psfc/pso/options.hpp"
#include "psfc/pso/problem.hpp"
#include "state_json.hpp"

namespace psfc::pso::detail {

class BatchEvaluation {
 public:
  BatchEvaluation() = default;
  /// Batches of up to `batch_rows` rows; cached when options.cache and the problem is all-integer.
  BatchEvaluation(const Problem& problem, const Options& options, std::size_t batch_rows);

  /// Scores the first `count` rows of `candidates` within the budget (evaluated[i] = 0 for a
  /// row past it, whose fitness(i) is left as it was). Returns the distinct evaluations made.
  std::size_t evaluate(const BatchFitness& batch_fitness, const Eigen::MatrixXd& candidates, std::size_t count,
                       Eigen::VectorXd& fitness, std::vector<char>& evaluated);

  bool cached() const noexcept { return cache_.has_value(); }
  /// Cached: every point of the space has been evaluated.
  bool space_exhausted() const noexcept { return cache_ && static_cast<double>(cache_->size()) >= space_size_; }
  std::size_t evaluations() const noexcept { return evaluations_; }  ///< distinct, in total
  std::size_t cache_hits() const noexcept { return cache_hits_; }    ///< rows answered by the cache, in total

  /// "evaluations", "cache_hits", "cache" (every cached vector: {position, fitness}).
  void write_state(nlohmann::json& state) const;
  void read_state(const StateReader& in, const nlohmann::json& state);

 private:
  std::size_t dimension_ = 0;
  std::size_t budget_ = 0;  // Stopping::max_evaluations, 0 = none
  std::optional<FitnessCache> cache_;
  double space_size_ = 0.0;  // points of the all-integer space (inf when huge)
  std::size_t evaluations_ = 0, cache_hits_ = 0;
};

}  // namespace psfc::pso::detail
