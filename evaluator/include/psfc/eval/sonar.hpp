// The 16-sonar ring of the MagellanPro (SPEC §2): each sonar sits on the body surface at its
// bearing and fires a beam of 3 rays over a 15° cone; the reading is the nearest echo of the
// three, from the body surface, clamped to [sonar_min_m, sonar_max_m], sonar_max_m meaning
// "no echo".
#pragma once

#include <array>
#include <cstdint>

#include "psfc/eval/field_geometry.hpp"
#include "psfc/eval/geometry.hpp"
#include "psfc/eval/kinematics.hpp"
#include "psfc/eval/raycast_grid.hpp"
#include "psfc/eval/robot.hpp"

namespace psfc::eval {

/// Optional additive Gaussian noise on every echo (SPEC §2 "noise", [chosen]). Each ray that
/// hits within range gets std_m·N(0,1) added, N drawn from the counter-based generator keyed by
/// (seed, field_index, rollout_index, step, sonar, ray) (noise.hpp); rays without an echo stay
/// "no echo". The beam's minimum is taken after the noise, the clamp to [min, max] last.
struct SonarNoise {
  double std_m = 0.0;               ///< standard deviation of the noise per echo [m]; 0 = off (exact readings)
  std::uint64_t seed = 0;           ///< the run's seed
  std::uint64_t field_index = 0;    ///< index of the field in the experiment
  std::uint64_t rollout_index = 0;  ///< index of the rollout on that field
};

/// One ray of a beam in the field frame.
struct SonarRay {
  Vec2 origin;  ///< on the body surface at the sonar's bearing [m]
  Vec2 dir;     ///< unit direction
};

/// The ring's geometry, precomputed once: per sonar its bearing and its three ray directions as
/// unit vectors relative to the heading, so a sweep needs one sin/cos pair (of the heading) and
/// no trigonometry per ray.
class SonarRing {
 public:
  /// mask selects the sonars a sweep computes; the rest read robot.sonar_max_m ("no echo"),
  /// which is what the controller's unread rear sonars hold (kControllerSonars).
  explicit SonarRing(const RobotParams& robot = {}, SonarMask mask = kControllerSonars);

  /// Readings [m] at the pose; step keys the noise (ignored when noise.std_m is 0). Casts
  /// through the field's sector table (DDA fallback); the hot path of a rollout.
  [[nodiscard]] SonarReadings read(const FieldGeometry& field, const Pose& pose,
                                   const SonarNoise& noise = {}, std::uint64_t step = 0) const noexcept;
  /// The same readings, every ray through the grid's DDA (no sector table).
  [[nodiscard]] SonarReadings read(const RaycastGrid& grid, const Pose& pose,
                                   const SonarNoise& noise = {}, std::uint64_t step = 0) const noexcept;

  /// Ray j (0..2, at −cone/2, 0, +cone/2) of sonar k at the pose: exactly the ray read() casts.
  [[nodiscard]] SonarRay ray(const Pose& pose, int sonar, int ray) const noexcept {
    return ray_from(std::cos(pose.heading_rad), std::sin(pose.heading_rad), pose, sonar, ray);
  }

  [[nodiscard]] const RobotParams& robot() const noexcept { return robot_; }
  [[nodiscard]] SonarMask mask() const noexcept { return mask_; }

 private:
  [[nodiscard]] SonarRay ray_from(double cos_h, double sin_h, const Pose& pose, int sonar,
                                  int ray) const noexcept {
    const Vec2 a = axis_[static_cast<std::size_t>(sonar)];
    const Vec2 d = ray_dir_[static_cast<std::size_t>(sonar)][static_cast<std::size_t>(ray)];
    return {{pose.x_m + robot_.radius_m * (cos_h * a.x_m - sin_h * a.y_m),
             pose.y_m + robot_.radius_m * (sin_h * a.x_m + cos_h * a.y_m)},
            {cos_h * d.x_m - sin_h * d.y_m, sin_h * d.x_m + cos_h * d.y_m}};
  }

  // A beam's rays in the field frame go centre ray first: the sector table's beam cast tries
  // them in this order, and the centre ray, most often the nearest, then bounds the side rays.
  // Slot i holds ray kBeamOrder[i] (the index ray() and the noise key use).
  static constexpr std::array<int, kBeamRayCount> kBeamOrder = {1, 0, 2};
  using BeamDirs = std::array<Vec2, kBeamRayCount>;      // unit directions, in kBeamOrder
  using BeamAngles = std::array<double, kBeamRayCount>;  // the directions' angles [rad]

  RobotParams robot_;
  SonarMask mask_;
  std::array<Vec2, kSonarCount> axis_;                                  // (cos, sin) of each bearing
  std::array<std::array<Vec2, kBeamRayCount>, kSonarCount> ray_dir_;    // (cos, sin) of bearing + offset
  std::array<std::array<double, kBeamRayCount>, kSonarCount> ray_angle_;  // bearing + offset [rad]

  // The readings at the pose: per sonar in the mask, nearest(origin, dirs, angles_rad, sonar)
  // gives the nearest echo of its beam [m], which is clamped to [sonar_min_m, sonar_max_m].
  template <class Nearest>
  SonarReadings sweep(const Pose& pose, Nearest&& nearest) const noexcept;
  // A beam's nearest echo cast ray by ray, cast(origin, dir, angle_rad) giving each ray's hit
  // [m], with the noise added to every echo.
  template <class Cast>
  static double nearest_echo(Vec2 origin, const BeamDirs& dirs, const BeamAngles& angles_rad, int sonar,
                             const SonarNoise& noise, std::uint64_t step, Cast&& cast) noexcept;
};

}  // namespace psfc::eval
