#include "psfc/pso/options.hpp"
#include "psfc/pso/record.hpp"

namespace psfc::pso {

std::string_view to_string(VelocityRule rule) noexcept {
  switch (rule) {
    case VelocityRule::inertia: return "inertia";
    case VelocityRule::constriction: return "constriction";
    case VelocityRule::spso2011: return "spso2011";
    case VelocityRule::comprehensive_learning: return "comprehensive_learning";
  }
  return "?";
}

std::string_view to_string(InertiaSchedule schedule) noexcept {
  switch (schedule) {
    case InertiaSchedule::constant: return "constant";
    case InertiaSchedule::linear: return "linear";
    case InertiaSchedule::sigmoid: return "sigmoid";
  }
  return "?";
}

std::string_view to_string(Topology topology) noexcept {
  switch (topology) {
    case Topology::global_best: return "global_best";
    case Topology::ring: return "ring";
    case Topology::von_neumann: return "von_neumann";
    case Topology::adaptive_random: return "adaptive_random";
  }
  return "?";
}

std::string_view to_string(BoundHandling bounds) noexcept {
  switch (bounds) {
    case BoundHandling::absorb: return "absorb";
    case BoundHandling::reflect: return "reflect";
    case BoundHandling::random: return "random";
  }
  return "?";
}

std::string_view to_string(MutationCentre centre) noexcept {
  switch (centre) {
    case MutationCentre::position: return "position";
    case MutationCentre::personal_best: return "personal_best";
  }
  return "?";
}

std::string_view to_string(StopReason reason) noexcept {
  switch (reason) {
    case StopReason::running: return "running";
    case StopReason::max_iterations: return "max_iterations";
    case StopReason::max_evaluations: return "max_evaluations";
    case StopReason::target_fitness: return "target_fitness";
    case StopReason::stall: return "stall";
    case StopReason::wall_time: return "wall_time";
    case StopReason::callback: return "callback";
    case StopReason::space_exhausted: return "space_exhausted";
  }
  return "?";
}

}  // namespace psfc::pso
