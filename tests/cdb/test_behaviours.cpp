// SPEC §4.6: the four behaviours, their properties, and closed-loop checks in a toy world.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "psfc/cdb/cdb.hpp"
#include "toy_world.hpp"
#include "random_percept.hpp"

using namespace psfc::cdb;
constexpr double pi = std::numbers::pi;

namespace {
const BehaviourParams kDefaults{};

bool within_limits(const Command& c) {
  return c.v_mps >= 0.0 && c.v_mps <= 0.5 && std::abs(c.omega_radps) <= 1.0;
}

// Sonar k <-> sonar -k (mod 16), y -> -y, angles negated: the world seen in a mirror.
Percept mirrored(const Percept& p) {
  Percept q = p;
  for (int k = 0; k < kSonarCount; ++k) q.sonar_m[k] = p.sonar_m[(kSonarCount - k) % kSonarCount];
  q.y_m = -p.y_m;
  q.heading_rad = -p.heading_rad;
  q.target_y_m = -p.target_y_m;
  return q;
}
}  // namespace

TEST_CASE("every behaviour stays within the robot's limits", "[behaviours]") {
  for (TNorm t : {TNorm::min, TNorm::product}) {
    for (double d = 0.0; d <= 6.0; d += 0.05) {
      for (double a = -pi; a <= pi; a += pi / 40) {
        REQUIRE(within_limits(goal_command(kDefaults.goal, d, a, t)));
        REQUIRE(within_limits(lwall_command(kDefaults.wall, d, a, t)));
        REQUIRE(within_limits(rwall_command(kDefaults.wall, d, a, t)));
        REQUIRE(within_limits(obs_command(kDefaults.obs, d, a, t)));
      }
    }
  }
}

TEST_CASE("goal turns toward the target on either side", "[behaviours][goal]") {
  for (TNorm t : {TNorm::min, TNorm::product}) {
    for (double d : {0.16, 0.3, 0.6, 1.0, 2.0, 8.0}) {
      CHECK(goal_command(kDefaults.goal, d, 0.0, t).omega_radps == 0.0);
      for (double a = 0.01; a <= pi; a += 0.01) {
        const Command left = goal_command(kDefaults.goal, d, a, t);
        const Command right = goal_command(kDefaults.goal, d, -a, t);
        REQUIRE(left.omega_radps > 0.0);
        REQUIRE(right.omega_radps < 0.0);
        REQUIRE(right.omega_radps == -left.omega_radps);  // symmetric by construction
        REQUIRE(right.v_mps == left.v_mps);
      }
    }
  }
}

TEST_CASE("goal slows near the target and when the target is off the heading", "[behaviours][goal]") {
  const GoalParams& g = kDefaults.goal;
  const TNorm t = TNorm::min;
  CHECK(goal_command(g, 5.0, 0.0, t).v_mps == 0.5);
  CHECK(goal_command(g, 0.2, 0.0, t).v_mps < 0.2);
  // v falls as the target comes nearer, at every bearing in front.
  for (double a : {0.0, 0.2, 0.5, 1.0}) {
    double previous = goal_command(g, 5.0, a, t).v_mps;
    for (double d = 4.9; d >= 0.0; d -= 0.1) {
      const double v = goal_command(g, d, a, t).v_mps;
      REQUIRE(v <= previous + 1e-15);
      previous = v;
    }
  }
  CHECK(goal_command(g, 5.0, 0.8, t).v_mps < goal_command(g, 5.0, 0.0, t).v_mps);
  // Target behind: turn on the spot, at full rate, toward the nearer side.
  for (double a : {pi / 2, 2.0, 3.0}) {
    const Command c = goal_command(g, 3.0, a, t);
    CHECK(c.v_mps == 0.0);
    CHECK(c.omega_radps == 1.0);
    CHECK(goal_command(g, 3.0, -a, t).omega_radps == -1.0);
  }
  // Straight behind, delta = +pi (the wrapped range is (-pi, pi]): CCW on the spot.
  CHECK(goal_command(g, 3.0, pi, t) == Command{0.0, 1.0});
}

TEST_CASE("goal reaches the target from every start in free space", "[behaviours][goal][closed-loop]") {
  const toy::World world;  // no walls
  int worst = 0;
  for (double heading = -pi; heading < pi; heading += pi / 8) {
    for (double d : {0.2, 0.5, 1.0, 3.0, 6.0}) {
      for (double bearing = -pi; bearing < pi; bearing += pi / 6) {
        toy::Pose pose{0.0, 0.0, heading};
        const double tx = d * std::cos(bearing), ty = d * std::sin(bearing);
        int steps = 0;
        for (; steps < 1000; ++steps) {
          const ContextInputs x = context_inputs(world.percept(pose, tx, ty));
          if (x.d_goal_m < 0.15) break;  // SPEC 3: reached
          const Command c = goal_command(kDefaults.goal, x.d_goal_m, x.delta_goal_rad, TNorm::min);
          pose = toy::advance(pose, c.v_mps, c.omega_radps);
        }
        INFO("heading " << heading << " distance " << d << " bearing " << bearing);
        REQUIRE(steps < 1000);
        worst = std::max(worst, steps);
      }
    }
  }
  // 6 m at 0.5 m/s is 120 steps; a half turn on the spot about 31.
  CHECK(worst < 220);
}

TEST_CASE("obs turns away from the nearer side and slows", "[behaviours][obs]") {
  const ObsParams& o = kDefaults.obs;
  for (TNorm t : {TNorm::min, TNorm::product}) {
    for (double front : {0.35, 0.5, 0.8, 1.1}) {
      for (double fl : {0.2, 0.4, 0.7, 1.0}) {
        for (double fr : {0.3, 0.6, 1.2, 5.0}) {
          if (std::abs(fl - fr) < 0.1) continue;
          const double f = std::min({front, fl, fr});
          const Command c = obs_command(o, f, fl - fr, t);
          INFO("front " << f << " left " << fl << " right " << fr);
          if (f > o.very_near_zero_m) {  // clear: the sign follows the freer side, always
            CHECK((fl < fr ? c.omega_radps < 0.0 : c.omega_radps > 0.0));
          }
          if (std::abs(fl - fr) >= 0.15) CHECK((fl < fr ? c.omega_radps < 0.0 : c.omega_radps > 0.0));
          CHECK(c.v_mps <= 0.25);
        }
      }
    }
    // Very near: turn on the spot.
    const Command c = obs_command(o, 0.25, -0.5, t);
    CHECK(c.v_mps == 0.0);
    CHECK(c.omega_radps == -1.0);
    CHECK(obs_command(o, 0.25, 0.5, t).omega_radps == 1.0);
    CHECK(obs_command(o, 0.25, 0.0, t).omega_radps != 0.0);  // never frozen head-on
  }
  // From a percept: an obstacle at the front-left.
  Percept p{};
  p.sonar_m.fill(5.0);
  p.target_x_m = 5.0;
  p.sonar_m[1] = 0.5;
  p.sonar_m[2] = 0.6;
  const Command c = behaviour_command(kDefaults, Behaviour::obs, behaviour_inputs(p, context_inputs(p)));
  CHECK(c.omega_radps < 0.0);
  CHECK(c.v_mps < 0.5);
}

TEST_CASE("lwall holds 0.5 m: no turn at the reference and turns back otherwise", "[behaviours][wall]") {
  const WallParams& w = kDefaults.wall;
  for (TNorm t : {TNorm::min, TNorm::product}) {
    CHECK(lwall_command(w, 0.5, 0.0, t).omega_radps == 0.0);
    CHECK(lwall_command(w, 0.5, 0.0, t).v_mps == 0.4);
    for (double d = 0.1; d < 0.5 - 1e-9; d += 0.05) CHECK(lwall_command(w, d, 0.0, t).omega_radps < 0.0);
    for (double d = 0.55; d < 0.8; d += 0.05) CHECK(lwall_command(w, d, 0.0, t).omega_radps > 0.0);
    CHECK(lwall_command(w, 0.5, -0.1, t).omega_radps < 0.0);  // heading toward the wall
    CHECK(lwall_command(w, 0.5, 0.1, t).omega_radps > 0.0);   // heading away from it
  }
}

TEST_CASE("rwall mirrors lwall exactly on mirrored percepts", "[behaviours][wall]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> range(0.1, 1.2);
  for (TNorm t : {TNorm::min, TNorm::product}) {
    BehaviourParams params;
    params.t_norm = t;
    for (int i = 0; i < 2000; ++i) {
      const Percept p = psfc::test::random_percept(rng, [&](auto& g) { return range(g); }, {-2, 2, pi});
      const Percept q = mirrored(p);
      const BehaviourInputs a = behaviour_inputs(p, context_inputs(p));
      const BehaviourInputs b = behaviour_inputs(q, context_inputs(q));
      const Command l = behaviour_command(params, Behaviour::lwall, a);
      const Command r = behaviour_command(params, Behaviour::rwall, b);
      REQUIRE(r.v_mps == l.v_mps);
      REQUIRE(r.omega_radps == -l.omega_radps);
      const Command l2 = behaviour_command(params, Behaviour::lwall, b);
      const Command r2 = behaviour_command(params, Behaviour::rwall, a);
      REQUIRE(r2.v_mps == l2.v_mps);
      REQUIRE(r2.omega_radps == -l2.omega_radps);
    }
  }
}

namespace {
struct WallRun {
  double final_gap_m;
  double final_heading_rad;
  double min_clearance_m;
};
// Wall along y = side * 1 (left wall: side = +1, right wall: side = -1), robot heading +x.
WallRun follow_wall(Behaviour b, double side, double start_gap, double start_heading) {
  const toy::World world{{{-5.0, side, 200.0, side}}};
  toy::Pose pose{0.0, side * (1.0 - toy::kRadius - start_gap), start_heading};
  double min_clearance = 10.0;
  for (int step = 0; step < 500; ++step) {
    const Percept p = world.percept(pose, 1000.0, 0.0);
    const Command c = behaviour_command(kDefaults, b, behaviour_inputs(p, context_inputs(p)));
    pose = toy::advance(pose, c.v_mps, c.omega_radps);
    min_clearance = std::min(min_clearance, world.clearance(pose));
  }
  return {world.clearance(pose), pose.theta, min_clearance};
}
}  // namespace

TEST_CASE("lwall and rwall hold 0.5 m from a wall in closed loop", "[behaviours][wall][closed-loop]") {
  for (double gap : {0.2, 0.35, 0.5, 0.65, 0.75}) {
    for (double heading : {-0.4, 0.0, 0.4}) {
      const WallRun l = follow_wall(Behaviour::lwall, +1.0, gap, heading);
      const WallRun r = follow_wall(Behaviour::rwall, -1.0, gap, -heading);
      INFO("start gap " << gap << " heading " << heading);
      CHECK(l.final_gap_m == Approx(0.5).margin(0.01).epsilon(0));
      CHECK(std::abs(l.final_heading_rad) < 0.02);
      CHECK(l.min_clearance_m > 0.1);
      // The mirror image of the same run.
      CHECK(r.final_gap_m == Approx(l.final_gap_m).margin(1e-9).epsilon(0));
      CHECK(r.final_heading_rad == Approx(-l.final_heading_rad).margin(1e-9).epsilon(0));
    }
  }
}

TEST_CASE("obs alone does not run into a wall ahead", "[behaviours][obs][closed-loop]") {
  const toy::World world{{{3.0, -10.0, 3.0, 10.0}}};
  for (double heading = -1.2; heading <= 1.2; heading += 0.2) {
    toy::Pose pose{0.0, 0.0, heading};
    double min_clearance = 10.0;
    for (int step = 0; step < 400; ++step) {
      const Percept p = world.percept(pose, 10.0, 0.0);
      const ContextInputs x = context_inputs(p);
      const Command c = behaviour_command(kDefaults, Behaviour::obs, behaviour_inputs(p, x));
      pose = toy::advance(pose, c.v_mps, c.omega_radps);
      min_clearance = std::min(min_clearance, world.clearance(pose));
    }
    INFO("heading " << heading);
    CHECK(min_clearance > 0.05);
  }
}

namespace {
struct Run {
  bool reached;
  int steps;
  int collisions;
};
// The whole controller with SFCR in a 10 x 10 m room; collisions revert the pose (SPEC 2).
Run drive(std::vector<toy::Segment> extra, toy::Pose pose, double tx, double ty) {
  toy::World world{{{0, 0, 10, 0}, {10, 0, 10, 10}, {10, 10, 0, 10}, {0, 10, 0, 0}}};
  for (const auto& s : extra) world.walls.push_back(s);
  const Controller controller(sfcr());
  Run run{false, 0, 0};
  bool in_contact = false;
  for (; run.steps < 2000; ++run.steps) {
    const Percept p = world.percept(pose, tx, ty);
    if (context_inputs(p).d_goal_m < 0.15) {
      run.reached = true;
      break;
    }
    const Command c = controller.command(p);
    const toy::Pose next = toy::advance(pose, c.v_mps, c.omega_radps);
    if (world.clearance(next) < 0.0) {
      run.collisions += in_contact ? 0 : 1;
      in_contact = true;
    } else {
      in_contact = false;
      pose = next;
    }
  }
  return run;
}
}  // namespace

TEST_CASE("SFCR with the four behaviours reaches targets in simple rooms", "[controller][closed-loop]") {
  const Run free = drive({}, {2, 2, 0}, 8, 7);
  CHECK(free.reached);
  CHECK(free.collisions == 0);
  const Run corridor = drive({{1, 4.25, 8, 4.25}, {1, 5.75, 8, 5.75}}, {1.5, 4.7, 0.3}, 9, 5);
  CHECK(corridor.reached);
  CHECK(corridor.collisions == 0);
  const Run obstacle = drive({{5, 4, 5, 6}}, {2, 5, 0}, 8, 5);
  CHECK(obstacle.reached);
  CHECK(obstacle.collisions == 0);
  const Run across = drive({{2, 6, 8, 6}}, {5, 4, pi / 2}, 5, 8);
  CHECK(across.reached);
  CHECK(across.collisions == 0);
}

TEST_CASE("behaviour parameters: vector round trip with names and bounds and validation", "[behaviours][params]") {
  const BehaviourParams p;
  const std::vector<double> v = p.to_vector();
  const auto names = BehaviourParams::parameter_names();
  const auto bounds = BehaviourParams::parameter_bounds();
  REQUIRE(v.size() == names.size());
  REQUIRE(v.size() == bounds.size());
  CHECK(names.front() == "goal.near_full_m");
  CHECK(std::find(names.begin(), names.end(), "wall.omega_radps[8]") != names.end());
  for (std::size_t i = 0; i < v.size(); ++i) {
    INFO(names[i]);
    CHECK(v[i] >= bounds[i].first);
    CHECK(v[i] <= bounds[i].second);
  }
  CHECK(BehaviourParams::from_vector(v) == p);
  std::vector<double> changed = v;
  changed[0] = 0.25;
  const BehaviourParams q = BehaviourParams::from_vector(changed, TNorm::product);
  CHECK(q.goal.near_full_m == 0.25);
  CHECK(q.t_norm == TNorm::product);
  CHECK(q.to_vector() == changed);

  std::vector<double> bad = v;
  bad[0] = 2.0;  // near_full above near_zero
  CHECK_THROWS_WITH(BehaviourParams::from_vector(bad), Catch::Contains("goal.near_full_m"));
  BehaviourParams fast;
  fast.goal.v_far_ahead_mps = 0.6;
  CHECK_THROWS_WITH(fast.validate(), Catch::Contains("goal.v_far_ahead_mps"));
  CHECK_THROWS_AS(Controller(sfcr(), fast), std::invalid_argument);
  BehaviourParams spin;
  spin.wall.omega_radps[2] = -1.5;
  CHECK_THROWS_WITH(spin.validate(), Catch::Contains("wall.omega_radps[2]"));
  CHECK_THROWS_AS(BehaviourParams::from_vector(std::vector<double>(3, 0.1)), std::invalid_argument);
}

TEST_CASE("behaviour parameters: JSON round trip and strict reading", "[behaviours][params][json]") {
  BehaviourParams p;
  p.t_norm = TNorm::product;
  p.goal.near_zero_m = 0.1 + 0.2 + 0.6;  // not a short decimal
  p.wall.v_mps[4] = 0.123456789012345678;
  const nlohmann::json j = to_json(p);
  CHECK(j["wall"]["v_mps"].size() == 9);
  const BehaviourParams back = behaviour_params_from_json(nlohmann::json::parse(j.dump()), "b.json");
  CHECK(back == p);
  // Missing keys keep the defaults.
  CHECK(behaviour_params_from_json(nlohmann::json::object(), "b.json") == BehaviourParams{});

  nlohmann::json typo = j;
  typo["goal"]["near_ful_m"] = 0.3;
  CHECK_THROWS_WITH(behaviour_params_from_json(typo, "b.json"),
                    Catch::StartsWith("b.json: /goal/near_ful_m: unknown key"));
  nlohmann::json negative = j;
  negative["obs"]["balance_band_m"] = -0.2;
  CHECK_THROWS_WITH(behaviour_params_from_json(negative, "b.json"), Catch::Contains("obs.balance_band_m"));
  nlohmann::json short_table = j;
  short_table["wall"]["omega_radps"] = {0.1, 0.2};
  CHECK_THROWS_WITH(behaviour_params_from_json(short_table, "b.json"),
                    Catch::StartsWith("b.json: /wall/omega_radps: expected an array of 9 numbers"));
}
