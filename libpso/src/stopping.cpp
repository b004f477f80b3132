#include "stopping.hpp"

#include <stdexcept>
#include <string>

namespace psfc::pso::detail {

StopCheck::StopCheck(const Stopping& criteria) : criteria_(criteria) {}

void StopCheck::require_an_end(bool cached, bool has_observer) const {
  const auto& s = criteria_;
  const bool bounded_by_iterations = s.max_iterations > 0 || s.stall_iterations > 0 || s.wall_time_s > 0.0;
  const bool bounded = bounded_by_iterations || (!cached && s.max_evaluations > 0);
  if (!bounded && !has_observer)
    throw std::invalid_argument(
        cached ? "pso::Swarm::run: a cached integer problem needs max_iterations, "
                 "stall_iterations, wall_time_s or an observer to be sure to end"
               : "pso::Swarm::run: no stopping criterion and no observer: the run would not end");
}

void StopCheck::check(const RunProgress& p) noexcept {
  const auto& s = criteria_;
  if (p.best <= s.target_fitness)
    reason_ = StopReason::target_fitness;
  else if (s.max_evaluations > 0 && p.evaluations >= s.max_evaluations)
    reason_ = StopReason::max_evaluations;
  else if (p.space_exhausted)
    reason_ = StopReason::space_exhausted;
  else if (s.max_iterations > 0 && p.iteration >= s.max_iterations)
    reason_ = StopReason::max_iterations;
  else if (s.stall_iterations > 0 && p.stall >= s.stall_iterations)
    reason_ = StopReason::stall;
  else if (s.wall_time_s > 0.0 && p.elapsed_s >= s.wall_time_s)
    reason_ = StopReason::wall_time;
}

double StopCheck::elapsed_s() const {
  return elapsed_before_s_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

void StopCheck::write_state(nlohmann::json& state) const {
  state["stop_reason"] = to_string(reason_);
  state["elapsed_s"] = number_json(elapsed_s());
}

void StopCheck::read_state(const StateReader& in, const nlohmann::json& state) {
  const nlohmann::json& reason = in.member(state, "", "stop_reason");
  const auto read = reason.is_string() ? from_string<StopReason>(reason.get_ref<const std::string&>()) : std::nullopt;
  if (!read) in.fail("/stop_reason", "expected a stop reason (\"running\", \"max_iterations\", ...)");
  reason_ = *read;
  elapsed_before_s_ = in.number(in.member(state, "", "elapsed_s"), "/elapsed_s");
  started_ = std::chrono::steady_clock::now();
}

}  // namespace psfc::pso::detail
