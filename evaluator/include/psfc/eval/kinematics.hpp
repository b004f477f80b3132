// Unicycle kinematics with exact arc integration (SPEC §2).
#pragma once

#include "psfc/eval/robot.hpp"

namespace psfc::eval {

/// Robot pose in the field frame.
struct Pose {
  double x_m = 0.0;          ///< centre of the body disc, x [m]
  double y_m = 0.0;          ///< centre of the body disc, y [m]
  double heading_rad = 0.0;  ///< heading, CCW from +x, wrapped to (−π, π] [rad]
};

/// A velocity command (same meaning as psfc::cdb::Command).
struct Velocity {
  double v_mps = 0.0;        ///< linear speed along the heading [m/s]
  double omega_radps = 0.0;  ///< angular speed, CCW > 0 [rad/s]
};

/// Below this |ω| [rad/s] a step is integrated as a straight line (SPEC §2).
inline constexpr double kStraightOmegaRadps = 1e-9;

/// Angle wrapped to (−π, π] [rad]. Exact: std::remainder introduces no rounding.
[[nodiscard]] double wrap_angle(double angle_rad) noexcept;

/// The command clamped to the limits: v to [v_min, v_max], ω to [−ω_max, ω_max]. A NaN
/// component becomes 0 (a non-finite command must not poison the pose).
[[nodiscard]] Velocity clamp_velocity(Velocity command, const RobotParams& robot) noexcept;

/// One step of dt with the clamped command, integrated exactly along the arc (SPEC §2):
///   x += (v/ω)(sin(θ+ωdt) − sin θ),  y −= (v/ω)(cos(θ+ωdt) − cos θ),  θ += ω·dt (wrapped);
/// a straight step x += v·dt·cos θ, y += v·dt·sin θ when |ω| < 1e-9.
[[nodiscard]] Pose integrate_step(const Pose& pose, Velocity command, const RobotParams& robot) noexcept;

}  // namespace psfc::eval
