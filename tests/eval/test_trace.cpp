// The trace of a recorded rollout (psfc-eval --trace, the Python module's arrays): one row per
// simulated step whose columns agree with each other and with the rollout's outcome.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "psfc/cdb/controller.hpp"
#include "psfc/eval/kinematics.hpp"
#include "psfc/eval/trace.hpp"
#include "rollout_helpers.hpp"

using namespace psfc::eval;
namespace cdb = psfc::cdb;

namespace {
std::size_t column(std::string_view name) {
  const auto columns = trace_columns();
  const auto it = std::find(columns.begin(), columns.end(), name);
  REQUIRE(it != columns.end());
  return static_cast<std::size_t>(it - columns.begin());
}
}  // namespace

TEST_CASE("trace: one row per step, columns consistent with the zones, the kinematics and the outcome", "[trace]") {
  const auto worlds = test::shipped_worlds();
  const cdb::Controller sfcr(cdb::sfcr());
  for (const std::size_t f : {1u, 5u, 9u, 14u}) {  // field02, field06 (paper's 6), field10, field15 (a trap)
    const World& world = *worlds[f];
    INFO(world.field.name);
    Recording recording;
    const RolloutOutcome out = rollout(world, sfcr, {}, &recording);
    const std::vector<TraceRow> rows = trace_rows(recording);
    REQUIRE(rows.size() == static_cast<std::size_t>(out.steps));  // a recording simulates every step
    int episodes = 0, reached = 0;
    bool was_blocked = false;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const TraceRow& r = rows[k];
      // d_front is the front zone's minimum: sonars at 0°, ±22.5°, ±45° (SPEC §2).
      const double front = std::min({r[column("sonar_0_m")], r[column("sonar_1_m")], r[column("sonar_2_m")],
                                     r[column("sonar_14_m")], r[column("sonar_15_m")]});
      CHECK(r[column("d_front_m")] == front);
      CHECK(r[column("d_left_m")] == std::min({r[column("sonar_3_m")], r[column("sonar_4_m")], r[column("sonar_5_m")]}));
      CHECK(r[column("t_s")] == Approx(0.1 * static_cast<double>(k)));
      const bool blocked = r[column("collision")] == 1.0;
      episodes += blocked && !was_blocked;
      was_blocked = blocked;
      // The next row's position: this pose moved by this command (exact arc), unless blocked.
      if (k + 1 < rows.size() && rows[k + 1][column("target")] == r[column("target")]) {
        const Pose next = integrate_step({r[column("x_m")], r[column("y_m")], r[column("theta_rad")]},
                                         {r[column("v_mps")], r[column("omega_radps")]}, RobotParams{});
        CHECK(rows[k + 1][column("x_m")] == (blocked ? r[column("x_m")] : next.x_m));
        CHECK(rows[k + 1][column("y_m")] == (blocked ? r[column("y_m")] : next.y_m));
      }
      if (k > 0 && r[column("target")] > rows[k - 1][column("target")]) ++reached;
    }
    int collisions = 0, reached_targets = 0;
    for (int i = 0; i < out.target_count; ++i) {
      collisions += out.targets[static_cast<std::size_t>(i)].collisions;
      reached_targets += out.targets[static_cast<std::size_t>(i)].reached;
    }
    CHECK(episodes == collisions);
    // The target index rises once per reached target but the last.
    CHECK(reached == std::max(0, std::min(reached_targets, out.target_count - 1)));
  }
}

TEST_CASE("trace: the CSV has the named header and reads back to the same numbers", "[trace]") {
  const World world = test::world_of({}, {1.0, 5.0, 0.0}, {{3.0, 5.0}}, 20.0);
  Recording recording;
  (void)rollout(world, cdb::Controller(cdb::sfcr()), {}, &recording);
  const std::string csv = trace_csv(recording);
  std::istringstream in(csv);
  std::string header;
  std::getline(in, header);
  CHECK(header.rfind("t_s,x_m,y_m,theta_rad,v_mps,omega_radps,bbc,w_obs,w_lwall,w_rwall,w_goal,sonar_0_m,", 0) == 0);
  CHECK(header.substr(header.size() - 16) == "collision,target");
  const std::vector<TraceRow> rows = trace_rows(recording);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line); ++n) {
    std::istringstream cells(line);
    std::string cell;
    for (std::size_t k = 0; std::getline(cells, cell, ','); ++k) CHECK(std::stod(cell) == rows[n][k]);
  }
  CHECK(n == rows.size());
  CHECK(n > 10);
}
