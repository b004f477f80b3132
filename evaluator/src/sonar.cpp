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
    }
  }
}

SonarReadings SonarRing::read(const RaycastGrid& grid, const Pose& pose, const SonarNoise& noise,
                              std::uint64_t step) const noexcept {
  SonarReadings readings;
  readings.fill(robot_.sonar_max_m);
  const double cos_h = std::cos(pose.heading_rad);
  const double sin_h = std::sin(pose.heading_rad);
  for (int k = 0; k < kSonarCount; ++k) {
    if (((mask_ >> k) & 1u) == 0) continue;
    double nearest_m = kNoHit;
    for (int j = 0; j < kBeamRayCount; ++j) {
      const SonarRay r = ray_from(cos_h, sin_h, pose, k, j);
      double t = grid.cast(r.origin, r.dir, robot_.sonar_max_m).t_m;
      if (noise.std_m != 0.0 && t != kNoHit) {
        const NoiseKey key{noise.seed, noise.field_index, noise.rollout_index, step,
                           static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(j)};
        t += noise.std_m * standard_normal(key);
      }
      nearest_m = std::fmin(nearest_m, t);
    }
    readings[static_cast<std::size_t>(k)] = std::fmax(robot_.sonar_min_m, std::fmin(robot_.sonar_max_m, nearest_m));
  }
  return readings;
}

}  // namespace psfc::eval
