#include "psfc/eval/trace.hpp"

#include <cstdio>

namespace psfc::eval {
namespace {

constexpr std::array<std::string_view, kTraceColumnCount> kColumns = {
    "t_s",        "x_m",        "y_m",        "theta_rad",  "v_mps",      "omega_radps", "bbc",
    "w_obs",      "w_lwall",    "w_rwall",    "w_goal",     "sonar_0_m",  "sonar_1_m",   "sonar_2_m",
    "sonar_3_m",  "sonar_4_m",  "sonar_5_m",  "sonar_6_m",  "sonar_7_m",  "sonar_8_m",   "sonar_9_m",
    "sonar_10_m", "sonar_11_m", "sonar_12_m", "sonar_13_m", "sonar_14_m", "sonar_15_m",  "d_front_m",
    "d_left_m",   "d_right_m",  "d_goal_m",   "delta_goal_rad", "collision", "target"};

}  // namespace

std::span<const std::string_view, kTraceColumnCount> trace_columns() noexcept { return kColumns; }

std::vector<TraceRow> trace_rows(const Recording& recording) {
  std::vector<TraceRow> rows;
  rows.reserve(recording.steps.size());
  for (const StepRecord& s : recording.steps) {
    TraceRow r{};
    std::size_t k = 0;
    r[k++] = s.t_s;
    r[k++] = s.pose.x_m;
    r[k++] = s.pose.y_m;
    r[k++] = s.pose.heading_rad;
    r[k++] = s.trace.command.v_mps;
    r[k++] = s.trace.command.omega_radps;
    r[k++] = s.trace.bbc;
    for (const double w : s.trace.weights) r[k++] = w;
    for (const double d : s.sonar_m) r[k++] = d;
    r[k++] = s.trace.inputs.d_front_m;
    r[k++] = s.trace.inputs.d_left_m;
    r[k++] = s.trace.inputs.d_right_m;
    r[k++] = s.trace.inputs.d_goal_m;
    r[k++] = s.trace.inputs.delta_goal_rad;
    r[k++] = s.collided ? 1.0 : 0.0;
    r[k++] = s.target;
    rows.push_back(r);
  }
  return rows;
}

std::string trace_csv(const Recording& recording) {
  std::string out;
  for (std::size_t k = 0; k < kTraceColumnCount; ++k) {
    out += kColumns[k];
    out += k + 1 < kTraceColumnCount ? ',' : '\n';
  }
  char number[32];
  for (const TraceRow& r : trace_rows(recording)) {
    for (std::size_t k = 0; k < kTraceColumnCount; ++k) {
      std::snprintf(number, sizeof number, "%.17g", r[k]);
      out += number;
      out += k + 1 < kTraceColumnCount ? ',' : '\n';
    }
  }
  return out;
}

}  // namespace psfc::eval
