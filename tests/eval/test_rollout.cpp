// Rollouts (SPEC §1, §2) and the fitness of eq. 5 (SPEC §6) on constructed cases.
#include <catch2/catch.hpp>

#include <cmath>

#include "psfc/cdb/controller.hpp"
#include "psfc/eval/collision.hpp"
#include "psfc/eval/fitness.hpp"
#include "psfc/eval/rollout.hpp"
#include "rollout_helpers.hpp"

using namespace psfc::eval;
using psfc::eval::test::world_of;
namespace cdb = psfc::cdb;

TEST_CASE("rollout: driven straight into a wall, one collision episode, outside it, time counts on", "[rollout]") {
  // Target straight ahead behind a wall across the way at x = 3: the goal-only table drives at
  // full speed along the heading.
  const World world = world_of({{{3.0, 2.0}, {3.0, 8.0}}}, {1.0, 5.0, 0.0}, {{5.0, 5.0}}, 20.0);
  const cdb::Controller controller(test::goal_only_table());
  Recording rec;
  const RolloutOutcome out = rollout(world, controller, {}, &rec);
  const TargetOutcome& t = out.targets[0];
  CHECK(out.target_count == 1);
  CHECK_FALSE(t.reached);
  CHECK(t.collisions == 1);
  CHECK(t.steps_allowed == 200);
  CHECK(t.steps_used == 200);  // the clock runs while the robot is pressed against the wall
  CHECK(out.steps == 200);
  CHECK(rec.steps.size() == 200u);
  // Outside the wall: the body never overlaps it, and it got within one step (0.05 m) of it.
  for (const StepRecord& r : rec.steps) CHECK_FALSE(disc_overlaps_any(world.geometry->grid, {r.pose.x_m, r.pose.y_m}, 0.2));
  CHECK(out.final_pose.x_m < 2.8);
  CHECK(out.final_pose.x_m > 2.75);
  CHECK(out.final_pose.y_m == 5.0);
  CHECK(t.distance_left_m == Approx(5.0 - out.final_pose.x_m).epsilon(1e-12));
  CHECK(t.leg_length_m == 4.0);
  // Every step after the first contact is a blocked step of the same episode.
  int blocked = 0;
  for (const StepRecord& r : rec.steps) blocked += r.collided ? 1 : 0;
  CHECK(blocked > 150);
  // Without a recorder (fixed point fast-forwarded) the outcome is the same.
  const RolloutOutcome fast = rollout(world, controller);
  CHECK(fast.targets[0].steps_used == t.steps_used);
  CHECK(fast.targets[0].collisions == 1);
  CHECK(fast.final_pose.x_m == out.final_pose.x_m);
  CHECK(fast.steps_per_bbc == out.steps_per_bbc);
  CHECK(fast.fast_forward_steps > 100);  // blocked and not turning: a fixed point
  CHECK(out.fast_forward_steps == 0);     // a recording steps every step

  const FitnessTerms f = fitness(out, {1.0, 1.0, 1.0, 0.0});
  CHECK(f.coll == 1.0);
  CHECK(f.time == 1.0);
  CHECK(f.way == Approx((5.0 - out.final_pose.x_m) / 4.0).epsilon(1e-12));
  CHECK(f.total == Approx(1.0 + f.way + 1.0).epsilon(1e-12));
}

TEST_CASE("rollout: a collision counts on the leg where its episode starts", "[rollout]") {
  // Goal-only table: the first target lies before the wall and is reached without contact; the
  // second lies behind it, so the robot is blocked on the second leg.
  const World world = world_of({{{6.0, 4.0}, {6.0, 6.0}}}, {1.0, 5.0, 0.0}, {{3.0, 5.0}, {8.0, 5.0}}, 20.0);
  const RolloutOutcome out = rollout(world, cdb::Controller(test::goal_only_table()));
  CHECK(out.targets[0].reached);
  CHECK(out.targets[0].collisions == 0);
  CHECK_FALSE(out.targets[1].reached);
  CHECK(out.targets[1].collisions == 1);
  CHECK(fitness(out, {0, 0, 1, 0}).coll == 1.0);
}

TEST_CASE("fitness: a target reached at half its time budget gives Time = 0.5, Way = 0", "[fitness]") {
  // Free space, target ahead: first find when the robot reaches it, from the recorded poses.
  const Pose start{1.0, 5.0, 0.0};
  const Vec2 target{6.0, 5.0};
  const cdb::Controller controller(cdb::sfcr());
  Recording rec;
  const RolloutOutcome probe = rollout(world_of({}, start, {target}, 60.0), controller, {}, &rec);
  REQUIRE(probe.targets[0].reached);
  // The step whose move brought the robot within 0.15 m: the first recorded pose inside is the
  // one after it (or the final pose).
  int n = static_cast<int>(rec.steps.size());
  for (std::size_t k = 0; k < rec.steps.size(); ++k) {
    const Pose& p = rec.steps[k].pose;
    if (std::hypot(target.x_m - p.x_m, target.y_m - p.y_m) < 0.15) {
      n = static_cast<int>(k);
      break;
    }
  }
  REQUIRE(std::hypot(target.x_m - probe.final_pose.x_m, target.y_m - probe.final_pose.y_m) < 0.15);
  CHECK(probe.targets[0].steps_used == n);
  // Now with a budget of exactly 2n steps.
  const RolloutOutcome out = rollout(world_of({}, start, {target}, 2 * n * 0.1), controller);
  REQUIRE(out.targets[0].steps_allowed == 2 * n);
  const FitnessTerms f = fitness(out, {1.0, 1.0, 1.0, 1.0});
  CHECK(f.time == 0.5);
  CHECK(f.way == 0.0);
  CHECK(f.coll == 0.0);
  CHECK(f.wall == 0.0);  // free space: the walls are never both seen
  CHECK(f.total == 0.5);
  CHECK(out.targets[0].distance_left_m == 0.0);
}

TEST_CASE("fitness: a robot that never moves gives Time = 1, Way = 1", "[fitness]") {
  const World world = world_of({}, {2.0, 2.0, 0.3}, {{7.0, 6.0}}, 10.0);
  const RolloutOutcome out = rollout(world, cdb::Controller(test::all_zero_table()));
  const TargetOutcome& t = out.targets[0];
  CHECK_FALSE(t.reached);
  CHECK(t.zero_weight_steps == 100);
  CHECK(t.steps_used == 100);
  CHECK(out.final_pose.x_m == 2.0);
  CHECK(out.final_pose.y_m == 2.0);
  const FitnessTerms f = fitness(out, {2.0, 3.0, 5.0, 7.0});
  CHECK(f.time == 1.0);
  CHECK(f.way == 1.0);
  CHECK(f.coll == 0.0);
  CHECK(f.total == 5.0);
}

TEST_CASE("fitness: DeltaWallSq by hand in a corridor", "[fitness]") {
  // A robot standing still (all-zero table) at (5, 5) heading +x between walls at y = 5.9 and
  // y = 4.4: the 90° sonar reads 5.9 − 5.2 = 0.7 m, the −90° sonar 4.8 − 4.4 = 0.4 m, both below
  // the NEAR breakpoint b = 0.8 m of d_left; the other side sonars read farther. 10 steps of
  // (0.7 − 0.4)²·0.1 = 0.009 m²·s.
  const World world = world_of({{{0.0, 5.9}, {10.0, 5.9}}, {{0.0, 4.4}, {10.0, 4.4}}}, {5.0, 5.0, 0.0}, {{9.0, 5.2}}, 1.0);
  const RolloutOutcome out = rollout(world, cdb::Controller(test::all_zero_table()));
  CHECK(out.targets[0].steps_used == 10);
  CHECK(out.targets[0].delta_wall_sq_m2s == Approx(0.09).epsilon(1e-12));
  CHECK(fitness(out, {0, 0, 0, 10.0}).total == Approx(0.9).epsilon(1e-12));
  // Standing still is a fixed point: stepped one by one (recording) it sums to the same bits.
  Recording rec;
  const RolloutOutcome stepped = rollout(world, cdb::Controller(test::all_zero_table()), {}, &rec);
  CHECK(out.fast_forward_steps == 9);
  CHECK(stepped.fast_forward_steps == 0);
  CHECK(stepped.targets[0].delta_wall_sq_m2s == out.targets[0].delta_wall_sq_m2s);
  // The ±45° sonars' outer rays (52.5°) see both walls within d_front's b: bbc7, not bbc3.
  CHECK(out.steps_per_bbc[7] == 10);

  // One wall beyond b (a 2.5 m corridor): the term is 0.
  const World wide = world_of({{{0.0, 6.4}, {10.0, 6.4}}, {{0.0, 4.4}, {10.0, 4.4}}}, {5.0, 5.0, 0.0}, {{9.0, 5.2}}, 1.0);
  CHECK(rollout(wide, cdb::Controller(test::all_zero_table())).targets[0].delta_wall_sq_m2s == 0.0);
}

TEST_CASE("rollout: a timed-out target ends the rollout, later targets count Time = Way = 1", "[rollout]") {
  const World world = world_of({}, {2.0, 2.0, 0.0}, {{7.0, 2.0}, {7.0, 7.0}, {2.0, 7.0}}, 5.0);
  const RolloutOutcome out = rollout(world, cdb::Controller(test::all_zero_table()));
  REQUIRE(out.target_count == 3);
  CHECK(out.steps == 50);  // only the first leg's budget was spent
  CHECK(out.targets[1].steps_used == 0);
  CHECK(out.targets[1].leg_length_m == 5.0);
  CHECK(out.targets[1].distance_left_m == 5.0);
  CHECK(out.targets[2].steps_allowed == 50);
  const FitnessTerms f = fitness(out, {1, 1, 1, 1});
  CHECK(f.time == 3.0);
  CHECK(f.way == 3.0);
  const FitnessTerms t2 = target_fitness(out.targets[2], {1, 1, 1, 1});
  CHECK(t2.time == 1.0);
  CHECK(t2.way == 1.0);
}

TEST_CASE("rollout: several targets are visited in order", "[rollout]") {
  const World world = world_of({}, {2.0, 2.0, 0.0}, {{7.0, 2.0}, {7.0, 7.0}, {2.0, 7.0}}, 40.0);
  const RolloutOutcome out = rollout(world, cdb::Controller(cdb::sfcr()));
  for (int i = 0; i < 3; ++i) CHECK(out.targets[static_cast<std::size_t>(i)].reached);
  CHECK(std::hypot(out.final_pose.x_m - 2.0, out.final_pose.y_m - 7.0) < 0.15);
  CHECK(out.steps == out.targets[0].steps_used + out.targets[1].steps_used + out.targets[2].steps_used);
  // Each later leg starts where the robot reached the previous target (within the radius).
  CHECK(out.targets[1].leg_length_m == Approx(5.0).margin(0.15));
}

TEST_CASE("rollout: recording does not change the outcome, the trace is per step", "[rollout]") {
  const World world = world_of({{{4.0, 3.0}, {4.0, 7.0}}}, {1.0, 5.0, 0.0}, {{8.0, 5.0}}, 60.0);
  const cdb::Controller controller(cdb::sfcr());
  Recording rec;
  const RolloutOutcome a = rollout(world, controller, {}, &rec);
  const RolloutOutcome b = rollout(world, controller);
  CHECK(a.steps == b.steps);
  CHECK(a.final_pose.x_m == b.final_pose.x_m);
  CHECK(a.final_pose.heading_rad == b.final_pose.heading_rad);
  CHECK(a.targets[0].delta_wall_sq_m2s == b.targets[0].delta_wall_sq_m2s);
  CHECK(a.steps_per_bbc == b.steps_per_bbc);
  REQUIRE(rec.steps.size() == static_cast<std::size_t>(a.steps));
  std::array<int, 8> per_bbc{};
  for (const StepRecord& r : rec.steps) ++per_bbc[static_cast<std::size_t>(r.trace.bbc)];
  CHECK(per_bbc == a.steps_per_bbc);
  CHECK(rec.steps.front().pose.x_m == 1.0);
  CHECK(rec.steps[1].t_s == Approx(0.1));
}

TEST_CASE("rollout: noise is keyed by (seed, field, rollout), not by call order", "[rollout][noise]") {
  const World world = world_of({{{4.0, 3.0}, {4.0, 7.0}}}, {1.0, 5.0, 0.0}, {{8.0, 5.0}}, 30.0);
  const cdb::Controller controller(cdb::sfcr());
  RolloutOptions noisy;
  noisy.noise.std_m = 0.05;
  noisy.noise.seed = 7;
  const RolloutOutcome a = rollout(world, controller, noisy);
  const RolloutOutcome exact = rollout(world, controller);
  const RolloutOutcome a_again = rollout(world, controller, noisy);
  CHECK(a.final_pose.x_m == a_again.final_pose.x_m);
  CHECK(a.final_pose.y_m == a_again.final_pose.y_m);
  CHECK(a.steps == a_again.steps);
  CHECK(a.final_pose.y_m != exact.final_pose.y_m);
  RolloutOptions other = noisy;
  other.noise.rollout_index = 1;
  const RolloutOutcome b = rollout(world, controller, other);
  CHECK((b.final_pose.x_m != a.final_pose.x_m || b.final_pose.y_m != a.final_pose.y_m));
}
