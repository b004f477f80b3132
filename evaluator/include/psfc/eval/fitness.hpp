// The fitness of fuzzy context rules, eq. 5 of the paper as SPEC §6 fixes it (minimised):
//   f = Σ_i ( c1·Time_i + c2·Way_i + c3·Coll_i + c4·DeltaWallSq_i )
#pragma once

#include "psfc/eval/rollout.hpp"

namespace psfc::eval {

/// The weights c1..c4 of eq. 5; they belong to each bbc's experiment (SPEC §6).
struct Weights {
  double c1 = 1.0;  ///< on Time: steps used / steps allowed (1 when not reached)
  double c2 = 1.0;  ///< on Way: distance left / leg length (0 when reached)
  double c3 = 1.0;  ///< on Coll: collision episodes
  double c4 = 1.0;  ///< on DeltaWallSq: Σ (d_left − d_right)²·dt with both walls seen [1/(m²·s)]
};

/// The four terms summed over the targets (unweighted) and the weighted total.
struct FitnessTerms {
  double time = 0.0;   ///< Σ_i Time_i, fractions in [0, 1] each
  double way = 0.0;    ///< Σ_i Way_i, fractions each
  double coll = 0.0;   ///< Σ_i Coll_i, episodes
  double wall = 0.0;   ///< Σ_i DeltaWallSq_i [m²·s]
  double total = 0.0;  ///< c1·time + c2·way + c3·coll + c4·wall
};

/// One target's terms, for per-target reports: Time_i, Way_i, Coll_i, DeltaWallSq_i and
/// c1·Time_i + c2·Way_i + c3·Coll_i + c4·DeltaWallSq_i.
[[nodiscard]] FitnessTerms target_fitness(const TargetOutcome& target, const Weights& weights) noexcept;

/// Eq. 5 over the outcome's targets: each term summed in target order, and `total` the sum of
/// the per-target totals (exactly the Σ_i of eq. 5).
[[nodiscard]] FitnessTerms fitness(const RolloutOutcome& outcome, const Weights& weights) noexcept;

}  // namespace psfc::eval
