#include "psfc/eval/rollout.hpp"

#include <cmath>

#include "psfc/cdb/percept.hpp"
#include "psfc/eval/collision.hpp"

namespace psfc::eval {

namespace {

// The sonars the controller reads (libcdb's list) as the sweep's mask: the rear ones are skipped.
SonarMask controller_mask() noexcept {
  SonarMask mask = 0;
  const auto read = cdb::sonars_read();
  for (int k = 0; k < kSonarCount; ++k) {
    if (read[static_cast<std::size_t>(k)]) mask = static_cast<SonarMask>(mask | (1u << k));
  }
  return mask;
}

double distance_m(const Pose& p, Vec2 t) noexcept { return std::hypot(t.x_m - p.x_m, t.y_m - p.y_m); }

int steps_for(double time_limit_s, double dt_s) noexcept {
  const long steps = std::lround(time_limit_s / dt_s);
  return steps < 1 ? 1 : static_cast<int>(steps);
}

}  // namespace

RolloutOutcome rollout(const World& world, const cdb::Controller& controller, const RolloutOptions& options,
                       Recording* recording) {
  const Field& field = world.field;
  const FieldGeometry& geometry = *world.geometry;
  const RobotParams& robot = options.robot;
  const SonarRing ring(robot, controller_mask());
  // A recording keeps all 16 ranges; the controller reads only its own sonars, whose readings
  // are the same rays and so the same bits in both sweeps.
  const SonarRing full_ring(robot, kAllSonars);
  // SPEC §6: "both walls seen" = d_left and d_right below the NEAR breakpoint b of d_left.
  const double wall_seen_m = controller.rules().memberships.d_left.b_m;
  const bool noisy = options.noise.std_m != 0.0;

  RolloutOutcome out;
  const int target_count = static_cast<int>(field.targets.size()) < kMaxTargets
                               ? static_cast<int>(field.targets.size())
                               : kMaxTargets;
  out.target_count = target_count;
  Pose pose = field.start;
  std::uint64_t step = 0;
  bool in_contact = false;
  int i = 0;
  for (; i < target_count; ++i) {
    const Vec2 target = field.targets[static_cast<std::size_t>(i)];
    TargetOutcome& leg = out.targets[static_cast<std::size_t>(i)];
    leg.steps_allowed = steps_for(field.time_limit_s, robot.dt_s);
    leg.leg_length_m = distance_m(pose, target);
    double d_goal = leg.leg_length_m;
    while (!(d_goal < options.target_radius_m) && leg.steps_used < leg.steps_allowed) {
      cdb::Percept percept;
      percept.sonar_m = ring.read(geometry, pose, options.noise, step);
      percept.x_m = pose.x_m;
      percept.y_m = pose.y_m;
      percept.heading_rad = pose.heading_rad;
      percept.target_x_m = target.x_m;
      percept.target_y_m = target.y_m;

      cdb::Command command;
      cdb::ContextInputs inputs;
      int bbc;
      bool zero_weight;
      cdb::StepTrace trace;
      if (recording != nullptr) {
        trace = controller.step(percept);
        command = trace.command;
        inputs = trace.inputs;
        bbc = trace.bbc;
        zero_weight = trace.zero_weight;
      } else {
        const cdb::StepSummary s = controller.summary(percept);
        command = s.command;
        inputs = s.inputs;
        bbc = s.bbc;
        zero_weight = s.zero_weight;
      }
      // SPEC §6 DeltaWallSq: (d_left − d_right)²·dt while both walls are seen.
      double wall_term = 0.0;
      const bool both_walls = inputs.d_left_m < wall_seen_m && inputs.d_right_m < wall_seen_m;
      if (both_walls) {
        const double diff = inputs.d_left_m - inputs.d_right_m;
        wall_term = diff * diff * robot.dt_s;
      }

      Pose next = integrate_step(pose, {command.v_mps, command.omega_radps}, robot);
      // SPEC §2 collision: the move is undone; the heading change is kept (a disc turning about
      // its centre covers the same points, so that pose is free too), which lets the
      // controller turn away instead of repeating the same blocked command forever.
      const bool collided = disc_overlaps_any(geometry.grid, {next.x_m, next.y_m}, robot.radius_m);
      if (collided) {
        if (!in_contact) ++leg.collisions;  // one per contact episode
        next.x_m = pose.x_m;
        next.y_m = pose.y_m;
      }
      in_contact = collided;

      if (recording != nullptr) {
        recording->steps.push_back({static_cast<double>(step) * robot.dt_s, i, pose, trace, collided,
                                    full_ring.read(geometry, pose, options.noise, step)});
      }
      ++leg.steps_used;
      ++out.steps_per_bbc[static_cast<std::size_t>(bbc)];
      leg.zero_weight_steps += zero_weight ? 1 : 0;
      leg.delta_wall_sq_m2s += wall_term;
      ++step;

      // A fixed point: without noise the next step sees the same pose, hence the same percept,
      // command and outcome, until the leg's time runs out. Account for those steps at once,
      // with the same additions in the same order (so the same bits as stepping them).
      if (!noisy && recording == nullptr && next.x_m == pose.x_m && next.y_m == pose.y_m &&
          next.heading_rad == pose.heading_rad) {
        const int remaining = leg.steps_allowed - leg.steps_used;
        for (int k = 0; k < remaining; ++k) leg.delta_wall_sq_m2s += wall_term;
        leg.steps_used += remaining;
        out.steps_per_bbc[static_cast<std::size_t>(bbc)] += remaining;
        leg.zero_weight_steps += zero_weight ? remaining : 0;
        step += static_cast<std::uint64_t>(remaining);
        out.fast_forward_steps += remaining;
      }
      pose = next;
      d_goal = distance_m(pose, target);
    }
    leg.reached = d_goal < options.target_radius_m;
    leg.distance_left_m = leg.reached ? 0.0 : d_goal;
    if (!leg.reached) break;
  }
  // A target timed out: the rollout ends there. The later targets were never started: their
  // leg is the planned one (previous target -> target), none of it covered (Time = Way = 1).
  for (int k = i + 1; k < target_count; ++k) {
    TargetOutcome& leg = out.targets[static_cast<std::size_t>(k)];
    const Vec2 from = field.targets[static_cast<std::size_t>(k - 1)];
    const Vec2 to = field.targets[static_cast<std::size_t>(k)];
    leg.steps_allowed = steps_for(field.time_limit_s, robot.dt_s);
    leg.leg_length_m = std::hypot(to.x_m - from.x_m, to.y_m - from.y_m);
    leg.distance_left_m = leg.leg_length_m;
  }
  out.steps = static_cast<int>(step);
  out.final_pose = pose;
  return out;
}

}  // namespace psfc::eval
