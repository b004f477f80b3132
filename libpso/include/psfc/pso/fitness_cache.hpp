#pragma once
// A memo in front of a batch fitness for integer vectors: each distinct vector is scored once.
// A batch's rows that were scored before are answered from the memo; the new distinct rows go
// to the batch fitness in one call, in the order of their first row. The swarm's cache
// (Options::cache) is one; any caller that scores integer vectors in batches can use another.
//
//   pso::FitnessCache cache(n);                   // vectors of n integers
//   pso::FitnessCache::Counts c = cache.evaluate(fitness, rows, values);
//   // values(i) for every row; c.evaluated rows reached `fitness`, c.hits were answered
//
// Exact only when the fitness is a pure function of the vector: a value that depends on the
// row's position in the batch (noise drawn per row) would be frozen at its first draw.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <vector>

#include <Eigen/Core>

#include "psfc/pso/problem.hpp"

namespace psfc::pso {

class FitnessCache {
 public:
  using Key = std::vector<std::int64_t>;  ///< a vector, each value converted to an integer
  using Entries = std::map<Key, double>;  ///< every vector scored, in lexicographic order

  /// What one evaluate() call did.
  struct Counts {
    std::size_t evaluated = 0;  ///< distinct new rows the batch fitness scored
    std::size_t hits = 0;       ///< rows answered without scoring: known before, or repeating an earlier row
  };

  /// Vectors of `dimension` values; scratch for batches of up to `batch_rows` rows is sized
  /// now (a larger batch enlarges it once).
  explicit FitnessCache(std::size_t dimension, std::size_t batch_rows = 0);

  /// Scores `rows` (one vector per row, integer values): values(i) for every row i.
  Counts evaluate(const BatchFitness& fitness, const Eigen::Ref<const Eigen::MatrixXd>& rows,
                  Eigen::Ref<Eigen::VectorXd> values);

  /// The same with at most `new_limit` distinct new rows scored: a row that would be one more
  /// gets evaluated[i] = 0 and keeps its values(i); every other row evaluated[i] = 1.
  /// `evaluated` must hold at least rows.rows() entries.
  Counts evaluate(const BatchFitness& fitness, const Eigen::Ref<const Eigen::MatrixXd>& rows,
                  Eigen::Ref<Eigen::VectorXd> values, std::size_t new_limit, std::vector<char>& evaluated);

  std::size_t size() const noexcept { return entries_.size(); }  ///< distinct vectors known
  const Entries& entries() const noexcept { return entries_; }
  /// Adds a known value (a restored cache); a vector already known keeps its value.
  void insert(Key key, double value) { entries_.emplace(std::move(key), value); }
  void clear() noexcept { entries_.clear(); }

 private:
  void reserve_rows(std::size_t rows);
  Counts evaluate_rows(const BatchFitness& fitness, const Eigen::Ref<const Eigen::MatrixXd>& rows,
                       Eigen::Ref<Eigen::VectorXd> values, std::size_t new_limit, char* evaluated);

  std::size_t dimension_;
  Entries entries_;
  Key key_;                            // scratch: a lookup allocates nothing
  Eigen::MatrixXd batch_;              // scratch: the distinct new rows of one call
  Eigen::VectorXd batch_values_;
  std::vector<std::ptrdiff_t> row_;    // scratch: row i -> row of batch_, kKnown or kOverLimit
};

}  // namespace psfc::pso
