// Tuning the behaviours: the repair rule that makes any point of the box valid, the coding that
// picks parameters by name, and rule tables that carry the behaviours they were tuned with.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "psfc/cdb/cdb.hpp"

using namespace psfc::cdb;

namespace {

// A point of the box from a counter-based stream (no library generator: the same on every libc).
std::vector<double> box_point(std::uint64_t seed) {
  const auto bounds = BehaviourParams::parameter_bounds();
  std::vector<double> x;
  std::uint64_t state = seed * 0x9E3779B97F4A7C15ull + 1;
  for (const auto& [lo, hi] : bounds) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double u = static_cast<double>(state >> 11) / 9007199254740992.0;
    x.push_back(lo + (hi - lo) * u);
  }
  return x;
}

}  // namespace

TEST_CASE("repair: every point of the box becomes valid, and repairing again changes nothing", "[behaviours][repair]") {
  const auto bounds = BehaviourParams::parameter_bounds();
  int invalid_before = 0;
  for (std::uint64_t seed = 1; seed <= 500; ++seed) {
    const std::vector<double> x = box_point(seed);
    try {
      (void)BehaviourParams::from_vector(x);
    } catch (const std::invalid_argument&) {
      ++invalid_before;
    }
    const BehaviourParams p = BehaviourParams::repaired(x);
    REQUIRE_NOTHROW(p.validate());
    const std::vector<double> y = p.to_vector();
    CHECK(BehaviourParams::repaired(y) == p);
  }
  CHECK(invalid_before > 100);  // the box is mostly invalid as it is: repair has work to do
}

TEST_CASE("repair: a valid point of the box comes back unchanged, out-of-order pairs are sorted", "[behaviours][repair]") {
  const BehaviourParams defaults;
  CHECK(BehaviourParams::repaired(defaults.to_vector()) == defaults);

  BehaviourParams swapped = defaults;
  std::swap(swapped.goal.near_full_m, swapped.goal.near_zero_m);  // 1.0 and 0.3
  const BehaviourParams r = BehaviourParams::repaired(swapped.to_vector());
  CHECK(r.goal.near_full_m == 0.3);
  CHECK(r.goal.near_zero_m == 1.0);

  std::vector<double> x = defaults.to_vector();
  const auto names = BehaviourParams::parameter_names();
  auto at = [&](const std::string& name) -> double& {
    return x[static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin())];
  };
  at("obs.very_near_full_m") = 0.7;
  at("obs.very_near_zero_m") = 0.7;         // equal: no ramp at all
  at("goal.side_peak_rad") = 0.0;           // must be positive
  at("goal.behind_full_rad") = 0.0;
  at("wall.v_mps[2]") = 3.0;                // beyond the speed limit
  at("goal.omega_behind_radps") = -7.0;     // beyond the turn limit
  const BehaviourParams q = BehaviourParams::repaired(x);
  CHECK(q.obs.very_near_full_m == 0.7);
  CHECK(q.obs.very_near_zero_m == Approx(0.7 + BehaviourParams::kRepairGap));
  CHECK(q.goal.side_peak_rad == BehaviourParams::kRepairGap);
  CHECK(q.goal.behind_full_rad == Approx(2 * BehaviourParams::kRepairGap));
  CHECK(q.wall.v_mps[2] == kMaxSpeedMps);
  CHECK(q.goal.omega_behind_radps == -kMaxTurnRateRadps);

  x[0] = std::nan("");
  CHECK_THROWS_WITH(BehaviourParams::repaired(x), Catch::Contains("goal.near_full_m is not finite"));
  CHECK_THROWS_WITH(BehaviourParams::repaired(std::vector<double>(3, 0.0)), Catch::Contains("expected 43 numbers"));
}

TEST_CASE("behaviour coding: names, groups and prefixes select parameters in their order", "[behaviours][coding]") {
  CHECK(BehaviourCoding().empty());
  CHECK(BehaviourCoding::all().dimension() == BehaviourParams::parameter_names().size());
  const BehaviourCoding goal = BehaviourCoding::select({"goal"});
  CHECK(goal.dimension() == 12);
  CHECK(goal.names().front() == "goal.near_full_m");
  CHECK(BehaviourCoding::select({"goal.*"}) == goal);
  const BehaviourCoding mixed = BehaviourCoding::select({"wall.v_mps[*", "goal.near_zero_m", "obs.v_*"});
  std::vector<std::string> want = {"goal.near_zero_m"};
  for (int i = 0; i < 9; ++i) want.push_back("wall.v_mps[" + std::to_string(i) + "]");
  for (const char* n : {"obs.v_clear_turn_mps", "obs.v_clear_balanced_mps", "obs.v_very_near_mps"}) want.push_back(n);
  CHECK(mixed.names() == want);  // parameter order, not pattern order
  CHECK(mixed.bounds().front() == std::make_pair(0.0, 3.0));
  CHECK_THROWS_WITH(BehaviourCoding::select({"goal", "gaol"}), Catch::Contains("\"gaol\" matches no parameter"));
  CHECK_THROWS_WITH(BehaviourCoding::select({}), Catch::Contains("no pattern"));
}

TEST_CASE("behaviour coding: decode sets only the selected numbers, repaired, encode reads them back", "[behaviours][coding]") {
  BehaviourParams base;
  base.t_norm = TNorm::product;
  base.obs.v_clear_turn_mps = 0.2;
  const BehaviourCoding goal_speeds = BehaviourCoding::select({"goal.v_*", "goal.near_full_m"});
  std::vector<double> x = goal_speeds.encode(base);
  REQUIRE(x.size() == 6);
  CHECK(goal_speeds.decode(base, x) == base);
  x[0] = 2.0;  // goal.near_full_m above goal.near_zero_m (1.0): repaired by sorting the pair
  x[1] = 0.45;
  const BehaviourParams p = goal_speeds.decode(base, x);
  CHECK(p.goal.near_full_m == 1.0);
  CHECK(p.goal.near_zero_m == 2.0);
  CHECK(p.goal.v_far_ahead_mps == 0.45);
  CHECK(p.obs == base.obs);  // untouched
  CHECK(p.t_norm == TNorm::product);
  CHECK_THROWS_WITH(goal_speeds.decode(base, std::vector<double>(2, 0.1)), Catch::Contains("expected 6 numbers"));
}

TEST_CASE("rule table: behaviour parameters travel with the table, a table without them drives the defaults", "[rule_table][behaviours]") {
  RuleTable tuned = sfcr();
  BehaviourParams b;
  b.goal.near_full_m = 0.45;
  b.goal.v_near_ahead_mps = 0.3;
  b.wall.omega_radps[4] = 0.1;
  b.t_norm = TNorm::product;
  tuned.behaviours = b;
  const std::string text = rule_table_text(tuned);
  CHECK_THAT(text, Catch::Contains("\"behaviour_parameters\""));
  const RuleTable back = rule_table_from_json(nlohmann::json::parse(text), "tuned.json");
  REQUIRE(back.behaviours.has_value());
  CHECK(*back.behaviours == b);
  CHECK_THAT(rule_table_text(sfcr()), !Catch::Contains("behaviour_parameters"));
  CHECK_FALSE(rule_table_from_json(nlohmann::json::parse(rule_table_text(sfcr())), "sfcr.json").behaviours);

  // The controller takes the table's behaviours; an explicit set overrides them.
  CHECK(Controller(back).behaviours() == b);
  CHECK(Controller(sfcr()).behaviours() == BehaviourParams{});
  CHECK(Controller(back, BehaviourParams{}).behaviours() == BehaviourParams{});
  Percept p{};
  p.sonar_m.fill(5.0);
  p.target_x_m = 0.6;  // near the target, ahead: NEAR & AHEAD drives the speed
  CHECK(Controller(back).command(p).v_mps != Controller(sfcr()).command(p).v_mps);

  // Bad parameters name the file and the path.
  nlohmann::json bad = nlohmann::json::parse(text);
  bad["behaviour_parameters"]["goal"]["near_zero_m"] = 0.1;
  CHECK_THROWS_WITH(rule_table_from_json(bad, "bad.json"), Catch::Contains("bad.json") && Catch::Contains("/behaviour_parameters"));
  bad["behaviour_parameters"] = {{"goal", {{"nope", 1}}}};
  CHECK_THROWS_WITH(rule_table_from_json(bad, "bad.json"), Catch::Contains("/behaviour_parameters/goal"));
}
