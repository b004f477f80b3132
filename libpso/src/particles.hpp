#pragma once
// The particles: positions, velocities and personal bests in internal coordinates, one
// contiguous row per particle (the velocity update walks a particle's dimensions), and the
// batch of this iteration: decoded positions (column-major, as the batch fitness takes them),
// their fitness, and which rows were evaluated (a row cut by the evaluation budget was not).

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "psfc/pso/random.hpp"
#include "search_box.hpp"
#include "state_json.hpp"

namespace psfc::pso::detail {

using ParticleMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Particles {
  Particles() = default;
  Particles(std::size_t size, std::size_t dimension);

  /// Positions: `initial` first (problem units, already checked to lie in the box), the rest
  /// uniform in the box, particle by particle; the personal bests start there.
  void place(const SearchBox& box, const std::vector<std::vector<double>>& initial, Random& random);

  std::size_t size() const noexcept { return static_cast<std::size_t>(positions.rows()); }
  std::size_t dimension() const noexcept { return static_cast<std::size_t>(positions.cols()); }

  /// "positions", "velocities", "personal_best_positions", "personal_best_fitness".
  void write_state(nlohmann::json& state) const;
  /// Reads them (sizes fixed by the swarm) and checks that every position lies in `box`.
  void read_state(const StateReader& in, const nlohmann::json& state, const SearchBox& box);

  ParticleMatrix positions, velocities, personal_best;
  Eigen::VectorXd personal_best_fitness;  // +inf before a particle's first evaluation
  Eigen::MatrixXd decoded;                // this iteration's batch: decoded positions
  Eigen::VectorXd fitness;                // this iteration's fitness per particle
  std::vector<char> evaluated;            // this iteration: 0 when the budget cut the row
};

}  // namespace psfc::pso::detail
