// The fifteen shipped fields (SPEC §3) under SFCR: they load, the robot does what each field is
// for, and every listed situation (bbc) is actually visited.
#include <catch2/catch.hpp>

#include <set>

#include "psfc/cdb/controller.hpp"
#include "psfc/eval/fitness.hpp"
#include "psfc/eval/rollout.hpp"
#include "rollout_helpers.hpp"

using namespace psfc::eval;
namespace cdb = psfc::cdb;

TEST_CASE("shipped fields: every listed situation is visited by SFCR, and together they cover bbc0..7", "[fields]") {
  const cdb::Controller sfcr(cdb::sfcr());
  std::set<int> listed, visited;
  for (const auto& path : test::shipped_field_paths()) {
    const World world = load_world(path);
    INFO(world.field.name);
    CHECK_FALSE(world.field.description.empty());
    CHECK(world.field.width_m == 10.0);
    REQUIRE_FALSE(world.field.situations.empty());
    const RolloutOutcome out = rollout(world, sfcr);
    for (const int s : world.field.situations) {
      INFO("bbc" << s);
      CHECK(out.steps_per_bbc[static_cast<std::size_t>(s)] > 0);
      listed.insert(s);
    }
    for (int b = 0; b < 8; ++b) {
      if (out.steps_per_bbc[static_cast<std::size_t>(b)] > 0) visited.insert(b);
    }
  }
  CHECK(listed == std::set<int>{0, 1, 2, 3, 4, 5, 6, 7});
  CHECK(visited == std::set<int>{0, 1, 2, 3, 4, 5, 6, 7});
}

TEST_CASE("shipped fields: SFCR reaches the targets of the free-space, wall, corridor and passage fields", "[fields]") {
  const cdb::Controller sfcr(cdb::sfcr());
  // Every field but the paper's field 6 and the trap (field10), which SFCR is expected to fail
  // (the paper's SFCR scores worst there); those must at least make progress.
  const auto paths = test::shipped_field_paths();
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const World world = load_world(paths[i]);
    INFO(world.field.name);
    const RolloutOutcome out = rollout(world, sfcr);
    if (i == 5 || i == 9) {
      CHECK(out.targets[0].distance_left_m < out.targets[0].leg_length_m);
      continue;
    }
    for (int t = 0; t < out.target_count; ++t) {
      INFO("target " << t);
      const TargetOutcome& leg = out.targets[static_cast<std::size_t>(t)];
      CHECK(leg.reached);
      CHECK(leg.steps_used < leg.steps_allowed);
      CHECK(leg.collisions == 0);
      CHECK(leg.zero_weight_steps == 0);
    }
  }
}

TEST_CASE("shipped fields: field06 is the paper's field 6", "[fields]") {
  const Field f = load_field(test::shipped_field_paths()[5]);
  CHECK(f.start.x_m == 2.5);
  CHECK(f.start.y_m == 1.25);
  CHECK(f.start.heading_rad == Approx(1.5707963267948966));
  REQUIRE(f.targets.size() == 1);
  CHECK(f.targets[0].x_m == 3.0);
  CHECK(f.targets[0].y_m == 4.75);
  // The corridor: two parallel walls 1.5 m apart around the start, ending before the target.
  REQUIRE(f.walls.size() >= 2);
  CHECK(f.walls[1].a.x_m - f.walls[0].a.x_m == 1.5);
  CHECK(f.walls[0].b.y_m < 4.75);
}
