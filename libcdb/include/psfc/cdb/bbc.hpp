#pragma once
// Basic behaviour combinations (SPEC §4.2, paper eq. 1 and Fig. 3).

#include <array>
#include <bit>
#include <string_view>

#include "psfc/cdb/memberships.hpp"

namespace psfc::cdb {

inline constexpr int kBehaviourCount = 4;  // obs, lwall, rwall, goal (particle order)
inline constexpr int kBbcCount = 8;        // bbc0 .. bbc7
enum class Behaviour : int { obs, lwall, rwall, goal };
inline constexpr std::array<std::string_view, kBehaviourCount> kBehaviourNames = {
    "obs", "lwall", "rwall", "goal"};
constexpr std::string_view behaviour_name(Behaviour b) noexcept {
  return kBehaviourNames[static_cast<int>(b)];
}

// bbc = 4*obs + 2*lwall + rwall; goal seeking is active in every bbc.
constexpr bool is_active(int bbc, Behaviour b) noexcept {
  switch (b) {
    case Behaviour::obs: return (bbc & 4) != 0;
    case Behaviour::lwall: return (bbc & 2) != 0;
    case Behaviour::rwall: return (bbc & 1) != 0;
    case Behaviour::goal: return true;
  }
  return false;
}

// Number of active behaviours of a bbc: 1 + popcount(bbc).
constexpr int active_count(int bbc) noexcept {
  return 1 + std::popcount(static_cast<unsigned>(bbc));
}

// SPEC §4.2: a behaviour is a candidate when the NEAR of its zone exceeds the threshold theta.
inline int bbc_of(const std::array<double, kInputCount>& mu, double threshold) noexcept {
  return 4 * (mu[0] > threshold) + 2 * (mu[1] > threshold) + (mu[2] > threshold);
}

}  // namespace psfc::cdb
