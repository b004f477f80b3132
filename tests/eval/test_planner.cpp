// The planner (planner.hpp) against what geometry says: straight-line lengths on open floor, the
// shortest way round a wall end (tangents and arc), gaps just narrower and just wider than the
// inflated body, legs that add up, the body's clearance along the path by brute force, and the
// fifteen hand fields.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "psfc/eval/noise.hpp"
#include "psfc/eval/planner.hpp"
#include "rollout_helpers.hpp"
#include "test_fields.hpp"

using namespace psfc::eval;

namespace {

Field open_floor(Vec2 start, std::vector<Vec2> targets, double w = 10.0, double h = 10.0) {
  Field f;
  f.name = "open";
  f.width_m = w;
  f.height_m = h;
  f.start = {start.x_m, start.y_m, 0.0};
  f.targets = std::move(targets);
  return f;
}

double distance(Vec2 a, Vec2 b) { return std::sqrt((a.x_m - b.x_m) * (a.x_m - b.x_m) + (a.y_m - b.y_m) * (a.y_m - b.y_m)); }

// The least distance from any point of the planned paths (sampled every millimetre) to any
// segment of the field, by brute force over every segment.
double least_clearance_along(const Field& field, const PlanResult& plan) {
  const std::vector<Segment> segments = field_segments(field);
  double least = kNoHit;
  for (const auto& path : plan.leg_paths) {
    for (std::size_t i = 1; i < path.size(); ++i) {
      const int samples = static_cast<int>(std::ceil(distance(path[i - 1], path[i]) / 0.001)) + 1;
      for (int k = 0; k <= samples; ++k) {
        const double t = static_cast<double>(k) / samples;
        const Vec2 p{path[i - 1].x_m + t * (path[i].x_m - path[i - 1].x_m), path[i - 1].y_m + t * (path[i].y_m - path[i - 1].y_m)};
        for (const Segment& s : segments) least = std::min(least, point_segment_distance(p, s));
      }
    }
  }
  return least;
}

// The shortest way from a to b round a disc of radius r about c (a and b outside it, the chord
// a–b passing through it): both tangents and the arc between their points of contact.
double way_round_disc(Vec2 a, Vec2 b, Vec2 c, double r) {
  const double da = distance(a, c), db = distance(b, c);
  const double angle_acb = std::acos(((a.x_m - c.x_m) * (b.x_m - c.x_m) + (a.y_m - c.y_m) * (b.y_m - c.y_m)) / (da * db));
  const double arc = 2.0 * std::numbers::pi - angle_acb - std::acos(r / da) - std::acos(r / db);
  return std::sqrt(da * da - r * r) + std::sqrt(db * db - r * r) + r * arc;
}

// A wall across the field at x = 5 with a gap of `gap_m` centred on y = 5.
Field wall_with_gap(double gap_m) {
  Field f = open_floor({2.0, 5.0}, {{8.0, 5.0}});
  f.walls = {{{5.0, 0.0}, {5.0, 5.0 - gap_m / 2.0}}, {{5.0, 5.0 + gap_m / 2.0}, {5.0, 10.0}}};
  return f;
}

}  // namespace

TEST_CASE("planner: on open floor every leg is the straight line, to the last bit of its length", "[planner]") {
  test::Rng rng(11);
  for (int k = 0; k < 50; ++k) {
    const Vec2 a{rng.uniform(0.5, 9.5), rng.uniform(0.5, 9.5)}, b{rng.uniform(0.5, 9.5), rng.uniform(0.5, 9.5)};
    const PlanResult plan = plan_route(open_floor(a, {b}));
    INFO("from (" << a.x_m << ", " << a.y_m << ") to (" << b.x_m << ", " << b.y_m << ")");
    REQUIRE(plan.solvable);
    CHECK(plan.failed_leg == -1);
    REQUIRE(plan.leg_length_m.size() == 1);
    // Within the grid's discretisation; in fact one segment, so exact up to rounding.
    CHECK(plan.leg_length_m[0] == Approx(distance(a, b)).margin(1e-9));
    CHECK(plan.total_length_m == plan.leg_length_m[0]);
  }
}

TEST_CASE("planner: the legs of several targets follow each other and add up", "[planner]") {
  PlannerOptions options;
  options.keep_paths = true;
  const PlanResult plan = plan_route(open_floor({1.0, 1.0}, {{9.0, 1.0}, {9.0, 9.0}, {1.0, 9.0}, {5.0, 5.0}}), options);
  REQUIRE(plan.solvable);
  REQUIRE(plan.leg_length_m.size() == 4);
  const double expected[4] = {8.0, 8.0, 8.0, std::sqrt(32.0)};
  for (int i = 0; i < 4; ++i) CHECK(plan.leg_length_m[static_cast<std::size_t>(i)] == Approx(expected[i]).margin(1e-9));
  CHECK(plan.total_length_m == Approx(24.0 + std::sqrt(32.0)).margin(1e-9));
  CHECK(plan.longest_leg_m() == plan.leg_length_m[0]);
  // Each leg starts where the one before ended: on its target.
  REQUIRE(plan.leg_paths.size() == 4);
  CHECK(plan.leg_paths[1].front().x_m == 9.0);
  CHECK(plan.leg_paths[1].front().y_m == 1.0);
  CHECK(plan.leg_paths[3].back().x_m == 5.0);
}

TEST_CASE("planner: a field walled in two is not solvable, and the failing leg is named", "[planner]") {
  Field f = open_floor({2.0, 5.0}, {{3.0, 3.0}, {8.0, 5.0}, {2.0, 2.0}});
  f.walls = {{{5.0, 0.0}, {5.0, 10.0}}};
  const PlanResult plan = plan_route(f);
  CHECK_FALSE(plan.solvable);
  CHECK(plan.failed_leg == 1);
  CHECK_FALSE(plan.start_blocked);
  REQUIRE(plan.leg_length_m.size() == 1);  // the first leg, planned; nothing after the failure
  CHECK(plan.leg_length_m[0] == Approx(std::sqrt(5.0)).margin(1e-9));
  // A closed box round the target: the same.
  Field boxed = open_floor({1.0, 1.0}, {{5.0, 5.0}});
  boxed.obstacles = {};
  boxed.walls = {{{4.0, 4.0}, {6.0, 4.0}}, {{6.0, 4.0}, {6.0, 6.0}}, {{6.0, 6.0}, {4.0, 6.0}}, {{4.0, 6.0}, {4.0, 4.0}}};
  CHECK_FALSE(plan_route(boxed).solvable);
}

TEST_CASE("planner: a gap narrower than the inflated body is refused, a wider one passes straight through", "[planner]") {
  const PlanResult probe = plan_route(wall_with_gap(1.0));
  const double inflated_diameter_m = 2.0 * probe.inflation_m;  // 0.5 m: body 0.4 m plus 0.05 m each side
  CHECK(inflated_diameter_m == Approx(0.5));
  // Narrower than 2R: every point of the gap is within R of a wall end, so no cell in it is free.
  for (const double gap : {0.30, 0.45, 0.49, 0.50}) {
    INFO("gap " << gap);
    CHECK_FALSE(plan_route(wall_with_gap(gap)).solvable);
  }
  // Wider than 2R plus two cells: passes, on the straight line through the gap's middle.
  for (const double gap : {0.62, 0.65, 0.8, 1.0, 2.0}) {
    INFO("gap " << gap);
    const PlanResult plan = plan_route(wall_with_gap(gap));
    REQUIRE(plan.solvable);
    CHECK(plan.leg_length_m[0] == Approx(6.0).margin(1e-9));
  }
}

TEST_CASE("planner: round a wall end the length is within 1.5 % of the tangents-and-arc optimum, never below it", "[planner]") {
  PlannerOptions options;
  options.keep_paths = true;
  for (const double wall_top : {4.0, 6.0, 8.5}) {
    Field f = open_floor({2.0, 2.0}, {{8.0, 2.0}});
    f.walls = {{{5.0, 0.0}, {5.0, wall_top}}};
    const PlanResult plan = plan_route(f, options);
    INFO("wall up to y = " << wall_top);
    REQUIRE(plan.solvable);
    // Every point of the path keeps more than R − h from every segment (h = cell·√2/2), so its
    // length is at least the shortest way round a disc of that radius about the wall's end.
    const double h = plan.cell_m * std::sqrt(2.0) / 2.0;
    const double lower = way_round_disc({2.0, 2.0}, {8.0, 2.0}, {5.0, wall_top}, plan.inflation_m - h);
    const double optimum = way_round_disc({2.0, 2.0}, {8.0, 2.0}, {5.0, wall_top}, plan.inflation_m);
    CHECK(plan.leg_length_m[0] >= lower);
    CHECK(plan.leg_length_m[0] <= 1.015 * optimum);
    CHECK(least_clearance_along(f, plan) > plan.inflation_m - h - 1e-9);
  }
}

TEST_CASE("planner: round a box (field11's second leg) within 1 % of the tangents, arcs and side, never below", "[planner]") {
  // From (8, 2) to (8, 8) past the 1 m box [7.5, 8.5] x [4.5, 5.5] straddling the line: the
  // shortest way keeps r from the box, touching the circles about two corners of one side.
  auto optimum = [](double r) {
    const double dx = 0.5, dy = 2.5, d = std::sqrt(dx * dx + dy * dy);
    const double gamma = std::atan2(dy, dx);
    return 2.0 * (std::sqrt(d * d - r * r) + r * (std::numbers::pi / 2.0 - gamma + std::asin(r / d))) + 1.0;
  };
  Field f = open_floor({8.0, 2.0}, {{8.0, 8.0}});
  f.obstacles = {{{7.5, 4.5}, {8.5, 4.5}, {8.5, 5.5}, {7.5, 5.5}}};
  const PlanResult plan = plan_route(f);
  REQUIRE(plan.solvable);
  const double h = plan.cell_m * std::sqrt(2.0) / 2.0;
  CHECK(plan.leg_length_m[0] >= optimum(plan.inflation_m - h));
  CHECK(plan.leg_length_m[0] <= 1.01 * optimum(plan.inflation_m));
}

TEST_CASE("planner: the body never touches a segment along planned paths (brute force) in cluttered fields", "[planner]") {
  PlannerOptions options;
  options.keep_paths = true;
  test::Rng rng(5);
  int solved = 0;
  for (int k = 0; k < 12; ++k) {
    Field f = open_floor({0.7, 0.7}, {{9.3, 9.3}, {0.7, 9.3}});
    for (int b = 0; b < 12; ++b) {
      const double x = rng.uniform(1.5, 8.0), y = rng.uniform(1.5, 8.0), w = rng.uniform(0.2, 1.5), h = rng.uniform(0.2, 1.5);
      f.obstacles.push_back({{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}});
    }
    for (int b = 0; b < 4; ++b) {
      const double x = rng.uniform(1.5, 8.5), y = rng.uniform(1.5, 8.5), l = rng.uniform(0.5, 3.0);
      f.walls.push_back(b % 2 ? Segment{{x, y}, {std::min(9.9, x + l), y}} : Segment{{x, y}, {x, std::min(9.9, y + l)}});
    }
    const PlanResult plan = plan_route(f, options);
    if (!plan.solvable) continue;
    ++solved;
    // Above the body radius by the margin less half a cell diagonal (0.05 − 0.035 m).
    CHECK(least_clearance_along(f, plan) > options.robot_radius_m + 0.014);
    for (std::size_t leg = 0; leg < plan.leg_paths.size(); ++leg) {
      CHECK(plan.leg_length_m[leg] >= distance(plan.leg_paths[leg].front(), plan.leg_paths[leg].back()) - 1e-12);
    }
  }
  CHECK(solved >= 6);
}

TEST_CASE("planner: all fifteen hand fields are solvable, each leg at least its straight line", "[planner][fields]") {
  for (const auto& path : test::shipped_field_paths()) {
    const Field field = load_field(path);
    INFO(field.name);
    const PlanResult plan = plan_route(field);
    CHECK(plan.solvable);
    REQUIRE(plan.leg_length_m.size() == field.targets.size());
    Vec2 from{field.start.x_m, field.start.y_m};
    for (std::size_t i = 0; i < field.targets.size(); ++i) {
      CHECK(plan.leg_length_m[i] >= distance(from, field.targets[i]) - 1e-9);
      from = field.targets[i];
    }
  }
  // field01 is open floor: its one leg is the straight line.
  const Field field01 = load_field(test::shipped_field_paths().front());
  CHECK(plan_route(field01).leg_length_m[0] == Approx(distance({1.5, 1.5}, {7.5, 7.0})).margin(1e-9));
}

TEST_CASE("planner: a 1 km field plans on a coarser grid within the cell cap", "[planner]") {
  const PlanResult plan = plan_route(open_floor({1.0, 1.0}, {{999.0, 998.0}}, 1000.0, 1000.0));
  REQUIRE(plan.solvable);
  CHECK(plan.cell_m > 0.05);
  CHECK(std::ceil(1000.0 / plan.cell_m) * std::ceil(1000.0 / plan.cell_m) <= static_cast<double>(kMaxPlannerCells));
  // The margin grows with the cell so the body still cannot touch: at least half a diagonal.
  CHECK(plan.inflation_m >= 0.20 + plan.cell_m * std::sqrt(2.0) / 2.0);
  CHECK(plan.leg_length_m[0] == Approx(distance({1.0, 1.0}, {999.0, 998.0})).margin(1e-6));
}

TEST_CASE("planner: the same field gives the same bits, and options out of range are refused", "[planner]") {
  const Field f = load_field(test::shipped_field_paths()[9]);  // the U-shaped trap
  PlannerOptions options;
  options.keep_paths = true;
  const PlanResult a = plan_route(f, options), b = plan_route(f, options);
  CHECK(a.leg_length_m == b.leg_length_m);
  REQUIRE(a.leg_paths.size() == b.leg_paths.size());
  for (std::size_t i = 0; i < a.leg_paths[0].size(); ++i) {
    CHECK(a.leg_paths[0][i].x_m == b.leg_paths[0][i].x_m);
    CHECK(a.leg_paths[0][i].y_m == b.leg_paths[0][i].y_m);
  }
  for (auto bad : {&PlannerOptions::cell_m, &PlannerOptions::robot_radius_m, &PlannerOptions::target_radius_m}) {
    PlannerOptions o;
    o.*bad = 0.0;
    CHECK_THROWS_AS(plan_route(f, o), std::invalid_argument);
  }
  PlannerOptions negative;
  negative.margin_m = -0.01;
  CHECK_THROWS_AS(plan_route(f, negative), std::invalid_argument);
}

TEST_CASE("planner: the time limit rule: 20 s plus three times the leg at full speed, whole seconds up", "[planner]") {
  CHECK(time_limit_for_leg_s(0.0) == 20.0);
  CHECK(time_limit_for_leg_s(8.0) == 68.0);             // 20 + 3 · 16
  CHECK(time_limit_for_leg_s(8.01) == 69.0);            // 68.06 rounded up
  CHECK(time_limit_for_leg_s(8.0, 0.25) == 116.0);      // half the speed, twice the driving time
  CHECK_THROWS_AS(time_limit_for_leg_s(1.0, 0.0), std::invalid_argument);
}
