#include "psfc/cdb/context.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace psfc::cdb {

double wrap_angle_rad(double angle_rad) noexcept {
  // remainder() is exact and lands in [-pi, pi]; -pi is moved to +pi so the range is (-pi, pi].
  constexpr double pi = std::numbers::pi;
  if (angle_rad > -pi && angle_rad <= pi) return angle_rad;  // the common case, exact
  double r = std::remainder(angle_rad, 2.0 * pi);
  if (r <= -pi) r += 2.0 * pi;
  return r;
}

ContextInputs context_inputs(const Percept& p) noexcept {
  const auto& s = p.sonar_m;
  ContextInputs x{};
  x.d_front_m = std::min({s[14], s[15], s[0], s[1], s[2]});
  x.d_left_m = std::min({s[3], s[4], s[5]});
  x.d_right_m = std::min({s[11], s[12], s[13]});
  const double dx = p.target_x_m - p.x_m;
  const double dy = p.target_y_m - p.y_m;
  // sqrt, not hypot: field coordinates cannot overflow, and sqrt is several times faster.
  x.d_goal_m = std::sqrt(dx * dx + dy * dy);
  // At the target itself the bearing is undefined; atan2(0, 0) = 0 reads as "aligned".
  x.delta_goal_rad = wrap_angle_rad(std::atan2(dy, dx) - p.heading_rad);
  return x;
}

}  // namespace psfc::cdb
