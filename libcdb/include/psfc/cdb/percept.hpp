#pragma once
// What the controller sees and what it commands (SPEC §2).

#include <array>

namespace psfc::cdb {

inline constexpr int kSonarCount = 16;        // sonar k at bearing k*22.5 deg CCW, 0 = heading
inline constexpr double kSonarSpacingRad = 0.39269908169872414;  // 22.5 deg
inline constexpr double kNoEchoRangeM = 5.0;  // a sonar without echo reads this (SPEC §2)

// One sample of the robot's senses.
struct Percept {
  std::array<double, kSonarCount> sonar_m;  // range from the body surface [m], 5.0 = no echo
  double x_m;                               // robot position, field frame [m]
  double y_m;                               // robot position, field frame [m]
  double heading_rad;                       // robot heading, field frame, CCW from +x [rad]
  double target_x_m;                        // current target, field frame [m]
  double target_y_m;                        // current target, field frame [m]
};

// A drive command for the unicycle.
struct Command {
  double v_mps;        // linear velocity [m/s], 0 <= v <= 0.5 from every behaviour
  double omega_radps;  // angular velocity [rad/s], CCW > 0, |omega| <= 1 from every behaviour
  friend bool operator==(const Command&, const Command&) = default;
};

// The sonars that the context inputs (SPEC §2 zones) and the four behaviours read: bearings
// -112.5 .. 112.5 deg, i.e. sonars 0..5 and 11..15. A simulator may skip the others (6..10,
// the rear) in its hot loop; the controller never looks at them.
inline constexpr std::array<bool, kSonarCount> kSonarsRead = {
    true, true, true, true, true, true,          // 0 .. 112.5 deg
    false, false, false, false, false,           // 135 .. 225 deg: rear, unused
    true, true, true, true, true};               // -112.5 .. -22.5 deg
constexpr std::array<bool, kSonarCount> sonars_read() noexcept { return kSonarsRead; }

// Sonar k's bearing relative to the heading [rad], in (-pi, pi].
constexpr double sonar_bearing_rad(int k) noexcept {
  return (k <= kSonarCount / 2 ? k : k - kSonarCount) * kSonarSpacingRad;
}

}  // namespace psfc::cdb
