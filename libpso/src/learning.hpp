#pragma once
// Comprehensive learning's exemplars (CLPSO, Liang, Qin, Suganthan & Baskar 2006): dimension d
// of particle i learns from the personal best of particle exemplar(i, d). A particle draws new
// exemplars in the first move and after `refresh_gap` iterations without a better personal
// best (CLPSO's refreshing gap m).

#include <cstddef>
#include <algorithm>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "psfc/pso/random.hpp"
#include "state_json.hpp"

namespace psfc::pso::detail {

class Exemplars {
 public:
  /// Every particle its own exemplar until its first draw; Pc_i rises from
  /// `probability_min` (i = 0) to `probability_max` (i = size − 1).
  Exemplars(std::size_t size, std::size_t dimension, double probability_min, double probability_max,
            std::size_t refresh_gap);

  /// Whether particle i draws new exemplars before this move.
  bool due(std::size_t i, bool first_move) const noexcept {
    return first_move || stall_[i] >= refresh_gap_;
  }
  /// New exemplars for particle i, drawn from `random`; its stall count restarts.
  void refresh(std::size_t i, Random& random, const double* personal_best_fitness) noexcept;

  /// offsets(i)[d]: where particle exemplar(i, d)'s personal best dimension d lies in the
  /// row-major personal-best matrix (exemplar · dimension + d), kept with the exemplars.
  const std::size_t* offsets(std::size_t i) const noexcept { return offset_.data() + i * dimension_; }

  /// After particle i's evaluation: its personal best improved (the stall count restarts) or not.
  void personal_best_improved(std::size_t i) noexcept { stall_[i] = 0; }
  void personal_best_stalled(std::size_t i) noexcept { ++stall_[i]; }

  /// "exemplars" (exemplars[i][d]: the particle whose personal best dimension d of i learns
  /// from) and "learning_stall" (per particle, iterations without a better personal best).
  void write_state(nlohmann::json& state) const;
  void read_state(const StateReader& in, const nlohmann::json& state);

 private:
  void draw(std::size_t i, Random& random, const double* personal_best_fitness) noexcept;
  void update_offsets() noexcept;

  std::size_t size_, dimension_, refresh_gap_;
  std::vector<std::uint32_t> exemplar_;  // exemplar_[i * dimension_ + d]
  std::vector<std::size_t> offset_;      // exemplar_[k] · dimension_ + k mod dimension_
  std::vector<std::size_t> stall_;       // per particle: iterations without a better personal best
  std::vector<double> probability_;      // Pc_i
};

// In the header: the move calls it with its generator in registers, and an out-of-line call
// would make the move keep the generator in memory (measured: CLPSO's step 4 % slower).
inline void Exemplars::refresh(std::size_t i, Random& random, const double* personal_best_fitness) noexcept {
  draw(i, random, personal_best_fitness);
  stall_[i] = 0;
}

inline void Exemplars::draw(std::size_t i, Random& random, const double* personal_best_fitness) noexcept {
  // Each dimension learns, with probability Pc_i, from the better personal best of two other
  // particles drawn at random (a tournament), else from i's own; at least one dimension learns
  // from another particle.
  std::uint32_t* exemplar = exemplar_.data() + i * dimension_;
  const auto own = static_cast<std::uint32_t>(i);
  if (size_ < 2) {
    std::fill_n(exemplar, dimension_, own);
    std::size_t* offset = offset_.data() + i * dimension_;
    for (std::size_t d = 0; d < dimension_; ++d) offset[d] = d;  // own row, particle 0
    return;
  }
  // Locals for the generator and the sizes: through the reference and the members, every draw
  // stored and reloaded the generator state (the exemplar stores may alias neither the locals).
  Random generator = random;
  const std::size_t n = size_, dim = dimension_;
  const double* fitness = personal_best_fitness;
  const auto other = [&]() -> std::size_t {
    const auto j = static_cast<std::size_t>(generator.below(n - 1));
    return j >= i ? j + 1 : j;
  };
  const auto tournament = [&]() -> std::uint32_t {
    const std::size_t a = other(), b = other();
    return static_cast<std::uint32_t>(fitness[b] < fitness[a] ? b : a);
  };
  bool learns_from_others = false;
  const double pc = probability_[i];
  double u1 = 0.0, u2 = 0.0;  // the halves of one draw serve two dimensions
  for (std::size_t d = 0; d < dim; ++d) {
    if (d % 2 == 0) generator.uniform_pair(u1, u2);
    if ((d % 2 == 0 ? u1 : u2) < pc) {
      exemplar[d] = tournament();
      learns_from_others = true;
    } else {
      exemplar[d] = own;
    }
  }
  if (!learns_from_others) exemplar[generator.below(dim)] = tournament();
  random = generator;
  std::size_t* offset = offset_.data() + i * dim;
  for (std::size_t d = 0; d < dim; ++d) offset[d] = exemplar[d] * dim + d;
}

}  // namespace psfc::pso::detail
