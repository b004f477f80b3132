#include "particles.hpp"

#include <limits>
#include <string>

namespace psfc::pso::detail {

Particles::Particles(std::size_t size, std::size_t dimension)
    : positions(size, dimension),
      velocities(size, dimension),
      personal_best(size, dimension),
      personal_best_fitness(Eigen::VectorXd::Constant(static_cast<Eigen::Index>(size),
                                                      std::numeric_limits<double>::infinity())),
      decoded(size, dimension),
      fitness(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(size))),
      evaluated(size, 0) {}

void Particles::place(const SearchBox& box, const std::vector<std::vector<double>>& initial, Random& random) {
  for (std::size_t i = 0; i < size(); ++i)
    for (std::size_t d = 0; d < dimension(); ++d)
      positions(i, d) = i < initial.size() ? initial[i][d] : random.uniform(box.lower(d), box.upper(d));
  personal_best = positions;
}

void Particles::write_state(nlohmann::json& state) const {
  state["positions"] = matrix_json(positions);
  state["velocities"] = matrix_json(velocities);
  state["personal_best_positions"] = matrix_json(personal_best);
  state["personal_best_fitness"] = vector_json(personal_best_fitness);
}

void Particles::read_state(const StateReader& in, const nlohmann::json& state, const SearchBox& box) {
  in.matrix(in.member(state, "", "positions"), "/positions", positions);
  in.matrix(in.member(state, "", "velocities"), "/velocities", velocities);
  in.matrix(in.member(state, "", "personal_best_positions"), "/personal_best_positions", personal_best);
  in.vector(in.member(state, "", "personal_best_fitness"), "/personal_best_fitness", personal_best_fitness);
  for (Eigen::Index i = 0; i < positions.rows(); ++i)
    for (Eigen::Index d = 0; d < positions.cols(); ++d) {
      const double x = positions(i, d);
      if (!(x >= box.lower(d) && x <= box.upper(d)))
        in.fail("/positions/" + std::to_string(i) + "/" + std::to_string(d),
                "expected a coordinate inside the box [" + std::to_string(box.lower(d)) + ", " +
                    std::to_string(box.upper(d)) + "]");
    }
}

}  // namespace psfc::pso::detail
