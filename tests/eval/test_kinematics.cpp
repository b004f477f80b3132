// Unicycle integration against the closed form (SPEC §2).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>

#include "psfc/eval/kinematics.hpp"

using namespace psfc::eval;
constexpr double pi = std::numbers::pi;

namespace {
Pose drive(Pose pose, Velocity command, int steps, const RobotParams& robot = {}) {
  for (int i = 0; i < steps; ++i) pose = integrate_step(pose, command, robot);
  return pose;
}
}  // namespace

TEST_CASE("straight line: N steps of v·dt along the heading", "[kinematics]") {
  const double heading = 0.3;
  const Pose end = drive({1.0, 2.0, heading}, {0.4, 0.0}, 50);
  // 50 steps of 0.1 s at 0.4 m/s: 2 m.
  CHECK(end.x_m == Approx(1.0 + 2.0 * std::cos(heading)).epsilon(1e-13));
  CHECK(end.y_m == Approx(2.0 + 2.0 * std::sin(heading)).epsilon(1e-13));
  CHECK(end.heading_rad == heading);
  // Below the 1e-9 rad/s threshold the step is straight too.
  const Pose almost = integrate_step({0.0, 0.0, 0.0}, {0.5, 5e-10}, {});
  CHECK(almost.x_m == 0.05);
  CHECK(almost.y_m == 0.0);
}

TEST_CASE("arc: the robot stays on the circle of radius v/ω about the closed-form centre", "[kinematics]") {
  const RobotParams robot;
  const double v = 0.5, omega = 0.8, theta0 = -2.0;
  const Pose start{3.0, 4.0, theta0};
  const double radius = v / omega;  // 0.625 m
  const double cx = start.x_m - radius * std::sin(theta0);
  const double cy = start.y_m + radius * std::cos(theta0);
  for (const int n : {1, 7, 100, 1000}) {
    const Pose end = drive(start, {v, omega}, n);
    const double theta_n = theta0 + n * omega * robot.dt_s;
    CHECK(end.x_m == Approx(cx + radius * std::sin(theta_n)).margin(1e-11));
    CHECK(end.y_m == Approx(cy - radius * std::cos(theta_n)).margin(1e-11));
    CHECK(std::hypot(end.x_m - cx, end.y_m - cy) == Approx(radius).margin(1e-11));
    CHECK(end.heading_rad == Approx(std::remainder(theta_n, 2.0 * pi)).margin(1e-11));
    CHECK(end.heading_rad > -pi);
    CHECK(end.heading_rad <= pi);
  }
  // A clockwise arc: centre on the right.
  const Pose cw = drive({0.0, 0.0, 0.0}, {0.3, -0.6}, 1);
  const double r = 0.5, dtheta = -0.06;
  CHECK(cw.x_m == Approx(-r * std::sin(dtheta)).margin(1e-15));
  CHECK(cw.y_m == Approx(-r + r * std::cos(dtheta)).margin(1e-15));
}

TEST_CASE("turn on the spot: position unchanged - heading wraps", "[kinematics]") {
  const Pose start{2.0, 2.0, 3.0};
  const Pose end = drive(start, {0.0, 1.0}, 5);  // +0.5 rad: past π
  CHECK(end.x_m == 2.0);
  CHECK(end.y_m == 2.0);
  CHECK(end.heading_rad == Approx(3.5 - 2.0 * pi).margin(1e-14));
  const Pose full = drive({0.0, 0.0, 0.0}, {0.0, -1.0}, 63);  // −6.3 rad
  CHECK(full.heading_rad == Approx(-6.3 + 2.0 * pi).margin(1e-12));
}

TEST_CASE("commands are clamped to the SPEC §2 limits", "[kinematics]") {
  const RobotParams robot;
  CHECK(clamp_velocity({2.0, 0.0}, robot).v_mps == 0.5);
  CHECK(clamp_velocity({-1.0, 0.0}, robot).v_mps == 0.0);
  CHECK(clamp_velocity({0.2, 5.0}, robot).omega_radps == 1.0);
  CHECK(clamp_velocity({0.2, -5.0}, robot).omega_radps == -1.0);
  CHECK(clamp_velocity({0.2, 0.3}, robot).v_mps == 0.2);
  CHECK(clamp_velocity({0.2, 0.3}, robot).omega_radps == 0.3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(clamp_velocity({nan, nan}, robot).v_mps == 0.0);
  CHECK(clamp_velocity({nan, nan}, robot).omega_radps == 0.0);
  // Clamping happens inside the step: 10 m/s forward for one step moves 0.05 m, not 1 m.
  const Pose fast = integrate_step({0.0, 0.0, 0.0}, {10.0, 0.0}, robot);
  CHECK(fast.x_m == 0.05);
  const Pose spin = integrate_step({0.0, 0.0, 0.0}, {0.0, 100.0}, robot);
  CHECK(spin.heading_rad == Approx(0.1).epsilon(1e-15));
  // Other limits are honoured when configured.
  RobotParams slow;
  slow.v_max_mps = 0.1;
  CHECK(integrate_step({0.0, 0.0, 0.0}, {0.5, 0.0}, slow).x_m == Approx(0.01).epsilon(1e-15));
}

TEST_CASE("wrap_angle maps onto minus pi (excluded) to pi (included)", "[kinematics]") {
  CHECK(wrap_angle(0.0) == 0.0);
  CHECK(wrap_angle(pi) == pi);
  CHECK(wrap_angle(-pi) == pi);
  CHECK(wrap_angle(1.5 * pi) == Approx(-0.5 * pi).epsilon(1e-15));
  CHECK(wrap_angle(-1.5 * pi) == Approx(0.5 * pi).epsilon(1e-15));
  CHECK(wrap_angle(100.0) == Approx(100.0 - 32.0 * pi).epsilon(1e-13));
}
