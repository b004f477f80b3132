#pragma once
// The four behaviours (SPEC §4.6): small zero-order Takagi-Sugeno controllers. Each input has a
// few trapezoid/triangle terms that partition [0, 1] (they sum to 1 everywhere), each rule has
// constant consequents for v and omega, a rule fires with the T-norm (BehaviourParams::t_norm,
// min by default, independent of the context rules' T-norm) of its antecedent memberships, and
// the output is the firing-weighted average of the consequents. Every consequent is within
// 0 <= v <= 0.5 m/s and |omega| <= 1 rad/s, so every output is too (it is a convex combination).
//
// Terms used below ("down(x; full, zero)" = 1 for x <= full, linear, 0 for x >= zero;
// "up(x; zero, full)" = its mirror; "tri(x; a, b, c)" = triangle with peak at b):
//
// goal   inputs d_goal [m], delta_goal [rad]
//        NEAR = down(d; near_full, near_zero), FAR = up(d; near_full, near_zero)
//        AHEAD = tri(delta; -side_peak, 0, side_peak),
//        LEFT = tri(delta; 0, side_peak, behind_full), RIGHT = its mirror,
//        BEHIND_LEFT = up(delta; side_peak, behind_full), BEHIND_RIGHT = its mirror
//        rules: FAR&AHEAD, FAR&LEFT, FAR&RIGHT, NEAR&AHEAD, NEAR&LEFT, NEAR&RIGHT,
//               BEHIND_LEFT (turn on the spot, CCW), BEHIND_RIGHT (CW)
// lwall  inputs the left distance d_left [m] and the wall angle, sonar 67.5 deg minus sonar
//        112.5 deg [m] (< 0: the wall comes nearer ahead, the robot heads toward it)
//        CLOSE = down(d; ref-band, ref), HOLD = tri(d; ref-band, ref, ref+band),
//        FAR = up(d; ref, ref+band); TOWARD = down(a; -angle_band, 0),
//        PARALLEL = tri(a; -angle_band, 0, angle_band), AWAY = up(a; 0, angle_band)
//        rules: the 3x3 table distance x angle, consequents WallParams::v_mps / omega_radps
// rwall  the exact mirror of lwall: the same WallParams on d_right and sonar -67.5 minus sonar
//        -112.5, with omega negated.
// obs    inputs d_front [m] and the front balance, min(sonar 22.5, 45 deg) minus
//        min(sonar -22.5, -45 deg) [m] (> 0: the left diagonal is freer). SPEC §4.6 names the
//        two diagonal distances as inputs; obs reads both but, as a deviation, its rules take
//        their difference, so "turn toward the freer side" is one term.
//        VERY_NEAR = down(f; very_near_full, very_near_zero), CLEAR = up(...);
//        RIGHT_FREER = down(b; -balance_band, 0), BALANCED = tri(b; -band, 0, band),
//        LEFT_FREER = up(b; 0, balance_band)
//        rules: CLEAR&LEFT_FREER, CLEAR&BALANCED, CLEAR&RIGHT_FREER, VERY_NEAR&LEFT_FREER,
//               VERY_NEAR&BALANCED, VERY_NEAR&RIGHT_FREER
//        When the diagonals balance, obs goes straight (slowly) while clear and turns on the
//        spot counter-clockwise when very near. That fixed tie-break means that, very near and
//        within |balance| < balance_band / 3 (0.1 m), obs may turn toward the slightly nearer
//        side; while clear, omega always has the sign of the balance.
//
// If no rule fires (only possible with hand-made parameters that leave gaps), the output is (0, 0).

#include <array>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "psfc/cdb/bbc.hpp"
#include "psfc/cdb/context.hpp"
#include "psfc/cdb/memberships.hpp"
#include "psfc/cdb/percept.hpp"

namespace psfc::cdb {

inline constexpr double kMaxSpeedMps = 0.5;     // SPEC §2 limit on v
inline constexpr double kMaxTurnRateRadps = 1.0;  // SPEC §2 limit on |omega|

struct GoalParams {
  double near_full_m = 0.3;                        // d_goal at or below which NEAR = 1 [m]
  double near_zero_m = 1.0;                        // d_goal at or above which NEAR = 0 [m]
  double side_peak_rad = std::numbers::pi / 6.0;   // |delta| where AHEAD = 0 and LEFT/RIGHT = 1
  double behind_full_rad = std::numbers::pi / 2.0; // |delta| from which BEHIND = 1 [rad]
  double v_far_ahead_mps = 0.5;     // FAR & AHEAD: full speed [m/s]
  double v_far_side_mps = 0.25;     // FAR & LEFT/RIGHT [m/s]
  double v_near_ahead_mps = 0.15;   // NEAR & AHEAD: slow approach [m/s]
  double v_near_side_mps = 0.05;    // NEAR & LEFT/RIGHT [m/s]
  double v_behind_mps = 0.0;        // BEHIND: turn on the spot [m/s]
  double omega_far_side_radps = 0.6;   // FAR & LEFT; FAR & RIGHT uses the negation [rad/s]
  double omega_near_side_radps = 0.8;  // NEAR & LEFT; NEAR & RIGHT uses the negation [rad/s]
  double omega_behind_radps = 1.0;     // BEHIND_LEFT; BEHIND_RIGHT uses the negation [rad/s]
  friend bool operator==(const GoalParams&, const GoalParams&) = default;
};

// Distance terms (rows): CLOSE, HOLD, FAR; angle terms (columns): TOWARD, PARALLEL, AWAY.
// Index [3 * row + column]. Consequents are for the LEFT wall; rwall negates omega.
struct WallParams {
  double reference_m = 0.5;       // distance held from the wall, body surface [m] (SPEC §4.6)
  double distance_band_m = 0.2;   // CLOSE is 1 at reference - band, FAR at reference + band [m]
  double angle_band_m = 0.15;     // |front - rear| at which TOWARD / AWAY are 1 [m]
  std::array<double, 9> v_mps = {0.15, 0.25, 0.35,  // CLOSE: toward, parallel, away [m/s]
                                 0.3, 0.4, 0.3,     // HOLD
                                 0.35, 0.3, 0.25};  // FAR
  std::array<double, 9> omega_radps = {-1.0, -0.5, 0.0,  // CLOSE: turn away from the wall
                                       -0.4, 0.0, 0.4,   // HOLD: align with it
                                       0.0, 0.4, 0.8};   // FAR: turn toward it [rad/s]
  friend bool operator==(const WallParams&, const WallParams&) = default;
};

struct ObsParams {
  double very_near_full_m = 0.3;   // d_front at or below which VERY_NEAR = 1 [m]
  double very_near_zero_m = 0.6;   // d_front at or above which VERY_NEAR = 0 [m]
  double balance_band_m = 0.3;     // |balance| at which LEFT_FREER / RIGHT_FREER = 1 [m]
  double v_clear_turn_mps = 0.25;      // CLEAR & a freer side [m/s]
  double v_clear_balanced_mps = 0.15;  // CLEAR & BALANCED [m/s]
  double v_very_near_mps = 0.0;        // VERY_NEAR: turn on the spot [m/s]
  double omega_clear_turn_radps = 0.8;       // CLEAR & LEFT_FREER (RIGHT_FREER: negated) [rad/s]
  double omega_clear_balanced_radps = 0.0;   // CLEAR & BALANCED [rad/s]
  double omega_very_near_turn_radps = 1.0;   // VERY_NEAR & LEFT_FREER (RIGHT_FREER: negated)
  double omega_very_near_balanced_radps = 0.5;  // VERY_NEAR & BALANCED: the tie-break [rad/s]
  friend bool operator==(const ObsParams&, const ObsParams&) = default;
};

// Every breakpoint and consequent of the four behaviours, in one place (tuned by a later PSO).
struct BehaviourParams {
  GoalParams goal;   // goal seeking
  WallParams wall;   // lwall, and mirrored rwall
  ObsParams obs;     // obstacle avoidance
  TNorm t_norm = TNorm::min;  // conjunction of the behaviours' rule antecedents

  // Throws std::invalid_argument naming the first bad field: breakpoints not ordered or not
  // positive, consequents outside the limits of SPEC §2, non-finite values.
  void validate() const;

  // The numbers as a flat vector (t_norm excluded), in the order of parameter_names().
  std::vector<double> to_vector() const;
  // Sets the numbers from such a vector (keeps t_norm), then validates.
  static BehaviourParams from_vector(std::span<const double> values, TNorm t_norm = TNorm::min);
  static std::vector<std::string> parameter_names();  // "goal.near_full_m", "wall.v_mps[4]", ...
  // A box for a continuous search: breakpoints within sensible ranges, consequents within the
  // limits. A point in the box may still fail validate() (e.g. near_full >= near_zero).
  static std::vector<std::pair<double, double>> parameter_bounds();
  // Any vector of parameter_names().size() finite numbers made valid, so that a search over the
  // box wastes no evaluation on a penalty (std::invalid_argument for a wrong length or a
  // non-finite number). The rule, in this order:
  //   1. each number is clamped to its parameter_bounds() range;
  //   2. a width that must be positive (wall.angle_band_m, obs.balance_band_m) and is below
  //      kRepairGap becomes kRepairGap;
  //   3. each ordered pair (goal.near_full_m < goal.near_zero_m, goal.side_peak_rad <
  //      goal.behind_full_rad, wall.distance_band_m < wall.reference_m, obs.very_near_full_m <
  //      obs.very_near_zero_m) that is out of order is sorted, its lower value raised to
  //      kRepairGap where it must be positive (side_peak, distance_band), and when the two are
  //      then closer than kRepairGap the upper one is moved up to lower + kRepairGap (or, at the
  //      top of its range, the lower one down).
  // A point of the box that already passes validate() comes back unchanged, so repair never
  // moves a point the search may legitimately hold, and repairing twice changes nothing more.
  static BehaviourParams repaired(std::span<const double> values, TNorm t_norm = TNorm::min);
  static constexpr double kRepairGap = 0.01;  // [m] or [rad]: the narrowest term repair makes
  friend bool operator==(const BehaviourParams&, const BehaviourParams&) = default;
};

nlohmann::json to_json(const BehaviourParams& params);
// Strict: unknown keys and bad values give InputError; missing keys keep the defaults.
BehaviourParams behaviour_params_from_json(const nlohmann::json& json, const std::string& file,
                                           const std::string& json_path = "");

// The behaviours' own inputs, derived from a percept (beside the context inputs).
struct BehaviourInputs {
  double goal_distance_m;     // d_goal [m]
  double goal_bearing_rad;    // delta_goal, (-pi, pi] [rad]
  double left_distance_m;     // d_left [m]
  double left_wall_angle_m;   // sonar 67.5 deg minus sonar 112.5 deg [m]
  double right_distance_m;    // d_right [m]
  double right_wall_angle_m;  // sonar -67.5 deg minus sonar -112.5 deg [m]
  double front_distance_m;    // d_front [m]
  double front_balance_m;     // min(sonar 22.5, 45) minus min(sonar -22.5, -45) [m]
};
BehaviourInputs behaviour_inputs(const Percept& percept, const ContextInputs& context) noexcept;

Command goal_command(const GoalParams& p, double distance_m, double bearing_rad, TNorm t) noexcept;
Command lwall_command(const WallParams& p, double distance_m, double wall_angle_m, TNorm t) noexcept;
Command rwall_command(const WallParams& p, double distance_m, double wall_angle_m, TNorm t) noexcept;
Command obs_command(const ObsParams& p, double front_m, double balance_m, TNorm t) noexcept;
Command behaviour_command(const BehaviourParams& p, Behaviour b, const BehaviourInputs& x) noexcept;

// The terms, exactly as fuzzylite computes Trapezoid(-inf, -inf, full, zero),
// Trapezoid(zero, full, inf, inf) and Triangle(a, b, c).
inline double ramp_down(double x, double full, double zero) noexcept {
  if (x <= full) return 1.0;
  if (x < zero) return (zero - x) / (zero - full);
  return 0.0;
}
inline double ramp_up(double x, double zero, double full) noexcept {
  if (x <= zero) return 0.0;
  if (x < full) return (x - zero) / (full - zero);
  return 1.0;
}
inline double triangle(double x, double a, double b, double c) noexcept {
  if (x <= a || x >= c) return 0.0;
  if (x == b) return 1.0;
  if (x < b) return (x - a) / (b - a);
  return (c - x) / (c - b);
}

}  // namespace psfc::cdb
