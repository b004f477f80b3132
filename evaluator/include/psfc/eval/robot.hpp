// The MagellanPro as a 2-D kinematic model: every number of SPEC §2 as a named default.
#pragma once

#include <array>
#include <cstdint>
#include <numbers>

namespace psfc::eval {

/// Sonars on the ring (SPEC §2). A compile-time constant because the controller's percept holds
/// exactly this many readings (psfc::cdb::Percept::sonar_m).
inline constexpr int kSonarCount = 16;
/// Rays per sonar beam (SPEC §2, [chosen]): at −cone/2, 0, +cone/2 about the sonar axis.
inline constexpr int kBeamRayCount = 3;

/// Which sonars a sweep computes: bit k set = sonar k is ray cast.
using SonarMask = std::uint16_t;
/// Every sonar.
inline constexpr SonarMask kAllSonars = 0xFFFF;
/// The sonars the controller reads: bearings −112.5° … 112.5°, i.e. sonars 0..5 and 11..15
/// (SPEC §2 zones: front ±45°, left 67.5..112.5°, right −67.5..−112.5°). Sonars 6..10 face
/// backwards and are never read, so the hot loop skips them.
inline constexpr SonarMask kControllerSonars = 0b1111'1000'0011'1111;

/// Robot model parameters. Defaults are SPEC §2; each is configurable.
struct RobotParams {
  double radius_m = 0.20;                                  ///< body disc radius [m] (sonar ring radius)
  double sonar_spacing_rad = std::numbers::pi / 8.0;       ///< sonar k at bearing k·22.5° CCW from heading [rad]
  double sonar_min_m = 0.10;                               ///< shortest reading, from the body surface [m]
  double sonar_max_m = 5.0;                                ///< longest reading = "no echo", from the body surface [m]
  double beam_cone_rad = 15.0 * std::numbers::pi / 180.0;  ///< full beam width; rays at −7.5°, 0, +7.5° [rad]
  double dt_s = 0.1;                                       ///< sample time of one step [s]
  double v_min_mps = 0.0;                                  ///< slowest linear speed (no reversing) [m/s]
  double v_max_mps = 0.5;                                  ///< fastest linear speed [m/s]
  double omega_max_radps = 1.0;                            ///< largest |angular speed|, CCW > 0 [rad/s]
};

/// Sonar readings [m] from the body surface, indexed by sonar (k at bearing k·spacing).
using SonarReadings = std::array<double, kSonarCount>;

}  // namespace psfc::eval
