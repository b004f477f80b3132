#include "psfc/eval/kinematics.hpp"

#include <cmath>
#include <numbers>

namespace psfc::eval {

double wrap_angle(double angle_rad) noexcept {
  const double wrapped = std::remainder(angle_rad, 2.0 * std::numbers::pi);  // [−π, π]
  return wrapped <= -std::numbers::pi ? wrapped + 2.0 * std::numbers::pi : wrapped;
}

Velocity clamp_velocity(Velocity command, const RobotParams& robot) noexcept {
  auto clamp = [](double value, double lo, double hi) {
    if (std::isnan(value)) value = 0.0;
    return value < lo ? lo : (value > hi ? hi : value);
  };
  return {clamp(command.v_mps, robot.v_min_mps, robot.v_max_mps),
          clamp(command.omega_radps, -robot.omega_max_radps, robot.omega_max_radps)};
}

Pose integrate_step(const Pose& pose, Velocity command, const RobotParams& robot) noexcept {
  const Velocity c = clamp_velocity(command, robot);
  const double theta = pose.heading_rad;
  Pose next = pose;
  if (std::fabs(c.omega_radps) < kStraightOmegaRadps) {
    next.x_m += c.v_mps * robot.dt_s * std::cos(theta);
    next.y_m += c.v_mps * robot.dt_s * std::sin(theta);
    next.heading_rad = wrap_angle(theta + c.omega_radps * robot.dt_s);
    return next;
  }
  // SPEC §2: exact integration along the arc of radius v/ω.
  const double theta_end = theta + c.omega_radps * robot.dt_s;
  const double radius_m = c.v_mps / c.omega_radps;
  next.x_m += radius_m * (std::sin(theta_end) - std::sin(theta));
  next.y_m -= radius_m * (std::cos(theta_end) - std::cos(theta));
  next.heading_rad = wrap_angle(theta_end);
  return next;
}

}  // namespace psfc::eval
