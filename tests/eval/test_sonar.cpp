// Sonar ring readings on hand-made geometry against closed forms (SPEC §2: sonars on the body
// surface, 3-ray 15° beam, nearest echo, range 0.10..5.0 m from the surface).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "psfc/eval/field_geometry.hpp"
#include "psfc/eval/sonar.hpp"
#include "test_fields.hpp"

using namespace psfc::eval;
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;

TEST_CASE("sonar: a wall straight ahead reads its distance from the body surface", "[sonar]") {
  const std::vector<Segment> walls = {{{6.5, 0.0}, {6.5, 10.0}}};
  const FieldGeometry field = make_field_geometry(10.0, 10.0, walls);
  const SonarRing ring;
  const SonarReadings r = ring.read(field.grid, {5.0, 5.0, 0.0});
  CHECK(r[0] == Approx(1.3).epsilon(1e-14));  // 6.5 − 5.0 − 0.2
  // Sonar 4 (90°) looks at the top outer wall: 5 m from the centre, 4.8 from the surface; the
  // side rays at ±7.5° are longer.
  CHECK(r[4] == Approx(4.8).epsilon(1e-14));
  // Sonar 12 (−90°) at the bottom wall, same distance.
  CHECK(r[12] == Approx(4.8).epsilon(1e-14));
}

TEST_CASE("sonar: a wall at an angle reads the nearest of the three rays (closed form)", "[sonar]") {
  const std::vector<Segment> walls = {{{6.5, 0.0}, {6.5, 10.0}}};
  const FieldGeometry field = make_field_geometry(10.0, 10.0, walls);
  const SonarRing ring;
  const double heading = 20.0 * deg;
  const SonarReadings r = ring.read(field.grid, {5.0, 5.0, heading});
  // A sonar with axis at angle α to the wall's normal (+x) sits at x = 5 + 0.2 cos α; its rays at
  // α − 7.5°, α, α + 7.5° hit x = 6.5 at (1.5 − 0.2 cos α) / cos(ray angle). The nearest ray is
  // the one closest to the normal.
  auto expected = [](double axis, double nearest_ray) {
    return (1.5 - 0.2 * std::cos(axis)) / std::cos(nearest_ray);
  };
  CHECK(r[0] == Approx(expected(20.0 * deg, 12.5 * deg)).epsilon(1e-13));
  CHECK(r[1] == Approx(expected(42.5 * deg, 35.0 * deg)).epsilon(1e-13));
  CHECK(r[15] == Approx(expected(-2.5 * deg, -2.5 * deg)).epsilon(1e-13));
  CHECK(r[14] == Approx(expected(-25.0 * deg, -17.5 * deg)).epsilon(1e-13));
}

TEST_CASE("sonar: an inside corner is read by the side rays - a convex corner by its tip", "[sonar]") {
  SECTION("inside corner at (6, 6), robot at (5, 5) facing it") {
    const std::vector<Segment> walls = {{{6.0, 0.0}, {6.0, 6.0}}, {{0.0, 6.0}, {6.0, 6.0}}};
    const FieldGeometry field = make_field_geometry(10.0, 10.0, walls);
    const SonarReadings r = SonarRing{}.read(field.grid, {5.0, 5.0, 45.0 * deg});
    // The central ray reaches the corner at √2 − 0.2; the ±7.5° rays hit the walls first.
    const double side = (1.0 - 0.2 * std::sin(45.0 * deg)) / std::sin(52.5 * deg);
    CHECK(side < std::sqrt(2.0) - 0.2);
    CHECK(r[0] == Approx(side).epsilon(1e-13));
  }
  SECTION("convex corner: a diamond's vertex straight ahead") {
    const std::vector<std::vector<Vec2>> obstacles = {{{7.0, 5.0}, {8.0, 6.0}, {9.0, 5.0}, {8.0, 4.0}}};
    const FieldGeometry field = make_field_geometry(10.0, 10.0, {}, obstacles);
    const SonarReadings r = SonarRing{}.read(field.grid, {5.0, 5.0, 0.0});
    CHECK(r[0] == Approx(1.8).epsilon(1e-14));  // the tip, exactly at two edges' shared endpoint
  }
}

TEST_CASE("sonar: nothing in range reads 5.0 - a wall closer than 0.10 reads 0.10", "[sonar]") {
  const FieldGeometry big = make_field_geometry(20.0, 20.0, {});
  const SonarReadings far = SonarRing{}.read(big.grid, {10.0, 10.0, 0.3});
  for (int k = 0; k < kSonarCount; ++k) CHECK(far[static_cast<std::size_t>(k)] == 5.0);
  // Exactly at range: the wall 5.2 m from the centre reads 5.0 (a hit at the maximum).
  const std::vector<Segment> at_range = {{{15.2, 0.0}, {15.2, 20.0}}};
  CHECK(SonarRing{}.read(make_field_geometry(20.0, 20.0, at_range).grid, {10.0, 10.0, 0.0})[0] ==
        Approx(5.0).epsilon(1e-15));

  const std::vector<Segment> close = {{{5.25, 0.0}, {5.25, 10.0}}};  // 0.05 m from the surface
  const FieldGeometry near_field = make_field_geometry(10.0, 10.0, close);
  const SonarReadings near = SonarRing{}.read(near_field.grid, {5.0, 5.0, 0.0});
  CHECK(near[0] == 0.10);
  CHECK(near[15] == 0.10);  // the −22.5° sonar's rays reach the wall within 0.10 too
}

TEST_CASE("sonar: the mask skips sonars - which read sonar_max_m", "[sonar]") {
  const FieldGeometry field = make_field_geometry(3.0, 3.0, {});
  const Pose pose{1.5, 1.5, 0.0};
  const SonarReadings controller = SonarRing{}.read(field.grid, pose);
  const SonarReadings all = SonarRing{RobotParams{}, kAllSonars}.read(field.grid, pose);
  for (int k = 0; k < kSonarCount; ++k) {
    const bool read = k <= 5 || k >= 11;
    CHECK(all[static_cast<std::size_t>(k)] < 2.0);  // in a 3 m box every beam echoes within 1.5·√2 − 0.2 m
    if (read) {
      CHECK(controller[static_cast<std::size_t>(k)] == all[static_cast<std::size_t>(k)]);
    } else {
      CHECK(controller[static_cast<std::size_t>(k)] == 5.0);
    }
  }
  CHECK(all[8] == Approx(1.3).epsilon(1e-14));  // straight back
}

TEST_CASE("sonar: readings equal a brute-force sweep bit for bit on random poses", "[sonar]") {
  test::Rng rng(99);
  const FieldGeometry field = make_field_geometry(10.0, 10.0, test::office_walls(rng, 46));
  const RobotParams robot;
  const SonarRing ring(robot, kAllSonars);
  for (int i = 0; i < 2000; ++i) {
    const Pose pose{rng.uniform(0.2, 9.8), rng.uniform(0.2, 9.8), rng.uniform(-pi, pi)};
    const SonarReadings got = ring.read(field.grid, pose);
    for (int k = 0; k < kSonarCount; ++k) {
      double nearest = kNoHit;
      for (int j = 0; j < kBeamRayCount; ++j) {
        const SonarRay ray = ring.ray(pose, k, j);
        nearest = std::fmin(nearest, ray_cast_brute_force(field.segments, ray.origin, ray.dir, 5.0).t_m);
      }
      const double expected = std::fmax(0.10, std::fmin(5.0, nearest));
      REQUIRE(got[static_cast<std::size_t>(k)] == expected);
    }
  }
}

TEST_CASE("sonar: the ray geometry is the SPEC §2 ring", "[sonar]") {
  const SonarRing ring;
  const Pose pose{1.0, 2.0, 30.0 * deg};
  for (int k = 0; k < kSonarCount; ++k) {
    const double bearing = pose.heading_rad + k * 22.5 * deg;
    for (int j = 0; j < kBeamRayCount; ++j) {
      // The reference angle itself carries ~1e-15 rad of rounding, hence the 1e-14 margins.
      const SonarRay ray = ring.ray(pose, k, j);
      CHECK(ray.origin.x_m == Approx(1.0 + 0.2 * std::cos(bearing)).margin(1e-14));
      CHECK(ray.origin.y_m == Approx(2.0 + 0.2 * std::sin(bearing)).margin(1e-14));
      const double angle = bearing + (j - 1) * 7.5 * deg;
      CHECK(ray.dir.x_m == Approx(std::cos(angle)).margin(1e-14));
      CHECK(ray.dir.y_m == Approx(std::sin(angle)).margin(1e-14));
    }
  }
}

TEST_CASE("sonar noise: zero std is exact - otherwise keyed - reproducible and unbiased", "[sonar][noise]") {
  const std::vector<Segment> walls = {{{6.5, 0.0}, {6.5, 10.0}}};
  const FieldGeometry field = make_field_geometry(10.0, 10.0, walls);
  const SonarRing ring;
  const Pose pose{5.0, 5.0, 0.0};
  const SonarReadings exact = ring.read(field.grid, pose);
  SonarNoise off;
  off.seed = 123;  // a seed alone changes nothing
  CHECK(ring.read(field.grid, pose, off, 17) == exact);

  SonarNoise noise;
  noise.std_m = 0.02;
  noise.seed = 5;
  noise.field_index = 2;
  noise.rollout_index = 9;
  // Order-independent: step 3 read after step 8 equals step 3 read first.
  const SonarReadings s3 = ring.read(field.grid, pose, noise, 3);
  const SonarReadings s8 = ring.read(field.grid, pose, noise, 8);
  CHECK(ring.read(field.grid, pose, noise, 3) == s3);
  CHECK(s3 != s8);
  CHECK(s3[0] != exact[0]);
  SonarNoise other_rollout = noise;
  other_rollout.rollout_index = 10;
  CHECK(ring.read(field.grid, pose, other_rollout, 3) != s3);

  // With a zero-width cone the three rays coincide, so sonar 0 reads 1.3 + σ·min(z1, z2, z3) for
  // three independent standard normals: E[min] = −3/(2√π) = −0.846284, sd(min) = 0.747966.
  RobotParams pencil;
  pencil.beam_cone_rad = 0.0;
  const SonarRing pencil_ring(pencil);
  const int n = 20000;
  double sum = 0.0, sum_sq = 0.0;
  for (int step = 0; step < n; ++step) {
    const double d = pencil_ring.read(field.grid, pose, noise, static_cast<std::uint64_t>(step))[0] - 1.3;
    sum += d;
    sum_sq += d * d;
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum_sq / n - mean * mean);
  // Standard errors at n = 2e4: mean 1.1e-4 m, sd ~0.8e-4 m.
  CHECK(mean == Approx(-0.846284 * 0.02).margin(5e-4));
  CHECK(sd == Approx(0.747966 * 0.02).margin(4e-4));
  // A noiseless-range wall far out of reach stays "no echo" under noise.
  const FieldGeometry big = make_field_geometry(20.0, 20.0, {});
  CHECK(ring.read(big.grid, {10.0, 10.0, 0.0}, noise, 1)[0] == 5.0);
}
