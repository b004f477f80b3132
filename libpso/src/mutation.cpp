#include "mutation.hpp"

#include <cstdint>

namespace psfc::pso::detail {

void mutate_integer_coordinates(Particles& particles, const Problem& problem, const SearchBox& box,
                                double probability, MutationCentre centre, Random& random_state) noexcept {
  Random random = random_state;
  const std::size_t n = particles.size(), dim = particles.dimension();
  double* decoded = particles.decoded.data();  // column-major: the move already wrote this iteration's batch
  const bool from_personal_best = centre == MutationCentre::personal_best;
  const std::vector<char>& is_integer = box.is_integer;
  for (std::size_t i = 0; i < n; ++i) {
    double* x = particles.positions.row(static_cast<Eigen::Index>(i)).data();
    double* v = particles.velocities.row(static_cast<Eigen::Index>(i)).data();
    const double* best = particles.personal_best.row(static_cast<Eigen::Index>(i)).data();
    bool returned = false;  // personal_best: x already holds the personal best's codes
    for (std::size_t d = 0; d < dim; ++d) {
      if (!is_integer[d]) continue;
      if (!(random.uniform() < probability)) continue;
      const double lo = problem.variables[d].lower, hi = problem.variables[d].upper;
      const auto others = static_cast<std::uint64_t>(hi - lo);  // values other than the current
      if (others == 0) continue;
      if (from_personal_best && !returned) {
        for (std::size_t e = 0; e < dim; ++e) {
          if (!is_integer[e]) continue;
          x[e] = decode_integer(best[e], problem.variables[e].lower, problem.variables[e].upper);
          v[e] = 0.0;
          decoded[e * n + i] = x[e];
        }
        returned = true;
      }
      const double current = decode_integer(x[d], lo, hi);
      double value = lo + static_cast<double>(random.below(others));
      if (value >= current) value += 1.0;  // skip the current value: every other one equally likely
      x[d] = value;
      v[d] = 0.0;
      decoded[d * n + i] = value;
    }
  }
  random_state = random;
}

}  // namespace psfc::pso::detail
