#pragma once
// Who informs whom (Options::topology): each particle follows the best personal best among its
// informants. The links are "j informs" lists of fixed capacity (no N × N matrix, so swarms of
// thousands of particles stay small); every particle informs itself. Global best needs no
// lists: every particle follows the swarm's best personal best.

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "psfc/pso/options.hpp"
#include "psfc/pso/random.hpp"
#include "state_json.hpp"

namespace psfc::pso::detail {

class InformantLinks {
 public:
  InformantLinks() = default;
  /// The topology's links for `size` particles; adaptive_random draws them from `random`
  /// (`informants` per particle, SPSO-2011's K).
  InformantLinks(Topology topology, std::size_t informants, std::size_t size, Random& random);

  /// local_best()[i] becomes the informant of i with the lowest personal-best fitness (the
  /// lowest index among equals).
  void compute_local_bests(const Eigen::VectorXd& personal_best_fitness);
  const std::vector<std::size_t>& local_best() const noexcept { return local_best_; }

  /// After an iteration: adaptive_random re-draws the links when the swarm's best did not improve.
  void after_iteration(bool best_improved, Random& random);

  /// "links": links[j] lists the particles that j informs.
  void write_state(nlohmann::json& state) const;
  void read_state(const StateReader& in, const nlohmann::json& state);

 private:
  void add(std::size_t from, std::size_t to) noexcept;
  void draw_adaptive(Random& random);

  Topology topology_ = Topology::global_best;
  std::size_t informants_ = 0;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;         // most particles one particle informs
  std::vector<std::size_t> links_;   // j informs links_[j * capacity_ + k], k < count_[j]
  std::vector<std::size_t> count_;
  std::vector<std::size_t> local_best_;
};

}  // namespace psfc::pso::detail
