#pragma once
// The velocity rules (Options::velocity: inertia, constriction, SPSO-2011, comprehensive
// learning) with their coefficients and inertia weights (Options::inertia, SPEC §5), the bound
// handling of the moved coordinates, and the two generator lanes of the rules' random
// coefficients (lane_random.hpp). The move is compiled once per rule and bound handling, and on
// x86-64 once more for AVX2, chosen at run time with the same bits (-ffp-contract=off, no FMA).

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "learning.hpp"
#include "particles.hpp"
#include "psfc/pso/options.hpp"
#include "psfc/pso/random.hpp"
#include "search_box.hpp"
#include "state_json.hpp"

namespace psfc::pso::detail {

class VelocityUpdate {
 public:
  VelocityUpdate() = default;
  /// The rule's coefficients (Options::cognitive and social, else the rule's own) and the
  /// schedules' horizon K: the iteration limit, else ceil(budget / swarm size). Throws
  /// std::invalid_argument for a linear or sigmoid schedule without one.
  VelocityUpdate(const Options& options, std::size_t dimension);

  /// Seeds the two coefficient lanes: the swarm's first eight draws.
  void seed_lanes(Random& random) noexcept;
  /// The particles' first velocities, particle by particle (after every position is placed).
  void initialise(Particles& particles, const SearchBox& box, Random& random) const;

  /// The weight on the old velocity in move k (k = 0 for the first): the inertia schedule's w,
  /// constriction's χ, SPSO-2011's w, or comprehensive learning's linear w (χ without a horizon).
  double weight(std::size_t k) const noexcept;

  /// Moves every particle with weight `w` towards its attractors (its own personal best or, with
  /// `exemplars`, the exemplars'; and local_best[i]'s) and writes the moved positions into the
  /// batch (particles.decoded). `first_move`: comprehensive learning draws every exemplar.
  void move(Particles& particles, const SearchBox& box, const std::vector<std::size_t>& local_best,
            Exemplars* exemplars, bool first_move, double w, Random& random);

  std::size_t horizon() const noexcept { return horizon_; }

  /// "inertia_horizon" and "coefficient_random" ({words: the two lanes' 4 words each}).
  void write_state(nlohmann::json& state) const;
  void read_state(const StateReader& in, const nlohmann::json& state);

 private:
  struct Move;  // what one move reads and writes, as plain pointers
  template <VelocityRule kRule, BoundHandling kBounds, bool kWide = false>
  void move_with(const Move& m, double w);
  template <VelocityRule kRule, BoundHandling kBounds>
  void move_with_avx2(const Move& m, double w);  // x86-64 only: move_with compiled for AVX2
  template <VelocityRule kRule, BoundHandling kBounds>
  void dispatch_move(const Move& m, double w);
  double inertia_weight(std::size_t k) const noexcept;

  VelocityRule rule_ = VelocityRule::inertia;
  BoundHandling bounds_ = BoundHandling::absorb;
  InertiaSchedule schedule_ = InertiaSchedule::constant;
  double inertia_start_ = 0.0, inertia_end_ = 0.0, sigmoid_n_ = 0.0;
  double cognitive_ = 0.0, social_ = 0.0;
  std::size_t horizon_ = 0;  // K of the linear and sigmoid schedules and of CLPSO's w
  // Lane k's words are [4k, 4k + 4) (lane_random.hpp).
  std::array<std::uint64_t, 8> coefficient_words_{};
  Eigen::VectorXd offset_, direction_;  // scratch of SPSO-2011: G − x and the random direction
};

}  // namespace psfc::pso::detail
