#pragma once
// The swarm as a steppable value: construct, step() one synchronous iteration (move, then one
// batch evaluation), or run() to the end; save the whole state as JSON and resume it bit for bit.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "psfc/io/input_error.hpp"
#include "psfc/pso/options.hpp"
#include "psfc/pso/problem.hpp"
#include "psfc/pso/record.hpp"

namespace psfc::pso {

/// The best point found so far.
struct Best {
  Eigen::VectorXd position;  ///< decoded position (problem units, integers exact)
  double fitness = 0.0;      ///< its fitness (+inf before the first evaluation)
};

class Swarm {
 public:
  /// Validates both (std::invalid_argument naming the bad field) and places the particles:
  /// `initial_positions` first, the rest uniform in the box, all drawn from `options.seed`.
  Swarm(Problem problem, Options options);

  /// Rebuilds a swarm saved by state_json(); it continues bit-identically when `problem` and
  /// `options` are the ones it was saved with. Throws io::InputError at the first malformed or
  /// inconsistent value: `file` names the source, and the error's JSON path is `pointer` (where
  /// the state sits in that file, e.g. "/swarm" in a checkpoint) followed by the value's path
  /// in the state ("ck.json: /swarm/velocities/3/7: expected a number ...").
  static Swarm from_state(Problem problem, Options options, const nlohmann::json& state,
                          const std::string& file = "swarm state", const std::string& pointer = "");

  /// A copy continues exactly as the original would. A moved-from swarm may only be assigned
  /// to or destroyed.
  Swarm(const Swarm& other);
  Swarm(Swarm&& other) noexcept;
  Swarm& operator=(const Swarm& other);
  Swarm& operator=(Swarm&& other) noexcept;
  ~Swarm();

  /// One iteration: move every particle (except in the first iteration), evaluate the batch,
  /// update the bests and the links, append a record, and check the stopping criteria.
  /// Throws std::logic_error when done().
  const IterationRecord& step();

  /// Steps until a stopping criterion or `observer` ends the run. Throws std::invalid_argument
  /// if nothing could end it (no criterion and no observer, or a cached integer problem with
  /// only an evaluation budget or target, which a converged swarm may never reach).
  Result run(const Observer& observer = {});

  bool done() const noexcept;
  StopReason stop_reason() const noexcept;
  const Best& best() const noexcept;
  Result result() const;
  const std::vector<IterationRecord>& records() const noexcept;
  std::size_t iteration() const noexcept;
  std::size_t evaluations() const noexcept;
  std::size_t cache_hits() const noexcept;
  const Problem& problem() const noexcept;
  const Options& options() const noexcept;

  /// Everything needed to continue: positions, velocities, personal bests and their fitness,
  /// the best, the informant links (`links[j]`: the particles j informs), both generators'
  /// states (`random`, `coefficient_random`), counters, the stall counter, the cache, the record
  /// history and the inertia horizon K; for comprehensive_learning also the exemplars
  /// (`exemplars[i][d]`: the particle whose personal best dimension d of i learns from) and each
  /// particle's learning stall counter; with local search its two flags (`local_search`:
  /// `descending`, `best_polished`). Non-finite numbers are written as the strings "inf",
  /// "-inf", "nan".
  nlohmann::json state_json() const;

 private:
  class Impl;  // the parts of a swarm, one concept each (libpso/src/swarm_impl.hpp)
  std::unique_ptr<Impl> impl_;
};

}  // namespace psfc::pso
