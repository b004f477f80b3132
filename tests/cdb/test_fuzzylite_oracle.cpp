// ORACLE: the four behaviours built independently with the fuzzylite 6.0 C++ API agree with
// libcdb to 1e-12 on grids that cross every term's flanks; the FLL export imports into
// fuzzylite and gives the same outputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <fl/Headers.h>

#include "psfc/cdb/cdb.hpp"

using namespace psfc::cdb;
constexpr double pi = std::numbers::pi;
constexpr double inf = std::numeric_limits<double>::infinity();

namespace {

struct ExactArithmetic {
  ExactArithmetic() { fl::fuzzylite::setMachEps(0.0); }  // no 1e-6 tolerance in comparisons
};
const ExactArithmetic exact_arithmetic;

// A zero-order Takagi-Sugeno engine: inputs with terms, outputs v and omega with one Constant
// per rule, WeightedAverage, rules "if A is a and B is b then v is r and omega is r".
class Oracle {
 public:
  Oracle(TNorm t) : engine_(std::make_unique<fl::Engine>("oracle")) {
    v_ = output("v");
    omega_ = output("omega");
    block_ = new fl::RuleBlock("rules");
    if (t == TNorm::min) {
      block_->setConjunction(new fl::Minimum);
    } else {
      block_->setConjunction(new fl::AlgebraicProduct);
    }
    block_->setImplication(fl::null);
    block_->setActivation(new fl::General);
    engine_->addRuleBlock(block_);
  }
  fl::InputVariable* input(const std::string& name, double lo, double hi) {
    auto* in = new fl::InputVariable(name, lo, hi);
    engine_->addInputVariable(in);
    return in;
  }
  void rule(const std::string& name, const std::string& antecedent, double v, double omega) {
    v_->addTerm(new fl::Constant(name, v));
    omega_->addTerm(new fl::Constant(name, omega));
    rules_.push_back("if " + antecedent + " then v is " + name + " and omega is " + name);
  }
  void finish() {
    for (const auto& r : rules_) block_->addRule(fl::Rule::parse(r, engine_.get()));
    std::string status;
    REQUIRE(engine_->isReady(&status));
  }
  Command run(const std::string& a, double x, const std::string& b, double y) {
    engine_->setInputValue(a, x);
    engine_->setInputValue(b, y);
    engine_->process();
    return {v_->getValue(), omega_->getValue()};
  }

 private:
  fl::OutputVariable* output(const std::string& name) {
    auto* out = new fl::OutputVariable(name, -1.0, 1.0);
    out->setAggregation(fl::null);
    out->setDefuzzifier(new fl::WeightedAverage(fl::WeightedAverage::TakagiSugeno));
    out->setDefaultValue(0.0);
    engine_->addOutputVariable(out);
    return out;
  }
  std::unique_ptr<fl::Engine> engine_;
  fl::OutputVariable* v_;
  fl::OutputVariable* omega_;
  fl::RuleBlock* block_;
  std::vector<std::string> rules_;
};

// The goal engine, from the rule list in behaviours.hpp.
std::unique_ptr<Oracle> goal_oracle(const GoalParams& p, TNorm t) {
  auto o = std::make_unique<Oracle>(t);
  auto* d = o->input("d_goal", 0.0, 15.0);
  d->addTerm(new fl::Trapezoid("near", -inf, -inf, p.near_full_m, p.near_zero_m));
  d->addTerm(new fl::Trapezoid("far", p.near_full_m, p.near_zero_m, inf, inf));
  auto* a = o->input("delta_goal", -pi, pi);
  a->addTerm(new fl::Triangle("ahead", -p.side_peak_rad, 0.0, p.side_peak_rad));
  a->addTerm(new fl::Triangle("left", 0.0, p.side_peak_rad, p.behind_full_rad));
  a->addTerm(new fl::Triangle("right", -p.behind_full_rad, -p.side_peak_rad, 0.0));
  a->addTerm(new fl::Trapezoid("behind_left", p.side_peak_rad, p.behind_full_rad, inf, inf));
  a->addTerm(new fl::Trapezoid("behind_right", -inf, -inf, -p.behind_full_rad, -p.side_peak_rad));
  o->rule("r1", "d_goal is far and delta_goal is ahead", p.v_far_ahead_mps, 0.0);
  o->rule("r2", "d_goal is far and delta_goal is left", p.v_far_side_mps, p.omega_far_side_radps);
  o->rule("r3", "d_goal is far and delta_goal is right", p.v_far_side_mps, -p.omega_far_side_radps);
  o->rule("r4", "d_goal is near and delta_goal is ahead", p.v_near_ahead_mps, 0.0);
  o->rule("r5", "d_goal is near and delta_goal is left", p.v_near_side_mps, p.omega_near_side_radps);
  o->rule("r6", "d_goal is near and delta_goal is right", p.v_near_side_mps, -p.omega_near_side_radps);
  o->rule("r7", "delta_goal is behind_left", p.v_behind_mps, p.omega_behind_radps);
  o->rule("r8", "delta_goal is behind_right", p.v_behind_mps, -p.omega_behind_radps);
  o->finish();
  return o;
}

// lwall (mirror = false) or rwall (mirror = true: same terms, omega negated).
std::unique_ptr<Oracle> wall_oracle(const WallParams& p, TNorm t, bool mirror) {
  auto o = std::make_unique<Oracle>(t);
  const double lo = p.reference_m - p.distance_band_m, hi = p.reference_m + p.distance_band_m;
  auto* d = o->input("distance", 0.0, 5.0);
  d->addTerm(new fl::Trapezoid("close", -inf, -inf, lo, p.reference_m));
  d->addTerm(new fl::Triangle("hold", lo, p.reference_m, hi));
  d->addTerm(new fl::Trapezoid("far", p.reference_m, hi, inf, inf));
  auto* a = o->input("angle", -5.0, 5.0);
  a->addTerm(new fl::Trapezoid("toward", -inf, -inf, -p.angle_band_m, 0.0));
  a->addTerm(new fl::Triangle("parallel", -p.angle_band_m, 0.0, p.angle_band_m));
  a->addTerm(new fl::Trapezoid("away", 0.0, p.angle_band_m, inf, inf));
  const char* rows[] = {"close", "hold", "far"};
  const char* cols[] = {"toward", "parallel", "away"};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const double omega = p.omega_radps[3 * r + c];
      o->rule(std::string("r") + rows[r] + cols[c],
              std::string("distance is ") + rows[r] + " and angle is " + cols[c], p.v_mps[3 * r + c],
              mirror ? -omega : omega);
    }
  }
  o->finish();
  return o;
}

std::unique_ptr<Oracle> obs_oracle(const ObsParams& p, TNorm t) {
  auto o = std::make_unique<Oracle>(t);
  auto* f = o->input("front", 0.0, 5.0);
  f->addTerm(new fl::Trapezoid("very_near", -inf, -inf, p.very_near_full_m, p.very_near_zero_m));
  f->addTerm(new fl::Trapezoid("clear", p.very_near_full_m, p.very_near_zero_m, inf, inf));
  auto* b = o->input("balance", -5.0, 5.0);
  b->addTerm(new fl::Trapezoid("right_freer", -inf, -inf, -p.balance_band_m, 0.0));
  b->addTerm(new fl::Triangle("balanced", -p.balance_band_m, 0.0, p.balance_band_m));
  b->addTerm(new fl::Trapezoid("left_freer", 0.0, p.balance_band_m, inf, inf));
  o->rule("r1", "front is clear and balance is left_freer", p.v_clear_turn_mps, p.omega_clear_turn_radps);
  o->rule("r2", "front is clear and balance is balanced", p.v_clear_balanced_mps, p.omega_clear_balanced_radps);
  o->rule("r3", "front is clear and balance is right_freer", p.v_clear_turn_mps, -p.omega_clear_turn_radps);
  o->rule("r4", "front is very_near and balance is left_freer", p.v_very_near_mps, p.omega_very_near_turn_radps);
  o->rule("r5", "front is very_near and balance is balanced", p.v_very_near_mps, p.omega_very_near_balanced_radps);
  o->rule("r6", "front is very_near and balance is right_freer", p.v_very_near_mps, -p.omega_very_near_turn_radps);
  o->finish();
  return o;
}

// A grid over [lo, hi] plus every breakpoint, its neighbours, and the midpoints between
// breakpoints (so each flank is crossed at its ends and inside).
std::vector<double> grid(double lo, double hi, int n, std::vector<double> breakpoints) {
  std::vector<double> out;
  for (int i = 0; i <= n; ++i) out.push_back(lo + (hi - lo) * i / n);
  std::sort(breakpoints.begin(), breakpoints.end());
  for (std::size_t i = 0; i < breakpoints.size(); ++i) {
    const double b = breakpoints[i];
    out.insert(out.end(), {b, std::nextafter(b, -inf), std::nextafter(b, inf), b - 1e-3, b + 1e-3});
    if (i + 1 < breakpoints.size()) {
      const double next = breakpoints[i + 1];
      out.insert(out.end(), {0.25 * b + 0.75 * next, 0.5 * (b + next), 0.75 * b + 0.25 * next});
    }
  }
  return out;
}

// Default parameters and a perturbed set (so agreement is not an accident of round numbers).
std::vector<BehaviourParams> parameter_sets() {
  BehaviourParams a;
  BehaviourParams b;
  std::vector<double> v = b.to_vector();
  const auto bounds = BehaviourParams::parameter_bounds();
  const auto names = BehaviourParams::parameter_names();
  for (std::size_t i = 0; i < v.size(); ++i) {
    // Consequents: move inside their bounds; breakpoints: scale slightly.
    const bool consequent = names[i].find(".v_") != std::string::npos || names[i].find(".omega_") != std::string::npos;
    if (consequent) {
      v[i] = bounds[i].first + (bounds[i].second - bounds[i].first) * std::fmod(0.37 * (i + 1), 1.0);
    } else {
      v[i] *= 1.0 + 0.013 * static_cast<double>(i % 5);
    }
  }
  b = BehaviourParams::from_vector(v);
  // A tuned table as the optimiser writes one: a repaired point of the search box, carried in the
  // table's "behaviour_parameters" and read back through the table reader.
  std::vector<double> box(v.size());
  for (std::size_t i = 0; i < box.size(); ++i) {
    box[i] = bounds[i].first + (bounds[i].second - bounds[i].first) * std::fmod(0.61 * static_cast<double>(i + 3), 1.0);
  }
  RuleTable tuned = sfcr();
  tuned.behaviours = BehaviourParams::repaired(box);
  const RuleTable loaded = rule_table_from_json(nlohmann::json::parse(rule_table_text(tuned)), "tuned.json");
  std::vector<BehaviourParams> sets = {a, b, loaded.behaviours.value()};
#ifdef PSFC_TUNED_TABLE
  // The committed tuned table (results/behaviours.json), as psfc-eval and the controller load it.
  sets.push_back(load_rule_table(PSFC_TUNED_TABLE).behaviours.value());
#endif
  return sets;
}

}  // namespace

TEST_CASE("ORACLE: fuzzylite 6.0 engines agree with libcdb to 1e-12", "[oracle][fuzzylite]") {
  for (const BehaviourParams& params : parameter_sets()) {
    for (TNorm t : {TNorm::min, TNorm::product}) {
      INFO((t == TNorm::min ? "min" : "product"));
      const GoalParams& g = params.goal;
      auto goal = goal_oracle(g, t);
      const auto ds = grid(0.0, 6.0, 60, {g.near_full_m, g.near_zero_m});
      const auto as = grid(-pi, pi, 72, {-g.behind_full_rad, -g.side_peak_rad, 0.0, g.side_peak_rad, g.behind_full_rad});
      int n = 0;
      for (double d : ds) {
        for (double a : as) {
          const Command want = goal->run("d_goal", d, "delta_goal", a);
          const Command got = goal_command(g, d, a, t);
          INFO("goal d " << d << " delta " << a);
          REQUIRE(got.v_mps == Approx(want.v_mps).margin(1e-12).epsilon(0));
          REQUIRE(got.omega_radps == Approx(want.omega_radps).margin(1e-12).epsilon(0));
          ++n;
        }
      }
      CHECK(n > 5000);

      const WallParams& w = params.wall;
      auto lwall = wall_oracle(w, t, false);
      auto rwall = wall_oracle(w, t, true);
      const auto dist = grid(0.0, 1.5, 30,
                             {w.reference_m - w.distance_band_m, w.reference_m, w.reference_m + w.distance_band_m});
      const auto angle = grid(-1.0, 1.0, 40, {-w.angle_band_m, 0.0, w.angle_band_m});
      for (double d : dist) {
        for (double a : angle) {
          INFO("wall distance " << d << " angle " << a);
          const Command l_want = lwall->run("distance", d, "angle", a);
          const Command l_got = lwall_command(w, d, a, t);
          REQUIRE(l_got.v_mps == Approx(l_want.v_mps).margin(1e-12).epsilon(0));
          REQUIRE(l_got.omega_radps == Approx(l_want.omega_radps).margin(1e-12).epsilon(0));
          const Command r_want = rwall->run("distance", d, "angle", a);
          const Command r_got = rwall_command(w, d, a, t);
          REQUIRE(r_got.v_mps == Approx(r_want.v_mps).margin(1e-12).epsilon(0));
          REQUIRE(r_got.omega_radps == Approx(r_want.omega_radps).margin(1e-12).epsilon(0));
        }
      }

      const ObsParams& o = params.obs;
      auto obs = obs_oracle(o, t);
      const auto fronts = grid(0.0, 1.5, 30, {o.very_near_full_m, o.very_near_zero_m});
      const auto balances = grid(-1.5, 1.5, 60, {-o.balance_band_m, 0.0, o.balance_band_m});
      for (double f : fronts) {
        for (double b : balances) {
          INFO("obs front " << f << " balance " << b);
          const Command want = obs->run("front", f, "balance", b);
          const Command got = obs_command(o, f, b, t);
          REQUIRE(got.v_mps == Approx(want.v_mps).margin(1e-12).epsilon(0));
          REQUIRE(got.omega_radps == Approx(want.omega_radps).margin(1e-12).epsilon(0));
        }
      }
    }
  }
}

TEST_CASE("FLL export: fuzzylite imports it and reproduces libcdb", "[fll][fuzzylite]") {
  for (const BehaviourParams& params : parameter_sets()) {
    for (TNorm t : {TNorm::min, TNorm::product}) {
      for (Behaviour b : {Behaviour::obs, Behaviour::lwall, Behaviour::rwall, Behaviour::goal}) {
        const std::string fll = to_fll(params, b, t);
        INFO(fll);
        std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(fll));
        std::string status;
        REQUIRE(engine->isReady(&status));
        REQUIRE(engine->numberOfInputVariables() == 2);
        REQUIRE(engine->numberOfOutputVariables() == 2);
        REQUIRE(engine->getRuleBlock(0)->getConjunction()->className() ==
                (t == TNorm::min ? "Minimum" : "AlgebraicProduct"));
        fl::InputVariable* x = engine->getInputVariable(0);
        fl::InputVariable* y = engine->getInputVariable(1);
        fl::OutputVariable* v = engine->getOutputVariable("v");
        fl::OutputVariable* omega = engine->getOutputVariable("omega");
        for (double a = -0.05; a <= 6.0; a += 0.0437) {
          for (double c = -pi; c <= pi; c += 0.0491) {
            x->setValue(a);
            y->setValue(c);
            engine->process();
            BehaviourInputs in{};
            in.goal_distance_m = a;
            in.goal_bearing_rad = c;
            in.left_distance_m = in.right_distance_m = in.front_distance_m = a;
            in.left_wall_angle_m = in.right_wall_angle_m = in.front_balance_m = c;
            BehaviourParams with_t = params;
            with_t.t_norm = t;
            const Command got = behaviour_command(with_t, b, in);
            REQUIRE(got.v_mps == Approx(v->getValue()).margin(1e-12).epsilon(0));
            REQUIRE(got.omega_radps == Approx(omega->getValue()).margin(1e-12).epsilon(0));
          }
        }
      }
    }
  }
  // The names a fuzzylite user sees.
  const std::string goal = to_fll(BehaviourParams{}, Behaviour::goal);
  CHECK_THAT(goal, Catch::Contains("Engine: goal"));
  CHECK_THAT(goal, Catch::Contains("term: near Trapezoid -inf -inf 0.3 1"));
  CHECK_THAT(goal, Catch::Contains("defuzzifier: WeightedAverage TakagiSugeno"));
  CHECK_THAT(goal, Catch::Contains("rule: if d_goal is far and delta_goal is ahead then v is far_ahead and omega is far_ahead"));
  CHECK_THAT(to_fll(BehaviourParams{}, Behaviour::rwall), Catch::Contains("InputVariable: d_right"));
}
