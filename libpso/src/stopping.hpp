#pragma once
// When a run ends (Options::stopping): the criteria, checked after every iteration in a fixed
// order (the first met wins), the reason once one is met, and the run's clock (the time before
// a resume plus the time since).

#include <chrono>
#include <cstddef>

#include <nlohmann/json.hpp>

#include "psfc/pso/options.hpp"
#include "psfc/pso/record.hpp"
#include "state_json.hpp"

namespace psfc::pso::detail {

/// What the criteria look at after an iteration.
struct RunProgress {
  double best = 0.0;             // the best fitness so far
  std::size_t evaluations = 0;   // distinct evaluations so far
  bool space_exhausted = false;  // cached: every point has been evaluated
  std::size_t iteration = 0;     // iterations done
  std::size_t stall = 0;         // iterations in a row without a better best
  double elapsed_s = 0.0;        // the run's time at the iteration's record
};

class StopCheck {
 public:
  StopCheck() = default;
  explicit StopCheck(const Stopping& criteria);

  /// Throws std::invalid_argument when nothing could end a run: no criterion and no observer,
  /// or a cached problem with only a budget or a target, which a converged swarm may never reach.
  void require_an_end(bool cached, bool has_observer) const;

  /// Sets the reason when a criterion is met (in the order target, budget, exhausted space,
  /// iterations, stall, wall time).
  void check(const RunProgress& progress) noexcept;
  void stop_by_callback() noexcept { reason_ = StopReason::callback; }

  bool done() const noexcept { return reason_ != StopReason::running; }
  StopReason reason() const noexcept { return reason_; }
  /// Seconds since the run started, those before a resume included (not deterministic).
  double elapsed_s() const;

  /// "stop_reason", "elapsed_s".
  void write_state(nlohmann::json& state) const;
  /// Reads them; the clock restarts now from the saved time.
  void read_state(const StateReader& in, const nlohmann::json& state);

 private:
  Stopping criteria_;
  StopReason reason_ = StopReason::running;
  double elapsed_before_s_ = 0.0;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

}  // namespace psfc::pso::detail
