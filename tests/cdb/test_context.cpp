// SPEC §2 zones and bearing, §4.1 memberships, §4.2 bbc, §4.3 particle layout.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "psfc/cdb/cdb.hpp"
#include "random_percept.hpp"

using namespace psfc::cdb;
constexpr double pi = std::numbers::pi;

namespace {
Percept free_space() {
  Percept p{};
  p.sonar_m.fill(5.0);
  p.target_x_m = 3.0;
  return p;
}
double below(double x) { return std::nextafter(x, -1e300); }
double above(double x) { return std::nextafter(x, 1e300); }
}  // namespace

TEST_CASE("context inputs take the minimum of each SPEC zone", "[context]") {
  // Zones by bearing: front -45..45, left 67.5..112.5, right -67.5..-112.5 (sonar k at k*22.5 deg).
  const int front[] = {0, 1, 2, 14, 15};
  const int left[] = {3, 4, 5};
  const int right[] = {11, 12, 13};
  for (int k : front) {
    Percept p = free_space();
    p.sonar_m[k] = 0.7;
    const ContextInputs x = context_inputs(p);
    CHECK(x.d_front_m == 0.7);
    CHECK(x.d_left_m == 5.0);
    CHECK(x.d_right_m == 5.0);
  }
  for (int k : left) {
    Percept p = free_space();
    p.sonar_m[k] = 0.45;
    const ContextInputs x = context_inputs(p);
    CHECK(x.d_left_m == 0.45);
    CHECK(x.d_front_m == 5.0);
    CHECK(x.d_right_m == 5.0);
  }
  for (int k : right) {
    Percept p = free_space();
    p.sonar_m[k] = 0.35;
    const ContextInputs x = context_inputs(p);
    CHECK(x.d_right_m == 0.35);
    CHECK(x.d_front_m == 5.0);
    CHECK(x.d_left_m == 5.0);
  }
  for (int k = 6; k <= 10; ++k) {  // the rear: 135..225 deg, in no zone
    Percept p = free_space();
    p.sonar_m[k] = 0.15;
    const ContextInputs x = context_inputs(p);
    CHECK(x.d_front_m == 5.0);
    CHECK(x.d_left_m == 5.0);
    CHECK(x.d_right_m == 5.0);
  }
}

TEST_CASE("sonars_read lists bearings -112.5..112.5 deg", "[context]") {
  const auto read = sonars_read();
  for (int k = 0; k < kSonarCount; ++k) {
    const double bearing_deg = sonar_bearing_rad(k) * 180.0 / pi;
    CHECK(read[k] == (std::abs(bearing_deg) <= 112.5 + 1e-9));
  }
  CHECK(sonar_bearing_rad(4) == Approx(pi / 2));
  CHECK(sonar_bearing_rad(12) == Approx(-pi / 2));
}

TEST_CASE("the sonars outside sonars_read never change the command", "[context][controller]") {
  const Controller controller(sfcr());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> range(0.1, 5.0);
  for (int i = 0; i < 500; ++i) {
    const Percept p = psfc::test::random_percept(rng, [&](auto& g) { return range(g); }, {-3.0, 3.0, pi});
    Percept q = p;
    for (int k = 0; k < kSonarCount; ++k) {
      if (!sonars_read()[k]) q.sonar_m[k] = range(rng);
    }
    const Command a = controller.command(p);
    const Command b = controller.command(q);
    REQUIRE(a.v_mps == b.v_mps);
    REQUIRE(a.omega_radps == b.omega_radps);
  }
}

TEST_CASE("target distance and bearing wrapped to the half-open range -pi to pi", "[context]") {
  Percept p = free_space();
  p.x_m = 1.0;
  p.y_m = 2.0;
  p.heading_rad = 0.0;
  p.target_x_m = 4.0;
  p.target_y_m = 6.0;
  ContextInputs x = context_inputs(p);
  CHECK(x.d_goal_m == Approx(5.0).epsilon(1e-15));
  CHECK(x.delta_goal_rad == Approx(std::atan2(4.0, 3.0)));

  p.target_x_m = 0.0;  // straight behind: +pi, never -pi
  p.target_y_m = 2.0;
  x = context_inputs(p);
  CHECK(x.delta_goal_rad == pi);

  p.heading_rad = pi / 2;
  x = context_inputs(p);
  CHECK(x.delta_goal_rad == Approx(pi / 2));  // now at the robot's left
  p.target_x_m = 2.0;                         // and now at its right
  x = context_inputs(p);
  CHECK(x.delta_goal_rad == Approx(-pi / 2));

  p.heading_rad = 7.0 * pi + 0.25;  // many turns: same as pi + 0.25
  p.target_x_m = 2.0;
  p.target_y_m = 2.0;  // target along +x, bearing -(pi + 0.25) = pi - 0.25 after wrapping
  x = context_inputs(p);
  CHECK(x.delta_goal_rad == Approx(pi - 0.25));
  CHECK(x.delta_goal_rad <= pi);
  CHECK(x.delta_goal_rad > -pi);

  CHECK(wrap_angle_rad(-pi) == pi);
  CHECK(wrap_angle_rad(3 * pi) == pi);
  CHECK(wrap_angle_rad(-3 * pi / 2) == Approx(pi / 2));
  CHECK(wrap_angle_rad(0.5) == 0.5);
}

TEST_CASE("NEAR and ALIGNED follow Table I", "[memberships]") {
  const Memberships m;  // defaults are Table I
  CHECK(m.d_front == NearTerm{0.8, 1.2});
  CHECK(m.d_left == NearTerm{0.4, 0.8});
  CHECK(m.d_right == NearTerm{0.4, 0.8});
  CHECK(m.d_goal == NearTerm{0.8, 1.2});
  CHECK(m.aligned_c_rad == pi / 16);

  CHECK(near_membership(0.0, m.d_front) == 1.0);
  CHECK(near_membership(0.8, m.d_front) == 1.0);
  CHECK(near_membership(1.0, m.d_front) == Approx(0.5));
  CHECK(near_membership(1.1, m.d_front) == Approx(0.25));
  CHECK(near_membership(1.2, m.d_front) == 0.0);
  CHECK(near_membership(5.0, m.d_front) == 0.0);
  CHECK(near_membership(0.6, m.d_left) == Approx(0.5));

  CHECK(aligned_membership(0.0, m.aligned_c_rad) == 1.0);
  CHECK(aligned_membership(pi / 32, m.aligned_c_rad) == Approx(0.5));
  CHECK(aligned_membership(-pi / 32, m.aligned_c_rad) == Approx(0.5));
  CHECK(aligned_membership(pi / 16, m.aligned_c_rad) == 0.0);
  CHECK(aligned_membership(-pi, m.aligned_c_rad) == 0.0);
}

TEST_CASE("bbc from distances at and around each breakpoint", "[bbc]") {
  const Memberships m;
  auto bbc_for = [&](double front, double left, double right, double theta) {
    const ContextInputs x{front, left, right, 3.0, 0.0};
    return bbc_of(context_memberships(x, m), theta);
  };
  // theta = 0: active as soon as NEAR > 0, i.e. strictly below b.
  CHECK(bbc_for(5, 5, 5, 0.0) == 0);
  CHECK(bbc_for(1.2, 0.8, 0.8, 0.0) == 0);
  CHECK(bbc_for(below(1.2), 5, 5, 0.0) == 4);
  CHECK(bbc_for(above(1.2), 5, 5, 0.0) == 0);
  CHECK(bbc_for(5, below(0.8), 5, 0.0) == 2);
  CHECK(bbc_for(5, 5, below(0.8), 0.0) == 1);
  CHECK(bbc_for(0.8, 5, 5, 0.0) == 4);  // at a: NEAR = 1
  CHECK(bbc_for(below(1.2), below(0.8), below(0.8), 0.0) == 7);
  CHECK(bbc_for(5, 0.4, 0.4, 0.0) == 3);  // corridor
  CHECK(bbc_for(1.0, 5, 0.5, 0.0) == 5);
  CHECK(bbc_for(1.0, 0.5, 5, 0.0) == 6);
  // theta = 0.5: active when NEAR > 0.5, i.e. strictly below the midpoint (a + b)/2. Breakpoints
  // chosen so that NEAR is exactly 0.5 at the midpoint in binary floating point.
  Memberships exact;
  exact.d_front = {1.0, 1.5};
  exact.d_left = {0.5, 1.0};
  exact.d_right = {0.5, 1.0};
  auto bbc_exact = [&](double front, double left, double right) {
    const ContextInputs x{front, left, right, 3.0, 0.0};
    return bbc_of(context_memberships(x, exact), 0.5);
  };
  CHECK(bbc_exact(1.25, 0.75, 0.75) == 0);  // exactly NEAR = 0.5: not above theta
  CHECK(bbc_exact(below(1.25), 5, 5) == 4);
  CHECK(bbc_exact(above(1.25), 5, 5) == 0);
  CHECK(bbc_exact(5, below(0.75), 0.75) == 2);
  CHECK(bbc_exact(5, 0.75, below(0.75)) == 1);
  CHECK(bbc_exact(5, 0.7, 0.8) == 2);
  CHECK(bbc_for(5, 0.55, 0.65, 0.5) == 2);
  CHECK(bbc_for(5, 0.65, 0.55, 0.5) == 1);
  // Every combination of the three bits appears with the expected number.
  for (int bits = 0; bits < 8; ++bits) {
    const double f = (bits & 4) ? 1.0 : 2.0;
    const double l = (bits & 2) ? 0.5 : 1.0;
    const double r = (bits & 1) ? 0.5 : 1.0;
    CHECK(bbc_for(f, l, r, 0.0) == bits);
  }
}

TEST_CASE("which behaviours each bbc activates", "[bbc]") {
  // bbc = 4 obs + 2 lwall + rwall; goal always (SPEC 4.2).
  CHECK(is_active(0, Behaviour::goal));
  CHECK_FALSE(is_active(0, Behaviour::obs));
  CHECK(is_active(2, Behaviour::lwall));
  CHECK_FALSE(is_active(2, Behaviour::rwall));
  CHECK(is_active(3, Behaviour::lwall));
  CHECK(is_active(3, Behaviour::rwall));
  CHECK(is_active(4, Behaviour::obs));
  CHECK_FALSE(is_active(4, Behaviour::lwall));
  for (int b = 0; b < 4; ++b) CHECK(is_active(7, static_cast<Behaviour>(b)));
}

TEST_CASE("particle lengths are 5 (1 + popcount(bbc))", "[rule_codes]") {
  const int expected[kBbcCount] = {5, 10, 10, 15, 10, 15, 15, 20};
  for (int k = 0; k < kBbcCount; ++k) CHECK(particle_length(k) == expected[k]);
  CHECK_THROWS_AS(particle_length(8), std::invalid_argument);
  CHECK_THROWS_AS(particle_length(-1), std::invalid_argument);
}

TEST_CASE("particles split into the active behaviours in the order obs lwall rwall goal", "[rule_codes]") {
  // bbc5 = obs + rwall + goal: 15 codes.
  const std::vector<int> particle = {1, 0, 0, 0, -1,   // obs
                                     0, 0, 1, -1, 0,   // rwall
                                     -1, -1, -1, 0, 0};  // goal
  const BbcRules r = bbc_rules_from_particle(5, particle);
  CHECK(r.codes[0] == RuleCode{1, 0, 0, 0, -1});
  CHECK(r.codes[1] == RuleCode{0, 0, 0, 0, 0});
  CHECK(r.codes[2] == RuleCode{0, 0, 1, -1, 0});
  CHECK(r.codes[3] == RuleCode{-1, -1, -1, 0, 0});
  CHECK(particle_from_bbc_rules(5, r) == particle);

  CHECK_THROWS_AS(bbc_rules_from_particle(5, std::vector<int>(10, 0)), std::invalid_argument);
  std::vector<int> bad = particle;
  bad[3] = 2;
  CHECK_THROWS_AS(bbc_rules_from_particle(5, bad), std::invalid_argument);
  CHECK_THROWS_AS(bbc_rules_from_particle(8, std::vector<int>(5, 0)), std::invalid_argument);
  // bbc0: the goal only.
  const BbcRules g = bbc_rules_from_particle(0, std::vector<int>{0, 0, 0, 1, 1});
  CHECK(g.codes[3] == RuleCode{0, 0, 0, 1, 1});
  CHECK(g.codes[0] == RuleCode{0, 0, 0, 0, 0});
}

TEST_CASE("describe_rule reads like the paper's rules", "[rule_codes]") {
  CHECK(describe_rule(Behaviour::obs, {1, 0, 0, -1, 0}) == "IF d_front NEAR AND NOT d_goal NEAR THEN obs");
  CHECK(describe_rule(Behaviour::goal, {-1, -1, -1, 0, 1}) ==
        "IF NOT d_front NEAR AND NOT d_left NEAR AND NOT d_right NEAR AND delta_goal ALIGNED THEN goal");
  CHECK(describe_rule(Behaviour::lwall, {0, 0, 0, 0, 0}) == "NEVER lwall (all codes 0: weight 0)");
}
