// The one list of names per enum, element k naming the value k. A value appended to an enum
// needs its name appended here: the static_asserts count up to the last value known here.
#include "psfc/pso/names.hpp"

#include <array>

#include "psfc/pso/options.hpp"
#include "psfc/pso/problem.hpp"
#include "psfc/pso/record.hpp"

namespace psfc::pso {
namespace {

constexpr std::array<std::string_view, 2> kVariableKind = {"continuous", "integer"};
constexpr std::array<std::string_view, 4> kVelocityRule = {"inertia", "constriction", "spso2011",
                                                           "comprehensive_learning"};
constexpr std::array<std::string_view, 3> kInertiaSchedule = {"constant", "linear", "sigmoid"};
constexpr std::array<std::string_view, 4> kTopology = {"global_best", "ring", "von_neumann", "adaptive_random"};
constexpr std::array<std::string_view, 3> kBoundHandling = {"absorb", "reflect", "random"};
constexpr std::array<std::string_view, 2> kMutationCentre = {"position", "personal_best"};
constexpr std::array<std::string_view, 8> kStopReason = {"running",     "max_iterations", "max_evaluations",
                                                         "target_fitness", "stall",        "wall_time",
                                                         "callback",    "space_exhausted"};

template <class Enum, std::size_t N>
constexpr bool names_every_value(const std::array<std::string_view, N>&, Enum last) {
  return static_cast<std::size_t>(last) + 1 == N;
}
static_assert(names_every_value(kVariableKind, VariableKind::integer));
static_assert(names_every_value(kVelocityRule, VelocityRule::comprehensive_learning));
static_assert(names_every_value(kInertiaSchedule, InertiaSchedule::sigmoid));
static_assert(names_every_value(kTopology, Topology::adaptive_random));
static_assert(names_every_value(kBoundHandling, BoundHandling::random));
static_assert(names_every_value(kMutationCentre, MutationCentre::personal_best));
static_assert(names_every_value(kStopReason, StopReason::space_exhausted));

template <class Enum, std::size_t N>
std::string_view name_of(const std::array<std::string_view, N>& all, Enum value) noexcept {
  const auto k = static_cast<std::size_t>(value);
  return k < N ? all[k] : std::string_view("?");
}

}  // namespace

template <> std::span<const std::string_view> names<VariableKind>() noexcept { return kVariableKind; }
template <> std::span<const std::string_view> names<VelocityRule>() noexcept { return kVelocityRule; }
template <> std::span<const std::string_view> names<InertiaSchedule>() noexcept { return kInertiaSchedule; }
template <> std::span<const std::string_view> names<Topology>() noexcept { return kTopology; }
template <> std::span<const std::string_view> names<BoundHandling>() noexcept { return kBoundHandling; }
template <> std::span<const std::string_view> names<MutationCentre>() noexcept { return kMutationCentre; }
template <> std::span<const std::string_view> names<StopReason>() noexcept { return kStopReason; }

std::string_view to_string(VariableKind kind) noexcept { return name_of(kVariableKind, kind); }
std::string_view to_string(VelocityRule rule) noexcept { return name_of(kVelocityRule, rule); }
std::string_view to_string(InertiaSchedule schedule) noexcept { return name_of(kInertiaSchedule, schedule); }
std::string_view to_string(Topology topology) noexcept { return name_of(kTopology, topology); }
std::string_view to_string(BoundHandling bounds) noexcept { return name_of(kBoundHandling, bounds); }
std::string_view to_string(MutationCentre centre) noexcept { return name_of(kMutationCentre, centre); }
std::string_view to_string(StopReason reason) noexcept { return name_of(kStopReason, reason); }

}  // namespace psfc::pso
