#include "psfc/cdb/behaviours.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "psfc/io/json_reader.hpp"

namespace psfc::cdb {

namespace {

// Zero-order Takagi-Sugeno accumulation: output = sum(f * z) / sum(f), rule by rule, in the
// order of the FLL export (the order fuzzylite sums them).
struct WeightedAverage {
  double firing = 0.0;
  double v = 0.0;
  double omega = 0.0;
  void add(double f, double v_mps, double omega_radps) noexcept {
    firing += f;
    v += f * v_mps;
    omega += f * omega_radps;
  }
  Command result() const noexcept {
    if (!(firing > 0.0)) return {0.0, 0.0};
    return {v / firing, omega / firing};
  }
};

}  // namespace

// SPEC §4.6 goal seeking.
Command goal_command(const GoalParams& p, double distance_m, double bearing_rad, TNorm t) noexcept {
  const double near = ramp_down(distance_m, p.near_full_m, p.near_zero_m);
  const double far = ramp_up(distance_m, p.near_full_m, p.near_zero_m);
  const double ahead = triangle(bearing_rad, -p.side_peak_rad, 0.0, p.side_peak_rad);
  const double left = triangle(bearing_rad, 0.0, p.side_peak_rad, p.behind_full_rad);
  const double right = triangle(bearing_rad, -p.behind_full_rad, -p.side_peak_rad, 0.0);
  const double behind_left = ramp_up(bearing_rad, p.side_peak_rad, p.behind_full_rad);
  const double behind_right = ramp_down(bearing_rad, -p.behind_full_rad, -p.side_peak_rad);
  WeightedAverage out;
  out.add(t_norm(t, far, ahead), p.v_far_ahead_mps, 0.0);
  out.add(t_norm(t, far, left), p.v_far_side_mps, p.omega_far_side_radps);
  out.add(t_norm(t, far, right), p.v_far_side_mps, -p.omega_far_side_radps);
  out.add(t_norm(t, near, ahead), p.v_near_ahead_mps, 0.0);
  out.add(t_norm(t, near, left), p.v_near_side_mps, p.omega_near_side_radps);
  out.add(t_norm(t, near, right), p.v_near_side_mps, -p.omega_near_side_radps);
  out.add(behind_left, p.v_behind_mps, p.omega_behind_radps);
  out.add(behind_right, p.v_behind_mps, -p.omega_behind_radps);
  return out.result();
}

// SPEC §4.6 left wall following.
Command lwall_command(const WallParams& p, double distance_m, double wall_angle_m, TNorm t) noexcept {
  const double lo = p.reference_m - p.distance_band_m;
  const double hi = p.reference_m + p.distance_band_m;
  const std::array<double, 3> dist = {ramp_down(distance_m, lo, p.reference_m),
                                      triangle(distance_m, lo, p.reference_m, hi),
                                      ramp_up(distance_m, p.reference_m, hi)};
  const std::array<double, 3> angle = {ramp_down(wall_angle_m, -p.angle_band_m, 0.0),
                                       triangle(wall_angle_m, -p.angle_band_m, 0.0, p.angle_band_m),
                                       ramp_up(wall_angle_m, 0.0, p.angle_band_m)};
  WeightedAverage out;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      out.add(t_norm(t, dist[row], angle[col]), p.v_mps[3 * row + col], p.omega_radps[3 * row + col]);
    }
  }
  return out.result();
}

// rwall is lwall seen in a mirror: same terms on the mirrored inputs, omega negated.
Command rwall_command(const WallParams& p, double distance_m, double wall_angle_m, TNorm t) noexcept {
  const Command left = lwall_command(p, distance_m, wall_angle_m, t);
  return {left.v_mps, -left.omega_radps};
}

// SPEC §4.6 obstacle avoidance.
Command obs_command(const ObsParams& p, double front_m, double balance_m, TNorm t) noexcept {
  const double very_near = ramp_down(front_m, p.very_near_full_m, p.very_near_zero_m);
  const double clear = ramp_up(front_m, p.very_near_full_m, p.very_near_zero_m);
  const double left_freer = ramp_up(balance_m, 0.0, p.balance_band_m);
  const double balanced = triangle(balance_m, -p.balance_band_m, 0.0, p.balance_band_m);
  const double right_freer = ramp_down(balance_m, -p.balance_band_m, 0.0);
  WeightedAverage out;
  out.add(t_norm(t, clear, left_freer), p.v_clear_turn_mps, p.omega_clear_turn_radps);
  out.add(t_norm(t, clear, balanced), p.v_clear_balanced_mps, p.omega_clear_balanced_radps);
  out.add(t_norm(t, clear, right_freer), p.v_clear_turn_mps, -p.omega_clear_turn_radps);
  out.add(t_norm(t, very_near, left_freer), p.v_very_near_mps, p.omega_very_near_turn_radps);
  out.add(t_norm(t, very_near, balanced), p.v_very_near_mps, p.omega_very_near_balanced_radps);
  out.add(t_norm(t, very_near, right_freer), p.v_very_near_mps, -p.omega_very_near_turn_radps);
  return out.result();
}

BehaviourInputs behaviour_inputs(const Percept& percept, const ContextInputs& c) noexcept {
  const auto& s = percept.sonar_m;
  BehaviourInputs x{};
  x.goal_distance_m = c.d_goal_m;
  x.goal_bearing_rad = c.delta_goal_rad;
  x.left_distance_m = c.d_left_m;
  x.left_wall_angle_m = s[3] - s[5];
  x.right_distance_m = c.d_right_m;
  x.right_wall_angle_m = s[13] - s[11];
  x.front_distance_m = c.d_front_m;
  x.front_balance_m = std::min(s[1], s[2]) - std::min(s[15], s[14]);
  return x;
}

Command behaviour_command(const BehaviourParams& p, Behaviour b, const BehaviourInputs& x) noexcept {
  switch (b) {
    case Behaviour::obs: return obs_command(p.obs, x.front_distance_m, x.front_balance_m, p.t_norm);
    case Behaviour::lwall:
      return lwall_command(p.wall, x.left_distance_m, x.left_wall_angle_m, p.t_norm);
    case Behaviour::rwall:
      return rwall_command(p.wall, x.right_distance_m, x.right_wall_angle_m, p.t_norm);
    case Behaviour::goal:
      return goal_command(p.goal, x.goal_distance_m, x.goal_bearing_rad, p.t_norm);
  }
  return {0.0, 0.0};
}

// ---- the parameter vector: one table drives names, access and bounds ----

namespace {

enum class Kind { distance, angle, speed, turn };

template <class F>
void for_each_number(BehaviourParams& p, F&& f) {
  constexpr double pi = std::numbers::pi;
  f("goal.near_full_m", p.goal.near_full_m, Kind::distance, 0.0, 3.0);
  f("goal.near_zero_m", p.goal.near_zero_m, Kind::distance, 0.0, 3.0);
  f("goal.side_peak_rad", p.goal.side_peak_rad, Kind::angle, 0.0, pi);
  f("goal.behind_full_rad", p.goal.behind_full_rad, Kind::angle, 0.0, pi);
  f("goal.v_far_ahead_mps", p.goal.v_far_ahead_mps, Kind::speed, 0.0, kMaxSpeedMps);
  f("goal.v_far_side_mps", p.goal.v_far_side_mps, Kind::speed, 0.0, kMaxSpeedMps);
  f("goal.v_near_ahead_mps", p.goal.v_near_ahead_mps, Kind::speed, 0.0, kMaxSpeedMps);
  f("goal.v_near_side_mps", p.goal.v_near_side_mps, Kind::speed, 0.0, kMaxSpeedMps);
  f("goal.v_behind_mps", p.goal.v_behind_mps, Kind::speed, 0.0, kMaxSpeedMps);
  f("goal.omega_far_side_radps", p.goal.omega_far_side_radps, Kind::turn, -kMaxTurnRateRadps, kMaxTurnRateRadps);
  f("goal.omega_near_side_radps", p.goal.omega_near_side_radps, Kind::turn, -kMaxTurnRateRadps, kMaxTurnRateRadps);
  f("goal.omega_behind_radps", p.goal.omega_behind_radps, Kind::turn, -kMaxTurnRateRadps, kMaxTurnRateRadps);
  f("wall.reference_m", p.wall.reference_m, Kind::distance, 0.0, 2.0);
  f("wall.distance_band_m", p.wall.distance_band_m, Kind::distance, 0.0, 1.0);
  f("wall.angle_band_m", p.wall.angle_band_m, Kind::distance, 0.0, 1.0);
  for (int i = 0; i < 9; ++i) {
    f("wall.v_mps[" + std::to_string(i) + "]", p.wall.v_mps[i], Kind::speed, 0.0, kMaxSpeedMps);
  }
  for (int i = 0; i < 9; ++i) {
    f("wall.omega_radps[" + std::to_string(i) + "]", p.wall.omega_radps[i], Kind::turn,
      -kMaxTurnRateRadps, kMaxTurnRateRadps);
  }
  f("obs.very_near_full_m", p.obs.very_near_full_m, Kind::distance, 0.0, 2.0);
  f("obs.very_near_zero_m", p.obs.very_near_zero_m, Kind::distance, 0.0, 2.0);
  f("obs.balance_band_m", p.obs.balance_band_m, Kind::distance, 0.0, 2.0);
  f("obs.v_clear_turn_mps", p.obs.v_clear_turn_mps, Kind::speed, 0.0, kMaxSpeedMps);
  f("obs.v_clear_balanced_mps", p.obs.v_clear_balanced_mps, Kind::speed, 0.0, kMaxSpeedMps);
  f("obs.v_very_near_mps", p.obs.v_very_near_mps, Kind::speed, 0.0, kMaxSpeedMps);
  f("obs.omega_clear_turn_radps", p.obs.omega_clear_turn_radps, Kind::turn, -kMaxTurnRateRadps, kMaxTurnRateRadps);
  f("obs.omega_clear_balanced_radps", p.obs.omega_clear_balanced_radps, Kind::turn, -kMaxTurnRateRadps, kMaxTurnRateRadps);
  f("obs.omega_very_near_turn_radps", p.obs.omega_very_near_turn_radps, Kind::turn, -kMaxTurnRateRadps, kMaxTurnRateRadps);
  f("obs.omega_very_near_balanced_radps", p.obs.omega_very_near_balanced_radps, Kind::turn, -kMaxTurnRateRadps, kMaxTurnRateRadps);
}

[[noreturn]] void invalid(const std::string& what) {
  throw std::invalid_argument("behaviour parameters: " + what);
}

void require_less(const char* lo_name, double lo, const char* hi_name, double hi) {
  if (!(lo < hi)) {
    invalid(std::string(lo_name) + " (" + std::to_string(lo) + ") must be below " + hi_name +
            " (" + std::to_string(hi) + ")");
  }
}

}  // namespace

void BehaviourParams::validate() const {
  BehaviourParams copy = *this;
  for_each_number(copy, [](const std::string& name, double& x, Kind kind, double, double) {
    if (!std::isfinite(x)) invalid(name + " is not finite");
    switch (kind) {
      case Kind::distance:
      case Kind::angle:
        if (!(x >= 0.0)) invalid(name + " must not be negative, got " + std::to_string(x));
        break;
      case Kind::speed:
        if (!(x >= 0.0 && x <= kMaxSpeedMps)) invalid(name + " must be in [0, 0.5] m/s, got " + std::to_string(x));
        break;
      case Kind::turn:
        if (!(std::abs(x) <= kMaxTurnRateRadps)) invalid(name + " must be in [-1, 1] rad/s, got " + std::to_string(x));
        break;
    }
  });
  require_less("goal.near_full_m", goal.near_full_m, "goal.near_zero_m", goal.near_zero_m);
  require_less("0", 0.0, "goal.side_peak_rad", goal.side_peak_rad);
  require_less("goal.side_peak_rad", goal.side_peak_rad, "goal.behind_full_rad", goal.behind_full_rad);
  if (goal.behind_full_rad > std::numbers::pi) invalid("goal.behind_full_rad must not exceed pi");
  require_less("0", 0.0, "wall.distance_band_m", wall.distance_band_m);
  require_less("wall.distance_band_m", wall.distance_band_m, "wall.reference_m", wall.reference_m);
  require_less("0", 0.0, "wall.angle_band_m", wall.angle_band_m);
  require_less("obs.very_near_full_m", obs.very_near_full_m, "obs.very_near_zero_m", obs.very_near_zero_m);
  require_less("0", 0.0, "obs.balance_band_m", obs.balance_band_m);
}

std::vector<double> BehaviourParams::to_vector() const {
  std::vector<double> out;
  BehaviourParams copy = *this;
  for_each_number(copy, [&](const std::string&, double& x, Kind, double, double) { out.push_back(x); });
  return out;
}

BehaviourParams BehaviourParams::from_vector(std::span<const double> values, TNorm t_norm) {
  BehaviourParams p;
  p.t_norm = t_norm;
  const std::size_t expected = parameter_names().size();
  if (values.size() != expected) {
    invalid("expected " + std::to_string(expected) + " numbers, got " + std::to_string(values.size()));
  }
  std::size_t i = 0;
  for_each_number(p, [&](const std::string&, double& x, Kind, double, double) { x = values[i++]; });
  p.validate();
  return p;
}

BehaviourParams BehaviourParams::repaired(std::span<const double> values, TNorm t_norm) {
  const std::size_t expected = parameter_names().size();
  if (values.size() != expected) {
    invalid("expected " + std::to_string(expected) + " numbers, got " + std::to_string(values.size()));
  }
  BehaviourParams p;
  p.t_norm = t_norm;
  std::size_t i = 0;
  for_each_number(p, [&](const std::string& name, double& x, Kind, double lo, double hi) {
    const double v = values[i++];
    if (!std::isfinite(v)) invalid(name + " is not finite");
    x = std::clamp(v, lo, hi);
  });
  const auto bounds = parameter_bounds();
  const auto names = parameter_names();
  const auto range_of = [&](const char* name) {
    return bounds[static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin())];
  };
  const auto positive = [](double& width) {
    if (width < kRepairGap) width = kRepairGap;
  };
  // `floor`: the least the lower value may be (kRepairGap for a width that must be positive).
  const auto ordered = [&](double& lower, double& upper, double floor, const char* upper_name) {
    if (lower < upper && lower >= floor) return;
    if (lower > upper) std::swap(lower, upper);
    lower = std::max(lower, floor);
    if (upper - lower >= kRepairGap) return;
    const double top = range_of(upper_name).second;
    if (lower + kRepairGap <= top) {
      upper = lower + kRepairGap;
    } else {
      upper = top;
      lower = top - kRepairGap;
    }
  };
  positive(p.wall.angle_band_m);
  positive(p.obs.balance_band_m);
  ordered(p.goal.near_full_m, p.goal.near_zero_m, 0.0, "goal.near_zero_m");
  ordered(p.goal.side_peak_rad, p.goal.behind_full_rad, kRepairGap, "goal.behind_full_rad");
  ordered(p.wall.distance_band_m, p.wall.reference_m, kRepairGap, "wall.reference_m");
  ordered(p.obs.very_near_full_m, p.obs.very_near_zero_m, 0.0, "obs.very_near_zero_m");
  p.validate();
  return p;
}

std::vector<std::string> BehaviourParams::parameter_names() {
  std::vector<std::string> out;
  BehaviourParams p;
  for_each_number(p, [&](const std::string& name, double&, Kind, double, double) { out.push_back(name); });
  return out;
}

std::vector<std::pair<double, double>> BehaviourParams::parameter_bounds() {
  std::vector<std::pair<double, double>> out;
  BehaviourParams p;
  for_each_number(p, [&](const std::string&, double&, Kind, double lo, double hi) { out.emplace_back(lo, hi); });
  return out;
}

// ---- JSON: {"t_norm": "min", "goal": {...}, "wall": {..., "v_mps": [9], ...}, "obs": {...}} ----

nlohmann::json to_json(const BehaviourParams& params) {
  nlohmann::json out = nlohmann::json::object();
  out["t_norm"] = params.t_norm == TNorm::min ? "min" : "product";
  BehaviourParams copy = params;
  for_each_number(copy, [&](const std::string& name, double& x, Kind, double, double) {
    const auto dot = name.find('.');
    const std::string group = name.substr(0, dot);
    std::string key = name.substr(dot + 1);
    const auto bracket = key.find('[');
    if (bracket == std::string::npos) {
      out[group][key] = x;
    } else {
      out[group][key.substr(0, bracket)].push_back(x);
    }
  });
  return out;
}

BehaviourParams behaviour_params_from_json(const nlohmann::json& json, const std::string& file,
                                           const std::string& json_path) {
  io::JsonObjectReader root(json, file, json_path);
  BehaviourParams p;
  p.t_norm = root.choice_or("t_norm", "min", {"min", "product"}) == "min" ? TNorm::min : TNorm::product;
  for (const char* group : {"goal", "wall", "obs"}) {
    if (!root.has(group)) {
      (void)root.optional_value(group);
      continue;
    }
    io::JsonObjectReader reader = root.object(group);
    std::vector<std::string> arrays_read;
    for_each_number(p, [&](const std::string& name, double& x, Kind, double, double) {
      const auto dot = name.find('.');
      if (name.substr(0, dot) != group) return;
      std::string key = name.substr(dot + 1);
      const auto bracket = key.find('[');
      if (bracket == std::string::npos) {
        x = reader.number_or(key, x);
        return;
      }
      const std::string array_key = key.substr(0, bracket);
      const int index = std::stoi(key.substr(bracket + 1));
      if (!reader.has(array_key)) {
        (void)reader.optional_value(array_key);
        return;
      }
      const std::vector<double> values = reader.number_array(array_key, 9);
      x = values[static_cast<std::size_t>(index)];
    });
    reader.finish();
  }
  root.finish();
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw io::InputError(file, json_path, e.what());
  }
  return p;
}

}  // namespace psfc::cdb
