#pragma once
// Exhaustive search of an all-integer Problem: every point of the box, scored in batches
// through the problem's batch fitness (so a parallel evaluator parallelises it), for ground
// truth against which a heuristic search is judged. Generic: it knows nothing of robots.
//
//   auto problem = pso::Problem::integer(10, -1, 1, batch_fn);      // 3^10 = 59,049 points
//   pso::ExhaustiveResult r = pso::exhaustive_minimize(problem);
//   // r.best_fitness, r.best_position (first best in enumeration order), r.best_count
//
// Enumeration order: lexicographic over the columns, column 0 slowest and the last column
// fastest, each from its lower to its upper bound (an odometer). Point k of that order has
// index k (point_index / point_at convert), i.e. the mixed-radix number with digits x_d − lo_d.

#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "psfc/pso/problem.hpp"

namespace psfc::pso {

/// How far an enumeration has got (passed to ExhaustiveOptions::progress after each batch).
struct ExhaustiveProgress {
  std::size_t evaluated = 0;  ///< points scored so far
  std::size_t total = 0;      ///< points in the space
  double best_fitness = 0.0;  ///< best fitness so far (+inf before the first point)
};

/// Settings of an enumeration.
struct ExhaustiveOptions {
  std::size_t batch_size = 1024;         ///< points per batch fitness call (>= 1)
  std::size_t max_points = 100'000'000;  ///< refuse (std::length_error) a space with more points
  bool keep_values = false;              ///< fill ExhaustiveResult::values (one double a point)
  /// Called after every batch (may be empty), e.g. to draw a progress bar.
  std::function<void(const ExhaustiveProgress&)> progress;
};

/// The outcome of an enumeration.
struct ExhaustiveResult {
  double best_fitness = 0.0;      ///< the least fitness of the space (NaN never counts as best)
  Eigen::VectorXd best_position;  ///< the first point (enumeration order) with that fitness
  std::size_t best_count = 0;     ///< points whose fitness equals best_fitness exactly
  std::size_t evaluated = 0;      ///< points scored (the size of the space)
  std::vector<double> values;     ///< keep_values: fitness of point k at index k; else empty
};

/// Points of an all-integer problem's box. Throws std::invalid_argument when a dimension is not
/// integer (or the problem is invalid), std::length_error when the count exceeds `max_points`
/// (the message gives the count, or says it overflows 64 bits).
[[nodiscard]] std::size_t point_count(const Problem& problem, std::size_t max_points = static_cast<std::size_t>(-1));

/// The enumeration index of `point` (integers inside the bounds; std::invalid_argument if not).
[[nodiscard]] std::size_t point_index(const Problem& problem, const Eigen::Ref<const Eigen::VectorXd>& point);

/// The point with enumeration index `index` (< point_count, else std::out_of_range).
[[nodiscard]] Eigen::VectorXd point_at(const Problem& problem, std::size_t index);

/// Scores every point once, in enumeration order and in batches of options.batch_size rows.
/// Throws as point_count does, and std::invalid_argument for batch_size 0.
[[nodiscard]] ExhaustiveResult exhaustive_minimize(const Problem& problem, const ExhaustiveOptions& options = {});

}  // namespace psfc::pso
