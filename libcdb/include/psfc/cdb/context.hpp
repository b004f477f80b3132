#pragma once
// The context inputs x = (d_front, d_left, d_right, d_goal, delta_goal) of SPEC §2.

#include <array>
#include <string_view>

#include "psfc/cdb/percept.hpp"

namespace psfc::cdb {

inline constexpr int kInputCount = 5;  // d_front, d_left, d_right, d_goal, delta_goal
enum class Input : int { d_front, d_left, d_right, d_goal, delta_goal };
inline constexpr std::array<std::string_view, kInputCount> kInputNames = {
    "d_front", "d_left", "d_right", "d_goal", "delta_goal"};
constexpr std::string_view input_name(Input i) noexcept { return kInputNames[static_cast<int>(i)]; }

// Sensor zones of SPEC §2 (sonar indices; sonar k at bearing k*22.5 deg CCW).
inline constexpr std::array<int, 5> kFrontZone = {14, 15, 0, 1, 2};  // -45 .. 45 deg
inline constexpr std::array<int, 3> kLeftZone = {3, 4, 5};           // 67.5, 90, 112.5 deg
inline constexpr std::array<int, 3> kRightZone = {13, 12, 11};       // -67.5, -90, -112.5 deg

struct ContextInputs {
  double d_front_m;       // minimum sonar reading of the front zone (-45..45 deg) [m]
  double d_left_m;        // minimum sonar reading of the left zone (67.5..112.5 deg) [m]
  double d_right_m;       // minimum sonar reading of the right zone (-67.5..-112.5 deg) [m]
  double d_goal_m;        // Euclidean distance from the robot centre to the target [m]
  double delta_goal_rad;  // target bearing relative to the heading, in (-pi, pi], CCW > 0 [rad]
};

// SPEC §2: zone minima, target distance and wrapped bearing.
ContextInputs context_inputs(const Percept& percept) noexcept;

// Wraps an angle to (-pi, pi].
double wrap_angle_rad(double angle_rad) noexcept;

// The inputs in the order of the rule codes (d_front, d_left, d_right, d_goal, delta_goal).
constexpr std::array<double, kInputCount> as_array(const ContextInputs& x) noexcept {
  return {x.d_front_m, x.d_left_m, x.d_right_m, x.d_goal_m, x.delta_goal_rad};
}

}  // namespace psfc::cdb
