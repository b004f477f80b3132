#pragma once
// Doubles in libpso's JSON (swarm states and options). JSON has no infinity or NaN, so those are
// written as the strings "inf", "-inf" and "nan"; every finite double round-trips exactly
// through nlohmann::json's shortest representation.

#include <cmath>
#include <limits>
#include <optional>

#include <nlohmann/json.hpp>

namespace psfc::pso::detail {

inline nlohmann::json number_json(double x) {
  if (std::isfinite(x)) return x;
  if (std::isnan(x)) return "nan";
  return x > 0 ? "inf" : "-inf";
}

/// The value of "inf", "-inf" or "nan"; nullopt for anything else (numbers included).
inline std::optional<double> non_finite_number(const nlohmann::json& j) {
  if (!j.is_string()) return std::nullopt;
  const auto& s = j.get_ref<const std::string&>();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  return std::nullopt;
}

}  // namespace psfc::pso::detail
