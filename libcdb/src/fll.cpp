#include "psfc/cdb/fll.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace psfc::cdb {

namespace {

// Shortest text that reads back as the same double (fuzzylite parses it with strtod).
std::string num(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  return std::string(buffer, end);
}

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Term {
  std::string name;
  std::string shape;  // "Trapezoid" or "Triangle"
  std::vector<double> vertices;
};
Term down(std::string name, double full, double zero) { return {std::move(name), "Trapezoid", {-kInf, -kInf, full, zero}}; }
Term up(std::string name, double zero, double full) { return {std::move(name), "Trapezoid", {zero, full, kInf, kInf}}; }
Term tri(std::string name, double a, double b, double c) { return {std::move(name), "Triangle", {a, b, c}}; }

struct Rule {
  std::string name;                        // also the name of its consequent terms
  std::vector<std::pair<std::string, std::string>> antecedent;  // (variable, term)
  double v_mps;
  double omega_radps;
};

class FllWriter {
 public:
  explicit FllWriter(const std::string& engine, const std::string& comment) {
    out_ << "# " << comment << "\n";
    out_ << "# Exported by libcdb (psfc::cdb::to_fll); zero-order Takagi-Sugeno.\n";
    out_ << "Engine: " << engine << "\n";
  }
  void input(const std::string& name, double lo, double hi, const std::vector<Term>& terms) {
    out_ << "InputVariable: " << name << "\n  enabled: true\n  range: " << num(lo) << " " << num(hi)
         << "\n  lock-range: false\n";
    for (const Term& t : terms) {
      out_ << "  term: " << t.name << " " << t.shape;
      for (double v : t.vertices) out_ << " " << num(v);
      out_ << "\n";
    }
  }
  void outputs_and_rules(const std::vector<Rule>& rules, TNorm conjunction) {
    output("v", 0.0, kMaxSpeedMps, rules, true);
    output("omega", -kMaxTurnRateRadps, kMaxTurnRateRadps, rules, false);
    out_ << "RuleBlock: rules\n  enabled: true\n  conjunction: "
         << (conjunction == TNorm::min ? "Minimum" : "AlgebraicProduct")
         << "\n  disjunction: none\n  implication: none\n  activation: General\n";
    for (const Rule& r : rules) {
      out_ << "  rule: if ";
      for (std::size_t i = 0; i < r.antecedent.size(); ++i) {
        out_ << (i ? " and " : "") << r.antecedent[i].first << " is " << r.antecedent[i].second;
      }
      out_ << " then v is " << r.name << " and omega is " << r.name << "\n";
    }
  }
  std::string str() const { return out_.str(); }

 private:
  void output(const std::string& name, double lo, double hi, const std::vector<Rule>& rules, bool is_v) {
    out_ << "OutputVariable: " << name << "\n  enabled: true\n  range: " << num(lo) << " " << num(hi)
         << "\n  lock-range: false\n  aggregation: none\n  defuzzifier: WeightedAverage TakagiSugeno\n"
         << "  default: 0\n  lock-previous: false\n";
    for (const Rule& r : rules) {
      out_ << "  term: " << r.name << " Constant " << num(is_v ? r.v_mps : r.omega_radps) << "\n";
    }
  }
  std::ostringstream out_;
};

std::string goal_fll(const GoalParams& p, TNorm t) {
  FllWriter w("goal", "goal seeking (SPEC 4.6): inputs d_goal [m], delta_goal [rad]");
  w.input("d_goal", 0.0, 15.0, {down("near", p.near_full_m, p.near_zero_m), up("far", p.near_full_m, p.near_zero_m)});
  w.input("delta_goal", -std::numbers::pi, std::numbers::pi,
          {down("behind_right", -p.behind_full_rad, -p.side_peak_rad),
           tri("right", -p.behind_full_rad, -p.side_peak_rad, 0.0),
           tri("ahead", -p.side_peak_rad, 0.0, p.side_peak_rad),
           tri("left", 0.0, p.side_peak_rad, p.behind_full_rad),
           up("behind_left", p.side_peak_rad, p.behind_full_rad)});
  w.outputs_and_rules(
      {{"far_ahead", {{"d_goal", "far"}, {"delta_goal", "ahead"}}, p.v_far_ahead_mps, 0.0},
       {"far_left", {{"d_goal", "far"}, {"delta_goal", "left"}}, p.v_far_side_mps, p.omega_far_side_radps},
       {"far_right", {{"d_goal", "far"}, {"delta_goal", "right"}}, p.v_far_side_mps, -p.omega_far_side_radps},
       {"near_ahead", {{"d_goal", "near"}, {"delta_goal", "ahead"}}, p.v_near_ahead_mps, 0.0},
       {"near_left", {{"d_goal", "near"}, {"delta_goal", "left"}}, p.v_near_side_mps, p.omega_near_side_radps},
       {"near_right", {{"d_goal", "near"}, {"delta_goal", "right"}}, p.v_near_side_mps, -p.omega_near_side_radps},
       {"behind_left", {{"delta_goal", "behind_left"}}, p.v_behind_mps, p.omega_behind_radps},
       {"behind_right", {{"delta_goal", "behind_right"}}, p.v_behind_mps, -p.omega_behind_radps}},
      t);
  return w.str();
}

std::string wall_fll(const WallParams& p, TNorm t, bool left) {
  const std::string side = left ? "left" : "right";
  FllWriter w(left ? "lwall" : "rwall",
              side + " wall following (SPEC 4.6): inputs d_" + side + " [m], wall_angle_" + side +
                  " = front minus rear side sonar [m]" + (left ? "" : "; the mirror of lwall"));
  const double lo = p.reference_m - p.distance_band_m;
  const double hi = p.reference_m + p.distance_band_m;
  const std::string distance = "d_" + side;
  const std::string angle = "wall_angle_" + side;
  w.input(distance, 0.0, 5.0, {down("close", lo, p.reference_m), tri("hold", lo, p.reference_m, hi), up("far", p.reference_m, hi)});
  w.input(angle, -5.0, 5.0,
          {down("toward", -p.angle_band_m, 0.0), tri("parallel", -p.angle_band_m, 0.0, p.angle_band_m),
           up("away", 0.0, p.angle_band_m)});
  const char* rows[] = {"close", "hold", "far"};
  const char* cols[] = {"toward", "parallel", "away"};
  std::vector<Rule> rules;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const double omega = p.omega_radps[3 * r + c];
      rules.push_back({std::string(rows[r]) + "_" + cols[c], {{distance, rows[r]}, {angle, cols[c]}},
                       p.v_mps[3 * r + c], left ? omega : -omega});
    }
  }
  w.outputs_and_rules(rules, t);
  return w.str();
}

std::string obs_fll(const ObsParams& p, TNorm t) {
  FllWriter w("obs", "obstacle avoidance (SPEC 4.6): inputs d_front [m], front_balance = "
                     "min(sonar 22.5, 45 deg) - min(sonar -22.5, -45 deg) [m]");
  w.input("d_front", 0.0, 5.0, {down("very_near", p.very_near_full_m, p.very_near_zero_m), up("clear", p.very_near_full_m, p.very_near_zero_m)});
  w.input("front_balance", -5.0, 5.0,
          {down("right_freer", -p.balance_band_m, 0.0), tri("balanced", -p.balance_band_m, 0.0, p.balance_band_m),
           up("left_freer", 0.0, p.balance_band_m)});
  w.outputs_and_rules(
      {{"clear_left", {{"d_front", "clear"}, {"front_balance", "left_freer"}}, p.v_clear_turn_mps, p.omega_clear_turn_radps},
       {"clear_balanced", {{"d_front", "clear"}, {"front_balance", "balanced"}}, p.v_clear_balanced_mps, p.omega_clear_balanced_radps},
       {"clear_right", {{"d_front", "clear"}, {"front_balance", "right_freer"}}, p.v_clear_turn_mps, -p.omega_clear_turn_radps},
       {"very_near_left", {{"d_front", "very_near"}, {"front_balance", "left_freer"}}, p.v_very_near_mps, p.omega_very_near_turn_radps},
       {"very_near_balanced", {{"d_front", "very_near"}, {"front_balance", "balanced"}}, p.v_very_near_mps, p.omega_very_near_balanced_radps},
       {"very_near_right", {{"d_front", "very_near"}, {"front_balance", "right_freer"}}, p.v_very_near_mps, -p.omega_very_near_turn_radps}},
      t);
  return w.str();
}

}  // namespace

std::string to_fll(const BehaviourParams& params, Behaviour behaviour, TNorm conjunction) {
  switch (behaviour) {
    case Behaviour::goal: return goal_fll(params.goal, conjunction);
    case Behaviour::lwall: return wall_fll(params.wall, conjunction, true);
    case Behaviour::rwall: return wall_fll(params.wall, conjunction, false);
    case Behaviour::obs: return obs_fll(params.obs, conjunction);
  }
  return {};
}

std::string to_fll(const BehaviourParams& params, Behaviour behaviour) {
  return to_fll(params, behaviour, params.t_norm);
}

}  // namespace psfc::cdb
