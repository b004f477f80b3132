// Is a field solvable, and how long is the way? A* on an occupancy grid inflated by the robot's
// body, from the start to each target in turn, and the time limit that follows from the length.
//
//   const Field field = load_field("experiments/fields/field10.json");
//   const PlanResult plan = plan_route(field);          // PlannerOptions{}: 0.05 m cells
//   if (!plan.solvable) std::cout << "target " << plan.failed_leg << " cannot be reached\n";
//   double limit_s = time_limit_for_leg_s(plan.longest_leg_m());   // the rule below
//
// Method. Every segment the robot can hit (the 4 outer walls, the walls, the obstacles' edges)
// blocks every grid cell whose centre lies within R = robot radius + margin of it (closed: at
// distance exactly R the cell is blocked). A* searches the free cells, 8-connected, steps of one
// cell or √2 cells [m], with the octile distance as its heuristic (consistent), so the grid path
// it finds is a shortest one through free cell centres. The path is then shortened by line of
// sight (from each kept point, the farthest later point in sight), which is what makes the
// length of a straight way its Euclidean length rather than the octile one (up to 8 % longer).
//
// Why the disc passes: a point of a step between two free centres, or of a line-of-sight
// segment, is within h = cell·√2/2 of a free centre (a line of sight is accepted only when every
// cell whose centre is within h of it is free: a superset of the cells it crosses). So every
// point of the planned path is more than R − h from every segment; with the margin at least h
// (0.05 m ≥ 0.035 m for 0.05 m cells) the body disc never touches one. The planner enforces it:
// the margin it uses is max(margin_m, h). The grid is conservative: a gap passes when it is
// wider than 2·R plus up to about two cells (0.1 m), so a check that says "solvable" is right,
// and one that says "not solvable" may be wrong only for gaps within that discretisation.
//
// Legs. Leg i runs from where leg i − 1 ended (the start for leg 0) to target i. It ends on the
// target itself when the target's cell is free; otherwise (a target nearer a wall than R) on the
// nearest free cell centre within target_radius_m of it, where the robot counts as arrived
// (SPEC §3: d_goal < 0.15 m). Obstacle interiors are not filled: cells inside a polygon farther
// than R from its edges are free but unreachable from a valid start, so they change nothing.
//
// Memory: the grid has at most kMaxPlannerCells cells; a larger field gets a coarser grid,
// cell = max(cell_m, sqrt(width·height / kMaxPlannerCells)), 17 bytes a cell (at most 72 MB).
// A 10 × 10 m field at 0.05 m has 40,000 cells (0.7 MB); the cell grows past 0.05 m only for
// fields over 102 × 102 m (a 1 × 1 km field plans on 0.49 m cells, and its margin becomes
// 0.35 m: conservative, never unsafe).
//
// Deterministic: the same field and options give the same bits (ties in the open list break on
// the lower cell index).
#pragma once

#include <cstddef>
#include <vector>

#include "psfc/eval/field.hpp"
#include "psfc/eval/geometry.hpp"
#include "psfc/eval/robot.hpp"

namespace psfc::eval {

/// Most cells an occupancy grid may have (2^22): see "Memory" above.
inline constexpr std::size_t kMaxPlannerCells = std::size_t{1} << 22;

struct PlannerOptions {
  double cell_m = 0.05;           ///< side of a grid cell [m], > 0; grows for huge fields (kMaxPlannerCells)
  double margin_m = 0.05;         ///< inflation beyond the body radius [m], >= 0; at least cell·√2/2 is used
  double robot_radius_m = RobotParams{}.radius_m;  ///< body disc radius [m] (SPEC §2: 0.20)
  double target_radius_m = 0.15;  ///< a target counts as reached within this distance [m] (SPEC §3)
  bool keep_paths = false;        ///< fill PlanResult::leg_paths
};

/// The plan of one field. Legs after the first that fails are not planned.
struct PlanResult {
  bool solvable = false;                     ///< every target reached in turn
  int failed_leg = -1;                       ///< index of the first target that cannot be reached, −1 when solvable
  bool start_blocked = false;                ///< the failed leg could not leave its start: no free cell within two cells of it
  std::vector<double> leg_length_m;          ///< planned length of each leg planned so far (all of them when solvable) [m]
  double total_length_m = 0.0;               ///< sum of leg_length_m [m]
  std::vector<std::vector<Vec2>> leg_paths;  ///< per leg the shortened path from its start to its end [m] (keep_paths only)
  double cell_m = 0.0;                       ///< the cell side used [m]
  double inflation_m = 0.0;                  ///< R: the robot radius plus the margin used [m]

  /// The longest planned leg [m] (0 when none was planned).
  [[nodiscard]] double longest_leg_m() const noexcept;
};

/// Every segment the body can hit: the 4 outer walls first (bottom, right, top, left, as
/// make_field_geometry lists them), then the walls, then each obstacle's edges.
[[nodiscard]] std::vector<Segment> field_segments(const Field& field);

/// Plans from the field's start through its targets in order. Throws std::invalid_argument for
/// options out of range (cell_m <= 0 or not finite, margin_m < 0, robot_radius_m <= 0,
/// target_radius_m <= 0). Costs about a millisecond per leg on a 10 × 10 m field.
[[nodiscard]] PlanResult plan_route(const Field& field, const PlannerOptions& options = {});

/// The time limit of a target whose leg is planned_leg_m long [s], in whole seconds:
///
///     time_limit_s = ceil( kTimeLimitBaseS + kTimeLimitSlowdown · planned_leg_m / v_max_mps )
///
/// with 20 s and 3. Why: the controller drives at v_max only in the open; beside walls, in
/// corridors and doors it blends wall following and obstacle avoidance and slows down, and it
/// turns at most 1 rad/s (a half turn at the start or after a target takes about 3 s, the
/// approach slows when d_goal is NEAR). On the hand fields SFCR takes 1.1 (open floor) to 2.1
/// (field05's 1 m corridor) times planned/v_max on the legs it reaches; 3× plus 20 s leaves room
/// for rules that hesitate or follow a wall round a box, without making a time-out the norm.
/// A leg of 8 m (a typical hand field) gets 68 s, close to the hand fields' 60 s.
inline constexpr double kTimeLimitBaseS = 20.0;
inline constexpr double kTimeLimitSlowdown = 3.0;
[[nodiscard]] double time_limit_for_leg_s(double planned_leg_m, double v_max_mps = RobotParams{}.v_max_mps);

}  // namespace psfc::eval
