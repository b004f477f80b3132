// One rollout (SPEC §1): one controller driven through one field until every target is reached
// or a target's time runs out. The optimiser's rollouts record nothing and allocate nothing
// per step; pass a Recording to get the trajectory and the behaviour activations (Fig. 6).
//
//   const World world = load_world("experiments/fields/field02.json");
//   const RolloutOutcome out = rollout(world, psfc::cdb::Controller(psfc::cdb::sfcr()));
//   const FitnessTerms f = fitness(out, {});          // fitness.hpp, eq. 5
//
// One step: sweep the sonars the controller reads (cdb::sonars_read()), build the percept, ask
// the controller (Controller::summary, or Controller::step when recording), integrate the exact
// arc, then check the body against every segment. Target i is reached when d_goal < 0.15 m after
// a step (or already at the start of its leg, with 0 steps); each target has its own budget
// round(time_limit_s / dt) steps, counted from the previous target.
//
// Defined here (SPEC leaves them open):
// - Collision: the step's move is undone (x, y back to the last free position) but the step's
//   heading change is kept. A disc turning about its centre covers the same points, so that
//   pose is free too; reverting the heading as well would make a deterministic controller
//   repeat the blocked command until the time runs out. One collision per contact episode: a
//   blocked step after an unblocked one. The clock runs on while the robot is blocked.
// - Time-out: when a target's budget runs out before it is reached, the rollout ends. That
//   target has Time = 1 and Way = distance left / leg length; every later target is never
//   started: steps_used 0, leg_length_m the planned leg (previous target to it) and
//   distance_left_m equal to it, so Time = Way = 1.
// - Without noise, a step that leaves the pose bit-identical (zero command, or blocked and not
//   turning) is a fixed point: every later step of the leg would be the same, so the remaining
//   steps are accounted at once with the same additions (same bits as stepping them). A
//   recording rollout steps them all.
// - DeltaWallSq (SPEC §6) uses the controller's table's NEAR breakpoint b of d_left as the
//   "both walls seen" distance.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "psfc/cdb/controller.hpp"
#include "psfc/eval/field.hpp"
#include "psfc/eval/kinematics.hpp"
#include "psfc/eval/robot.hpp"
#include "psfc/eval/sonar.hpp"

namespace psfc::eval {

/// Most targets a field may have (outcomes are kept in fixed storage, no allocation).
inline constexpr int kMaxTargets = kMaxTargetsPerField;

/// How a rollout runs. Defaults: SPEC §2 robot, no noise, SPEC §3 reach radius.
struct RolloutOptions {
  RobotParams robot;              ///< the MagellanPro model (SPEC §2)
  double target_radius_m = 0.15;  ///< a target is reached when d_goal < this [m] (SPEC §3)
  SonarNoise noise;               ///< optional sonar noise, keyed by (seed, field, rollout)
};

/// What happened on one leg (start or previous target -> this target), the inputs of eq. 5.
struct TargetOutcome {
  int steps_used = 0;            ///< steps spent on this leg
  int steps_allowed = 0;         ///< round(time_limit_s / dt)
  bool reached = false;          ///< d_goal fell below target_radius_m within steps_allowed
  double distance_left_m = 0.0;  ///< distance to the target when the leg ended (0 when reached) [m]
  double leg_length_m = 0.0;     ///< distance from the leg's start position to the target [m]
  int collisions = 0;            ///< contact episodes on this leg (SPEC §2)
  double delta_wall_sq_m2s = 0.0;  ///< Σ (d_left − d_right)²·dt over steps with both walls seen [m²·s]
  int zero_weight_steps = 0;     ///< steps on which every behaviour weight was 0 (command (0, 0))
};

/// Everything a rollout produced; plain data, no heap.
struct RolloutOutcome {
  std::array<TargetOutcome, kMaxTargets> targets{};  ///< first target_count entries are used
  int target_count = 0;                              ///< = the field's target count
  int steps = 0;                                     ///< all steps of the rollout
  int fast_forward_steps = 0;                        ///< of `steps`, those accounted at a fixed point without being simulated (a benchmark leaves them out of its steps/s)
  Pose final_pose;                                   ///< where the robot ended
  std::array<int, 8> steps_per_bbc{};                ///< steps spent in each bbc (situations check)
};

/// One recorded step (only with a Recording).
struct StepRecord {
  double t_s = 0.0;          ///< time at the start of the step [s]
  int target = 0;            ///< index of the current target
  Pose pose;                 ///< pose at the start of the step
  cdb::StepTrace trace;      ///< bbc, weights, behaviour commands, fused command
  bool collided = false;     ///< the step's move was reverted
  SonarReadings sonar_m{};   ///< all 16 sonar ranges at the pose [m] (the controller reads 0..5, 11..15)
};
struct Recording {
  std::vector<StepRecord> steps;
};

/// Runs `controller` on `world`. `recording` (optional) receives every step.
[[nodiscard]] RolloutOutcome rollout(const World& world, const cdb::Controller& controller,
                                     const RolloutOptions& options = {},
                                     Recording* recording = nullptr);

}  // namespace psfc::eval
