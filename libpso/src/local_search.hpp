#pragma once
// Local search on the swarm's best (Options::local_search_stall; the integer dimensions of an
// integer or mixed problem): when the best has not improved for `stall_after` iterations in a
// row, an iteration scores the best's one-integer-coordinate neighbours (continuous coordinates
// kept as the best's) instead of moving the particles (one steepest-descent step),
// and the descent goes on while it improves the best. When no neighbour is better the best is
// a local optimum ("polished") and the swarm moves again until it finds a new best.

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "evaluation.hpp"
#include "psfc/pso/problem.hpp"
#include "state_json.hpp"

namespace psfc::pso::detail {

class LocalSearch {
 public:
  LocalSearch() = default;
  /// Off when `stall_after` is 0; else room for Σ (upper − lower) neighbours, over the integer
  /// dimensions.
  LocalSearch(const Problem& problem, std::size_t stall_after);

  bool enabled() const noexcept { return stall_after_ > 0; }
  std::size_t neighbour_count() const noexcept { return static_cast<std::size_t>(neighbours_.rows()); }

  /// Whether iteration `iteration` (1-based) searches, after `stall` iterations without a
  /// better best.
  bool due(std::size_t iteration, std::size_t stall) const noexcept {
    return stall_after_ > 0 && iteration > 1 && (descending_ || (stall >= stall_after_ && !best_polished_));
  }

  /// Scores every neighbour of `best` (decoded, integer values) through `evaluation`: returns the
  /// row of the best neighbour better than `best_fitness` (the first among equals), or -1.
  std::ptrdiff_t search(const Problem& problem, BatchEvaluation& evaluation, const Eigen::VectorXd& best,
                        double best_fitness);

  /// The swarm found a new best by moving: it is not known to be a local optimum.
  void best_improved() noexcept { best_polished_ = false; }

  const Eigen::MatrixXd& neighbours() const noexcept { return neighbours_; }
  const Eigen::VectorXd& fitness() const noexcept { return fitness_; }
  const std::vector<char>& evaluated() const noexcept { return evaluated_; }

  /// "local_search": {descending, best_polished}, only when enabled.
  void write_state(nlohmann::json& state) const;
  void read_state(const StateReader& in, const nlohmann::json& state);

 private:
  std::size_t stall_after_ = 0;
  Eigen::MatrixXd neighbours_;  // the best's one-coordinate neighbours, one per row
  Eigen::VectorXd fitness_;
  std::vector<char> evaluated_;
  bool descending_ = false;     // the last iteration was a search that improved the best
  bool best_polished_ = false;  // no neighbour of the current best is better
};

}  // namespace psfc::pso::detail
