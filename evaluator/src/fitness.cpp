#include "psfc/eval/fitness.hpp"

namespace psfc::eval {

FitnessTerms target_fitness(const TargetOutcome& t, const Weights& w) noexcept {
  FitnessTerms f;
  // SPEC §6: Time = steps used / steps allowed, 1 when not reached; Way = distance left / leg
  // length, 0 when reached (1 for an unreached leg of zero length, which cannot be covered).
  f.time = t.reached ? static_cast<double>(t.steps_used) / static_cast<double>(t.steps_allowed) : 1.0;
  f.way = t.reached ? 0.0 : (t.leg_length_m > 0.0 ? t.distance_left_m / t.leg_length_m : 1.0);
  f.coll = static_cast<double>(t.collisions);
  f.wall = t.delta_wall_sq_m2s;
  f.total = w.c1 * f.time + w.c2 * f.way + w.c3 * f.coll + w.c4 * f.wall;
  return f;
}

FitnessTerms fitness(const RolloutOutcome& outcome, const Weights& weights) noexcept {
  FitnessTerms sum;
  for (int i = 0; i < outcome.target_count; ++i) {  // eq. 5: Σ over the targets, in order
    const FitnessTerms f = target_fitness(outcome.targets[static_cast<std::size_t>(i)], weights);
    sum.time += f.time;
    sum.way += f.way;
    sum.coll += f.coll;
    sum.wall += f.wall;
    sum.total += f.total;
  }
  return sum;
}

}  // namespace psfc::eval
