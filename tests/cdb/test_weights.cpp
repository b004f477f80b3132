// SPEC §4.3 behaviour weights (eq. 4), §4.4 fusion (eq. 6), the zero-weight case, the controller.
#include <catch2/catch.hpp>

#include <numbers>
#include <random>

#include "psfc/cdb/cdb.hpp"
#include "random_percept.hpp"

using namespace psfc::cdb;
constexpr double pi = std::numbers::pi;

namespace {
Percept free_space_percept() {
  Percept p{};
  p.sonar_m.fill(5.0);
  p.target_x_m = 3.0;  // 3 m straight ahead
  return p;
}
Percept random_percept(std::mt19937_64& rng) {
  // Half the sonars near the context breakpoints, half anywhere in range.
  std::uniform_real_distribution<double> range(0.1, 1.6), far(0.1, 5.0);
  std::bernoulli_distribution pick(0.5);
  return psfc::test::random_percept(rng, [&](auto& g) { return pick(g) ? range(g) : far(g); }, {-3.0, 3.0, pi});
}
}  // namespace

TEST_CASE("the paper's example particle in free space: only the goal has weight", "[weights]") {
  // r = [00000 00000 00000 -1-1-1 0 0] (a bbc7 particle).
  const std::vector<int> particle = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, -1, -1, 0, 0};
  const BbcRules rules = bbc_rules_from_particle(7, particle);
  const ContextInputs x = context_inputs(free_space_percept());
  const auto mu = context_memberships(x, Memberships{});
  for (int b = 0; b < 3; ++b) CHECK(rule_weight(rules.codes[b], mu, TNorm::min) == 0.0);
  CHECK(rule_weight(rules.codes[3], mu, TNorm::min) == 1.0);  // min(1-0, 1-0, 1-0)
  CHECK(rule_weight(rules.codes[3], mu, TNorm::product) == 1.0);

  // In the controller (SFCR uses the same goal code): free space is bbc0, goal alone, weight 1,
  // so the fused command is the goal behaviour's own command.
  const Controller controller(sfcr());
  const StepTrace t = controller.step(free_space_percept());
  CHECK(t.bbc == 0);
  CHECK(t.weights == std::array<double, 4>{0.0, 0.0, 0.0, 1.0});
  CHECK_FALSE(t.zero_weight);
  const Command goal = goal_command(BehaviourParams{}.goal, 3.0, 0.0, TNorm::min);
  CHECK(t.command == goal);
  CHECK(t.command.v_mps == 0.5);  // far and aligned: full speed
  CHECK(t.command.omega_radps == 0.0);
}

TEST_CASE("weights with min and with product by hand", "[weights]") {
  const std::array<double, 5> mu = {0.25, 0.5, 0.8, 1.0, 0.0};
  const RuleCode a = {1, -1, 1, 0, 0};  // 0.25, 1-0.5, 0.8
  CHECK(rule_weight(a, mu, TNorm::min) == 0.25);
  CHECK(rule_weight(a, mu, TNorm::product) == Approx(0.25 * 0.5 * 0.8).epsilon(1e-15));
  const RuleCode b = {0, 0, -1, -1, -1};  // 1-0.8, 1-1, 1-0
  CHECK(rule_weight(b, mu, TNorm::min) == 0.0);
  CHECK(rule_weight(b, mu, TNorm::product) == 0.0);
  const RuleCode c = {0, 0, 0, 0, -1};  // a single negation: 1 - 0
  CHECK(rule_weight(c, mu, TNorm::min) == 1.0);
  const RuleCode d = {-1, 0, 1, 0, 0};  // 0.75, 0.8
  CHECK(rule_weight(d, mu, TNorm::min) == 0.75);
  CHECK(rule_weight(d, mu, TNorm::product) == Approx(0.6).epsilon(1e-15));
}

TEST_CASE("an all-zero code has weight 0 and not the T-norm identity", "[weights]") {
  const RuleCode zero = {0, 0, 0, 0, 0};
  for (const auto& mu : {std::array<double, 5>{0, 0, 0, 0, 0}, std::array<double, 5>{1, 1, 1, 1, 1},
                         std::array<double, 5>{0.3, 0.9, 0.1, 0.5, 0.7}}) {
    CHECK(rule_weight(zero, mu, TNorm::min) == 0.0);
    CHECK(rule_weight(zero, mu, TNorm::product) == 0.0);
  }
}

TEST_CASE("eq. 6 fusion by hand", "[fusion]") {
  {
    const Fused f = fuse({0.5, 0.0, 0.25, 0.25}, {Command{0.2, 1.0}, Command{9.0, 9.0},
                                                  Command{0.4, -1.0}, Command{0.0, 0.5}});
    CHECK_FALSE(f.zero_weight);
    CHECK(f.command.v_mps == Approx(0.2).epsilon(1e-15));         // (0.1 + 0.1 + 0) / 1
    CHECK(f.command.omega_radps == Approx(0.375).epsilon(1e-15));  // (0.5 - 0.25 + 0.125) / 1
  }
  {
    const Fused f = fuse({0.2, 0.6, 0.0, 0.0}, {Command{0.5, 0.0}, Command{0.1, 1.0}, Command{}, Command{}});
    CHECK(f.command.v_mps == Approx(0.2).epsilon(1e-15));   // (0.1 + 0.06) / 0.8
    CHECK(f.command.omega_radps == Approx(0.75).epsilon(1e-15));  // 0.6 / 0.8
  }
  {
    const Fused f = fuse({0.0, 0.0, 0.0, 0.3}, {Command{}, Command{}, Command{}, Command{0.37, -0.2}});
    CHECK(f.command.v_mps == Approx(0.37).epsilon(1e-15));  // one behaviour: its own command
    CHECK(f.command.omega_radps == Approx(-0.2).epsilon(1e-15));
  }
  {
    const Fused f = fuse({0.0, 0.0, 0.0, 0.0}, {Command{0.4, 0.4}, Command{0.4, 0.4}, Command{0.4, 0.4}, Command{0.4, 0.4}});
    CHECK(f.zero_weight);
    CHECK(f.command == Command{0.0, 0.0});
  }
}

TEST_CASE("every weight zero: the command is zero and the step says so", "[controller]") {
  RuleTable table = sfcr();
  table.bbcs[0].codes[3] = {0, 0, 0, 0, 0};  // bbc0: goal never fires
  const Controller controller(table);
  const StepTrace t = controller.step(free_space_percept());
  CHECK(t.bbc == 0);
  CHECK(t.zero_weight);
  CHECK(t.command == Command{0.0, 0.0});
  CHECK(controller.command(free_space_percept()) == Command{0.0, 0.0});
  CHECK(controller.summary(free_space_percept()).zero_weight);
  // The goal's own command is still reported.
  CHECK(t.behaviour_commands[3].v_mps == 0.5);
}

TEST_CASE("behaviours the bbc does not activate get weight 0 whatever their codes", "[controller]") {
  RuleTable table = sfcr();
  table.bbcs[0].codes[0] = {0, 0, 0, 0, -1};  // obs is not active in bbc0
  table.bbcs[0].codes[1] = {0, 0, 0, 1, 1};
  const StepTrace t = Controller(table).step(free_space_percept());
  CHECK(t.bbc == 0);
  CHECK(t.weights[0] == 0.0);
  CHECK(t.weights[1] == 0.0);
  CHECK(t.weights[3] == 1.0);
}

TEST_CASE("the controller step follows SPEC 4.2-4.4 recomputed independently", "[controller]") {
  // SFCR by hand: obs = NEAR(d_front), lwall = NEAR(d_left), rwall = NEAR(d_right),
  // goal = min(1-NEAR(d_front), 1-NEAR(d_left), 1-NEAR(d_right)); active by bbc.
  const Controller controller(sfcr());
  std::mt19937_64 rng(42);
  std::array<int, 8> seen{};
  for (int i = 0; i < 3000; ++i) {
    const Percept p = random_percept(rng);
    const StepTrace t = controller.step(p);
    auto near = [](double d, double a, double b) { return d <= a ? 1.0 : d >= b ? 0.0 : (b - d) / (b - a); };
    const double nf = near(t.inputs.d_front_m, 0.8, 1.2);
    const double nl = near(t.inputs.d_left_m, 0.4, 0.8);
    const double nr = near(t.inputs.d_right_m, 0.4, 0.8);
    const int bbc = 4 * (nf > 0) + 2 * (nl > 0) + (nr > 0);
    REQUIRE(t.bbc == bbc);
    ++seen[bbc];
    const std::array<double, 4> w = {(bbc & 4) ? nf : 0.0, (bbc & 2) ? nl : 0.0, (bbc & 1) ? nr : 0.0,
                                     std::min({1 - nf, 1 - nl, 1 - nr})};
    for (int b = 0; b < 4; ++b) REQUIRE(t.weights[b] == Approx(w[b]).margin(1e-15).epsilon(0));
    double sw = 0, sv = 0, so = 0;
    for (int b = 0; b < 4; ++b) {
      sw += w[b];
      sv += w[b] * t.behaviour_commands[b].v_mps;
      so += w[b] * t.behaviour_commands[b].omega_radps;
    }
    if (sw == 0) {
      REQUIRE(t.zero_weight);
      REQUIRE(t.command == Command{0.0, 0.0});
    } else {
      REQUIRE_FALSE(t.zero_weight);
      REQUIRE(t.command.v_mps == Approx(sv / sw).margin(1e-12).epsilon(0));
      REQUIRE(t.command.omega_radps == Approx(so / sw).margin(1e-12).epsilon(0));
    }
    // command() and summary() are the hot paths of the same step: identical bits.
    const Command c = controller.command(p);
    REQUIRE(c.v_mps == t.command.v_mps);
    REQUIRE(c.omega_radps == t.command.omega_radps);
    const StepSummary s = controller.summary(p);
    REQUIRE(s.command == t.command);
    REQUIRE(s.bbc == t.bbc);
    REQUIRE(s.zero_weight == t.zero_weight);
    REQUIRE(s.inputs.d_left_m == t.inputs.d_left_m);
    REQUIRE(s.inputs.d_goal_m == t.inputs.d_goal_m);
  }
  for (int k = 0; k < 8; ++k) CHECK(seen[k] > 0);  // the sample covered every bbc
}

TEST_CASE("product T-norm in the context rules", "[controller]") {
  RuleTable table = sfcr();
  table.t_norm = TNorm::product;
  Percept p = free_space_percept();
  p.sonar_m[4] = 0.6;   // d_left: NEAR 0.5
  p.sonar_m[12] = 0.7;  // d_right: NEAR 0.25
  const StepTrace t = Controller(table).step(p);
  CHECK(t.bbc == 3);
  CHECK(t.weights[3] == Approx(0.5 * 0.75).epsilon(1e-15));  // (1-0)(1-0.5)(1-0.25)
  table.t_norm = TNorm::min;
  CHECK(Controller(table).step(p).weights[3] == Approx(0.5).epsilon(1e-15));
}

TEST_CASE("set_bbc_rules swaps one bbc's codes", "[controller]") {
  Controller controller(sfcr());
  BbcRules r;
  r.codes[3] = {0, 0, 0, 0, 1};  // goal weight = ALIGNED
  controller.set_bbc_rules(0, r);
  CHECK(controller.rules().bbcs[0] == r);
  CHECK(controller.rules().bbcs[1] == sfcr().bbcs[1]);
  Percept p = free_space_percept();
  p.target_x_m = 3.0 * std::cos(pi / 32);
  p.target_y_m = 3.0 * std::sin(pi / 32);  // half of c = pi/16 off the heading
  CHECK(controller.step(p).weights[3] == Approx(0.5).epsilon(1e-12));
  CHECK_THROWS_AS(controller.set_bbc_rules(8, r), std::invalid_argument);
}

TEST_CASE("the threshold theta comes from the table", "[controller]") {
  RuleTable table = sfcr();
  table.bbc_threshold = 0.5;
  Percept p = free_space_percept();
  p.sonar_m[0] = 1.05;  // NEAR(d_front) = 0.375
  CHECK(Controller(table).step(p).bbc == 0);
  p.sonar_m[0] = 0.9;  // 0.75
  CHECK(Controller(table).step(p).bbc == 4);
}
