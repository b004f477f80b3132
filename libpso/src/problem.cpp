#include "psfc/pso/problem.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace psfc::pso {

bool Problem::all_integer() const noexcept {
  for (const auto& v : variables)
    if (v.kind != VariableKind::integer) return false;
  return !variables.empty();
}

void Problem::validate() const {
  if (variables.empty()) throw std::invalid_argument("pso::Problem: no variables (dimension 0)");
  if (!fitness) throw std::invalid_argument("pso::Problem: no batch fitness function");
  for (std::size_t d = 0; d < variables.size(); ++d) {
    const auto& v = variables[d];
    const std::string where = "pso::Problem: variable " + std::to_string(d) + ": ";
    if (!std::isfinite(v.lower) || !std::isfinite(v.upper))
      throw std::invalid_argument(where + "bounds must be finite");
    if (v.kind == VariableKind::continuous && !(v.lower < v.upper))
      throw std::invalid_argument(where + "continuous bounds need lower < upper");
    if (v.kind == VariableKind::integer) {
      if (std::floor(v.lower) != v.lower || std::floor(v.upper) != v.upper)
        throw std::invalid_argument(where + "integer bounds must be integral");
      if (v.lower > v.upper) throw std::invalid_argument(where + "integer bounds need lower <= upper");
    }
  }
}

Problem Problem::box(std::size_t dimension, double lower, double upper, BatchFitness fitness) {
  Problem p;
  p.variables.assign(dimension, Variable{lower, upper, VariableKind::continuous});
  p.fitness = std::move(fitness);
  return p;
}

Problem Problem::integer(std::size_t dimension, long lower, long upper, BatchFitness fitness) {
  Problem p;
  p.variables.assign(dimension, Variable{static_cast<double>(lower), static_cast<double>(upper),
                                         VariableKind::integer});
  p.fitness = std::move(fitness);
  return p;
}

}  // namespace psfc::pso
