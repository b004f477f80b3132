#pragma once
// What libpso optimises: a box of continuous and integer variables and a batch fitness that
// scores all candidates of one iteration at once (minimisation). SPEC §5.

#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "psfc/pso/names.hpp"

namespace psfc::pso {

/// How a dimension is searched.
enum class VariableKind {
  continuous,  ///< any real value in [lower, upper]
  integer,     ///< the integers lower, lower+1, ..., upper (e.g. the codes -1, 0, 1)
};

/// One dimension of the search space.
struct Variable {
  double lower = 0.0;                             ///< smallest allowed value (integral for integer)
  double upper = 1.0;                             ///< largest allowed value (integral for integer)
  VariableKind kind = VariableKind::continuous;   ///< continuous box or integer range
};

/// Scores a batch: `positions` has one row per candidate of an iteration and one column per
/// dimension (integer columns hold exact, decoded integers); fill `fitness(row)` for every row,
/// lower is better. Rows are independent, so the function may score them in parallel; it must
/// give each row the same value whatever the thread count, which keeps runs deterministic.
using BatchFitness = std::function<void(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                        Eigen::Ref<Eigen::VectorXd> fitness)>;

/// A minimisation problem: the dimensions and the batch fitness.
struct Problem {
  std::vector<Variable> variables;  ///< one entry per dimension, in column order
  BatchFitness fitness;             ///< scores a batch of candidates (minimised)

  std::size_t dimension() const noexcept { return variables.size(); }
  /// True when every dimension is an integer (the fitness cache applies then).
  bool all_integer() const noexcept;
  /// Throws std::invalid_argument naming the first bad dimension (empty problem, lower > upper,
  /// non-finite or non-integral integer bounds, missing fitness).
  void validate() const;

  /// `dimension` continuous variables in [lower, upper].
  static Problem box(std::size_t dimension, double lower, double upper, BatchFitness fitness);
  /// `dimension` integer variables in {lower, ..., upper}.
  static Problem integer(std::size_t dimension, long lower, long upper, BatchFitness fitness);
};

}  // namespace psfc::pso
