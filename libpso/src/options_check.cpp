#include "options_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace psfc::pso::detail {

void check_options(const Problem& problem, const Options& o) {
  const auto bad = [](const std::string& what) {
    throw std::invalid_argument("pso::Options: " + what);
  };
  if (o.swarm_size < 1) bad("swarm_size must be at least 1");
  if (o.swarm_size > std::numeric_limits<std::uint32_t>::max()) bad("swarm_size must be below 2^32");
  if (o.topology == Topology::adaptive_random && o.informants < 1)
    bad("informants must be at least 1 for the adaptive random topology");
  if (!std::isfinite(o.inertia_start) || !std::isfinite(o.inertia_end) || !std::isfinite(o.sigmoid_n))
    bad("inertia_start, inertia_end and sigmoid_n must be finite");
  if ((o.cognitive && !std::isfinite(*o.cognitive)) || (o.social && !std::isfinite(*o.social)))
    bad("cognitive and social must be finite");
  if (std::isnan(o.velocity_clamp)) bad("velocity_clamp must be a number");
  if (o.velocity == VelocityRule::comprehensive_learning) {
    if (o.refresh_gap < 1) bad("refresh_gap must be at least 1");
    if (!(o.learning_probability_min >= 0.0 && o.learning_probability_min <= 1.0) ||
        !(o.learning_probability_max >= 0.0 && o.learning_probability_max <= 1.0))
      bad("learning_probability_min and learning_probability_max must be in [0, 1]");
  }
  if (!(o.mutation_probability >= 0.0 && o.mutation_probability <= 1.0))
    bad("mutation_probability must be in [0, 1]");
  if (o.local_search_stall > 0 &&
      std::none_of(problem.variables.begin(), problem.variables.end(),
                   [](const Variable& v) { return v.kind == VariableKind::integer; }))
    bad("local_search_stall needs at least one integer dimension (it searches one-integer-coordinate changes)");
  if (std::isnan(o.stopping.target_fitness)) bad("stopping.target_fitness must not be NaN");
  if (!(o.stopping.wall_time_s >= 0.0)) bad("stopping.wall_time_s must be >= 0");
  if (o.initial_positions.size() > o.swarm_size)
    bad("more initial_positions (" + std::to_string(o.initial_positions.size()) +
        ") than swarm_size (" + std::to_string(o.swarm_size) + ")");
  for (std::size_t i = 0; i < o.initial_positions.size(); ++i) {
    const auto& x = o.initial_positions[i];
    const std::string where = "initial_positions[" + std::to_string(i) + "]";
    if (x.size() != problem.dimension())
      bad(where + " has " + std::to_string(x.size()) + " values, expected " +
          std::to_string(problem.dimension()));
    for (std::size_t d = 0; d < x.size(); ++d) {
      const auto& v = problem.variables[d];
      if (!(x[d] >= v.lower && x[d] <= v.upper))
        bad(where + "[" + std::to_string(d) + "] = " + std::to_string(x[d]) + " is outside [" +
            std::to_string(v.lower) + ", " + std::to_string(v.upper) + "]");
      if (v.kind == VariableKind::integer && std::floor(x[d]) != x[d])
        bad(where + "[" + std::to_string(d) + "] must be an integer");
    }
  }
}

}  // namespace psfc::pso::detail
