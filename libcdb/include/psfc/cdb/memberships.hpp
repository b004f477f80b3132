#pragma once
// The context memberships of SPEC §4.1 (paper, Table I): one linguistic term per input.

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "psfc/cdb/context.hpp"

namespace psfc::cdb {

// NEAR(d; a, b): 1 for d <= a, (b - d)/(b - a) between, 0 for d >= b. Requires 0 <= a < b.
struct NearTerm {
  double a_m;  // distance at or below which NEAR is 1 [m]
  double b_m;  // distance at or above which NEAR is 0 [m]
  friend bool operator==(const NearTerm&, const NearTerm&) = default;
};

// Table I of the paper; ALIGNED(delta; c) = max(0, 1 - |delta|/c) (the triangle is SPEC's choice).
struct Memberships {
  NearTerm d_front{0.8, 1.2};                      // NEAR of the front zone distance [m]
  NearTerm d_left{0.4, 0.8};                       // NEAR of the left zone distance [m]
  NearTerm d_right{0.4, 0.8};                      // NEAR of the right zone distance [m]
  NearTerm d_goal{0.8, 1.2};                       // NEAR of the target distance [m]
  double aligned_c_rad = std::numbers::pi / 16.0;  // half-width of ALIGNED, > 0 [rad]
  friend bool operator==(const Memberships&, const Memberships&) = default;
};

// Conjunction used by the context rules (SPEC §4.3) and by the behaviours' rule bases.
enum class TNorm { min, product };

inline double near_membership(double d_m, const NearTerm& t) noexcept {
  if (d_m <= t.a_m) return 1.0;
  if (d_m >= t.b_m) return 0.0;
  return (t.b_m - d_m) / (t.b_m - t.a_m);
}

inline double aligned_membership(double delta_rad, double c_rad) noexcept {
  return std::max(0.0, 1.0 - std::abs(delta_rad) / c_rad);
}

// mu_j(x_j) for the five inputs, in rule-code order (SPEC §4.1).
inline std::array<double, kInputCount> context_memberships(const ContextInputs& x,
                                                           const Memberships& m) noexcept {
  return {near_membership(x.d_front_m, m.d_front), near_membership(x.d_left_m, m.d_left),
          near_membership(x.d_right_m, m.d_right), near_membership(x.d_goal_m, m.d_goal),
          aligned_membership(x.delta_goal_rad, m.aligned_c_rad)};
}

inline double t_norm(TNorm t, double a, double b) noexcept {
  return t == TNorm::min ? std::min(a, b) : a * b;
}

}  // namespace psfc::cdb
