#include "psfc/pso/exhaustive.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace psfc::pso {
namespace {

// Values one integer dimension takes (bounds validated by Problem::validate).
std::size_t radix(const Variable& v) { return static_cast<std::size_t>(v.upper - v.lower) + 1; }

}  // namespace

std::size_t point_count(const Problem& problem, std::size_t max_points) {
  problem.validate();
  if (!problem.all_integer())
    throw std::invalid_argument("pso::exhaustive: every dimension must be integer (a continuous box has no points to count)");
  std::size_t count = 1;
  bool overflow = false;
  double approximate = 1.0;  // for the message when the exact count does not fit
  for (const Variable& v : problem.variables) {
    const std::size_t r = radix(v);
    approximate *= static_cast<double>(r);
    if (!overflow && count > std::numeric_limits<std::size_t>::max() / r) overflow = true;
    if (!overflow) count *= r;
  }
  if (overflow)
    throw std::length_error("pso::exhaustive: about " + std::to_string(approximate) +
                            " points, more than a 64-bit count holds");
  if (count > max_points)
    throw std::length_error("pso::exhaustive: " + std::to_string(count) + " points exceed the limit of " +
                            std::to_string(max_points));
  return count;
}

std::size_t point_index(const Problem& problem, const Eigen::Ref<const Eigen::VectorXd>& point) {
  if (static_cast<std::size_t>(point.size()) != problem.dimension())
    throw std::invalid_argument("pso::point_index: the point has " + std::to_string(point.size()) +
                                " coordinates, the problem " + std::to_string(problem.dimension()));
  std::size_t index = 0;
  for (std::size_t d = 0; d < problem.dimension(); ++d) {
    const Variable& v = problem.variables[d];
    const double x = point(static_cast<Eigen::Index>(d));
    if (!(x >= v.lower && x <= v.upper) || x != std::floor(x))
      throw std::invalid_argument("pso::point_index: coordinate " + std::to_string(d) + " = " + std::to_string(x) +
                                  " is not an integer in [" + std::to_string(v.lower) + ", " +
                                  std::to_string(v.upper) + "]");
    index = index * radix(v) + static_cast<std::size_t>(x - v.lower);
  }
  return index;
}

Eigen::VectorXd point_at(const Problem& problem, std::size_t index) {
  const std::size_t count = point_count(problem);
  if (index >= count)
    throw std::out_of_range("pso::point_at: index " + std::to_string(index) + " of a space of " +
                            std::to_string(count) + " points");
  Eigen::VectorXd point(static_cast<Eigen::Index>(problem.dimension()));
  for (std::size_t d = problem.dimension(); d-- > 0;) {
    const Variable& v = problem.variables[d];
    const std::size_t r = radix(v);
    point(static_cast<Eigen::Index>(d)) = v.lower + static_cast<double>(index % r);
    index /= r;
  }
  return point;
}

ExhaustiveResult exhaustive_minimize(const Problem& problem, const ExhaustiveOptions& options) {
  if (options.batch_size == 0) throw std::invalid_argument("pso::exhaustive_minimize: batch_size must be at least 1");
  const std::size_t total = point_count(problem, options.max_points);
  const auto dim = static_cast<Eigen::Index>(problem.dimension());

  ExhaustiveResult result;
  result.best_fitness = std::numeric_limits<double>::infinity();
  result.best_position = point_at(problem, 0);
  if (options.keep_values) result.values.reserve(total);

  Eigen::VectorXd odometer = point_at(problem, 0);  // the next point to enumerate
  const std::size_t rows_max = std::min(options.batch_size, total);
  Eigen::MatrixXd batch(static_cast<Eigen::Index>(rows_max), dim);
  Eigen::VectorXd fitness(static_cast<Eigen::Index>(rows_max));
  std::size_t best_index = 0;
  while (result.evaluated < total) {
    const auto rows = static_cast<Eigen::Index>(std::min(rows_max, total - result.evaluated));
    for (Eigen::Index r = 0; r < rows; ++r) {
      batch.row(r) = odometer.transpose();
      for (Eigen::Index d = dim; d-- > 0;) {  // advance: the last column fastest
        if (odometer(d) < problem.variables[static_cast<std::size_t>(d)].upper) {
          odometer(d) += 1.0;
          break;
        }
        odometer(d) = problem.variables[static_cast<std::size_t>(d)].lower;
      }
    }
    problem.fitness(batch.topRows(rows), fitness.head(rows));
    for (Eigen::Index r = 0; r < rows; ++r) {
      const double f = fitness(r);
      if (options.keep_values) result.values.push_back(f);
      if (f < result.best_fitness) {
        result.best_fitness = f;
        result.best_count = 1;
        best_index = result.evaluated + static_cast<std::size_t>(r);
      } else if (f == result.best_fitness) {
        ++result.best_count;
      }
    }
    result.evaluated += static_cast<std::size_t>(rows);
    if (options.progress) options.progress({result.evaluated, total, result.best_fitness});
  }
  result.best_position = point_at(problem, best_index);
  return result;
}

}  // namespace psfc::pso
