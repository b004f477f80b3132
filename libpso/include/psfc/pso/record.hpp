#pragma once
// What a run reports: one record per iteration, the reason it stopped, and the result.

#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "psfc/pso/names.hpp"

namespace psfc::pso {

/// The state of the run after one iteration.
struct IterationRecord {
  std::size_t iteration = 0;    ///< iterations done, 1 for the first batch
  std::size_t evaluations = 0;  ///< distinct fitness evaluations so far (cumulative)
  std::size_t cache_hits = 0;   ///< particles answered by the cache so far (cumulative)
  double best = 0.0;            ///< best fitness found so far
  double mean = 0.0;            ///< mean fitness of this iteration's particles
  double diversity = 0.0;       ///< mean distance of the particles to their centroid divided by
                                ///< the box diagonal, dimensionless in [0, 1]
  double inertia = 0.0;         ///< weight on the old velocity used in this iteration's move
                                ///< (w, χ or SPSO's w); 0 in the first iteration (no move)
  double elapsed_s = 0.0;       ///< seconds since the run started (not deterministic)
};

/// Why a run ended.
enum class StopReason {
  running,            ///< not ended yet
  max_iterations,     ///< Stopping::max_iterations reached
  max_evaluations,    ///< Stopping::max_evaluations reached
  target_fitness,     ///< best ≤ Stopping::target_fitness
  stall,              ///< Stopping::stall_iterations without improvement
  wall_time,          ///< Stopping::wall_time_s passed
  callback,           ///< the observer asked to stop
  space_exhausted,    ///< all-integer problem: every point of the space has been evaluated
};

/// Sees every record; return false to stop the run (reason `callback`).
using Observer = std::function<bool(const IterationRecord&)>;

/// The outcome of a run.
struct Result {
  Eigen::VectorXd best_position;         ///< best point found, decoded (integers exact)
  double best_fitness = 0.0;             ///< its fitness
  std::vector<IterationRecord> records;  ///< one per iteration, in order
  StopReason stop_reason = StopReason::running;  ///< why the run ended
  std::size_t evaluations = 0;           ///< distinct fitness evaluations in total
  std::size_t cache_hits = 0;            ///< particles answered by the cache in total
};

}  // namespace psfc::pso
