#pragma once
// The names of libpso's enums as option files and swarm states spell them: the enumerator's own
// identifier ("comprehensive_learning", "von_neumann"). Each enum has exactly one list of names
// (src/names.cpp); to_string, from_string and the list for "expected one of ..." all read it.
//
//   pso::to_string(pso::Topology::ring)                        // "ring"
//   std::optional<pso::Topology> t = pso::from_string<pso::Topology>("ring");
//   for (std::string_view name : pso::names<pso::Topology>()) ...  // in the order of the values
//   reader.choice("topology", pso::name_list<pso::Topology>());    // io::JsonObjectReader

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace psfc::pso {

// Declared here so that every header defining one of them can declare its names; each is
// defined with its documentation in its own header (problem.hpp, options.hpp, record.hpp).
enum class VariableKind;
enum class VelocityRule;
enum class InertiaSchedule;
enum class Topology;
enum class BoundHandling;
enum class MutationCentre;
enum class StopReason;

/// The name of a value; "?" for a value outside the enum (a cast from a wrong integer).
std::string_view to_string(VariableKind kind) noexcept;
std::string_view to_string(VelocityRule rule) noexcept;
std::string_view to_string(InertiaSchedule schedule) noexcept;
std::string_view to_string(Topology topology) noexcept;
std::string_view to_string(BoundHandling bounds) noexcept;
std::string_view to_string(MutationCentre centre) noexcept;
std::string_view to_string(StopReason reason) noexcept;

/// Every valid name of `Enum`, element k naming the value k (all these enums count from 0).
template <class Enum>
std::span<const std::string_view> names() noexcept;
template <> std::span<const std::string_view> names<VariableKind>() noexcept;
template <> std::span<const std::string_view> names<VelocityRule>() noexcept;
template <> std::span<const std::string_view> names<InertiaSchedule>() noexcept;
template <> std::span<const std::string_view> names<Topology>() noexcept;
template <> std::span<const std::string_view> names<BoundHandling>() noexcept;
template <> std::span<const std::string_view> names<MutationCentre>() noexcept;
template <> std::span<const std::string_view> names<StopReason>() noexcept;

/// The value called `name` (exact, case-sensitive), or nullopt when no value has that name.
template <class Enum>
std::optional<Enum> from_string(std::string_view name) noexcept {
  const std::span<const std::string_view> all = names<Enum>();
  for (std::size_t k = 0; k < all.size(); ++k)
    if (all[k] == name) return static_cast<Enum>(k);
  return std::nullopt;
}

/// names<Enum>() as strings, the form io::JsonObjectReader::choice takes.
template <class Enum>
std::vector<std::string> name_list() {
  const std::span<const std::string_view> all = names<Enum>();
  return {all.begin(), all.end()};
}

/// names<Enum>() quoted and comma-separated for messages: "\"absorb\", \"reflect\", \"random\"".
template <class Enum>
std::string quoted_names() {
  std::string out;
  for (std::string_view name : names<Enum>()) {
    if (!out.empty()) out += ", ";
    out += '"';
    out += name;
    out += '"';
  }
  return out;
}

}  // namespace psfc::pso
