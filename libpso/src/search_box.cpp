#include "search_box.hpp"

#include <limits>

namespace psfc::pso::detail {

SearchBox::SearchBox(const Problem& problem, double velocity_clamp) {
  const auto dimension = static_cast<Eigen::Index>(problem.dimension());
  lower.resize(dimension);
  upper.resize(dimension);
  is_integer.resize(problem.dimension());
  for (Eigen::Index d = 0; d < dimension; ++d) {
    const Variable& v = problem.variables[static_cast<std::size_t>(d)];
    const bool integer = v.kind == VariableKind::integer;
    is_integer[static_cast<std::size_t>(d)] = integer;
    lower(d) = integer ? v.lower - 0.5 : v.lower;
    upper(d) = integer ? v.upper + 0.5 : v.upper;
  }
  range = upper - lower;
  range_norm = range.norm();
  velocity_limit = velocity_clamp > 0.0
                       ? Eigen::VectorXd(velocity_clamp * range)
                       : Eigen::VectorXd::Constant(dimension, std::numeric_limits<double>::infinity());
}

}  // namespace psfc::pso::detail
