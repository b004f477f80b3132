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

template <class Nearest>
SonarReadings SonarRing::sweep(const Pose& pose, Nearest&& nearest) const noexcept {
  SonarReadings readings;
  readings.fill(robot_.sonar_max_m);
  const double cos_h = std::cos(pose.heading_rad);
  const double sin_h = std::sin(pose.heading_rad);
  for (int k = 0; k < kSonarCount; ++k) {
    if (((mask_ >> k) & 1u) == 0) continue;
    // Three arguments, not one struct: GCC keeps them out of memory, a struct passed by
    // reference cost 3-4 % of the noise-free sweep.
    Vec2 origin;
    BeamDirs dirs;
    BeamAngles angles_rad;
    for (std::size_t i = 0; i < kBeamRayCount; ++i) {
      const int j = kBeamOrder[i];
      const SonarRay r = ray_from(cos_h, sin_h, pose, k, j);
      origin = r.origin;  // the same for every ray of the sonar
      dirs[i] = r.dir;
      angles_rad[i] = pose.heading_rad + ray_angle_[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)];
    }
    const double nearest_m = nearest(origin, dirs, angles_rad, k);
    // Clamp to [min, max] (SPEC §2); a beam without echo reads max.
    const double clamped = nearest_m < robot_.sonar_max_m ? nearest_m : robot_.sonar_max_m;
    readings[static_cast<std::size_t>(k)] = clamped > robot_.sonar_min_m ? clamped : robot_.sonar_min_m;
  }
  return readings;
}

template <class Cast>
double SonarRing::nearest_echo(Vec2 origin, const BeamDirs& dirs, const BeamAngles& angles_rad, int sonar,
                               const SonarNoise& noise, std::uint64_t step, Cast&& cast) noexcept {
  // The min does not depend on the order of the rays: no t is NaN or -0 (the noise is finite).
  double nearest_m = kNoHit;
  for (std::size_t i = 0; i < kBeamRayCount; ++i) {
    double t = cast(origin, dirs[i], angles_rad[i]);
    if (noise.std_m != 0.0 && t != kNoHit) {
      const NoiseKey key{noise.seed, noise.field_index, noise.rollout_index, step,
                         static_cast<std::uint32_t>(sonar), static_cast<std::uint32_t>(kBeamOrder[i])};
      t += noise.std_m * standard_normal(key);
    }
    nearest_m = nearest_m < t ? nearest_m : t;
  }
  return nearest_m;
}

SonarReadings SonarRing::read(const FieldGeometry& field, const Pose& pose, const SonarNoise& noise,
                              std::uint64_t step) const noexcept {
  if (noise.std_m != 0.0) {  // every echo needs its own noise: ray by ray
    return sweep(pose, [&](Vec2 origin, const BeamDirs& dirs, const BeamAngles& angles_rad, int sonar) {
      return nearest_echo(origin, dirs, angles_rad, sonar, noise, step, [&](Vec2 o, Vec2 dir, double angle_rad) {
        return field.sonar_table.cast(field.grid, o, dir, angle_rad, robot_.sonar_max_m).t_m;
      });
    });
  }
  // Noise-free: the beam's reading is the min of its rays, so cast them together (a ray stops
  // once it cannot beat the beam's best); the min is the same bits as ray by ray.
  return sweep(pose, [&](Vec2 origin, const BeamDirs& dirs, const BeamAngles& angles_rad, int) {
    return field.sonar_table.cast_beam(field.grid, origin, dirs, angles_rad, robot_.sonar_max_m);
  });
}

SonarReadings SonarRing::read(const RaycastGrid& grid, const Pose& pose, const SonarNoise& noise,
                              std::uint64_t step) const noexcept {
  return sweep(pose, [&](Vec2 origin, const BeamDirs& dirs, const BeamAngles& angles_rad, int sonar) {
    return nearest_echo(origin, dirs, angles_rad, sonar, noise, step,
                        [&](Vec2 o, Vec2 dir, double) { return grid.cast(o, dir, robot_.sonar_max_m).t_m; });
  });
}

}  // namespace psfc::eval
