// A recorded rollout as a table: one row per simulated step, the columns a researcher plots
// (pose, command, bbc, behaviour weights, sonar ranges, context inputs, collisions). What
// `psfc-eval --trace DIR` writes as CSV and the Python module returns as arrays.
//
//   psfc::eval::Recording recording;
//   (void)psfc::eval::rollout(world, controller, {}, &recording);
//   std::string csv = psfc::eval::trace_csv(recording);   // header line + one line per step
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "psfc/eval/rollout.hpp"

namespace psfc::eval {

/// Columns, units in the names: t_s (time at the start of the step), x_m, y_m, theta_rad (the
/// pose at the start of the step), v_mps, omega_radps (the fused command of the step), bbc,
/// w_obs, w_lwall, w_rwall, w_goal (behaviour weights, 0 when not active), sonar_0_m ..
/// sonar_15_m (sonar k at bearing k·22.5° CCW from the heading, 5 = no echo), d_front_m,
/// d_left_m, d_right_m, d_goal_m, delta_goal_rad (the context inputs, SPEC §2), collision (1:
/// the step's move was reverted), target (index of the current target).
inline constexpr std::size_t kTraceColumnCount = 34;
[[nodiscard]] std::span<const std::string_view, kTraceColumnCount> trace_columns() noexcept;

using TraceRow = std::array<double, kTraceColumnCount>;
/// One row per recorded step, in trace_columns() order.
[[nodiscard]] std::vector<TraceRow> trace_rows(const Recording& recording);
/// The same as CSV: a header line, then one line per step, numbers with 17 significant digits
/// (they read back to the same doubles).
[[nodiscard]] std::string trace_csv(const Recording& recording);

}  // namespace psfc::eval
