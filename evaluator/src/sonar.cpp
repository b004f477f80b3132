#include "psfc/eval/sonar.hpp"

#include <cmath>

#include "psfc/eval/noise.hpp"

namespace psfc::eval {

SonarRing::SonarRing(const RobotParams& robot, SonarMask mask) : robot_(robot), mask_(mask) {
  for (int k = 0; k < kSonarCount; ++k) {
    const double bearing = k * robot.sonar_spacing_rad;
    axis_[static_cast<std::size_t>(k)] = {std::cos(bearing), std::sin(bearing)};
    for (int j = 0; j < kBeamRayCount; ++j) {
      const double offset = (j - (kBeamRayCount - 1) / 2) * (robot.beam_cone_rad / (kBeamRayCount - 1));
      ray_dir_[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] = {std::cos(bearing + offset),
                                                                            std::sin(bearing + offset)};
      ray_angle_[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] = bearing + offset;
    }
  }
}

template <class Cast>
SonarReadings SonarRing::sweep(const Pose& pose, const SonarNoise& noise, std::uint64_t step,
                               Cast&& cast) const noexcept {
  SonarReadings readings;
  readings.fill(robot_.sonar_max_m);
  const double cos_h = std::cos(pose.heading_rad);
  const double sin_h = std::sin(pose.heading_rad);
  for (int k = 0; k < kSonarCount; ++k) {
    if (((mask_ >> k) & 1u) == 0) continue;
    double nearest_m = kNoHit;
    for (int j = 0; j < kBeamRayCount; ++j) {
      const SonarRay r = ray_from(cos_h, sin_h, pose, k, j);
      double t = cast(r, pose.heading_rad + ray_angle_[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)]);
      if (noise.std_m != 0.0 && t != kNoHit) {
        const NoiseKey key{noise.seed, noise.field_index, noise.rollout_index, step,
                           static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(j)};
        t += noise.std_m * standard_normal(key);
      }
      nearest_m = nearest_m < t ? nearest_m : t;
    }
    // Clamp to [min, max] (SPEC §2); a beam without echo reads max.
    const double clamped = nearest_m < robot_.sonar_max_m ? nearest_m : robot_.sonar_max_m;
    readings[static_cast<std::size_t>(k)] = clamped > robot_.sonar_min_m ? clamped : robot_.sonar_min_m;
  }
  return readings;
}

SonarReadings SonarRing::read(const FieldGeometry& field, const Pose& pose, const SonarNoise& noise,
                              std::uint64_t step) const noexcept {
  if (noise.std_m != 0.0) {  // every echo needs its own noise: ray by ray
    return sweep(pose, noise, step, [&](const SonarRay& r, double angle_rad) {
      return field.sonar_table.cast(field.grid, r.origin, r.dir, angle_rad, robot_.sonar_max_m).t_m;
    });
  }
  // Noise-free: the beam's reading is the min of its rays, so cast them together (a ray stops
  // once it cannot beat the beam's best); the min is the same bits as ray by ray.
  SonarReadings readings;
  readings.fill(robot_.sonar_max_m);
  const double cos_h = std::cos(pose.heading_rad);
  const double sin_h = std::sin(pose.heading_rad);
  for (int k = 0; k < kSonarCount; ++k) {
    if (((mask_ >> k) & 1u) == 0) continue;
    std::array<Vec2, kBeamRayCount> dirs;
    std::array<double, kBeamRayCount> angles;
    Vec2 origin;
    // Centre ray first: it is most often the nearest, and then bounds the side rays.
    constexpr std::array<int, kBeamRayCount> order = {1, 0, 2};
    for (int i = 0; i < kBeamRayCount; ++i) {
      const int j = order[static_cast<std::size_t>(i)];
      const SonarRay r = ray_from(cos_h, sin_h, pose, k, j);
      origin = r.origin;
      dirs[static_cast<std::size_t>(i)] = r.dir;
      angles[static_cast<std::size_t>(i)] =
          pose.heading_rad + ray_angle_[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)];
    }
    const double nearest_m = field.sonar_table.cast_beam(field.grid, origin, dirs, angles, robot_.sonar_max_m);
    const double clamped = nearest_m < robot_.sonar_max_m ? nearest_m : robot_.sonar_max_m;
    readings[static_cast<std::size_t>(k)] = clamped > robot_.sonar_min_m ? clamped : robot_.sonar_min_m;
  }
  return readings;
}

SonarReadings SonarRing::read(const RaycastGrid& grid, const Pose& pose, const SonarNoise& noise,
                              std::uint64_t step) const noexcept {
  return sweep(pose, noise, step, [&](const SonarRay& r, double) {
    return grid.cast(r.origin, r.dir, robot_.sonar_max_m).t_m;
  });
}

}  // namespace psfc::eval
